// The simulator's answer to a control message. Every SIM_CONTROL,
// CONTROL_HANDOVER and TASK_<ship> message of the run gets one EVENTS event
// from sim_process: KIND_CONTROL_ACCEPTED (what was done) or
// KIND_CONTROL_REJECTED (why not). The event names the request so that its
// sender can tell its answer from others' (event_t has no field for it, and
// adding one would make every event of older logs unreadable):
//
//   ship  the ship concerned ("" for the clock)
//   other the sender of the control message (its `sender` field)
//   text  "<action> request <request_id>: <detail>"
//         e.g. "pause request 8123: paused at tick 40"
//              "handover request 77: unknown ship 'zulu'"
//
// format_control_ack_text() writes the text, parse_control_ack() reads the
// event back (helmsman_ctl, helmsman_view, log readers). helmsman_replay
// answers SIM_CONTROL the same way, with source "helmsman_replay".
#pragma once

#include "helmsman/event_t.hpp"
#include "helmsman/sim_control_t.hpp"

#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>

namespace helmsman {

// The action names of the answers: the helmsman_ctl command that sends it.
inline const char* sim_control_action_name(int8_t action) {
  switch (action) {
    case sim_control_t::ACTION_PAUSE: return "pause";
    case sim_control_t::ACTION_RESUME: return "resume";
    case sim_control_t::ACTION_STEP: return "step";
    case sim_control_t::ACTION_SET_SPEED_FACTOR: return "speed";
    case sim_control_t::ACTION_STOP: return "stop";
    case sim_control_t::ACTION_REMOVE_SHIP: return "remove";
    case sim_control_t::ACTION_SEEK: return "seek";
  }
  return "sim_control";
}
inline constexpr const char* kHandoverActionName = "handover";  // CONTROL_HANDOVER
inline constexpr const char* kTaskActionName = "task";          // TASK_<ship>

struct ControlAck {
  bool accepted = false;
  std::string action;      // "pause", "handover", "task", ... (no spaces)
  int64_t request_id = 0;  // of the control message; 0 when it had none
  std::string sender;      // of the control message
  std::string ship;        // "" for the clock
  std::string detail;      // what was done, or why not
};

inline constexpr const char* kControlAckRequest = " request ";

inline std::string format_control_ack_text(const std::string& action, int64_t request_id, const std::string& detail) {
  return action + kControlAckRequest + std::to_string(request_id) + ": " + detail;
}

// nullopt unless e is a CONTROL_ACCEPTED / CONTROL_REJECTED event whose text
// has the form above.
inline std::optional<ControlAck> parse_control_ack(const event_t& e) {
  if (e.kind != event_t::KIND_CONTROL_ACCEPTED && e.kind != event_t::KIND_CONTROL_REJECTED) return std::nullopt;
  const std::string& t = e.text;
  const std::size_t at = t.find(kControlAckRequest);
  if (at == std::string::npos || at == 0 || t.find(' ') < at) return std::nullopt;
  const std::size_t id_at = at + std::char_traits<char>::length(kControlAckRequest);
  const std::size_t colon = t.find(": ", id_at);
  if (colon == std::string::npos || colon == id_at) return std::nullopt;
  const std::string id = t.substr(id_at, colon - id_at);
  if (id.find_first_not_of("-0123456789") != std::string::npos || id.size() > 20) return std::nullopt;
  ControlAck a;
  a.accepted = e.kind == event_t::KIND_CONTROL_ACCEPTED;
  a.action = t.substr(0, at);
  a.request_id = std::strtoll(id.c_str(), nullptr, 10);
  a.sender = e.other;
  a.ship = e.ship;
  a.detail = t.substr(colon + 2);
  return a;
}

// The one line a person reads: "accepted: pause: paused at tick 40",
// "rejected: handover zulu: unknown ship 'zulu'".
inline std::string describe_control_ack(const ControlAck& a) {
  return std::string(a.accepted ? "accepted" : "rejected") + ": " + a.action + (a.ship.empty() ? "" : " " + a.ship) +
         ": " + a.detail;
}

}  // namespace helmsman
