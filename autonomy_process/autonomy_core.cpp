#include "autonomy_process/autonomy_core.h"

#include "autonomy_process/local_planner/cpa.h"
#include "common/messages.h"

#include <cmath>
#include <sstream>

namespace helmsman {

AutonomyCore::AutonomyCore(std::string ship, std::string run_id)
    : ship_(std::move(ship)), run_id_(std::move(run_id)) {}

void AutonomyCore::on_scenario(const scenario_t& msg) {
  if (scenario_) return;  // republished every second for late joiners
  auto sc = std::make_unique<Scenario>(from_message(msg));
  const Ship* own = nullptr;
  for (const Ship& s : sc->ships)
    if (s.name == ship_) own = &s;
  if (!own) throw AutonomyError("ship '" + ship_ + "' is not in scenario '" + sc->name + "'");
  const auto cls = sc->classes.find(own->vessel_class);
  if (cls == sc->classes.end())
    throw AutonomyError("ship '" + ship_ + "': vessel class '" + own->vessel_class + "' missing in scenario_t");
  own_class_ = &cls->second;
  try {
    navmesh_ = std::make_unique<NavMesh>(sc->navmesh_for(*own_class_));
  } catch (const NavMeshError& e) {
    throw AutonomyError(std::string("navmesh of class '") + own_class_->name + "': " + e.what());
  }
  global_planner_ = std::make_unique<GlobalPlanner>(navmesh_.get());
  local_planner_ = std::make_unique<LocalPlanner>(*own_class_);
  task_planner_ = TaskPlanner(TaskPlannerConfig::from_params(own_class_->params));
  task_planner_.set_task(own->task);
  scenario_ = std::move(sc);
}

void AutonomyCore::on_task(const task_t& msg) {
  if (!scenario_) return;  // on_scenario sets the scenario's task anyway
  const Task task = from_message(msg);
  if (const auto problem = task_problem(*scenario_, task)) {
    pending_events_.push_back(make_event(event_t::KIND_WARNING, msg.utime,
                                         "ship '" + ship_ + "': TASK_" + ship_ + " rejected: " + *problem +
                                             "; keeping the previous task"));
    return;
  }
  task_planner_.set_task(task);
  task_done_reported_ = false;
}

std::string AutonomyCore::combiner_name() const {
  return local_planner_ ? local_planner_->combiner_name() : std::string();
}

event_t AutonomyCore::make_event(int8_t kind, int64_t utime, const std::string& text) const {
  event_t e{};
  e.utime = utime;
  e.run_id = run_id_;
  e.kind = kind;
  e.source = "autonomy_process/" + ship_;
  e.ship = ship_;
  e.text = text;
  return e;
}

route_t AutonomyCore::route_message(const Route& r, int64_t utime) const {
  route_t m{};
  m.utime = utime;
  m.run_id = run_id_;
  m.ship = ship_;
  m.valid = r.valid;
  m.reason = r.reason;
  m.goal_x_m = r.goal_m.x();
  m.goal_y_m = r.goal_m.y();
  m.polygon_ids.assign(r.polygons.begin(), r.polygons.end());
  m.num_polygons = static_cast<int32_t>(m.polygon_ids.size());
  for (const Gate& g : r.gates) {
    m.gate_ax_m.push_back(g.a_m.x());
    m.gate_ay_m.push_back(g.a_m.y());
    m.gate_bx_m.push_back(g.b_m.x());
    m.gate_by_m.push_back(g.b_m.y());
  }
  m.num_gates = static_cast<int32_t>(r.gates.size());
  for (const Vec2& p : r.path_m) {
    m.path_x_m.push_back(p.x());
    m.path_y_m.push_back(p.y());
  }
  m.num_path = static_cast<int32_t>(r.path_m.size());
  return m;
}

namespace {

ShipSnapshot snapshot(const ship_state_t& s) {
  ShipSnapshot o;
  o.name = s.name;
  o.type = static_cast<VesselType>(s.type);
  o.length_m = s.length_m;
  o.beam_m = s.beam_m;
  o.position_m = Vec2(s.x_m, s.y_m);
  o.heading_rad = s.heading_rad;
  o.speed_mps = s.speed_mps;
  o.turn_rate_radps = s.turn_rate_radps;
  o.control = static_cast<ControlMode>(s.control_mode);
  o.collided = s.collided;
  return o;
}

std::string point_text(const char* what, const Vec2& p) {
  std::ostringstream os;
  os << what << " (" << p.x() << ", " << p.y() << ")";
  return os.str();
}

}  // namespace

WorldView AutonomyCore::world_view(const world_state_t& msg, const ship_state_t& own_msg) const {
  WorldView view;
  view.t_s = to_seconds(msg.utime);
  view.scenario = scenario_.get();
  view.own_class = own_class_;
  view.navmesh = navmesh_.get();
  view.own = snapshot(own_msg);
  for (const ship_state_t& s : msg.ships)
    if (s.name != ship_) view.others.push_back(snapshot(s));
  view.environment.wind_mps = Vec2(msg.environment.wind_x_mps, msg.environment.wind_y_mps);
  view.environment.current_mps = Vec2(msg.environment.current_x_mps, msg.environment.current_y_mps);
  view.environment.sight_ratio = msg.environment.sight_ratio;
  return view;
}

void AutonomyCore::run_task_planner(WorldView& view, int64_t utime, AutonomyOutputs& out) {
  std::vector<TaskEvent> task_events;
  const Vec2 drift_mps = view.environment.wind_mps * own_class_->tau_wind +
                         view.environment.current_mps * own_class_->tau_current;
  const std::optional<Goal> goal = task_planner_.update(view.own, view.t_s, task_events, drift_mps);
  for (const TaskEvent& te : task_events) {
    if (te.kind == TaskEvent::goal_reached) {
      event_t e = make_event(event_t::KIND_GOAL_REACHED, utime, te.text);
      e.x_m = te.point_m.x();
      e.y_m = te.point_m.y();
      out.events.push_back(e);
    } else if (!task_done_reported_) {
      event_t e = make_event(event_t::KIND_TASK_DONE, utime, te.text);
      e.x_m = te.point_m.x();
      e.y_m = te.point_m.y();
      out.events.push_back(e);
      task_done_reported_ = true;
    }
  }
  if (goal) {
    view.goal_m = goal->point_m;
    view.stop_at_goal = goal->stop_here;
  }
}

void AutonomyCore::run_global_planner(WorldView& view, int64_t utime, AutonomyOutputs& out) {
  if (global_planner_->update(view.own.position_m, view.goal_m)) {
    const Route& r = global_planner_->route();
    out.route = route_message(r, utime);
    if (!r.valid && view.goal_m) {
      if (last_route_valid_) {
        event_t e = make_event(event_t::KIND_ROUTE_FAILED, utime,
                               point_text("no route to goal", *view.goal_m) + ": " + r.reason +
                                   "; holding position inside the current polygon");
        e.x_m = view.own.position_m.x();
        e.y_m = view.own.position_m.y();
        out.events.push_back(e);
      }
      last_route_valid_ = false;
    } else {
      last_route_valid_ = true;
    }
  }
  view.route = global_planner_->planning_route();
  if (global_planner_->holding()) {  // stop where the route failed, keep clear of others there
    view.goal_m = global_planner_->planning_route()->goal_m;
    view.stop_at_goal = true;
  }
}

void AutonomyCore::run_local_planner(const WorldView& view, const world_state_t& msg, AutonomyOutputs& out) {
  LocalPlanResult plan = local_planner_->plan(view);
  for (const SituationChange& c : plan.changes) {
    event_t e = make_event(c.decision  ? event_t::KIND_INFO
                           : c.started ? event_t::KIND_SITUATION_START
                                       : event_t::KIND_SITUATION_END,
                           msg.utime, c.text);
    e.other = c.other_ship;
    e.rule = c.rule;
    e.x_m = view.own.position_m.x();
    e.y_m = view.own.position_m.y();
    out.events.push_back(e);
  }
  // The limit report is an info event too, but not a situation change: it
  // does not make the debug schedule record every tick.
  if (!plan.limit_event.empty()) {
    event_t e = make_event(event_t::KIND_INFO, msg.utime, plan.limit_event);
    e.x_m = view.own.position_m.x();
    e.y_m = view.own.position_m.y();
    out.events.push_back(e);
  }
  if (plan.debug.plan_valid != last_plan_valid_) {
    out.events.push_back(make_event(plan.debug.plan_valid ? event_t::KIND_INFO : event_t::KIND_NO_VALID_PLAN,
                                    msg.utime,
                                    plan.debug.plan_valid ? "valid plan again"
                                                          : "no valid plan: slowing down and keeping clear"));
    last_plan_valid_ = plan.debug.plan_valid;
  }

  command_t cmd{};
  cmd.utime = msg.utime;
  cmd.run_id = run_id_;
  cmd.ship = ship_;
  cmd.tick = msg.tick;
  cmd.v_target_mps = plan.command.v_target_mps;
  cmd.a_mps2 = plan.command.a_mps2;
  cmd.psi_target_rad = plan.command.psi_target_rad;
  cmd.omega_radps = plan.command.omega_radps;
  out.command = cmd;
  last_command_ = cmd;
  std::vector<double> situation_t_cpa_s;
  for (const Situation& s : plan.situations)
    for (const ShipSnapshot& o : view.others)
      if (o.name == s.other_ship) situation_t_cpa_s.push_back(compute_cpa(view.own, o).t_cpa_s);
  if (debug_schedule_.due(view.t_s, !plan.changes.empty(), situation_t_cpa_s))
    out.debug = to_message(plan, ship_, run_id_, msg.utime, msg.tick, debug_schedule_.config().plan_tree);
}

AutonomyOutputs AutonomyCore::on_world_state(const world_state_t& msg) {
  AutonomyOutputs out;
  if (!scenario_ || msg.run_id != run_id_) return out;
  for (event_t& e : pending_events_) {
    e.utime = msg.utime;  // sim time; the task's utime is the sender's word
    out.events.push_back(std::move(e));
  }
  pending_events_.clear();
  if (msg.tick < last_tick_) return out;  // stale
  if (msg.tick == last_tick_) {           // resent while the simulator waits: answer again
    out.command = last_command_;
    return out;
  }

  const ship_state_t* own_msg = nullptr;
  for (const ship_state_t& s : msg.ships)
    if (s.name == ship_) own_msg = &s;
  if (!own_msg) {
    out.own_ship_gone = true;
    out.events.push_back(make_event(event_t::KIND_INFO, msg.utime, "own ship removed from the world: stopping"));
    return out;
  }
  last_tick_ = msg.tick;
  last_command_.reset();

  WorldView view = world_view(msg, *own_msg);
  if (view.own.control != ControlMode::autonomous) return out;  // manual / course keeping: not ours to steer
  run_task_planner(view, msg.utime, out);
  run_global_planner(view, msg.utime, out);
  run_local_planner(view, msg, out);
  return out;
}

}  // namespace helmsman
