// helmsman_replay: replays a recorded run paced by simulation time, with a
// clock that the view (or helmsman_ctl) pauses, steps, speeds up and seeks.
// Wiring only: the log, the cursor and the clock are tools/lib/sim_time_replay.h.
#include "common/channels.h"
#include "common/cli.h"
#include "common/lcm_guard.h"
#include "tools/lib/sim_time_replay.h"

#include "helmsman/heartbeat_t.hpp"
#include "helmsman/sim_control_t.hpp"
#include "common/messages.h"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <stdexcept>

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

double now_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

struct Context {
  helmsman::Replayer* replayer;
};

void on_control(const lcm::ReceiveBuffer* rbuf, const std::string&, Context* ctx) {
  helmsman::sim_control_t m{};
  if (m.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
  ctx->replayer->on_control(m, now_s());
}
}  // namespace

int main(int argc, char** argv) {
  using namespace helmsman;
  try {
    CliArgs args(argc, argv, {"--speed", "--start-s", "--lcm-url", "--run-id"},
                 {"--help", "--paused", "--hold-at-end", "--quiet"});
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
    Replayer r(log, speed, [&](const std::string& channel, const std::vector<uint8_t>& data) {
      lcm.publish(channel, data.data(), static_cast<unsigned>(data.size()));
    });
    Context ctx{&r};
    lcm::Subscription* sub = lcm.subscribeFunction(channels::kSimControl, &on_control, &ctx);
    if (!lcm_subscribed(sub)) throw std::runtime_error("--lcm-url: " + lcm_subscribe_error(channels::kSimControl));
    if (!args.flag("--quiet"))
      std::cout << "helmsman_replay: run " << log.run_id << ", " << log.events.size() << " events, sim time "
                << to_seconds(log.first_utime) << " to " << to_seconds(log.last_utime) << " s, speed " << speed << std::endl;
    r.start(start_s >= 0 ? static_cast<int64_t>(std::llround(start_s * 1e6)) : log.first_utime, args.flag("--paused"),
            now_s());
    heartbeat_t hb{};
    hb.run_id = log.run_id;
    hb.process = "helmsman_replay";
    double next_heartbeat_s = now_s();
    const bool hold = args.flag("--hold-at-end");
    while (!stop_requested() && !r.stopped() && !(r.done() && !hold)) {
      if (hold) r.pause_at_end(now_s());
      r.update(now_s());
      if (now_s() >= next_heartbeat_s) {
        hb.utime = r.position_utime();
        hb.tick = r.cursor().last_world() ? r.cursor().last_world()->tick : -1;
        hb.state = r.paused() ? heartbeat_t::STATE_READY : heartbeat_t::STATE_RUNNING;
        lcm.publish(channels::kHeartbeat, &hb);
        next_heartbeat_s = now_s() + 1.0;
      }
      lcm.handleTimeout(std::max(1, static_cast<int>(r.wait_s(now_s()) * 1000.0)));
      while (lcm.handleTimeout(0) > 0) {
      }
    }
    lcm.unsubscribe(sub);
    if (!args.flag("--quiet"))
      std::cout << "helmsman_replay: done at sim time " << to_seconds(r.position_utime()) << " s" << std::endl;
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "helmsman_replay: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "helmsman_replay: " << e.what() << "\n";
    return 1;
  }
}
