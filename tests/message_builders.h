// Messages the tests send, built in one place: a command answering a tick and
// a control handover. The tools' own builders (tools/lib/control_messages.h)
// make what helmsman_ctl sends; these take every field, as a test wants.
#pragma once

#include "helmsman/command_t.hpp"
#include "helmsman/control_handover_t.hpp"

#include <cmath>
#include <cstdint>
#include <string>

namespace helmsman::test {

// COMMAND_<ship> answering `tick`.
inline command_t command_msg(const std::string& run_id, const std::string& ship, int64_t tick, double v_target_mps,
                             double a_mps2, double psi_target_rad, double omega_radps, int64_t utime = 0) {
  command_t m{};
  m.utime = utime;
  m.run_id = run_id;
  m.ship = ship;
  m.tick = tick;
  m.v_target_mps = v_target_mps;
  m.a_mps2 = a_mps2;
  m.psi_target_rad = psi_target_rad;
  m.omega_radps = omega_radps;
  return m;
}

// CONTROL_HANDOVER to `mode` (ship_state_t::CONTROL_*); a NaN course or
// speed keeps the ship's current one.
inline control_handover_t handover_msg(const std::string& run_id, const std::string& ship, int8_t mode,
                                       double course_rad = std::nan(""), double speed_mps = std::nan(""),
                                       int64_t utime = 0) {
  control_handover_t h{};
  h.utime = utime;
  h.run_id = run_id;
  h.ship = ship;
  h.mode = mode;
  h.course_rad = course_rad;
  h.speed_mps = speed_mps;
  return h;
}

}  // namespace helmsman::test
