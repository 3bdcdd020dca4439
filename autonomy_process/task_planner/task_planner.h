// Task planner (thesis ch. 4.1.1.3): turns the ship's task into one goal at a
// time for the global planner. Modules: move to target (the thesis's
// MoveToTarget), waypoints (once or looping) and shuttle between two ports
// (named as future modules in the thesis). A task_t message replaces the task.
#pragma once

#include "autonomy_process/ship_snapshot.h"
#include "common/scenario.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

struct TaskPlannerConfig {
  // [ship lengths] > 0: a stopping goal is reached within this distance
  // (plus arrival_min_m), e.g. 0.25 L = 10 m for a 40 m coaster.
  double arrival_radius_lengths = 0.25;
  // [m] >= 0: floor of the arrival radius for very small craft.
  double arrival_min_m = 3.0;
  // [m/s] > 0: "stopped" below this speed.
  double stopped_speed_mps = 0.25;
  // [ship lengths] > 0: a pass-through waypoint counts as passed within this distance.
  double waypoint_radius_lengths = 2.0;

  // Each field once more with its key, range, unit and doc (the default is
  // its initializer): autonomy_process/planner_params.h.
  template <class V>
  void visit(V& v) {
    v(arrival_radius_lengths, "task.arrival_radius_lengths", 0.01, 10.0, "ship lengths",
      "a stopping goal is reached within this many own lengths (10 m for a 40 m coaster)");
    v(arrival_min_m, "task.arrival_min_m", 0.0, 1000.0, "m", "floor of the arrival radius, for small craft");
    v(stopped_speed_mps, "task.stopped_speed_mps", 0.01, 5.0, "m/s",
      "a ship slower than this through the water, or over the ground (through the water plus the drift of wind "
      "and current), counts as stopped at its goal");
    v(waypoint_radius_lengths, "task.waypoint_radius_lengths", 0.1, 50.0, "ship lengths",
      "a pass-through waypoint counts as passed within this many own lengths");
  }
  static TaskPlannerConfig from_params(const std::map<std::string, double>& params);
  double arrival_radius_m(double length_m) const;
};

// One goal for the global planner.
struct Goal {
  Vec2 point_m = Vec2::Zero();
  bool stop_here = true;  // false: pass through (intermediate waypoint)
};

// Progress reports for the event log.
struct TaskEvent {
  enum Kind { goal_reached, task_done } kind;
  Vec2 point_m;
  std::string text;
};

class TaskModule {
 public:
  virtual ~TaskModule() = default;
  virtual const char* tag() const = 0;
  // Current goal, advancing over reached points; nullopt when nothing to do.
  // drift_mps: what wind and current add to own's velocity through the
  // water (the sim's tau_wind, tau_current); a stop counts as reached when
  // own is slow through the water (stopped, drifting with the stream) or
  // over the ground (holding station against the stream with steerage way).
  virtual std::optional<Goal> update(const ShipSnapshot& own, double t_s, std::vector<TaskEvent>& events,
                                     const Vec2& drift_mps) = 0;
  virtual bool done() const = 0;
};

class TaskPlanner {
 public:
  explicit TaskPlanner(TaskPlannerConfig cfg = {}) : cfg_(cfg) {}
  // Replaces the running task (kind none: no goal).
  void set_task(const Task& task);
  std::optional<Goal> update(const ShipSnapshot& own, double t_s, std::vector<TaskEvent>& events,
                             const Vec2& drift_mps = Vec2::Zero());
  bool done() const { return !module_ || module_->done(); }
  bool has_task() const { return module_ != nullptr; }

 private:
  TaskPlannerConfig cfg_;
  std::unique_ptr<TaskModule> module_;
};

}  // namespace helmsman
