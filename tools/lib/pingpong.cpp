#include "tools/lib/pingpong.h"

#include "common/lcm_guard.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

namespace helmsman {
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string ship_name(int i) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "s%02d", i + 1);
  return buf;
}

// Free functions with a context pointer (subscribeFunction): LCM 1.3's
// member-pointer trampoline misbehaves under GCC's -fsanitize=vptr.
struct PongContext {
  lcm::LCM* lcm;
  const std::string* ship;
  const std::string* run_id;
  bool done;
};
void on_ping_state(const lcm::ReceiveBuffer*, const std::string&, const world_state_t* w, PongContext* c) {
  if (w->run_id != *c->run_id) return;
  if (w->tick < 0) {
    c->done = true;
    return;
  }
  const command_t cmd = pingpong_command(*c->ship, w->tick, *c->run_id);
  c->lcm->publish(kPongChannel, &cmd);
}

struct PingContext {
  int64_t tick = 0;
  std::set<std::string> answered;
  const std::string* run_id = nullptr;
};
void on_pong_command(const lcm::ReceiveBuffer*, const std::string&, const command_t* c, PingContext* h) {
  if (c->run_id == *h->run_id && c->tick == h->tick) h->answered.insert(c->ship);
}

}  // namespace

world_state_t pingpong_world_state(int ships, const std::string& run_id) {
  world_state_t w{};
  w.utime = 0;
  w.run_id = run_id;
  w.tick = 0;
  w.paused = false;
  w.num_ships = ships;
  for (int i = 0; i < ships; ++i) {
    ship_state_t s{};
    s.name = ship_name(i);
    s.vessel_class = "ship150";
    s.length_m = 150;
    s.beam_m = 25;
    s.x_m = 100.0 * i;
    s.y_m = -50.0 * i;
    s.heading_rad = 0.1 * i;
    s.speed_mps = 6.17;
    w.ships.push_back(s);
  }
  return w;
}

command_t pingpong_command(const std::string& ship, int64_t tick, const std::string& run_id) {
  command_t c{};
  c.run_id = run_id;
  c.ship = ship;
  c.tick = tick;
  c.v_target_mps = 6.17;
  c.psi_target_rad = 0.5;
  return c;
}

int run_pong(lcm::LCM& lcm, const std::string& ship, const std::string& run_id, const std::function<bool()>& stop) {
  PongContext ctx{&lcm, &ship, &run_id, false};
  lcm::Subscription* sub = lcm.subscribeFunction(kPingChannel, &on_ping_state, &ctx);
  if (!lcm_subscribed(sub)) throw std::runtime_error("--lcm-url: " + lcm_subscribe_error(kPingChannel));
  sub->setQueueCapacity(1000);
  while (!ctx.done && !stop()) {
    const int r = lcm.handleTimeout(100);
    if (r < 0) return 1;
  }
  lcm.unsubscribe(sub);
  return 0;
}

PingPongResult run_ping(lcm::LCM& lcm, const PingPongOptions& opt) {
  if (opt.ships < 1 || opt.pongs < 1 || opt.round_trips < 1 || opt.warmup < 0 || !(opt.resend_s > 0) ||
      !(opt.timeout_s > 0))
    throw std::invalid_argument("ping-pong: bad options");
  PingPongResult res;
  world_state_t w = pingpong_world_state(opt.ships, opt.run_id);
  res.world_state_bytes = static_cast<std::size_t>(w.getEncodedSize());
  res.command_bytes = static_cast<std::size_t>(pingpong_command(ship_name(0), 0, opt.run_id).getEncodedSize());

  PingContext h;
  h.run_id = &opt.run_id;
  lcm::Subscription* sub = lcm.subscribeFunction(kPongChannel, &on_pong_command, &h);
  if (!lcm_subscribed(sub)) throw std::runtime_error("--lcm-url: " + lcm_subscribe_error(kPongChannel));
  sub->setQueueCapacity(1000);

  const long total = opt.warmup + opt.round_trips;
  double t_start = now_s();
  for (long k = 0; k < total; ++k) {
    if (k == opt.warmup) t_start = now_s();
    h.tick = k;
    h.answered.clear();
    w.tick = k;
    lcm.publish(kPingChannel, &w);
    double sent = now_s(), last_answer = sent;
    size_t seen = 0;
    while (h.answered.size() < static_cast<size_t>(opt.pongs)) {
      const double t = now_s();
      const double wait_s = std::max(0.0, sent + opt.resend_s - t);
      const int r = lcm.handleTimeout(static_cast<int>(std::ceil(wait_s * 1000)));
      if (r < 0) throw std::runtime_error("ping-pong: LCM receive failed");
      if (h.answered.size() != seen) {
        seen = h.answered.size();
        last_answer = now_s();
      }
      if (r == 0 && now_s() >= sent + opt.resend_s && h.answered.size() < static_cast<size_t>(opt.pongs)) {
        if (now_s() - last_answer > opt.timeout_s)
          throw std::runtime_error("ping-pong: no answer to tick " + std::to_string(k) + " for " +
                                   std::to_string(opt.timeout_s) + " s (" + std::to_string(h.answered.size()) +
                                   " of " + std::to_string(opt.pongs) + " pongers answered)");
        lcm.publish(kPingChannel, &w);
        sent = now_s();
        if (k >= opt.warmup) ++res.resends;
      }
    }
  }
  res.seconds = now_s() - t_start;
  res.round_trips = opt.round_trips;
  w.tick = -1;  // stop the pongers (twice: UDP may drop one)
  lcm.publish(kPingChannel, &w);
  lcm.publish(kPingChannel, &w);
  lcm.unsubscribe(sub);
  return res;
}

}  // namespace helmsman
