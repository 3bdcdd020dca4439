// Controls sent by the page over the WebSocket, as JSON objects, turned into
// the existing control messages (built by tools/lib/control_messages.h, the
// same as helmsman_ctl's), with sender "helmsman_view" and a fresh request id each:
//
//   {"cmd":"pause"} {"cmd":"resume"} {"cmd":"step","steps":N}
//   {"cmd":"speed","factor":X}                         SIM_CONTROL
//   {"cmd":"seek","t_s":T}                             SIM_CONTROL (helmsman_replay only)
//   {"cmd":"take","ship":S}                            CONTROL_HANDOVER manual, keep course and speed
//   {"cmd":"manual","ship":S,"course_deg":C,"speed_mps":V}
//                                                      CONTROL_HANDOVER manual, nautical course
//   {"cmd":"handover","ship":S,"mode":"autonomous"|"manual"|"course_keeping"}
//   {"cmd":"goal","ship":S,"x_m":X,"y_m":Y}            TASK_<S> move to
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace helmsman::view {

struct OutgoingMessage {
  std::string channel;
  std::vector<uint8_t> bytes;  // encoded LCM message
};

struct PageCommandResult {
  bool ok = false;
  std::string error;    // what is wrong with the command, when !ok
  std::string summary;  // one line for the process log and the page, when ok
  std::vector<OutgoingMessage> messages;
};

// Parses one command of the page for run `run_id`. Never throws: a malformed
// or out-of-range command gives ok = false and an error naming the field.
PageCommandResult page_command(const std::string& json, const std::string& run_id);

}  // namespace helmsman::view
