#include "autonomy_process/task_planner/task_planner.h"

#include "autonomy_process/planner_params.h"

#include <algorithm>
#include <sstream>

namespace helmsman {

TaskPlannerConfig TaskPlannerConfig::from_params(const std::map<std::string, double>& p) {
  return read_params<TaskPlannerConfig>(p);
}

double TaskPlannerConfig::arrival_radius_m(double length_m) const {
  return std::max(arrival_min_m, arrival_radius_lengths * length_m);
}

namespace {

std::string describe(const char* what, const Vec2& p) {
  std::ostringstream os;
  os << what << " (" << p.x() << ", " << p.y() << ")";
  return os.str();
}

// Visits points in order. A point with dwell or the final point of a
// non-looping list is a stop; others are passed through. The shuttle is a
// looping list of two stops.
class PointSequence : public TaskModule {
 public:
  PointSequence(const char* tag, std::vector<Vec2> points, bool loop, bool stop_at_every_point, double dwell_s,
                const TaskPlannerConfig& cfg)
      : tag_(tag), points_(std::move(points)), loop_(loop), stop_all_(stop_at_every_point), dwell_s_(dwell_s),
        cfg_(cfg) {}

  const char* tag() const override { return tag_; }
  bool done() const override { return done_; }

  std::optional<Goal> update(const ShipSnapshot& own, double t_s, std::vector<TaskEvent>& events,
                             const Vec2& drift_mps) override {
    if (done_ || points_.empty()) return std::nullopt;
    const Vec2& p = points_[index_];
    const bool stop = is_stop(index_);
    const double d = (own.position_m - p).norm();
    if (dwell_until_s_ < 0.0) {
      const bool reached = stop ? (d <= cfg_.arrival_radius_m(own.length_m) &&
                                   std::min(std::abs(own.speed_mps), (own.velocity_mps() + drift_mps).norm()) <=
                                       cfg_.stopped_speed_mps)
                                : d <= cfg_.waypoint_radius_lengths * own.length_m;
      if (reached) {
        events.push_back({TaskEvent::goal_reached, p, describe("reached", p)});
        dwell_until_s_ = t_s + (stop ? dwell_s_ : 0.0);
      }
    }
    if (dwell_until_s_ >= 0.0 && t_s >= dwell_until_s_) {
      dwell_until_s_ = -1.0;
      if (index_ + 1 < points_.size()) {
        ++index_;
      } else if (loop_) {
        index_ = 0;
      } else {
        done_ = true;
        events.push_back({TaskEvent::task_done, p, std::string(tag_) + " task done"});
        return Goal{p, true};  // keep holding position at the last point
      }
    }
    return Goal{points_[index_], is_stop(index_)};
  }

 private:
  bool is_stop(size_t i) const { return stop_all_ || dwell_s_ > 0.0 || (!loop_ && i + 1 == points_.size()); }

  const char* tag_;
  std::vector<Vec2> points_;
  bool loop_;
  bool stop_all_;
  double dwell_s_;
  TaskPlannerConfig cfg_;
  size_t index_ = 0;
  double dwell_until_s_ = -1.0;
  bool done_ = false;
};

}  // namespace

void TaskPlanner::set_task(const Task& task) {
  switch (task.kind) {
    case TaskKind::none:
      module_.reset();
      break;
    case TaskKind::move_to:
      module_ = std::make_unique<PointSequence>("move_to_target", task.points_m, false, true, 0.0, cfg_);
      break;
    case TaskKind::waypoints:
      module_ = std::make_unique<PointSequence>("waypoints", task.points_m, task.loop, false, task.dwell_s, cfg_);
      break;
    case TaskKind::shuttle:
      module_ = std::make_unique<PointSequence>("shuttle", task.points_m, true, true, task.dwell_s, cfg_);
      break;
  }
}

std::optional<Goal> TaskPlanner::update(const ShipSnapshot& own, double t_s, std::vector<TaskEvent>& events,
                                        const Vec2& drift_mps) {
  if (!module_) return std::nullopt;
  return module_->update(own, t_s, events, drift_mps);
}

}  // namespace helmsman
