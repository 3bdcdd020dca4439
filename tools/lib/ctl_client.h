// helmsman_ctl's side of the bus: send a control message and wait for the
// simulator's answer (common/control_ack.h), or wait for its status
// (SIM_STATUS), and write either as text for people. The waits are on the
// wall clock: this is a tool talking to a process, not simulation.
#pragma once

#include "common/control_ack.h"

#include "helmsman/event_t.hpp"
#include "helmsman/sim_status_t.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

// helmsman_ctl's exit codes (its --help lists them).
inline constexpr int kCtlAccepted = 0;  // the simulator accepted it (status: a status arrived)
inline constexpr int kCtlRejected = 1;  // the simulator rejected it; the reason is printed
inline constexpr int kCtlUsage = 2;     // bad command line, nothing sent
inline constexpr int kCtlNoAnswer = 3;  // no answer (no status) within --timeout-s
inline constexpr int kCtlNoBus = 4;     // LCM could not be opened

// The answer of run run_id to request (sender, request_id), if e is it.
std::optional<ControlAck> answer_to(const event_t& e, const std::string& run_id, const std::string& sender,
                                    int64_t request_id);

// Subscribes to EVENTS, then calls publish() (so that no answer can come
// before the subscription) and waits up to timeout_s [s] of wall time for
// the answer to (run_id, sender, request_id). Events that do not decode are
// skipped. nullopt: no answer in time.
std::optional<ControlAck> await_answer(lcm::LCM& lcm, const std::string& run_id, const std::string& sender,
                                       int64_t request_id, double timeout_s, const std::function<void()>& publish);

// Publishes msg (a stamped sim_control_t, control_handover_t or task_t) on
// channel and waits for its answer as await_answer does.
template <class Msg>
std::optional<ControlAck> send_and_wait(lcm::LCM& lcm, const std::string& channel, const Msg& msg, double timeout_s) {
  return await_answer(lcm, msg.run_id, msg.sender, msg.request_id, timeout_s,
                      [&] { lcm.publish(channel, &msg); });
}

// The first SIM_STATUS of run run_id within timeout_s [s] of wall time.
std::optional<sim_status_t> await_status(lcm::LCM& lcm, const std::string& run_id, double timeout_s);

// The status for people: one line for the clock, then a table with one row
// per ship (control mode, task, command lag), e.g.
//   run r1: tick 412, sim time 41.2 s, clock real time x2, running
//   ship     control     task                  lag [ticks]
//   alpha    autonomous  move to (1500, 200)   0 (max 3)
//   trainee  manual      none                  -
std::string format_status(const sim_status_t& status);
// "lock-step" / "real time x2", then "running" / "paused" / "starting" / "ended".
std::string describe_clock(const sim_status_t& status);

}  // namespace helmsman
