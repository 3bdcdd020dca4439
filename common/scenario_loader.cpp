#include "common/scenario_loader.h"

#include "common/navmesh.h"
#include "common/geometry_tolerances.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace helmsman {
namespace {

// One YAML node with the path of keys that led to it, so every error can name
// file, line, column and field.
class Field {
 public:
  Field(const YAML::Node& node, std::string path, const std::string* file, YAML::Mark parent_mark)
      : node_(node), path_(std::move(path)), file_(file), parent_mark_(parent_mark) {}

  Field(const Field&) = default;
  // YAML::Node's operator= writes through to the referenced node; rebind instead.
  Field& operator=(const Field& o) {
    node_.reset(o.node_);
    path_ = o.path_;
    file_ = o.file_;
    parent_mark_ = o.parent_mark_;
    return *this;
  }

  [[noreturn]] void fail(const std::string& what) const { throw ScenarioError(message(what)); }
  // "file:line:column: path: what", as fail() would throw it.
  std::string message(const std::string& what) const {
    const YAML::Mark m = node_ && node_.Mark().line >= 0 ? node_.Mark() : parent_mark_;
    std::ostringstream os;
    os << *file_ << ':' << (m.line + 1) << ':' << (m.column + 1) << ": " << path_ << ": " << what;
    return os.str();
  }

  bool present() const { return node_.IsDefined() && !node_.IsNull(); }
  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }

  Field operator[](const std::string& key) const {
    if (present() && !node_.IsMap()) fail("expected a mapping with key '" + key + "'");
    const YAML::Node child = present() ? node_[key] : YAML::Node();
    return Field(child, path_.empty() ? key : path_ + "." + key, file_, mark());
  }
  Field operator[](size_t i) const {
    return Field(node_[i], path_ + "[" + std::to_string(i) + "]", file_, mark());
  }
  size_t size() const { return node_.size(); }

  // Rejects keys outside `allowed` (Drake / MOOS-IvP style: typos are errors).
  void only_keys(std::initializer_list<const char*> allowed) const {
    if (!present()) return;
    if (!node_.IsMap()) fail("expected a mapping");
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; })) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        Field(kv.first, path_.empty() ? k : path_ + "." + k, file_, mark())
            .fail("unknown key (expected one of: " + list + ")");
      }
    }
  }

  Field require() const {
    if (!present()) fail("missing required field");
    return *this;
  }

  double number() const {
    require();
    if (!node_.IsScalar()) fail("expected a number");
    double v = 0.0;
    try {
      v = node_.as<double>();
    } catch (const YAML::Exception&) {
      fail("expected a number, got '" + node_.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail("expected a finite number, got '" + node_.Scalar() + "'");
    return v;
  }
  double number_or(double dflt) const { return present() ? number() : dflt; }
  // A number in [lo, hi] ((lo, hi] with lo_open); the error states the range.
  double number_in(double lo, double hi, bool lo_open = false) const {
    const double v = number();
    if (!(lo_open ? v > lo : v >= lo) || !(v <= hi))
      fail("must be in " + std::string(lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
    return v;
  }
  double number_in_or(double dflt, double lo, double hi, bool lo_open = false) const {
    return present() ? number_in(lo, hi, lo_open) : dflt;
  }
  // (0, hi] and [lo, 0): quantities that must not be zero.
  double positive_up_to(double hi) const { return number_in(0.0, hi, true); }
  double positive_or(double dflt) const {
    const double v = number_or(dflt);
    if (!(v > 0.0)) fail("must be > 0, got " + fmt(v));
    return v;
  }
  double non_negative_or(double dflt) const {
    const double v = number_or(dflt);
    if (v < 0.0) fail("must be >= 0, got " + fmt(v));
    return v;
  }
  bool boolean_or(bool dflt) const {
    if (!present()) return dflt;
    if (!node_.IsScalar()) fail("expected true or false");
    try {
      return node_.as<bool>();
    } catch (const YAML::Exception&) {
      fail("expected true or false, got '" + node_.Scalar() + "'");
    }
  }
  std::string text() const {
    require();
    if (!node_.IsScalar()) fail("expected a string");
    return node_.Scalar();
  }
  std::string text_or(const std::string& dflt) const { return present() ? text() : dflt; }

  Vec2 point() const {
    require();
    if (!node_.IsSequence() || node_.size() != 2) fail("expected a point [x_m, y_m]");
    using scenario_limits::kMaxCoordinate_m;
    return {(*this)[0].number_in(-kMaxCoordinate_m, kMaxCoordinate_m),
            (*this)[1].number_in(-kMaxCoordinate_m, kMaxCoordinate_m)};
  }
  std::vector<Vec2> points(size_t min_count) const {
    require();
    if (!node_.IsSequence()) fail("expected a list of points [[x_m, y_m], ...]");
    if (node_.size() < min_count) fail("expected at least " + std::to_string(min_count) + " points, got " +
                                       std::to_string(node_.size()));
    std::vector<Vec2> pts;
    for (size_t i = 0; i < node_.size(); ++i) pts.push_back((*this)[i].point());
    return pts;
  }
  void sequence() const {
    require();
    if (!node_.IsSequence()) fail("expected a list");
  }

  static std::string fmt(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  }

 private:
  YAML::Mark mark() const { return node_ && node_.Mark().line >= 0 ? node_.Mark() : parent_mark_; }

  YAML::Node node_;
  std::string path_;
  const std::string* file_;
  YAML::Mark parent_mark_;
};

using namespace scenario_limits;

// An angle in [-2 pi, 2 pi].
double read_angle(const Field& f, double dflt) { return f.number_in_or(dflt, -kMaxAngle_rad, kMaxAngle_rad); }

// A velocity given as direction (where it moves towards) and speed in [0, max_speed_mps].
Vec2 read_flow(const Field& f, double max_speed_mps) {
  f.only_keys({"direction_rad", "speed_mps"});
  const double dir = read_angle(f["direction_rad"], 0.0);
  const double speed = f["speed_mps"].number_in_or(0.0, 0.0, max_speed_mps);
  return heading_vector(dir) * speed;
}

double read_sight_ratio(const Field& f, double dflt) {
  const double r = f.number_or(dflt);
  if (r < 0.0 || r > 1.0) f.fail("must be in [0, 1], got " + Field::fmt(r));
  return r;
}

// Land and navmesh polygons must be simple; orientation is normalised to CCW.
Polygon read_polygon(const Field& f) {
  Polygon poly = f.points(3);
  if (const auto problem = polygon_simplicity_problem(poly)) f.fail("polygon is not simple: " + *problem);
  if (std::abs(signed_area(poly)) <= tol::kArea_m2) f.fail("polygon has zero area");
  if (signed_area(poly) < 0.0) std::reverse(poly.begin(), poly.end());
  return poly;
}

Task read_task(const Field& f) {
  f.only_keys({"goal", "waypoints", "shuttle", "loop", "dwell_s", "unreachable"});
  Task t;
  int kinds = 0;
  if (f["goal"].present()) {
    t.kind = TaskKind::move_to;
    t.points_m = {f["goal"].point()};
    ++kinds;
  }
  if (f["waypoints"].present()) {
    t.kind = TaskKind::waypoints;
    t.points_m = f["waypoints"].points(1);
    ++kinds;
  }
  if (f["shuttle"].present()) {
    t.kind = TaskKind::shuttle;
    t.points_m = f["shuttle"].points(2);
    if (t.points_m.size() != 2) f["shuttle"].fail("expected exactly two ports [[x_m, y_m], [x_m, y_m]]");
    ++kinds;
  }
  if (kinds > 1) f.fail("give exactly one of goal, waypoints, shuttle");
  if (kinds == 0) f.fail("missing goal, waypoints or shuttle");
  t.loop = f["loop"].boolean_or(false);
  if (t.loop && t.kind != TaskKind::waypoints) f["loop"].fail("loop applies to waypoints only");
  t.dwell_s = f["dwell_s"].number_in_or(0.0, 0.0, kMaxDuration_s);
  const Field unreachable = f["unreachable"];
  if (unreachable.present()) {
    if (unreachable.text() != "expected")
      unreachable.fail("expected the word expected (a point of this task is meant to be out of reach), got '" +
                       unreachable.text() + "'");
    t.unreachable_expected = true;
  }
  return t;
}

// A class's combiner: one of the names the autonomy injected; absent, the first.
std::string read_combiner(const Field& f, const std::vector<std::string>& names) {
  if (!f.present()) return names.empty() ? std::string() : names.front();
  const std::string name = f.text();
  if (names.empty()) f.fail("this program knows no combiners (load options without the planner's names)");
  if (std::find(names.begin(), names.end(), name) != names.end()) return name;
  std::string expected;
  for (size_t i = 0; i < names.size(); ++i)
    expected += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  f.fail("expected " + expected + ", got '" + name + "'");
  return name;
}

// A class's `autonomy:` map, each key and value checked by the autonomy's registry.
std::map<std::string, double> read_autonomy_params(
    const Field& autonomy, const std::function<std::optional<std::string>(const std::string&, double)>& check) {
  std::map<std::string, double> params;
  if (!autonomy.present()) return params;
  if (!autonomy.node().IsMap()) autonomy.fail("expected a mapping of planner parameters");
  for (const auto& kv : autonomy.node()) {
    const std::string key = kv.first.as<std::string>();
    const Field pf = autonomy[key];
    const double v = pf.number();
    if (!check) pf.fail("this program cannot check planner parameters (load options without the planner's registry)");
    if (const auto err = check(key, v)) pf.fail(*err);
    params[key] = v;
  }
  return params;
}

VesselClass read_class(const std::string& name, const Field& f, const LoadOptions& options) {
  f.only_keys({"type", "length_m", "beam_m", "height_m", "v_min_mps", "v_max_mps", "a_max_mps2", "a_min_mps2",
               "omega_max_radps", "tau_wind", "tau_current", "clearance_margin_m", "combiner", "autonomy"});
  VesselClass c;
  c.name = name;
  const Field type = f["type"];
  const auto t = vessel_type_from_string(type.text());
  if (!t)
    type.fail("unknown vessel type '" + type.text() +
              "' (expected power_driven, sailing, fishing, restricted, not_under_command, constrained_by_draught)");
  c.type = *t;
  c.length_m = f["length_m"].number_in(kMinShipLength_m, kMaxShipLength_m);
  c.beam_m = f["beam_m"].number_in(kMinBeam_m, kMaxBeam_m);
  c.height_m = f["height_m"].number_in_or(c.height_m, 0.0, kMaxHeight_m);
  c.v_min_mps = f["v_min_mps"].number_or(c.v_min_mps);
  if (c.v_min_mps > 0.0) f["v_min_mps"].fail("must be <= 0 (ships must be able to stop), got " + Field::fmt(c.v_min_mps));
  if (c.v_min_mps < -kMaxShipSpeed_mps) f["v_min_mps"].number_in(-kMaxShipSpeed_mps, 0.0);
  c.v_max_mps = f["v_max_mps"].positive_up_to(kMaxShipSpeed_mps);
  c.a_max_mps2 = f["a_max_mps2"].positive_up_to(kMaxAcceleration_mps2);
  c.a_min_mps2 = f["a_min_mps2"].require().number();
  if (!(c.a_min_mps2 < 0.0)) f["a_min_mps2"].fail("must be < 0 (largest deceleration), got " + Field::fmt(c.a_min_mps2));
  if (c.a_min_mps2 < -kMaxAcceleration_mps2) f["a_min_mps2"].number_in(-kMaxAcceleration_mps2, 0.0);
  c.omega_max_radps = f["omega_max_radps"].positive_up_to(kMaxTurnRate_radps);
  c.tau_wind = f["tau_wind"].number_in_or(c.tau_wind, 0.0, kMaxDriftFactor);
  c.tau_current = f["tau_current"].number_in_or(c.tau_current, 0.0, kMaxDriftFactor);
  c.clearance_margin_m = f["clearance_margin_m"].number_in_or(c.clearance_margin_m, 0.0, kMaxClearanceMargin_m);
  c.combiner = read_combiner(f["combiner"], options.combiner_names);
  c.params = read_autonomy_params(f["autonomy"], options.check_autonomy_param);
  return c;
}

Tsa read_tsa(const Field& f, size_t index) {
  f.only_keys({"name", "center_m", "angle_rad", "length_m", "width_m", "separation_width_m"});
  Tsa t;
  t.name = f["name"].text_or("tsa" + std::to_string(index));
  t.center_m = f["center_m"].point();
  t.angle_rad = read_angle(f["angle_rad"].require(), 0.0);
  t.length_m = f["length_m"].positive_up_to(kMaxTsaSize_m);
  t.width_m = f["width_m"].positive_up_to(kMaxTsaSize_m);
  t.separation_width_m = f["separation_width_m"].non_negative_or(0.0);
  if (t.separation_width_m >= t.width_m)
    f["separation_width_m"].fail("must be smaller than width_m (" + Field::fmt(t.width_m) + ")");
  return t;
}

void read_map(const Field& f, const LoadOptions& opts, Scenario& sc, Field& navmesh_field) {
  f.require().only_keys({"area", "land", "navmesh"});
  const Field area = f["area"];
  area.require().only_keys({"length_m", "width_m"});
  sc.area_length_m = area["length_m"].number_in(kMinAreaSide_m, kMaxAreaSide_m);
  sc.area_width_m = area["width_m"].number_in(kMinAreaSide_m, kMaxAreaSide_m);
  const Field land = f["land"];
  if (land.present()) {
    land.sequence();
    for (size_t i = 0; i < land.size(); ++i) sc.land.push_back(read_polygon(land[i]));
  }
  navmesh_field = f["navmesh"];
  const Field& nm = navmesh_field;
  if (!nm.present()) nm.fail("missing required field (a list of convex polygons, or auto)");
  if (nm.node().IsScalar()) {
    if (nm.node().Scalar() != "auto") nm.fail("expected auto or a list of convex polygons");
    if (!opts.navmesh_generator)
      nm.fail("navmesh: auto needs the CGAL navmesh generator, which this program was not built with");
    sc.navmesh_auto = true;
    return;
  }
  nm.sequence();
  for (size_t i = 0; i < nm.size(); ++i) sc.navmesh.push_back(read_polygon(nm[i]));
}

void check_inside_water(const Scenario& sc, const Field& f, const Vec2& p, const std::string& what) {
  if (const auto problem = water_point_problem(sc, p)) f.fail(what + " " + *problem);
}

// Run settings beyond all use (a step of 1e-9 s, a run of 1e300 s).
void check_run_ranges(const Field& run, const RunSettings& r) {
  auto in = [&](const char* key, double v, double lo, double hi, bool lo_open) {
    if (!(lo_open ? v > lo : v >= lo) || !(v <= hi))
      run[key].fail("must be in " + std::string(lo_open ? "(" : "[") + Field::fmt(lo) + ", " + Field::fmt(hi) +
                    "], got " + Field::fmt(v));
  };
  in("duration_s", r.duration_s, 0.0, kMaxDuration_s, true);
  in("dt_s", r.dt_s, kMinDt_s, kMaxDt_s, false);
  in("speed_factor", r.speed_factor, kMinSpeedFactor, kMaxSpeedFactor, false);
  in("history_interval_s", r.history_interval_s, 0.0, kMaxDuration_s, true);
}

// Task points that no route on the class's navmesh reaches, one message per
// point (in the file:line:column form of every other error).
void check_routes(const Scenario& sc, const Field& ships, std::vector<std::string>& problems) {
  std::map<std::string, NavMesh> meshes;
  for (size_t i = 0; i < sc.ships.size(); ++i) {
    const Ship& s = sc.ships[i];
    if (s.control != ControlMode::autonomous || s.task.kind == TaskKind::none) continue;
    auto mesh = meshes.find(s.vessel_class);
    if (mesh == meshes.end())
      mesh = meshes.emplace(s.vessel_class, NavMesh(sc.navmesh_for(sc.class_of(s)))).first;
    const Field task = ships[i]["task"];
    const char* key = to_string(s.task.kind);  // the task's YAML key: goal, waypoints or shuttle
    std::vector<std::string> found;
    Vec2 from = s.position_m;
    std::string from_text = "its start position";
    const std::vector<Vec2>& pts = s.task.points_m;
    for (size_t k = 0; k < pts.size(); ++k) {
      const Route r = mesh->second.plan(from, pts[k]);
      const Field f = s.task.kind == TaskKind::move_to ? task[key] : task[key][k];
      std::ostringstream os;
      os << "ship '" << s.name << "': no route from " << from_text << " (" << from.x() << ", " << from.y()
         << ") reaches " << (s.task.kind == TaskKind::move_to ? "the goal" : "point " + std::to_string(k)) << " ("
         << pts[k].x() << ", " << pts[k].y() << ") on the navmesh of class '" << s.vessel_class << "': " << r.reason
         << " (if that is intended, add `unreachable: expected` to the task)";
      if (!r.valid) {
        found.push_back(f.message(os.str()));
        continue;  // the next leg starts where the ship still is
      }
      from = pts[k];
      from_text = "point " + std::to_string(k);
    }
    if (s.task.unreachable_expected) {
      if (found.empty())
        problems.push_back(task["unreachable"].message(
            "ship '" + s.name + "': the task is marked unreachable, but a route reaches every point of it"));
      continue;
    }
    problems.insert(problems.end(), found.begin(), found.end());
  }
}

// Stages of parse(), in file order.

void read_environment(const Field& env, Scenario& sc) {
  env.only_keys({"wind", "current", "sight_ratio", "changes"});
  if (env["wind"].present()) sc.environment.wind_mps = read_flow(env["wind"], kMaxWind_mps);
  if (env["current"].present()) sc.environment.current_mps = read_flow(env["current"], kMaxCurrent_mps);
  sc.environment.sight_ratio = read_sight_ratio(env["sight_ratio"], 1.0);
  const Field changes = env["changes"];
  if (changes.present()) {
    changes.sequence();
    double last_t = -1.0;
    for (size_t i = 0; i < changes.size(); ++i) {
      const Field c = changes[i];
      c.only_keys({"t_s", "wind", "current", "sight_ratio"});
      EnvironmentChange ec;
      ec.t_s = c["t_s"].require().number_in(0.0, kMaxDuration_s);
      if (ec.t_s < last_t) c["t_s"].fail("changes must be sorted by t_s");
      last_t = ec.t_s;
      if (c["wind"].present()) ec.wind_mps = read_flow(c["wind"], kMaxWind_mps);
      if (c["current"].present()) ec.current_mps = read_flow(c["current"], kMaxCurrent_mps);
      if (c["sight_ratio"].present()) ec.sight_ratio = read_sight_ratio(c["sight_ratio"], 1.0);
      sc.environment_changes.push_back(ec);
    }
  }
}

void read_classes(const Field& classes, const LoadOptions& opts, Scenario& sc) {
  classes.require();
  if (!classes.node().IsMap() || classes.size() == 0) classes.fail("expected a mapping of class name -> definition");
  for (const auto& kv : classes.node()) {
    const std::string name = kv.first.as<std::string>();
    sc.classes[name] = read_class(name, classes[name], opts);
  }
}

void read_ships(const Field& ships, Scenario& sc) {
  ships.sequence();
  std::set<std::string> names;
  for (size_t i = 0; i < ships.size(); ++i) {
    const Field f = ships[i];
    f.only_keys({"name", "class", "position_m", "heading_rad", "speed_mps", "control", "task"});
    Ship s;
    s.name = f["name"].text();
    if (const auto problem = ship_name_problem(s.name)) f["name"].fail(*problem);
    if (!names.insert(s.name).second) f["name"].fail("duplicate ship name '" + s.name + "'");
    s.vessel_class = f["class"].text();
    if (!sc.classes.count(s.vessel_class)) f["class"].fail("unknown vessel class '" + s.vessel_class + "'");
    s.position_m = f["position_m"].point();
    check_inside_water(sc, f["position_m"], s.position_m, "position");
    s.heading_rad = normalize_angle(read_angle(f["heading_rad"], 0.0));
    s.speed_mps = f["speed_mps"].number_or(0.0);
    const VesselClass& c = sc.classes.at(s.vessel_class);
    if (s.speed_mps < c.v_min_mps || s.speed_mps > c.v_max_mps)
      f["speed_mps"].fail("must be within the class's [v_min_mps, v_max_mps] = [" + Field::fmt(c.v_min_mps) + ", " +
                          Field::fmt(c.v_max_mps) + "], got " + Field::fmt(s.speed_mps));
    const Field control = f["control"];
    const auto mode = control_mode_from_string(control.text_or("autonomous"));
    if (!mode) control.fail("expected autonomous, course_keeping or manual, got '" + control.text() + "'");
    s.control = *mode;
    if (f["task"].present()) {
      if (s.control != ControlMode::autonomous) f["task"].fail("only autonomous ships have a task");
      s.task = read_task(f["task"]);
      for (size_t k = 0; k < s.task.points_m.size(); ++k)
        check_inside_water(sc, f["task"], s.task.points_m[k], "task point " + std::to_string(k));
    }
    sc.ships.push_back(s);
  }
}

void read_run(const Field& run, RunSettings& r) {
  run.only_keys({"duration_s", "dt_s", "stop_when_goals_reached", "clock", "speed_factor", "command_timeout_s",
                 "command_resend_s", "startup_timeout_s", "history_interval_s", "autonomy_lost_s",
                 "on_autonomy_lost", "lag_warning_ticks", "lag_warning_after_s"});
  r.duration_s = run["duration_s"].positive_or(r.duration_s);
  r.dt_s = run["dt_s"].positive_or(r.dt_s);
  r.stop_when_goals_reached = run["stop_when_goals_reached"].boolean_or(r.stop_when_goals_reached);
  const std::string clock = run["clock"].text_or("lockstep");
  if (clock == "lockstep") r.clock = ClockMode::lockstep;
  else if (clock == "realtime") r.clock = ClockMode::realtime;
  else run["clock"].fail("expected lockstep or realtime, got '" + clock + "'");
  r.speed_factor = run["speed_factor"].positive_or(r.speed_factor);
  if (run["command_timeout_s"].present())
    run["command_timeout_s"].fail("retired: lock-step now waits for every live autonomy process however slow; "
                                  "use autonomy_lost_s (the wall time after which a silent one is lost)");
  r.autonomy_lost_s = run["autonomy_lost_s"].positive_or(r.autonomy_lost_s);
  const std::string lost = run["on_autonomy_lost"].text_or("end");
  if (lost == "end") r.on_autonomy_lost = AutonomyLostPolicy::end_run;
  else if (lost == "continue") r.on_autonomy_lost = AutonomyLostPolicy::continue_run;
  else run["on_autonomy_lost"].fail("expected end or continue, got '" + lost + "'");
  const double lag_ticks = run["lag_warning_ticks"].non_negative_or(static_cast<double>(r.lag_warning_ticks));
  if (lag_ticks > 1e9 || lag_ticks != std::floor(lag_ticks))
    run["lag_warning_ticks"].fail("expected a whole number of ticks in [0, 1e9], got " + Field::fmt(lag_ticks));
  r.lag_warning_ticks = static_cast<int64_t>(lag_ticks);
  r.lag_warning_after_s = run["lag_warning_after_s"].positive_or(r.lag_warning_after_s);
  r.command_resend_s = run["command_resend_s"].positive_or(r.command_resend_s);
  r.startup_timeout_s = run["startup_timeout_s"].positive_or(r.startup_timeout_s);
  r.history_interval_s = run["history_interval_s"].positive_or(r.history_interval_s);

  check_run_ranges(run, r);
}

// Generates a navmesh per class for `navmesh: auto`, and validates the meshes.
void finish_navmesh(Scenario& sc, const LoadOptions& opts, const Field& navmesh_field) {
  if (sc.navmesh_auto) {
    const Polygon area = sc.area_polygon();
    double smallest_clearance = 1e300;
    for (auto& [name, c] : sc.classes) {
      const double clearance_m = 0.5 * c.beam_m + c.clearance_margin_m;
      try {
        c.navmesh = opts.navmesh_generator(area, sc.land, clearance_m);
      } catch (const std::exception& e) {
        navmesh_field.fail("generating the navmesh for class '" + name + "' failed: " + e.what());
      }
      if (c.navmesh.empty()) navmesh_field.fail("generated navmesh for class '" + name + "' is empty");
      if (clearance_m < smallest_clearance) {
        smallest_clearance = clearance_m;
        sc.navmesh = c.navmesh;  // shown by viewers
      }
    }
  }
  try {
    if (sc.navmesh_auto) {
      for (const auto& [name, c] : sc.classes) NavMesh check(c.navmesh);
    } else {
      NavMesh check(sc.navmesh);
    }
  } catch (const NavMeshError& e) {
    if (!sc.navmesh_auto && e.polygon_index >= 0 && static_cast<size_t>(e.polygon_index) < navmesh_field.size())
      navmesh_field[e.polygon_index].fail(e.what());
    navmesh_field.fail(e.what());
  }
}

Scenario parse(const YAML::Node& root, const std::string& file, const LoadOptions& opts) {
  const Field top(root, "", &file, YAML::Mark());
  if (!root.IsMap()) top.fail("expected a mapping at the top level");
  top.only_keys({"name", "description", "map", "tsas", "environment", "vessel_classes", "ships", "run",
                 "expectations", "source"});
  Scenario sc;
  sc.source_file = file;
  sc.name = top["name"].text();
  if (const auto problem = scenario_name_problem(sc.name)) top["name"].fail(*problem);
  sc.description = top["description"].text_or("");

  Field navmesh_field = top;
  read_map(top["map"], opts, sc, navmesh_field);

  const Field tsas = top["tsas"];
  if (tsas.present()) {
    tsas.sequence();
    for (size_t i = 0; i < tsas.size(); ++i) sc.tsas.push_back(read_tsa(tsas[i], i));
  }

  read_environment(top["environment"], sc);
  read_classes(top["vessel_classes"], opts, sc);
  const Field ships = top["ships"];
  read_ships(ships, sc);

  read_run(top["run"], sc.run);

  if (top["expectations"].present()) {
    YAML::Emitter out;
    out << top["expectations"].node();
    sc.expectations_yaml = out.c_str();
  }

  finish_navmesh(sc, opts, navmesh_field);
  if (opts.check_routes) {
    std::vector<std::string> problems;
    check_routes(sc, ships, problems);
    if (!problems.empty()) {
      std::string all;
      for (const std::string& p : problems) all += (all.empty() ? "" : "\n") + p;
      throw ScenarioError(all);
    }
  }
  return sc;
}

// yaml-cpp keeps both entries of a repeated key and lookups find the first
// one; a repeated key is a slip, so it is an error. Aliased nodes (*ref) are
// walked once, by the position of their anchor.
void check_duplicate_keys(const YAML::Node& root, const std::string& file) {
  std::set<std::pair<int, int>> walked;
  auto where = [&](const YAML::Mark& m) {
    std::ostringstream os;
    os << file << ':' << (m.line + 1) << ':' << (m.column + 1) << ": ";
    return os.str();
  };
  std::vector<std::pair<YAML::Node, std::string>> todo{{root, ""}};
  while (!todo.empty()) {
    const YAML::Node node = todo.back().first;
    const std::string path = todo.back().second;
    todo.pop_back();
    if (!node.IsMap() && !node.IsSequence()) continue;
    if (!walked.insert({node.Mark().line, node.Mark().column}).second) continue;
    if (node.IsSequence()) {
      for (size_t i = 0; i < node.size(); ++i) todo.push_back({node[i], path + "[" + std::to_string(i) + "]"});
      continue;
    }
    std::map<std::string, int> first_line;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) continue;  // a complex key: only_keys reports it
      const std::string key = kv.first.Scalar();
      const std::string child = path.empty() ? key : path + "." + key;
      const auto [it, fresh] = first_line.emplace(key, kv.first.Mark().line + 1);
      if (!fresh)
        throw ScenarioError(where(kv.first.Mark()) + child + ": duplicate key '" + key + "' (first given on line " +
                            std::to_string(it->second) + ")");
      todo.push_back({kv.second, child});
    }
  }
}

[[noreturn]] void second_document_error(const std::string& text, const YAML::Node& second, const std::string& file) {
  YAML::Mark m = second.Mark();
  if (m.line < 0) {  // an empty document has no mark: name the last '---' line
    m.line = 0;
    m.column = 0;
    int line = 0;
    for (size_t at = 0; at < text.size(); ++line) {
      if (text.compare(at, 3, "---") == 0) m.line = line;
      const size_t eol = text.find('\n', at);
      if (eol == std::string::npos) break;
      at = eol + 1;
    }
  }
  std::ostringstream os;
  os << file << ':' << (m.line + 1) << ':' << (m.column + 1)
     << ": a second YAML document: a scenario file holds exactly one (remove the '---' and what follows, or split "
        "the file)";
  throw ScenarioError(os.str());
}

}  // namespace

Scenario load_scenario_from_string(const std::string& yaml_text, const std::string& name_for_errors,
                                   const LoadOptions& options) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(yaml_text);
  } catch (const YAML::ParserException& e) {
    std::ostringstream os;
    os << name_for_errors << ':' << (e.mark.line + 1) << ':' << (e.mark.column + 1) << ": YAML syntax error: " << e.msg;
    throw ScenarioError(os.str());
  }
  if (docs.size() > 1) second_document_error(yaml_text, docs[1], name_for_errors);
  const YAML::Node root = docs.empty() ? YAML::Node() : docs[0];
  if (!root || root.IsNull()) throw ScenarioError(name_for_errors + ":1:1: the file is empty");
  check_duplicate_keys(root, name_for_errors);
  try {
    return parse(root, name_for_errors, options);
  } catch (const ScenarioError&) {
    throw;
  } catch (const YAML::Exception& e) {
    std::ostringstream os;
    os << name_for_errors << ':' << (e.mark.line + 1) << ':' << (e.mark.column + 1) << ": " << e.msg;
    throw ScenarioError(os.str());
  }
}

Scenario load_scenario(const std::string& path, const LoadOptions& options) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot open the scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_scenario_from_string(ss.str(), path, options);
}

}  // namespace helmsman
