#include "tools/lib/ctl_client.h"

#include "common/channels.h"
#include "common/lcm_guard.h"
#include "common/messages.h"
#include "common/scenario.h"
#include "tools/lib/control_messages.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

namespace helmsman {

namespace {

using Clock = std::chrono::steady_clock;

// Handles LCM messages until done() or timeout_s [s] of wall time passed.
void handle_until(lcm::LCM& lcm, double timeout_s, const std::function<bool()>& done) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  while (!done()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return;
    if (lcm.handleTimeout(static_cast<int>(std::min<long long>(left, 100))) < 0) return;
  }
}

struct AnswerWait {
  std::string run_id, sender;
  int64_t request_id = 0;
  std::optional<ControlAck> answer;
};

void on_event(const lcm::ReceiveBuffer* rbuf, const std::string&, AnswerWait* w) {
  event_t e;
  if (!decode_checked(rbuf->data, rbuf->data_size, e).empty()) return;
  if (!w->answer) w->answer = answer_to(e, w->run_id, w->sender, w->request_id);
}

struct StatusWait {
  std::string run_id;
  std::optional<sim_status_t> status;
};

void on_status(const lcm::ReceiveBuffer* rbuf, const std::string&, StatusWait* w) {
  sim_status_t s;
  if (w->status || !decode_checked(rbuf->data, rbuf->data_size, s).empty() || s.run_id != w->run_id) return;
  w->status = std::move(s);
}

std::string number(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace

std::optional<ControlAck> answer_to(const event_t& e, const std::string& run_id, const std::string& sender,
                                    int64_t request_id) {
  if (e.run_id != run_id) return std::nullopt;
  std::optional<ControlAck> a = parse_control_ack(e);
  if (!a || a->sender != sender || a->request_id != request_id) return std::nullopt;
  return a;
}

std::optional<ControlAck> await_answer(lcm::LCM& lcm, const std::string& run_id, const std::string& sender,
                                       int64_t request_id, double timeout_s, const std::function<void()>& publish) {
  AnswerWait w{run_id, sender, request_id, std::nullopt};
  lcm::Subscription* sub = lcm.subscribeFunction(channels::kEvents, &on_event, &w);
  if (!lcm_subscribed(sub)) throw std::runtime_error("--lcm-url: " + lcm_subscribe_error(channels::kEvents));
  publish();
  handle_until(lcm, timeout_s, [&] { return w.answer.has_value(); });
  lcm.unsubscribe(sub);
  return w.answer;
}

std::optional<sim_status_t> await_status(lcm::LCM& lcm, const std::string& run_id, double timeout_s) {
  StatusWait w{run_id, std::nullopt};
  lcm::Subscription* sub = lcm.subscribeFunction(channels::kSimStatus, &on_status, &w);
  if (!lcm_subscribed(sub)) throw std::runtime_error("--lcm-url: " + lcm_subscribe_error(channels::kSimStatus));
  handle_until(lcm, timeout_s, [&] { return w.status.has_value(); });
  lcm.unsubscribe(sub);
  return w.status;
}

std::string describe_clock(const sim_status_t& st) {
  std::string s = st.clock_mode == sim_status_t::CLOCK_MODE_LOCKSTEP ? "lock-step" : "real time x" + number(st.speed_factor);
  if (st.phase == sim_status_t::PHASE_STARTING) return s + ", starting (waiting for the autonomy processes)";
  if (st.phase == sim_status_t::PHASE_FINISHED) return s + ", ended";
  return s + (st.paused ? ", paused" : ", running");
}

std::string format_status(const sim_status_t& st) {
  std::ostringstream out;
  out << "run " << st.run_id << ": tick " << st.tick << ", sim time " << number(static_cast<double>(st.utime) / 1e6)
      << " s, clock " << describe_clock(st) << "\n";
  std::vector<std::vector<std::string>> rows{{"ship", "control", "task", "lag [ticks]"}};
  for (const ship_status_t& s : st.ships) {
    std::string control = control_mode_name(s.control_mode);
    if (s.collided) control += " (collided)";
    std::string task = describe_task(from_message(s.task));
    if (s.task_done) task += " (done)";
    const std::string lag =
        s.lag_ticks < 0 ? "-" : std::to_string(s.lag_ticks) + " (max " + std::to_string(std::max(0, s.max_lag_ticks)) + ")";
    rows.push_back({s.name, control, task, lag});
  }
  if (st.ships.empty()) rows.push_back({"(no ships)", "", "", ""});
  std::vector<std::size_t> width(4, 0);
  for (const auto& r : rows)
    for (std::size_t i = 0; i < r.size(); ++i) width[i] = std::max(width[i], r[i].size());
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t i = 0; i < r.size(); ++i) {
      line += r[i];
      if (i + 1 < r.size()) line += std::string(width[i] - r[i].size() + 2, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << "\n";
  }
  return out.str();
}

}  // namespace helmsman
