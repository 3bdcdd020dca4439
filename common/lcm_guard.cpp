#include "common/lcm_guard.h"
#include "common/channels.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <set>
#include <stdexcept>
#include <utility>

namespace helmsman {

namespace {

// Collects the first problem of a message; each check is a no-op once one
// was found, so a validator reads as a flat list of checks.
class Check {
 public:
  bool ok() const { return why_.empty(); }
  std::string result() const { return why_; }

  void fail(const std::string& what) {
    if (ok()) why_ = what;
  }
  void finite(const char* field, double v) {
    if (ok() && !std::isfinite(v)) why_ = std::string(field) + " is not finite";
  }
  void coordinate(const char* field, double v) {
    finite(field, v);
    if (ok() && std::fabs(v) > kMaxAbsCoordinate_m) why_ = std::string(field) + " is out of range";
  }
  void positive(const char* field, double v) {
    finite(field, v);
    if (ok() && !(v > 0.0)) why_ = std::string(field) + " must be > 0";
  }
  void non_negative(const char* field, double v) {
    finite(field, v);
    if (ok() && v < 0.0) why_ = std::string(field) + " must be >= 0";
  }
  void in_range(const char* field, int64_t v, int64_t lo, int64_t hi) {
    if (ok() && (v < lo || v > hi))
      why_ = std::string(field) + " " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
             std::to_string(hi) + "]";
  }
  template <class V>
  void count(const char* field, int32_t n, const V& v) {
    if (ok() && (n < 0 || static_cast<std::size_t>(n) != v.size()))
      why_ = std::string(field) + " " + std::to_string(n) + " does not match its array (" +
             std::to_string(v.size()) + ")";
  }
  void points(const char* field, int32_t n, const std::vector<double>& x, const std::vector<double>& y) {
    count(field, n, x);
    count(field, n, y);
    for (std::size_t i = 0; ok() && i < x.size(); ++i) {
      coordinate("x_m", x[i]);
      coordinate("y_m", y[i]);
    }
  }
  // Prefixes the problem found by a nested check, e.g. "ships[3]: ...".
  void nested(const std::string& where, const std::string& why) {
    if (ok() && !why.empty()) why_ = where + ": " + why;
  }

 private:
  std::string why_;
};

std::string check_ship_state(const ship_state_t& s) {
  Check c;
  if (s.name.empty()) c.fail("name is empty");
  c.in_range("type", s.type, vessel_class_t::TYPE_POWER_DRIVEN, vessel_class_t::TYPE_CONSTRAINED_BY_DRAUGHT);
  c.in_range("control_mode", s.control_mode, ship_state_t::CONTROL_AUTONOMOUS, ship_state_t::CONTROL_COURSE_KEEPING);
  c.positive("length_m", s.length_m);
  c.positive("beam_m", s.beam_m);
  c.coordinate("x_m", s.x_m);
  c.coordinate("y_m", s.y_m);
  c.finite("heading_rad", s.heading_rad);
  c.finite("speed_mps", s.speed_mps);
  c.finite("turn_rate_radps", s.turn_rate_radps);
  return c.result();
}

std::string check_environment(const environment_t& e) {
  Check c;
  c.finite("wind_x_mps", e.wind_x_mps);
  c.finite("wind_y_mps", e.wind_y_mps);
  c.finite("current_x_mps", e.current_x_mps);
  c.finite("current_y_mps", e.current_y_mps);
  c.finite("sight_ratio", e.sight_ratio);
  if (c.ok() && (e.sight_ratio < 0.0 || e.sight_ratio > 1.0)) c.fail("sight_ratio must be in [0, 1]");
  return c.result();
}

std::string check_polygon(const polygon_t& p) {
  Check c;
  c.points("num_points", p.num_points, p.x_m, p.y_m);
  return c.result();
}

template <class V, class F>
void check_each(Check& c, const char* field, const V& v, F&& f) {
  for (std::size_t i = 0; c.ok() && i < v.size(); ++i) {
    const std::string why = f(v[i]);
    if (!why.empty()) c.nested(std::string(field) + "[" + std::to_string(i) + "]", why);
  }
}

// task_t without the envelope (also nested in ship_info_t).
std::string check_task_body(const task_t& m) {
  Check c;
  c.in_range("kind", m.kind, task_t::KIND_NONE, task_t::KIND_SHUTTLE);
  c.non_negative("dwell_s", m.dwell_s);
  c.points("num_points", m.num_points, m.x_m, m.y_m);
  if (c.ok() && (m.kind == task_t::KIND_MOVE_TO || m.kind == task_t::KIND_WAYPOINTS) && m.num_points < 1)
    c.fail("no points");
  if (c.ok() && m.kind == task_t::KIND_SHUTTLE && m.num_points < 2) c.fail("a shuttle needs 2 points");
  return c.result();
}

}  // namespace

std::string validate(const command_t& m) {
  Check c;
  c.in_range("tick", m.tick, 0, INT64_MAX);
  c.finite("v_target_mps", m.v_target_mps);
  c.finite("a_mps2", m.a_mps2);
  c.finite("psi_target_rad", m.psi_target_rad);
  c.finite("omega_radps", m.omega_radps);
  return c.result();
}

std::string validate(const control_handover_t& m) {
  Check c;
  c.in_range("mode", m.mode, ship_state_t::CONTROL_AUTONOMOUS, ship_state_t::CONTROL_COURSE_KEEPING);
  // NaN means "keep the current one" (helmsman_ctl handover SHIP manual).
  if (std::isinf(m.course_rad)) c.fail("course_rad is infinite");
  if (std::isinf(m.speed_mps)) c.fail("speed_mps is infinite");
  return c.result();
}

std::string validate(const event_t& m) {
  Check c;
  c.in_range("kind", m.kind, event_t::KIND_INFO, event_t::KIND_CONTROL_REJECTED);
  c.coordinate("x_m", m.x_m);
  c.coordinate("y_m", m.y_m);
  return c.result();
}

std::string validate(const heartbeat_t& m) {
  Check c;
  c.in_range("state", m.state, heartbeat_t::STATE_STARTING, heartbeat_t::STATE_STOPPING);
  c.in_range("tick", m.tick, -1, INT64_MAX);  // -1: nothing handled yet
  return c.result();
}

std::string validate(const planner_debug_t& m) {
  Check c;
  c.count("num_sources", m.num_sources, m.sources);
  c.count("num_nodes", m.num_nodes, m.nodes);
  c.count("num_situations", m.num_situations, m.situations);
  for (std::size_t i = 0; c.ok() && i < m.sources.size(); ++i) {
    const potential_source_t& s = m.sources[i];
    c.count("sources[].num_points", s.num_points, s.x_m);
    c.count("sources[].num_points", s.num_points, s.y_m);
  }
  for (std::size_t i = 0; c.ok() && i < m.nodes.size(); ++i) {
    const plan_node_t& n = m.nodes[i];
    c.in_range("nodes[].parent", n.parent, -1, m.num_nodes - 1);
    c.finite("nodes[].t_s", n.t_s);
    c.coordinate("nodes[].x_m", n.x_m);
    c.coordinate("nodes[].y_m", n.y_m);
  }
  for (std::size_t i = 0; c.ok() && i < m.situations.size(); ++i)
    c.in_range("situations[].role", m.situations[i].role, situation_t::ROLE_NONE, situation_t::ROLE_STAND_ON);
  return c.result();
}

std::string validate(const route_t& m) {
  Check c;
  c.count("num_polygons", m.num_polygons, m.polygon_ids);
  c.count("num_gates", m.num_gates, m.gate_ax_m);
  c.count("num_gates", m.num_gates, m.gate_ay_m);
  c.count("num_gates", m.num_gates, m.gate_bx_m);
  c.count("num_gates", m.num_gates, m.gate_by_m);
  c.points("num_path", m.num_path, m.path_x_m, m.path_y_m);
  for (int32_t id : m.polygon_ids) c.in_range("polygon_ids[]", id, 0, INT32_MAX);
  for (std::size_t i = 0; c.ok() && i < m.gate_ax_m.size(); ++i) {
    c.coordinate("gate_ax_m", m.gate_ax_m[i]);
    c.coordinate("gate_ay_m", m.gate_ay_m[i]);
    c.coordinate("gate_bx_m", m.gate_bx_m[i]);
    c.coordinate("gate_by_m", m.gate_by_m[i]);
  }
  return c.result();
}

std::string validate(const scenario_t& m) {
  Check c;
  c.positive("area_length_m", m.area_length_m);
  c.positive("area_width_m", m.area_width_m);
  c.positive("dt_s", m.dt_s);
  c.count("num_land", m.num_land, m.land);
  c.count("num_navmesh", m.num_navmesh, m.navmesh);
  c.count("num_tsas", m.num_tsas, m.tsas);
  c.count("num_classes", m.num_classes, m.classes);
  c.count("num_ships", m.num_ships, m.ships);
  check_each(c, "land", m.land, check_polygon);
  check_each(c, "navmesh", m.navmesh, check_polygon);
  check_each(c, "tsas", m.tsas, [](const tsa_t& t) {
    Check n;
    n.coordinate("center_x_m", t.center_x_m);
    n.coordinate("center_y_m", t.center_y_m);
    n.finite("angle_rad", t.angle_rad);
    n.positive("length_m", t.length_m);
    n.positive("width_m", t.width_m);
    n.non_negative("separation_width_m", t.separation_width_m);
    return n.result();
  });
  std::set<std::string> class_names;
  check_each(c, "classes", m.classes, [&class_names](const vessel_class_t& v) {
    Check n;
    class_names.insert(v.name);
    n.in_range("type", v.type, vessel_class_t::TYPE_POWER_DRIVEN, vessel_class_t::TYPE_CONSTRAINED_BY_DRAUGHT);
    n.positive("length_m", v.length_m);
    n.positive("beam_m", v.beam_m);
    n.non_negative("height_m", v.height_m);
    n.finite("v_min_mps", v.v_min_mps);
    n.finite("v_max_mps", v.v_max_mps);
    n.positive("a_max_mps2", v.a_max_mps2);
    n.finite("a_min_mps2", v.a_min_mps2);
    n.positive("omega_max_radps", v.omega_max_radps);
    n.finite("tau_wind", v.tau_wind);
    n.finite("tau_current", v.tau_current);
    n.count("num_navmesh", v.num_navmesh, v.navmesh);
    n.count("num_params", v.num_params, v.params);
    check_each(n, "navmesh", v.navmesh, check_polygon);
    for (const param_t& p : v.params) n.finite("params[].value", p.value);
    return n.result();
  });
  check_each(c, "ships", m.ships, [&class_names](const ship_info_t& s) {
    Check n;
    if (s.name.empty()) n.fail("name is empty");
    if (n.ok() && !class_names.count(s.vessel_class)) n.fail("vessel class '" + s.vessel_class + "' not in the scenario");
    n.in_range("control_mode", s.control_mode, ship_state_t::CONTROL_AUTONOMOUS, ship_state_t::CONTROL_COURSE_KEEPING);
    n.nested("task", check_task_body(s.task));
    return n.result();
  });
  return c.result();
}

std::string validate(const sim_control_t& m) {
  Check c;
  // SEEK is for helmsman_replay; the simulator rejects it, as it rejects
  // steps < 1 and speed factors <= 0, with an answer to the sender.
  c.in_range("action", m.action, sim_control_t::ACTION_PAUSE, sim_control_t::ACTION_SEEK);
  if (m.action == sim_control_t::ACTION_SET_SPEED_FACTOR) c.finite("speed_factor", m.speed_factor);
  return c.result();
}

std::string validate(const sim_status_t& m) {
  Check c;
  c.in_range("tick", m.tick, 0, INT64_MAX);
  c.in_range("clock_mode", m.clock_mode, sim_status_t::CLOCK_MODE_LOCKSTEP, sim_status_t::CLOCK_MODE_REALTIME);
  c.in_range("phase", m.phase, sim_status_t::PHASE_STARTING, sim_status_t::PHASE_FINISHED);
  c.positive("speed_factor", m.speed_factor);
  c.count("num_ships", m.num_ships, m.ships);
  check_each(c, "ships", m.ships, [](const ship_status_t& s) {
    Check n;
    if (s.name.empty()) n.fail("name is empty");
    n.in_range("control_mode", s.control_mode, ship_state_t::CONTROL_AUTONOMOUS, ship_state_t::CONTROL_COURSE_KEEPING);
    n.in_range("lag_ticks", s.lag_ticks, -1, INT32_MAX);
    n.in_range("max_lag_ticks", s.max_lag_ticks, -1, INT32_MAX);
    n.nested("task", check_task_body(s.task));
    return n.result();
  });
  return c.result();
}

std::string validate(const task_t& m) { return check_task_body(m); }

std::string validate(const world_state_t& m) {
  Check c;
  c.in_range("tick", m.tick, 0, INT64_MAX);
  c.in_range("utime", m.utime, 0, INT64_MAX);
  c.nested("environment", check_environment(m.environment));
  c.count("num_ships", m.num_ships, m.ships);
  check_each(c, "ships", m.ships, check_ship_state);
  if (c.ok() && m.ships.size() > 1) {  // sorted pointers: no copies of the names
    std::vector<const std::string*> names;
    names.reserve(m.ships.size());
    for (const ship_state_t& s : m.ships) names.push_back(&s.name);
    std::sort(names.begin(), names.end(), [](const std::string* a, const std::string* b) { return *a < *b; });
    for (std::size_t i = 1; c.ok() && i < names.size(); ++i)
      if (*names[i] == *names[i - 1]) c.fail("ship '" + *names[i] + "' twice");
  }
  return c.result();
}

std::optional<std::string> peek_run_id(const void* data, std::size_t size) {
  static const int64_t kHashes[] = {
      command_t::getHash(),   control_handover_t::getHash(), event_t::getHash(),   heartbeat_t::getHash(),
      planner_debug_t::getHash(), route_t::getHash(),        scenario_t::getHash(), sim_control_t::getHash(),
      sim_status_t::getHash(),    task_t::getHash(),         world_state_t::getHash()};
  const auto* b = static_cast<const unsigned char*>(data);
  auto be = [b](std::size_t at, int n) {
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v = (v << 8) | b[at + static_cast<std::size_t>(i)];
    return v;
  };
  // hash (8) + utime (8) + string length (4), then the string with its NUL
  if (size < 20) return std::nullopt;
  const auto hash = static_cast<int64_t>(be(0, 8));
  bool known = false;
  for (int64_t h : kHashes) known = known || h == hash;
  if (!known) return std::nullopt;
  const auto len = static_cast<int32_t>(be(16, 4));
  if (len < 1 || static_cast<std::size_t>(len) > size - 20) return std::nullopt;
  return std::string(reinterpret_cast<const char*>(b + 20), static_cast<std::size_t>(len) - 1);
}

std::string regex_escape(const std::string& name) {
  std::string out;
  out.reserve(name.size() * 2);
  for (char ch : name) {
    const auto u = static_cast<unsigned char>(ch);
    const bool plain = (u >= '0' && u <= '9') || (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || u == '_' ||
                       u >= 0x80;
    if (!plain) out += '\\';
    out += ch;
  }
  return out;
}

std::string channel_regex(const std::string& channel, bool prefix) {
  return regex_escape(channel) + (prefix ? ".*" : "");
}

MessageGuard::MessageGuard(std::string process, WarnFn warn, MessageGuardOptions options, ClockFn clock)
    : process_(std::move(process)), warn_(std::move(warn)), options_(options), clock_(std::move(clock)) {
  if (!(options_.warning_interval_s > 0.0))
    throw std::invalid_argument("MessageGuardOptions::warning_interval_s must be > 0");
  if (!clock_) {
    clock_ = [] {
      using namespace std::chrono;
      return duration<double>(steady_clock::now().time_since_epoch()).count();
    };
  }
}

bool MessageGuard::handle(const std::string& channel, const void* data, std::size_t size) {
  for (std::size_t i = 0; i < routes_.size(); ++i) {
    const Route& r = routes_[i];
    if (r.prefix ? channel.compare(0, r.channel.size(), r.channel) == 0 : channel == r.channel)
      return handle_route(i, channel, data, size);
  }
  return false;
}

bool MessageGuard::handle_route(std::size_t i, const std::string& channel, const void* data, std::size_t size) {
  return routes_.at(i).handle(channel, data, size);
}

void MessageGuard::drop(const std::string& channel, const std::string& why) {
  ++dropped_;
  ChannelDrops& d = drops_[channel];
  ++d.count;
  const double now_s = clock_();
  if (d.reported > 0 && now_s - d.last_warning_s < options_.warning_interval_s) return;
  const int64_t since = d.count - d.reported;
  std::string text = "dropped a malformed message on " + channel + " (" + why + "); " + std::to_string(d.count) +
                     " dropped on " + channel + " so far";
  if (d.reported > 0) text += ", " + std::to_string(since) + " since the last warning";
  d.reported = d.count;
  d.last_warning_s = now_s;
  std::cerr << process_ << ": warning: " << text << "\n";
  if (warn_) warn_(channel, text);
}

int64_t MessageGuard::dropped(const std::string& channel) const {
  const auto it = drops_.find(channel);
  return it == drops_.end() ? 0 : it->second.count;
}

namespace {
// Reads lcm::Subscription's protected C handle through a pointer to member
// named in a derived class (the access rule allows it; no object is cast).
struct SubscriptionHandle : lcm::Subscription {
  static lcm_subscription_t* of(const lcm::Subscription& s) { return s.*(&SubscriptionHandle::c_subs); }
};
}  // namespace

bool lcm_subscribed(const lcm::Subscription* s) { return s != nullptr && SubscriptionHandle::of(*s) != nullptr; }

std::string lcm_subscribe_error(const std::string& channel) {
  return "LCM refused the subscription to '" + channel +
         "': for a udpm:// URL most likely its port is held by another socket (\"bind: Address already in use\" "
         "above); choose another port in --lcm-url";
}

namespace {
void on_raw(const lcm::ReceiveBuffer* rbuf, const std::string& channel, GuardedSubscriptions::Binding* b) {
  b->guard->handle_route(b->route, channel, rbuf->data, rbuf->data_size);
}
}  // namespace

GuardedSubscriptions::GuardedSubscriptions(lcm::LCM& lcm, MessageGuard& guard) : lcm_(lcm) {
  for (std::size_t i = 0; i < guard.routes().size(); ++i) {
    const MessageGuard::Route& r = guard.routes()[i];
    bindings_.push_back(std::make_unique<Binding>(Binding{&guard, i}));
    // A free function with a context pointer (subscribeFunction): LCM 1.3's
    // member-pointer trampoline misbehaves under GCC's -fsanitize=vptr.
    lcm::Subscription* s = lcm_.subscribeFunction(channel_regex(r.channel, r.prefix), &on_raw, bindings_.back().get());
    if (!lcm_subscribed(s)) {
      for (lcm::Subscription* done : subs_) lcm_.unsubscribe(done);
      throw std::runtime_error(lcm_subscribe_error(r.channel + (r.prefix ? "*" : "")));
    }
    s->setQueueCapacity(r.queue_capacity);
    subs_.push_back(s);
  }
}

GuardedSubscriptions::~GuardedSubscriptions() {
  for (lcm::Subscription* s : subs_) lcm_.unsubscribe(s);
}

MessageGuard::WarnFn lcm_warning_publisher(lcm::LCM& lcm, std::string run_id, std::string source) {
  return [&lcm, run_id = std::move(run_id), source = std::move(source)](const std::string&, const std::string& text) {
    event_t e{};
    e.run_id = run_id;
    e.kind = event_t::KIND_WARNING;
    e.source = source;
    e.text = text;
    lcm.publish(channels::kEvents, &e);
  };
}

}  // namespace helmsman
