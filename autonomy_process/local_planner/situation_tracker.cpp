#include "autonomy_process/local_planner/situation_tracker.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>
#include <sstream>

namespace helmsman {

namespace {

// Stands in for a rule set without a manoeuvre: never acts.
class NoManoeuvre : public ManoeuvreRule {
 public:
  const char* tag() const override { return "none"; }
  void process(const WorldView&, const std::vector<ManoeuvreDemand>&, BehaviorData&) override {}
  const ManoeuvreState& state() const override { return state_; }
  void clear() override {}

 private:
  ManoeuvreState state_;
};

}  // namespace

SituationTracker::SituationTracker(const std::map<std::string, double>& params)
    : SituationTracker(std::move(standard_rule_set(params).encounters)) {}

SituationTracker::SituationTracker(EncounterRules rules)
    : rules_(std::move(rules.encounter)),
      last_moment_(std::move(rules.last_moment)),
      visibility_(std::move(rules.visibility)),
      manoeuvre_(rules.manoeuvre ? std::move(rules.manoeuvre) : std::make_unique<NoManoeuvre>()) {}

const EncounterRule* SituationTracker::rule_by_tag(const std::string& tag) const {
  for (const auto& r : rules_)
    if (tag == r->tag()) return r.get();
  if (is_visibility_rule(tag)) return visibility_.get();
  return nullptr;
}

const char* SituationTracker::phrase(const Situation& s) const {
  const EncounterRule* r = rule_by_tag(s.rule);
  if (!r && last_moment_ && s.rule == last_moment_->tag()) r = last_moment_.get();
  return r ? r->phrase(s) : "situation with";
}

bool SituationTracker::is_visibility_rule(const std::string& tag) const {
  return visibility_ && tag == visibility_->tag();
}

bool SituationTracker::update_sight(const WorldView& world, const ShipSnapshot& other) {
  if (!visibility_) return true;
  const auto it = in_sight_.find(other.name);
  const bool sight = visibility_->in_sight(world, other, it != in_sight_.end() && it->second);
  in_sight_[other.name] = sight;
  return sight;
}

void SituationTracker::emit(SituationEvent::Kind kind, const Situation& s, double t_s, const std::string& why,
                            const Entry* entry) {
  SituationEvent e;
  e.kind = kind;
  e.rule = s.rule;
  e.other_ship = s.other_ship;
  e.role = s.role;
  e.t_s = t_s;
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(0);
  os << s.rule << ' ' << phrase(s) << ' ' << s.other_ship << ": ";
  if (kind == SituationEvent::Kind::start) {
    os << to_string(s.role) << ", d_cpa " << s.d_cpa_m << " m in " << s.t_cpa_s << " s";
    if (!why.empty()) os << "; " << why;
  } else {
    os << "ended (" << why << ")";
    if (entry && std::isfinite(entry->min_range_m))
      os << ", CPA achieved " << entry->min_range_m << " m at " << entry->min_range_t_s << " s";
  }
  e.text = os.str();
  events_.push_back(std::move(e));
}

void SituationTracker::emit_decision(const WorldView& world, const std::vector<ManoeuvreDemand>& demands) {
  const ManoeuvreState& m = manoeuvre_->state();
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(0);
  os << manoeuvre_->tag() << " manoeuvre";
  if (m.plans > 1) os << " (leg " << m.plans << ")";
  os << ": ";
  if (m.alteration_rad != 0.0)
    os << std::abs(m.alteration_rad) * 180.0 / kPi << " deg to " << (m.alteration_rad < 0.0 ? "starboard" : "port");
  else
    os << "course kept";
  if (std::isfinite(m.speed_limit_mps)) {
    os.precision(1);
    os << " at " << m.speed_limit_mps << " m/s";
    os.precision(0);
  } else {
    os << " at full speed";
  }
  os << ", for";
  std::string first;
  for (size_t i = 0; i < demands.size(); ++i) {
    const std::string& n = demands[i].other->name;
    if (first.empty()) first = n;
    os << (i ? "; " : " ") << n;
    const auto it = entries_.find(n);
    if (it != entries_.end()) {
      const Entry& e = it->second;
      if (e.last_moment) {
        os << " (" << last_moment_->clause(*e.last_moment) << ", stand-on acts";
      } else if (e.encounter) {
        os << " (" << e.encounter->rule << ' ' << to_string(e.encounter->role);
        if (e.encounter->role == Role::stand_on) os << ", rule 2(b): own gives way to another, so passes her clear too";
      } else {
        os << " (";
      }
      os << ")";
    }
    if (i < m.predicted_m.size() && std::isfinite(m.predicted_m[i]))
      os << " predicted CPA " << m.predicted_m[i] << " m";
  }
  SituationEvent e;
  e.kind = SituationEvent::Kind::decision;
  e.rule = manoeuvre_->tag();
  e.other_ship = demands.size() == 1 ? first : std::string();
  e.role = Role::give_way;
  e.t_s = world.t_s;
  e.text = os.str();
  events_.push_back(std::move(e));
}

void SituationTracker::process(const WorldView& world, BehaviorData& data) {
  forget_departed(world);
  // 1. Alg. 4 start / end for every ship, and the rule-17 layer's.
  update_situations(world);
  // 2. Rule 8: one manoeuvre for all give-way situations.
  run_manoeuvre(world, manoeuvre_demands(world), data);
  // 3. Processing.
  process_situations(world, data);
}

void SituationTracker::forget_departed(const WorldView& world) {
  // Ships that left the world end their situations.
  std::set<std::string> present;
  for (const ShipSnapshot& o : world.others) present.insert(o.name);
  for (auto it = in_sight_.begin(); it != in_sight_.end();)
    it = present.count(it->first) ? std::next(it) : in_sight_.erase(it);
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (present.count(it->first)) {
      ++it;
      continue;
    }
    if (it->second.encounter) emit(SituationEvent::Kind::end, *it->second.encounter, world.t_s, "ship gone", &it->second);
    if (it->second.last_moment)
      emit(SituationEvent::Kind::end, *it->second.last_moment, world.t_s, "ship gone", &it->second);
    it = entries_.erase(it);
  }
}

void SituationTracker::update_situations(const WorldView& world) {
  for (const ShipSnapshot& other : world.others) {
    if (other.name == world.own.name) continue;
    const bool sight = update_sight(world, other);
    Entry& e = entries_[other.name];
    if (e.encounter || e.last_moment) {
      const double range = (other.position_m - world.own.position_m).norm();
      if (range < e.min_range_m) {
        e.min_range_m = range;
        e.min_range_t_s = world.t_s;
      }
      // Each situation's own CPA achieved, for its end test (past_and_clear).
      for (std::optional<Situation>* s : {&e.encounter, &e.last_moment})
        if (*s) (*s)->min_range_m = std::min((*s)->min_range_m, range);
    }
    update_encounter(world, other, sight, e);
    update_last_moment(world, other, sight, e);
    if (!e.encounter && !e.last_moment) entries_.erase(other.name);
  }
}

void SituationTracker::update_encounter(const WorldView& world, const ShipSnapshot& other, bool sight, Entry& e) {
  if (e.encounter) {
    const EncounterRule* r = rule_by_tag(e.encounter->rule);
    // Rules 12-18 bind ships in sight of one another, rule 19 the others.
    const bool wrong_set = is_visibility_rule(e.encounter->rule) == sight;
    if (!r || wrong_set || r->end(world, other, *e.encounter)) {
      emit(SituationEvent::Kind::end, *e.encounter, world.t_s,
           !r ? "rule removed" : wrong_set ? (sight ? "in sight" : "not in sight") : "passed and clear", &e);
      e.encounter.reset();
    }
  } else if (!sight) {
    std::optional<Situation> s = visibility_->start(world, other);
    if (s && visibility_->end(world, other, *s)) s.reset();
    if (s) {
      e.encounter = std::move(s);
      emit(SituationEvent::Kind::start, *e.encounter, world.t_s, "");
    }
  } else {
    for (const auto& r : rules_) {
      std::optional<Situation> s = r->start(world, other);
      // A situation its own end test closes at once is over before it
      // began (e.g. a ship already left behind that still closes in from
      // astern): started anyway it ended and began again every cycle.
      if (s && r->end(world, other, *s)) s.reset();
      if (s) {
        e.encounter = std::move(s);
        e.other_heading0_rad = other.heading_rad;
        e.other_speed0_mps = other.speed_mps;
        if (!e.last_moment) {
          e.min_range_m = (other.position_m - world.own.position_m).norm();
          e.min_range_t_s = world.t_s;
        }
        emit(SituationEvent::Kind::start, *e.encounter, world.t_s, "");
        break;
      }
    }
  }
}

void SituationTracker::update_last_moment(const WorldView& world, const ShipSnapshot& other, bool sight,
                                          Entry& e) {
  // The rule-17 layer, only in sight and while own is not the give-way ship.
  if (!last_moment_) return;
  const bool may_act = sight && (!e.encounter || e.encounter->role != Role::give_way);
  if (e.last_moment) {
    if (!may_act || last_moment_->end(world, other, *e.last_moment)) {
      emit(SituationEvent::Kind::end, *e.last_moment, world.t_s,
           may_act ? "danger passed" : !sight ? "not in sight" : "own gives way", &e);
      e.last_moment.reset();
    }
    return;
  }
  if (!may_act) return;
  // 17(b) first (the last moment), then 17(a)(ii) for a stand-on
  // encounter whose give-way ship is not acting.
  std::string why = "17(b): collision cannot be avoided by her action alone";
  std::optional<Situation> s = last_moment_->start(world, other);
  if (!s && e.encounter)
    s = last_moment_->start_not_acting(world, other, *e.encounter, e.other_heading0_rad, e.other_speed0_mps, &why);
  if (s && last_moment_->end(world, other, *s)) s.reset();
  if (s) {
    e.last_moment = std::move(s);
    if (!e.encounter) {
      e.min_range_m = (other.position_m - world.own.position_m).norm();
      e.min_range_t_s = world.t_s;
    }
    emit(SituationEvent::Kind::start, *e.last_moment, world.t_s, why);
  }
}

std::vector<ManoeuvreDemand> SituationTracker::manoeuvre_demands(const WorldView& world) {
  // One manoeuvre for all give-way situations, the stand-on vessel's action
  // (rule17.manoeuvre), and, while own gives way to one, its stand-on ships
  // (rule 2(b), see the header).
  std::vector<ManoeuvreDemand> demands;
  bool gives_way = false;
  for (const ShipSnapshot& other : world.others) {
    const auto it = entries_.find(other.name);
    if (it == entries_.end()) continue;
    const Entry& e = it->second;
    ManoeuvreDemand d;
    d.other = &other;
    if (e.encounter && e.encounter->role == Role::give_way && !is_visibility_rule(e.encounter->rule)) {
      // (rule 19 situations shape no rule-8 manoeuvre: see the header)
      const EncounterRule* r = rule_by_tag(e.encounter->rule);
      if (r) d.passing = r->passing_demand(world, other, *e.encounter);
      demands.push_back(d);
      gives_way = true;
    } else if (e.last_moment && by_manoeuvre(*e.last_moment)) {
      // 17(c): never to port for a vessel on own's port side.
      d.passing.starboard_only = relative_bearing_rad(world.own, other) > 0.0;
      d.stand_on = true;
      demands.push_back(d);
    }
  }
  for (const ShipSnapshot& other : world.others) {
    const auto it = entries_.find(other.name);
    if (it == entries_.end() || it->second.last_moment || !it->second.encounter ||
        it->second.encounter->role != Role::stand_on || !(gives_way || it->second.departed))
      continue;
    it->second.departed = true;
    ManoeuvreDemand d;
    d.other = &other;
    d.stand_on = true;
    demands.push_back(d);
  }
  return demands;
}

void SituationTracker::run_manoeuvre(const WorldView& world, const std::vector<ManoeuvreDemand>& demands,
                                     BehaviorData& data) {
  manoeuvre_->process(world, demands, data);
  if (!manoeuvre_->active()) {
    decisions_seen_ = 0;
  } else if (manoeuvre_->state().plans != decisions_seen_) {
    decisions_seen_ = manoeuvre_->state().plans;
    emit_decision(world, demands);
  }
}

void SituationTracker::process_situations(const WorldView& world, BehaviorData& data) {
  // A stand-on situation keeps its course (rule 17(a)(i)) unless the
  // last-moment layer acts for it, or own is manoeuvring for another ship
  // (the manoeuvre keeps that one no closer than it would come anyway).
  for (const ShipSnapshot& other : world.others) {
    const auto it = entries_.find(other.name);
    if (it == entries_.end()) continue;
    Entry& e = it->second;
    if (e.last_moment && !by_manoeuvre(*e.last_moment)) last_moment_->process(world, other, *e.last_moment, data);
    if (!e.encounter) continue;
    const bool stand_on = e.encounter->role == Role::stand_on;
    if (stand_on && (e.last_moment || manoeuvre_->active())) continue;
    const std::string note = e.encounter->note;
    rule_by_tag(e.encounter->rule)->process(world, other, *e.encounter, data);
    // A new note of the rule (what it decided and why): reported once.
    if (!e.encounter->note.empty() && e.encounter->note != note) {
      SituationEvent ev;
      ev.kind = SituationEvent::Kind::decision;
      ev.rule = e.encounter->rule;
      ev.other_ship = e.encounter->other_ship;
      ev.role = e.encounter->role;
      ev.t_s = world.t_s;
      ev.text = e.encounter->rule + ' ' + e.encounter->note;
      events_.push_back(std::move(ev));
    }
  }
}

std::vector<SituationEvent> SituationTracker::take_events() {
  std::vector<SituationEvent> out;
  out.swap(events_);
  return out;
}

std::vector<Situation> SituationTracker::active_situations() const {
  std::vector<Situation> out;
  for (const auto& [name, e] : entries_) {
    if (e.encounter) out.push_back(*e.encounter);
    if (e.last_moment) out.push_back(*e.last_moment);
  }
  return out;
}

const Situation* SituationTracker::encounter_with(const std::string& other_ship) const {
  const auto it = entries_.find(other_ship);
  return it != entries_.end() && it->second.encounter ? &*it->second.encounter : nullptr;
}

const Situation* SituationTracker::last_moment_with(const std::string& other_ship) const {
  const auto it = entries_.find(other_ship);
  return it != entries_.end() && it->second.last_moment ? &*it->second.last_moment : nullptr;
}

}  // namespace helmsman
