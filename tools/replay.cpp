// helmsman_replay: replays a recorded run paced by simulation time, with a
// clock that the view (or helmsman_ctl) pauses, steps, speeds up and seeks.
#include "common/cli.h"
#include "tools/lib/sim_time_replay.h"

#include "helmsman/heartbeat_t.hpp"
#include "helmsman/sim_control_t.hpp"
#include "helmsman/world_state_t.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

namespace {
const char* kHelp = R"HELP(helmsman_replay: replay a Helmsman log by simulation time.

usage: helmsman_replay LOG [--speed X] [--start-s T] [--lcm-url URL] [--run-id ID] [--paused]

  --speed X       sim seconds per wall second (default 1)
  --start-s T     start at sim time T [s] (default: the log's first world state)
  --run-id ID     run of the log to replay (default: the first SCENARIO's)
  --paused        start paused (a SIM_CONTROL resume or step starts it)
  --hold-at-end   at the end pause instead of exiting (seek back, or stop to end)
  --lcm-url URL   where to publish (default $LCM_DEFAULT_URL)
  --quiet         print nothing but errors

Every event of the log is published once the replay clock reaches its sim time:
WORLD_STATE messages by their utime, everything else in log order between them.
While paused, the last world state is republished every second with paused = true.
controls (sim_control_t on SIM_CONTROL with the log's run id): pause, resume,
step N (the next N world states), speed factor, seek (utime = target sim time), stop.
reads: SIM_CONTROL; writes: every channel of the log (not its SIM_CONTROL), and
HEARTBEAT (process "helmsman_replay", utime = replay position) every second.
example: helmsman_replay runs/default-20261213-120000/run.lcmlog --speed 4 --start-s 30
)HELP";

using Clock = std::chrono::steady_clock;

struct Replay {
  lcm::LCM& lcm;
  const helmsman::ReplayLog& log;
  helmsman::ReplayCursor cursor;
  double speed = 1.0;
  bool paused = false;
  bool stop = false;
  int pending_steps = 0;
  int64_t position_utime = 0;  // [us] replay clock
  Clock::time_point anchor_wall = Clock::now();
  int64_t anchor_utime = 0;
  Clock::time_point next_paused_publish = Clock::now();

  Replay(lcm::LCM& l, const helmsman::ReplayLog& lg) : lcm(l), log(lg), cursor(lg) {}

  void publish(const std::vector<const helmsman::ReplayEvent*>& events) {
    for (const auto* e : events) lcm.publish(e->channel, e->data.data(), static_cast<unsigned>(e->data.size()));
  }
  void rebase() {
    anchor_wall = Clock::now();
    anchor_utime = position_utime;
  }
  void seek(int64_t utime) {
    position_utime = std::clamp(utime, log.first_utime, log.last_utime);
    publish(cursor.seek(position_utime));
    rebase();
    next_paused_publish = Clock::now();
  }
  void republish_paused() {
    const helmsman::ReplayEvent* w = cursor.last_world();
    if (!w) return;
    helmsman::world_state_t m;
    if (m.decode(w->data.data(), 0, static_cast<int>(w->data.size())) < 0) return;
    m.paused = true;
    lcm.publish("WORLD_STATE", &m);
  }
  void on_control(const helmsman::sim_control_t& m) {
    using helmsman::sim_control_t;
    if (m.run_id != log.run_id) return;
    switch (m.action) {
      case sim_control_t::ACTION_PAUSE: paused = true; pending_steps = 0; next_paused_publish = Clock::now(); break;
      case sim_control_t::ACTION_RESUME: paused = false; pending_steps = 0; rebase(); break;
      case sim_control_t::ACTION_STEP: paused = true; pending_steps += std::max(1, m.steps); break;
      case sim_control_t::ACTION_SET_SPEED_FACTOR:
        if (m.speed_factor > 0 && std::isfinite(m.speed_factor)) {
          speed = m.speed_factor;
          rebase();
        }
        break;
      case sim_control_t::ACTION_SEEK: seek(m.utime); break;
      case sim_control_t::ACTION_STOP: stop = true; break;
      default: break;
    }
  }
  // One turn of the loop: play what is due.
  void play_due() {
    if (pending_steps > 0) {
      // the next world state and what follows it up to the one after
      publish(cursor.advance(INT64_MAX, 1));
      if (cursor.last_world()) position_utime = cursor.last_world()->sim_utime;
      --pending_steps;
      rebase();
      next_paused_publish = Clock::now() + std::chrono::seconds(1);
      return;
    }
    if (paused) {
      if (Clock::now() >= next_paused_publish) {
        republish_paused();
        next_paused_publish = Clock::now() + std::chrono::seconds(1);
      }
      return;
    }
    const double wall_s = std::chrono::duration<double>(Clock::now() - anchor_wall).count();
    position_utime = anchor_utime + static_cast<int64_t>(wall_s * speed * 1e6);
    publish(cursor.advance(position_utime));
  }
  // [ms] how long to wait for a control message before the next event is due
  int wait_ms() const {
    if (paused || pending_steps > 0) return pending_steps > 0 ? 0 : 100;
    const double due_s = static_cast<double>(cursor.next_utime() - position_utime) * 1e-6 / speed;
    return static_cast<int>(std::clamp(due_s * 1000.0, 0.0, 50.0));
  }
};

void on_control(const lcm::ReceiveBuffer* rbuf, const std::string&, Replay* r) {
  helmsman::sim_control_t m;
  if (m.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
  r->on_control(m);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  try {
    CliArgs args(argc, argv, {"--speed", "--start-s", "--lcm-url", "--run-id"}, {"--help", "--paused", "--hold-at-end", "--quiet"});
    if (args.flag("--help")) {
      std::cout << kHelp;
      return 0;
    }
    if (args.positional().size() != 1) throw UsageError("expected one LOG file (see --help)");
    const double speed = args.number("--speed", 1.0);
    if (!(speed > 0) || !std::isfinite(speed)) throw UsageError("--speed: must be > 0");
    const double start_s = args.number("--start-s", -1.0);
    install_stop_handlers(false);
    const ReplayLog log = load_replay_log(args.positional()[0], args.get("--run-id", ""));
    const std::string url = lcm_url_from(args);
    lcm::LCM lcm(url);
    if (!lcm.good()) throw std::runtime_error("--lcm-url: cannot open LCM at '" + url + "'");
    Replay r(lcm, log);
    r.speed = speed;
    r.paused = args.flag("--paused");
    lcm::Subscription* sub = lcm.subscribeFunction("SIM_CONTROL", &on_control, &r);
    if (!args.flag("--quiet"))
      std::cout << "helmsman_replay: run " << log.run_id << ", " << log.events.size() << " events, sim time "
                << log.first_utime * 1e-6 << " to " << log.last_utime * 1e-6 << " s, speed " << speed << std::endl;
    r.seek(start_s >= 0 ? static_cast<int64_t>(std::llround(start_s * 1e6)) : log.first_utime);
    heartbeat_t hb{};
    hb.run_id = log.run_id;
    hb.process = "helmsman_replay";
    auto next_heartbeat = Clock::now();
    const bool hold = args.flag("--hold-at-end");
    while (!stop_requested() && !r.stop && !(r.cursor.done() && !hold)) {
      if (r.cursor.done() && !r.paused) {
        r.paused = true;
        r.next_paused_publish = Clock::now();
      }
      r.play_due();
      if (Clock::now() >= next_heartbeat) {
        hb.utime = r.position_utime;
        hb.tick = r.cursor.last_world() ? r.cursor.last_world()->tick : -1;
        hb.state = r.paused ? heartbeat_t::STATE_READY : heartbeat_t::STATE_RUNNING;
        lcm.publish("HEARTBEAT", &hb);
        next_heartbeat = Clock::now() + std::chrono::seconds(1);
      }
      lcm.handleTimeout(std::max(r.wait_ms(), 1));
      while (lcm.handleTimeout(0) > 0) {
      }
    }
    lcm.unsubscribe(sub);
    if (!args.flag("--quiet")) std::cout << "helmsman_replay: done at sim time " << r.position_utime * 1e-6 << " s" << std::endl;
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "helmsman_replay: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_replay: " << e.what() << "\n";
    return 1;
  }
}
