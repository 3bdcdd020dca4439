#include "tools/view/view_state.h"
#include "common/channels.h"

#include "common/geometry.h"
#include "tools/lib/control_messages.h"
#include "tools/lib/csv_export.h"
#include "tools/view/json_writer.h"

#include "helmsman/event_t.hpp"
#include "helmsman/heartbeat_t.hpp"
#include "helmsman/situation_t.hpp"
#include "common/messages.h"

#include <cmath>
#include <exception>

namespace helmsman::view {

namespace {

// Decodes `data` into `msg`; false when it does not decode (truncated,
// another type's fingerprint, garbage). LCM's decode returns < 0 on failure;
// a throwing allocation of an absurd array count is caught as well.
template <typename T>
bool decode(const void* data, int size, T& msg) {
  try {
    return msg.decode(data, 0, size) == size;
  } catch (const std::exception&) {
    return false;
  }
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

const char* role_name(int role) {
  switch (role) {
    case situation_t::ROLE_GIVE_WAY: return "give_way";
    case situation_t::ROLE_STAND_ON: return "stand_on";
    default: return "none";
  }
}

void write_polygons(JsonWriter& w, const std::vector<polygon_t>& polys) {
  w.begin_array();
  for (const polygon_t& p : polys) {
    w.begin_array();
    for (int i = 0; i < p.num_points && i < static_cast<int>(p.x_m.size()); ++i) w.point(p.x_m[i], p.y_m[i]);
    w.end_array();
  }
  w.end_array();
}

}  // namespace

bool ViewState::adopt_run(const std::string& run_id) {
  if (run_id_.empty() && config_.run_id.empty()) run_id_ = run_id;
  if (run_id_.empty()) run_id_ = config_.run_id;
  return run_id == run_id_;
}

bool ViewState::on_message(const std::string& channel, const void* data, int size) {
  // Decode, count a failure, and apply a message of the run shown.
  auto take = [&](auto msg, bool may_adopt, auto apply) {
    if (!decode(data, size, msg)) {
      ++bad_messages_;
      return false;
    }
    const bool ours = may_adopt ? adopt_run(msg.run_id) : (!run_id_.empty() && msg.run_id == run_id_);
    if (ours) apply(msg);
    return ours;
  };
  if (channel == channels::kScenario) return take(scenario_t{}, true, [&](const scenario_t& m) { on_scenario(m); });
  if (channel == channels::kWorldState) return take(world_state_t{}, true, [&](const world_state_t& m) { on_world(m); });
  if (starts_with(channel, channels::kRoutePrefix))
    return take(route_t{}, false, [&](const route_t& m) { on_route(m); });
  if (starts_with(channel, channels::kPlannerDebugPrefix))
    return take(planner_debug_t{}, false, [&](const planner_debug_t& m) { on_debug(m); });
  if (channel == channels::kEvents) return take(event_t{}, false, [&](const event_t& m) { on_event(m); });
  if (channel == channels::kHeartbeat)
    return take(heartbeat_t{}, false, [&](const heartbeat_t& m) {
      if (m.process == "helmsman_replay" && !replay_) {
        replay_ = true;
        ++version_;
      }
    });
  return false;
}

void ViewState::on_scenario(const scenario_t& m) {
  if (has_scenario_) return;  // republished every second for late joiners
  scenario_ = m;
  has_scenario_ = true;
  ++scenario_version_;
  ++version_;
}

void ViewState::on_world(const world_state_t& m) {
  ++world_states_received_;
  if (has_world_ && m.tick == world_.tick) {
    // A resend (lock-step wait, paused): only the paused flag can change.
    // The page is still told, so that it sees the clock is alive but stopped.
    world_.paused = m.paused;
    ++version_;
    return;
  }
  const bool jumped_back = has_world_ && m.tick < world_.tick;  // a replay seeked backwards
  world_ = m;
  has_world_ = true;
  const double t_s = to_seconds(m.utime);
  for (const ship_state_t& s : m.ships) {
    ShipExtras& e = extras_[s.name];
    if (jumped_back) {
      e.trail.clear();
      e.last_trail_t_s = -1e300;
    }
    if (t_s - e.last_trail_t_s >= config_.trail_spacing_s) {
      e.trail.push_back({s.x_m, s.y_m});
      e.last_trail_t_s = t_s;
      while (static_cast<int>(e.trail.size()) > config_.trail_points) e.trail.pop_front();
    }
  }
  ++version_;
}

void ViewState::on_route(const route_t& m) {
  ShipExtras& e = extras_[m.ship];
  e.route = m;
  e.has_route = true;
  ++version_;
}

void ViewState::on_debug(const planner_debug_t& m) {
  ShipExtras& e = extras_[m.ship];
  e.plan.clear();
  for (const plan_node_t& n : m.nodes)
    if (n.chosen) e.plan.push_back({n.x_m, n.y_m});
  e.plan_valid = m.plan_valid;
  e.debug_utime = m.utime;
  e.debug_situations.clear();
  for (const situation_t& s : m.situations) e.debug_situations.push_back({s.rule, s.other_ship, s.role});
  ++version_;
}

void ViewState::on_event(const event_t& m) {
  if (m.kind == event_t::KIND_SITUATION_START && !m.ship.empty())
    extras_[m.ship].event_situations[m.rule + "/" + m.other] = {m.rule, m.other, situation_t::ROLE_NONE};
  if (m.kind == event_t::KIND_SITUATION_END && !m.ship.empty())
    extras_[m.ship].event_situations.erase(m.rule + "/" + m.other);
  events_.push_back(m);
  ++events_total_;
  while (static_cast<int>(events_.size()) > config_.events_kept) events_.pop_front();
  ++version_;
}

std::string ViewState::scenario_json() const {
  JsonWriter w;
  w.begin_object().key("type").value("scenario").key("run_id").value(run_id_);
  w.key("known").value(has_scenario_);
  w.key("name").value(scenario_.name);
  w.key("area_length_m").value(scenario_.area_length_m, 1).key("area_width_m").value(scenario_.area_width_m, 1);
  w.key("dt_s").value(scenario_.dt_s, 4);
  w.key("land");
  write_polygons(w, scenario_.land);
  w.key("navmesh");
  write_polygons(w, scenario_.navmesh);
  w.key("tsas").begin_array();
  for (const tsa_t& t : scenario_.tsas) {
    w.begin_object().key("name").value(t.name);
    w.key("center").point(t.center_x_m, t.center_y_m);
    w.key("angle_rad").value(t.angle_rad, 6).key("length_m").value(t.length_m, 1);
    w.key("width_m").value(t.width_m, 1).key("separation_width_m").value(t.separation_width_m, 1);
    w.end_object();
  }
  w.end_array();
  w.key("classes").begin_array();
  for (const vessel_class_t& c : scenario_.classes) {
    w.begin_object().key("name").value(c.name).key("type").value(static_cast<int>(c.type));
    w.key("length_m").value(c.length_m, 2).key("beam_m").value(c.beam_m, 2);
    w.key("v_min_mps").value(c.v_min_mps, 2).key("v_max_mps").value(c.v_max_mps, 2);
    w.key("navmesh");
    write_polygons(w, c.navmesh);
    w.end_object();
  }
  w.end_array();
  w.key("ships").begin_array();
  for (const ship_info_t& s : scenario_.ships) {
    w.begin_object().key("name").value(s.name).key("class").value(s.vessel_class);
    w.key("control").value(control_mode_name(s.control_mode)).end_object();
  }
  w.end_array();
  w.end_object();
  return w.str();
}

std::string ViewState::state_json() const {
  JsonWriter w;
  w.begin_object().key("type").value("state").key("run_id").value(run_id_);
  w.key("has_world").value(has_world_);
  w.key("tick").value(static_cast<long long>(world_.tick));
  w.key("t_s").value(to_seconds(world_.utime), 2);
  w.key("paused").value(static_cast<bool>(world_.paused));
  w.key("replay").value(replay_);
  w.key("controls_allowed").value(config_.controls_allowed);
  w.key("world_states_received").value(static_cast<long long>(world_states_received_));
  w.key("bad_messages").value(static_cast<long long>(bad_messages_));
  w.key("ships").begin_array();
  for (const ship_state_t& s : world_.ships) {
    w.begin_object().key("name").value(s.name).key("class").value(s.vessel_class);
    w.key("type").value(static_cast<int>(s.type));
    w.key("x_m").value(s.x_m, 2).key("y_m").value(s.y_m, 2);
    w.key("heading_rad").value(s.heading_rad, 5).key("speed_mps").value(s.speed_mps, 3);
    // For people: nautical degrees, rounded to 0.1 (359.96 reads 0.0, not 360.0).
    const double course_deg = std::round(heading_rad_to_nautical_deg(s.heading_rad) * 10.0) / 10.0;
    w.key("course_deg").value(course_deg >= 360.0 ? 0.0 : course_deg, 1);
    w.key("turn_rate_radps").value(s.turn_rate_radps, 5);
    w.key("length_m").value(s.length_m, 2).key("beam_m").value(s.beam_m, 2);
    w.key("control").value(control_mode_name(s.control_mode)).key("collided").value(static_cast<bool>(s.collided));
    w.key("trail").begin_array();
    const auto it = extras_.find(s.name);
    if (it != extras_.end())
      for (const TrailPoint& p : it->second.trail) w.point(p.x_m, p.y_m, 1);
    w.end_array().end_object();
  }
  w.end_array();

  const double now_s = to_seconds(world_.utime);
  w.key("routes").begin_object();
  for (const auto& [name, e] : extras_) {
    if (!e.has_route) continue;
    w.key(name).begin_object().key("valid").value(static_cast<bool>(e.route.valid)).key("reason").value(e.route.reason);
    w.key("goal").point(e.route.goal_x_m, e.route.goal_y_m);
    w.key("path").begin_array();
    for (size_t i = 0; i < e.route.path_x_m.size() && i < e.route.path_y_m.size(); ++i)
      w.point(e.route.path_x_m[i], e.route.path_y_m[i], 1);
    w.end_array().end_object();
  }
  w.end_object();
  w.key("plans").begin_object();
  for (const auto& [name, e] : extras_) {
    if (e.plan.empty()) continue;
    w.key(name).begin_array();
    for (const TrailPoint& p : e.plan) w.point(p.x_m, p.y_m, 1);
    w.end_array();
  }
  w.end_object();
  w.key("situations").begin_object();
  for (const auto& [name, e] : extras_) {
    const bool fresh = e.debug_utime >= 0 && now_s - to_seconds(e.debug_utime) <= config_.debug_fresh_s;
    w.key(name).begin_array();
    auto write = [&](const Situation& s) {
      w.begin_object().key("rule").value(s.rule).key("other").value(s.other).key("role").value(role_name(s.role));
      w.end_object();
    };
    if (fresh) {
      for (const Situation& s : e.debug_situations) write(s);
    } else {
      for (const auto& kv : e.event_situations) write(kv.second);
    }
    w.end_array();
  }
  w.end_object();
  w.key("events_total").value(static_cast<long long>(events_total_));
  w.key("events").begin_array();
  for (const event_t& e : events_) {
    w.begin_object().key("t_s").value(to_seconds(e.utime), 1);
    w.key("kind").value(helmsman::event_kind_name(e.kind)).key("source").value(e.source);
    w.key("ship").value(e.ship).key("other").value(e.other).key("rule").value(e.rule).key("text").value(e.text);
    w.end_object();
  }
  w.end_array();
  w.end_object();
  return w.str();
}

}  // namespace helmsman::view
