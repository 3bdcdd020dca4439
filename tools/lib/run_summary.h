// Key figures of a recorded run: per ship the distance travelled, the final
// position, the closest approach to every other ship (centre to centre and
// hull to hull), collisions and goals reached; duration and tick count.
#pragma once

#include "common/lag_stats.h"
#include "tools/lib/run_log.h"

#include <optional>

#include <string>
#include <vector>

namespace helmsman {

// One collision, from an EVENTS message of kind KIND_COLLISION or, for a ship
// whose collided flag came up without such an event, from the world state.
struct CollisionRecord {
  double t_s = 0.0;  // [s] sim time
  std::string ship;
  std::string other;  // other ship, "land", or empty when only the flag is known
  Vec2 position_m = Vec2::Zero();
};

struct GoalRecord {
  double t_s = 0.0;  // [s] sim time
  int8_t kind = 0;   // event_t::KIND_GOAL_REACHED or KIND_TASK_DONE
  std::string text;
};

// Closest approach between two ships over the ticks both are in the world.
struct ClosestApproach {
  std::string other;
  double centre_m = 0.0;  // [m] min distance of the hull centres
  double centre_t_s = 0.0;  // [s] when
  double hull_m = 0.0;    // [m] min distance of the hull rectangles (0: touching / overlapping)
  double hull_t_s = 0.0;  // [s] when
};

struct ShipSummary {
  std::string name;
  std::string vessel_class;
  VesselType type = VesselType::power_driven;
  double length_m = 0.0;
  double beam_m = 0.0;
  double distance_m = 0.0;  // [m] sum of the tick-to-tick displacements
  Vec2 start_m = Vec2::Zero();
  Vec2 final_m = Vec2::Zero();
  double final_heading_rad = 0.0;
  double final_speed_mps = 0.0;
  bool collided = false;  // the flag in the last world state that holds the ship
  std::vector<ClosestApproach> closest;  // one per other ship, in ship order
  std::vector<GoalRecord> goals;         // goal-reached / task-done events, log order
  // Command lag as sim_process measured it (its INFO event at the end of the
  // run, common/lag_stats.h); none for ships nobody steered by autonomy.
  std::optional<LagStats> lag;
};

// A WARNING or ERROR event of the run.
struct ProblemRecord {
  double t_s = 0.0;  // [s] sim time
  int8_t kind = 0;   // event_t::KIND_WARNING or KIND_ERROR
  std::string source;
  std::string ship;
  std::string text;
};

struct RunSummary {
  std::string run_id;
  std::string scenario_name;  // empty without a SCENARIO message
  int64_t ticks = 0;          // distinct ticks in the log
  double start_s = 0.0;       // [s] sim time of the first tick
  double end_s = 0.0;         // [s] sim time of the last tick
  double duration_s() const { return end_s - start_s; }
  std::vector<ShipSummary> ships;  // in RunLog::ship_names() order
  std::vector<CollisionRecord> collisions;  // sim-time order
  bool run_end_event = false;  // an EVENTS KIND_RUN_END of this run is in the log
  std::string run_end_text;    // its text
  // False when sim_process went on without a lost autonomy
  // (run.on_autonomy_lost: continue): RUN_END says "NOT REPRODUCIBLE".
  bool reproducible = true;
  std::vector<ProblemRecord> problems;  // every WARNING and ERROR event, log order
  int64_t trailing_bytes = 0;  // copied from the log: > 0 means it was cut off
  int64_t skipped_events = 0;  // copied from the log (num_undecodable): malformed events not read
  int64_t skipped_bytes = 0;   // copied from the log (num_skipped_bytes)
};

// Collisions of the run: KIND_COLLISION events, the same pair at the same
// utime counted once (both ships may report it), plus flag-only collisions.
std::vector<CollisionRecord> collisions_of(const RunLog& log);

// Distance between two hulls (oriented rectangles): 0 when they overlap or
// touch, else the smallest corner-to-edge distance, which is exact for two
// disjoint convex polygons.
double hull_distance_m(const OrientedRect& a, const OrientedRect& b);

RunSummary summarize(const RunLog& log);

// A few human-readable lines: the run, then one line per ship, the command
// lag per ship, "NOT REPRODUCIBLE" when so, the collisions, then every
// WARNING and ERROR event. Fixed-point numbers (0.1 m, 0.1 s),
// newline-terminated.
std::string format_summary(const RunSummary& summary);
std::string format_summary(const RunLog& log);

}  // namespace helmsman
