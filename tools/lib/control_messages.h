// The control messages a person sends to a running simulation, built in one
// place for every front end (helmsman_ctl on the shell, helmsman_view in the
// browser). Courses are typed and read in nautical degrees (0 = north,
// clockwise); the bus carries world headings (0 = east, counter-clockwise).
#pragma once

#include "common/geometry.h"  // nautical_deg_to_heading_rad, heading_rad_to_nautical_deg

#include "helmsman/control_handover_t.hpp"
#include "common/channels.h"
#include "helmsman/sim_control_t.hpp"
#include "helmsman/task_t.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

// A run folder's run.env (KEY='VALUE' lines written by tools/helmsman-run):
// sets url and run_id from LCM_URL and RUN_ID. Throws UsageError naming the
// file when it cannot be read or lacks either key.
void read_run_env(const std::string& dir, std::string& url, std::string& run_id);

// Sender names in the control messages (and so in the simulator's answers).
inline constexpr const char* kCtlSender = "helmsman_ctl";
inline constexpr const char* kViewSender = "helmsman_view";

// A fresh request id: random in [1, 2^62), so that two senders' ids do not
// collide in practice (the answer is matched by sender and id).
int64_t new_request_id();

// Names the sender of a control message (sim_control_t, control_handover_t,
// task_t) and gives it a fresh request id; returns the id. The make_*
// functions below leave both unset (0, ""): such a message is still
// answered, but its answer names no request.
template <class Msg>
int64_t stamp_request(Msg& msg, const std::string& sender) {
  msg.sender = sender;
  msg.request_id = new_request_id();
  return msg.request_id;
}

// "autonomous" | "manual" | "course_keeping" -> ship_state_t::CONTROL_*; nullopt otherwise.
std::optional<int8_t> parse_control_mode(const std::string& name);
// The other way round; "unknown" for any other value.
const char* control_mode_name(int8_t mode);

// SIM_CONTROL: `action` is one of sim_control_t::ACTION_*; steps 1 and speed
// factor 1 unless the caller sets them.
sim_control_t make_sim_control(const std::string& run_id, int8_t action);

// CONTROL_HANDOVER to `mode` (ship_state_t::CONTROL_*). Manual without a
// course or speed keeps the ship's current ones (NaN on the bus).
control_handover_t make_handover(const std::string& run_id, const std::string& ship, int8_t mode);
// CONTROL_HANDOVER to manual control: steer to course_deg (nautical) at speed_mps.
control_handover_t make_manual_order(const std::string& run_id, const std::string& ship, double course_deg,
                                     double speed_mps);

// TASK_<ship>: kind is task_t::KIND_*; points as x/y pairs [m].
task_t make_task(const std::string& run_id, const std::string& ship, int8_t kind, const std::vector<double>& x_m,
                 const std::vector<double>& y_m, bool loop = false, double dwell_s = 0.0);
inline std::string task_channel(const std::string& ship) { return channels::task(ship); }

}  // namespace helmsman
