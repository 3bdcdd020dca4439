#include "autonomy_process/autonomy_app.h"
#include "common/channels.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

namespace helmsman {

namespace {
constexpr int kQueueCapacity = 1000;  // LCM's default of 30 drops bursts
}  // namespace

AutonomyApp::AutonomyApp(lcm::LCM& lcm, AutonomyAppOptions options)
    : lcm_(lcm),
      opt_(std::move(options)),
      guard_("autonomy_process/" + opt_.ship,
             lcm_warning_publisher(lcm_, opt_.run_id, "autonomy_process/" + opt_.ship)),
      core_(opt_.ship, opt_.run_id) {
  guard_.route<scenario_t>(channels::kScenario, [this](const scenario_t& m) { on_scenario(m); }, kQueueCapacity);
  guard_.route<world_state_t>(channels::kWorldState, [this](const world_state_t& m) { on_world_state(m); }, kQueueCapacity);
  guard_.route<task_t>(channels::task(opt_.ship), [this](const task_t& m) { on_task(m); }, kQueueCapacity);
  guard_.route<event_t>(channels::kEvents, [this](const event_t& m) { on_event(m); }, kQueueCapacity);
  guard_.route<sim_control_t>(channels::kSimControl, [this](const sim_control_t& m) { on_sim_control(m); }, kQueueCapacity);
  guard_.route<heartbeat_t>(channels::kHeartbeat, [this](const heartbeat_t& m) { on_heartbeat(m); }, kQueueCapacity);
  subs_ = std::make_unique<GuardedSubscriptions>(lcm_, guard_);
  core_.set_debug_schedule(opt_.debug);
}

AutonomyApp::~AutonomyApp() = default;

void AutonomyApp::fail(const std::string& what) {
  std::cerr << "autonomy_process/" << opt_.ship << ": " << what << "\n";
  event_t e{};
  e.run_id = opt_.run_id;
  e.kind = event_t::KIND_ERROR;
  e.source = "autonomy_process/" + opt_.ship;
  e.ship = opt_.ship;
  e.text = what;
  lcm_.publish(channels::kEvents, &e);
  done_ = true;
  exit_code_ = 1;
}

void AutonomyApp::on_scenario(const scenario_t& m) {
  const scenario_t* msg = &m;
  if (msg->run_id != opt_.run_id || core_.ready() || done_) return;
  try {
    core_.on_scenario(*msg);
  } catch (const std::exception& e) {
    fail(e.what());
    return;
  }
  std::cerr << "autonomy_process/" << opt_.ship << ": scenario '" << msg->name << "' received, combiner "
            << core_.combiner_name() << "\n";
  publish_heartbeat(heartbeat_t::STATE_READY);
}

void AutonomyApp::on_world_state(const world_state_t& m) {
  if (m.run_id != opt_.run_id || !core_.ready() || done_) return;
  if (newest_ && m.tick < newest_->tick) return;  // older than what is waiting
  if (newest_ && m.tick > newest_->tick) ++stale_dropped_;
  newest_ = m;
}

bool AutonomyApp::plan_pending() {
  if (!newest_ || done_) return false;
  const world_state_t ws = std::move(*newest_);
  newest_.reset();
  plan(ws);
  return true;
}

void AutonomyApp::plan(const world_state_t& m) {
  const world_state_t* msg = &m;
  AutonomyOutputs out;
  try {
    // Wall time is measured for the report only; planning never reads it.
    const auto t0 = std::chrono::steady_clock::now();
    const int64_t tick_before = core_.last_tick();
    out = core_.on_world_state(*msg);
    if (core_.last_tick() != tick_before)  // a planned cycle, not a resend
      cycle_ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  } catch (const std::exception& e) {
    fail(std::string("planning failed at tick ") + std::to_string(msg->tick) + ": " + e.what());
    return;
  }
  for (const event_t& e : out.events) lcm_.publish(channels::kEvents, &e);
  if (out.route) lcm_.publish(channels::route(opt_.ship), &*out.route);
  if (out.debug && opt_.publish_debug) lcm_.publish(channels::planner_debug(opt_.ship), &*out.debug);
  if (out.command) lcm_.publish(channels::command(opt_.ship), &*out.command);
  if (state_ != heartbeat_t::STATE_RUNNING) publish_heartbeat(heartbeat_t::STATE_RUNNING);
  if (out.own_ship_gone) done_ = true;
  others_seen_ = std::max(others_seen_, msg->ships.size() > 0 ? msg->ships.size() - 1 : std::size_t{0});
}

void AutonomyApp::on_task(const task_t& m) {
  const task_t* msg = &m;
  if (msg->run_id != opt_.run_id) return;  // another run's: not ours to answer
  const std::string channel = channels::task(opt_.ship);
  // The simulator answers a task request; a task this process cannot plan
  // is reported, never dropped silently (the ship would keep another task
  // than the one the simulator confirmed).
  if (msg->ship != opt_.ship)
    return guard_.drop(channel, "task_t: ship '" + msg->ship + "' is not the ship of channel " + channel);
  if (!core_.ready())
    return guard_.drop(channel, "task_t: received before the scenario; the scenario's task applies");
  core_.on_task(*msg);
}

void AutonomyApp::on_event(const event_t& m) {
  const event_t* msg = &m;
  if (msg->run_id == opt_.run_id && msg->kind == event_t::KIND_RUN_END) done_ = true;
}

void AutonomyApp::on_sim_control(const sim_control_t& m) {
  const sim_control_t* msg = &m;
  if (msg->run_id != opt_.run_id) return;
  if (msg->action == sim_control_t::ACTION_STOP) done_ = true;
  if (msg->action == sim_control_t::ACTION_REMOVE_SHIP && msg->ship == opt_.ship) done_ = true;
}

void AutonomyApp::on_heartbeat(const heartbeat_t& m) {
  if (m.run_id == opt_.run_id && m.process == "sim_process") ++sim_heartbeats_;
}

void AutonomyApp::publish_heartbeat(int8_t state) {
  state_ = state;
  heartbeat_t h{};
  h.run_id = opt_.run_id;
  h.process = "autonomy_process";
  h.ship = opt_.ship;
  h.state = state;
  h.tick = core_.last_tick();
  lcm_.publish(channels::kHeartbeat, &h);
}

int AutonomyApp::run(const std::function<bool()>& should_stop) {
  using clock = std::chrono::steady_clock;  // wall time only paces heartbeats
  publish_heartbeat(heartbeat_t::STATE_STARTING);
  auto next_heartbeat = clock::now() + std::chrono::seconds(1);
  // [messages] most taken in one go before planning, so that a flood cannot
  // starve the heartbeat.
  constexpr int kMaxDrain = 100000;
  int64_t sim_heartbeats_seen = 0;
  auto sim_heard = clock::now();
  auto last_loop = sim_heard;
  while (!done_ && !should_stop()) {
    if (lcm_.handleTimeout(100) > 0)
      for (int n = 0; n < kMaxDrain && !done_ && lcm_.handleTimeout(0) > 0; ++n) {
      }
    plan_pending();
    const auto now = clock::now();
    // This process itself stalled (stopped, suspended, one very long cycle):
    // that time is not the simulator's silence.
    if (now - last_loop > std::chrono::seconds(1)) sim_heard += now - last_loop;
    last_loop = now;
    if (now >= next_heartbeat) {
      publish_heartbeat(state_);
      next_heartbeat = now + std::chrono::seconds(1);
    }
    if (sim_heartbeats_ != sim_heartbeats_seen) {
      sim_heartbeats_seen = sim_heartbeats_;
      sim_heard = now;
    } else if (sim_heartbeats_seen > 0 && opt_.sim_lost_s > 0.0 && !done_ &&
               std::chrono::duration<double>(now - sim_heard).count() >= opt_.sim_lost_s) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "no heartbeat from sim_process for %.0f s (--sim-lost-s %g): the simulator is gone; exiting",
                    std::chrono::duration<double>(now - sim_heard).count(), opt_.sim_lost_s);
      fail(buf);
    }
  }
  publish_heartbeat(heartbeat_t::STATE_STOPPING);
  if (!cycle_ms_.empty()) {
    std::vector<double> s = cycle_ms_;
    std::sort(s.begin(), s.end());
    std::fprintf(stderr, "autonomy_process/%s: %zu cycles, %zu other ships, cycle wall time median %.3f ms, p99 %.3f ms, worst %.3f ms\n",
                 opt_.ship.c_str(), s.size(), others_seen_, s[s.size() / 2], s[std::min(s.size() - 1, s.size() * 99 / 100)],
                 s.back());
  }
  if (stale_dropped_ > 0)
    std::fprintf(stderr, "autonomy_process/%s: %lld stale world states dropped (planned on the newest instead)\n",
                 opt_.ship.c_str(), static_cast<long long>(stale_dropped_));
  return exit_code_;
}

}  // namespace helmsman
