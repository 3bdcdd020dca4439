// The scenario model (SPEC section 1, thesis ch. 2.2.5): map, environment,
// vessel classes, ships and run settings. Loaded from YAML by
// scenario_loader.h; every key is described in scenarios/FORMAT.md.
// SI units and radians throughout; the unit is in each field's name.
#pragma once

#include "common/channels.h"
#include "common/geometry.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

// COLREG vessel categories needed by rules 12, 15 and 18 (table 2.1).
// Values equal vessel_class_t.TYPE_*.
enum class VesselType : int8_t {
  power_driven = 0,
  sailing = 1,
  fishing = 2,
  restricted = 3,  // restricted in her ability to manoeuvre
  not_under_command = 4,
  constrained_by_draught = 5,
};
const char* to_string(VesselType t);
std::optional<VesselType> vessel_type_from_string(const std::string& s);

// Who steers a ship. Values equal ship_state_t.CONTROL_*.
enum class ControlMode : int8_t { autonomous = 0, manual = 1, course_keeping = 2 };
const char* to_string(ControlMode m);
std::optional<ControlMode> control_mode_from_string(const std::string& s);

// A straight traffic separation area (rule 10). Lane 1 lies to the right of
// the centre line seen along angle_rad and carries traffic along angle_rad;
// lane 2 carries traffic along angle_rad + pi (starboard-hand traffic).
struct Tsa {
  std::string name;
  Vec2 center_m = Vec2::Zero();
  double angle_rad = 0.0;
  double length_m = 0.0;            // [m] > 0
  double width_m = 0.0;             // [m] > separation_width_m
  double separation_width_m = 0.0;  // [m] >= 0
  // Outline, counter-clockwise.
  Polygon outline() const;
};

struct VesselClass {
  std::string name;
  VesselType type = VesselType::power_driven;
  double length_m = 20.0;          // [m] > 0
  double beam_m = 5.0;             // [m] > 0
  double height_m = 5.0;           // [m] >= 0
  double v_min_mps = -2.0;         // [m/s] <= 0 allowed: astern
  double v_max_mps = 10.0;         // [m/s] > v_min
  double a_max_mps2 = 0.5;         // [m/s^2] > 0
  double a_min_mps2 = -0.5;        // [m/s^2] < 0
  double omega_max_radps = 0.1;    // [rad/s] > 0
  double tau_wind = 0.0;           // [-] >= 0
  double tau_current = 1.0;        // [-] >= 0
  double clearance_margin_m = 0.0; // [m] >= 0: auto navmesh keeps beam/2 + this from land
  // Navmesh generated for this class (navmesh: auto); empty: use Scenario::navmesh.
  std::vector<Polygon> navmesh;
  // Local planner's combiner by name; empty: the autonomy's default. The
  // loader fills in the default of the names LoadOptions::combiner_names.
  std::string combiner;
  // Planner tunables by key (documented in scenarios/FORMAT.md); unknown keys
  // are rejected by the loader via LoadOptions::check_autonomy_param.
  std::map<std::string, double> params;
};

enum class TaskKind : int8_t { none = 0, move_to = 1, waypoints = 2, shuttle = 3 };  // = task_t.KIND_*
const char* to_string(TaskKind k);

struct Task {
  TaskKind kind = TaskKind::none;
  std::vector<Vec2> points_m;  // goal (1), waypoints (>= 1) or the two ports
  bool loop = false;           // waypoints: start again at the first
  double dwell_s = 0.0;        // [s] stay at each port / waypoint
  // The file says that some point is meant to be out of reach (`unreachable:
  // expected`): `helmsman_scenario check` then skips the route check.
  bool unreachable_expected = false;
};

// One line for people: "none", "move to (1500, 200)", "waypoints (0, 0) (900, 0)
// loop", "shuttle (0, 0) <-> (900, 0), dwell 30 s" (metres, rounded to 0.1).
std::string describe_task(const Task& task);

struct Ship {
  std::string name;
  std::string vessel_class;  // key into Scenario::classes
  Vec2 position_m = Vec2::Zero();
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  ControlMode control = ControlMode::autonomous;
  Task task;  // autonomous ships
};

// A timed change of the environment; unset fields keep their value.
struct EnvironmentChange {
  double t_s = 0.0;
  std::optional<Vec2> wind_mps;
  std::optional<Vec2> current_mps;
  std::optional<double> sight_ratio;
};

struct Environment {
  Vec2 wind_mps = Vec2::Zero();     // velocity of the air (direction it moves towards)
  Vec2 current_mps = Vec2::Zero();  // velocity of the water
  double sight_ratio = 1.0;         // [-] in [0, 1], 1 = perfect visibility
};

enum class ClockMode { lockstep, realtime };

// What the simulator does when a ship's autonomy process is lost (run.on_autonomy_lost).
enum class AutonomyLostPolicy {
  end_run,        // "end": ERROR event, RUN_END, sim_process exits 3 (default)
  continue_run,   // "continue": ERROR event, the ship keeps its last command; the run
                  // is marked not reproducible and sim_process exits 4
};

struct RunSettings {
  double duration_s = 300.0;             // [s] sim time, > 0
  double dt_s = 0.1;                     // [s] simulation step (10 Hz), > 0
  bool stop_when_goals_reached = true;   // end once every autonomous ship is done
  ClockMode clock = ClockMode::lockstep;
  double speed_factor = 1.0;             // [-] real-time mode: sim seconds per wall second
  // [s] wall, > 0: a ship's autonomy process that sent no HEARTBEAT (nor a
  // command) for this long is lost. Lock-step waits for a live autonomy
  // however slow it is; a lost one ends the run (or, with on_autonomy_lost =
  // continue, is left behind and the run is marked not reproducible). Far
  // above any stall a loaded machine causes: heartbeats come every 1 s.
  double autonomy_lost_s = 30.0;
  AutonomyLostPolicy on_autonomy_lost = AutonomyLostPolicy::end_run;
  // Real-time lag (tick now minus the tick a ship's latest command answered):
  // a WARNING when it stays above lag_warning_ticks for lag_warning_after_s
  // of sim time.
  int64_t lag_warning_ticks = 20;        // [ticks] >= 0
  double lag_warning_after_s = 5.0;      // [s] sim, > 0
  double command_resend_s = 0.25;        // [s] wall: republish the world state while waiting
  double startup_timeout_s = 30.0;       // [s] wall: wait for autonomy processes to be ready
  double history_interval_s = 5.0;       // [s] sim: history points for plots (thesis ch. 2.2)
};

struct Scenario {
  std::string name;
  std::string source_file;  // path it was loaded from
  std::string description;
  double area_length_m = 2000.0;  // [m] x extent, centred on the origin
  double area_width_m = 2000.0;   // [m] y extent
  std::vector<Polygon> land;
  bool navmesh_auto = false;      // generate the navmesh from land and area
  std::vector<Polygon> navmesh;   // convex polygons (hand-drawn or generated)
  std::vector<Tsa> tsas;
  Environment environment;
  std::vector<EnvironmentChange> environment_changes;  // sorted by t_s
  std::map<std::string, VesselClass> classes;
  std::vector<Ship> ships;
  RunSettings run;
  // Raw YAML text of the `expectations` block (checked by the evaluation tools).
  std::string expectations_yaml;

  const VesselClass& class_of(const Ship& s) const { return classes.at(s.vessel_class); }
  // The navmesh a ship of class c plans on.
  const std::vector<Polygon>& navmesh_for(const VesselClass& c) const {
    return c.navmesh.empty() ? navmesh : c.navmesh;
  }
  // Area rectangle, counter-clockwise.
  Polygon area_polygon() const;
};

// Accepted ranges of scenario values, listed in scenarios/FORMAT.md. They are
// physical bounds with a margin, so that a slip (1e300, 1e-9) is an error
// rather than a run that hangs or means nothing.
namespace scenario_limits {
constexpr double kMaxCoordinate_m = 1e7;    // |x|, |y| of any point: a quarter of the Earth's circumference
constexpr double kMinAreaSide_m = 1.0;      // area.length_m, area.width_m
constexpr double kMaxAreaSide_m = 2e6;      // a whole sea (the North Sea is ~1000 km long)
constexpr double kMaxAngle_rad = 2.0 * kPi; // headings and directions in [-2 pi, 2 pi]
constexpr double kMaxWind_mps = 100.0;      // above any hurricane's sustained wind (Patricia 2015: ~96 m/s)
constexpr double kMaxCurrent_mps = 10.0;    // the fastest tidal races (Saltstraumen, ~10 m/s)
constexpr double kMaxDuration_s = 30.0 * 86400.0;  // 30 days of sim time
constexpr double kMinDt_s = 1e-3;           // simulation step
constexpr double kMaxDt_s = 10.0;
constexpr double kMinSpeedFactor = 0.01;    // real-time mode
constexpr double kMaxSpeedFactor = 1000.0;
constexpr double kMinShipLength_m = 0.1;    // length_m (drones and models) ...
constexpr double kMaxShipLength_m = 500.0;  // ... to the largest ships built (~460 m)
constexpr double kMinBeam_m = 0.05;
constexpr double kMaxBeam_m = 100.0;        // the widest hulls are ~70 m
constexpr double kMaxHeight_m = 200.0;      // air draught
constexpr double kMaxShipSpeed_mps = 50.0;  // v_max_mps and -v_min_mps: ~100 kn, racing craft
constexpr double kMaxAcceleration_mps2 = 10.0;  // a_max_mps2 and -a_min_mps2: ~1 g
constexpr double kMaxTurnRate_radps = 2.0;  // omega_max_radps: ~115 deg/s, a jet ski
constexpr double kMaxDriftFactor = 1.0;     // tau_wind, tau_current: a share of the flow
constexpr double kMaxClearanceMargin_m = 10000.0;
constexpr double kMaxTsaSize_m = 2e6;       // tsas length_m, width_m
}  // namespace scenario_limits

// LCM channels named per ship: <prefix><ship>. LCM refuses channel names
// longer than LCM_MAX_CHANNEL_NAME_LENGTH (63, lcm/lcm.h) and compiles
// subscriptions as regular expressions.
constexpr const char* kShipChannelPrefixes[] = {channels::kCommandPrefix, channels::kTaskPrefix, channels::kRoutePrefix,
                                                channels::kPlannerDebugPrefix};
constexpr size_t kLcmMaxChannelLength = 63;
// 63 - strlen("PLANNER_DEBUG_"), the longest prefix.
constexpr size_t kMaxShipNameLength = 49;
// Scenario names name the run folder <runs-dir>/<name>-<timestamp>.
constexpr size_t kMaxScenarioNameLength = 100;

// Why `name` cannot name a ship, or nullopt: 1 to kMaxShipNameLength
// characters from [A-Za-z0-9_-], starting with a letter or digit (no
// regular-expression characters, no path separators).
std::optional<std::string> ship_name_problem(const std::string& name);
// Why `name` cannot name a scenario (and so a folder), or nullopt: 1 to
// kMaxScenarioNameLength characters from [A-Za-z0-9_.-], starting with a
// letter or digit (so never "..", "/" or a hidden name).
std::optional<std::string> scenario_name_problem(const std::string& name);

// Why a ship cannot be sent to `p`, e.g. "(5000, 0) lies outside the area",
// or nullopt: finite, inside the area (border included), not on land.
std::optional<std::string> water_point_problem(const Scenario& sc, const Vec2& p);
// Why `task` cannot run in `sc` (unknown kind, wrong number of points, a
// point that water_point_problem rejects, dwell_s out of range), or nullopt.
// Used by the loader and for TASK_<ship> messages at run time.
std::optional<std::string> task_problem(const Scenario& sc, const Task& task);

}  // namespace helmsman
