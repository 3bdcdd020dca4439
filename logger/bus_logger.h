// Captures every message on the bus into a standard LCM log file (readable by
// lcm-logplayer, lcm-spy's log mode and tools/helmsman_export_csv), except
// repeated copies of the same SCENARIO (the simulator resends it every wall
// second for late joiners): each distinct scenario is logged once.
// Each event is flushed to the kernel as it is written, so a logger that is
// killed leaves every completed event readable; SIGINT / SIGTERM close the
// file cleanly.
#pragma once

#include "common/lcm_guard.h"

#include <lcm/eventlog.h>
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace helmsman {

// What the logger has seen of the run so far (for a progress line).
struct LoggedRunStatus {
  int64_t tick = -1;         // latest WORLD_STATE logged
  double sim_time_s = 0.0;   // [s] its sim time
  int64_t warnings = 0;      // EVENTS of kind WARNING logged
  int64_t errors = 0;        // ... ERROR
  int64_t collisions = 0;    // ... COLLISION
};

// Replaces a file with one progress line (LoggedRunStatus and the speed
// against real time) every period_s of wall time; wall time only paces it
// and measures that speed. An empty path writes nothing.
class RunStatusFile {
 public:
  using clock = std::chrono::steady_clock;
  RunStatusFile(std::string path, double period_s) : path_(std::move(path)), period_s_(period_s) {}
  void update(const LoggedRunStatus& s, clock::time_point now);

 private:
  std::string path_;
  double period_s_;
  bool started_ = false;
  clock::time_point last_;
  double last_sim_s_ = 0.0;
};

class BusLogger {
 public:
  // Opens `path` for writing (throws std::runtime_error naming the file).
  // Subscribes to `channel_regex` (default: everything).
  BusLogger(lcm::LCM& lcm, const std::string& path, const std::string& channel_regex = ".*");

  // Flow control for lock-step runs: after logging each WORLD_STATE of
  // `run_id`, publish a HEARTBEAT (process "logger", tick = that tick) so the
  // simulator never runs further ahead than the logger can record. Without
  // it a simulator running as fast as it can floods LCM's receive queue.
  // Also sets the run id (set_run_id).
  void enable_acks(const std::string& run_id) {
    ack_run_id_ = run_id;
    run_id_ = run_id;
  }
  // Records only messages of `run_id` (and messages that are not Helmsman
  // types), and only its RUN_END ends the run: two runs on one LCM URL keep
  // their own logs. Empty (the default): everything, any RUN_END.
  void set_run_id(const std::string& run_id) { run_id_ = run_id; }
  // Messages of other runs not recorded; malformed messages read for acks
  // and RUN_END (they are recorded, the log readers skip them).
  int64_t other_run_messages() const { return other_run_messages_; }
  int64_t dropped() const { return guard_.dropped(); }
  void publish_heartbeat(int8_t state);
  ~BusLogger();
  BusLogger(const BusLogger&) = delete;
  BusLogger& operator=(const BusLogger&) = delete;

  int64_t events_written() const { return events_; }
  // Identical SCENARIO copies not written.
  int64_t scenario_copies_skipped() const { return scenario_copies_skipped_; }
  const std::map<std::string, int64_t>& counts() const { return counts_; }
  const LoggedRunStatus& status() const { return status_; }
  // Set when an EVENTS message of kind RUN_END was logged.
  bool run_ended() const { return run_ended_; }
  // HEARTBEATs of process "sim_process" logged (of the --ack-run-id run when
  // acks are on, of any run otherwise): main's watchdog counts on it.
  int64_t sim_heartbeats() const { return sim_heartbeats_; }
  void close();
  // Writes one received message (called by the subscription).
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel);

 private:

  lcm::LCM& lcm_;
  lcm::Subscription* sub_ = nullptr;
  lcm_eventlog_t* log_ = nullptr;
  std::string path_;
  int64_t events_ = 0;
  std::map<std::string, int64_t> counts_;
  bool run_ended_ = false;
  std::string ack_run_id_;     // empty: no acks
  std::string run_id_;         // empty: every run
  int64_t other_run_messages_ = 0;
  MessageGuard guard_;         // decodes WORLD_STATE (acks) and EVENTS (RUN_END)
  int64_t last_tick_ = -1;     // last WORLD_STATE tick of ack_run_id_ logged
  std::vector<uint8_t> last_scenario_;  // bytes of the last SCENARIO logged
  LoggedRunStatus status_;
  int64_t scenario_copies_skipped_ = 0;
  int64_t sim_heartbeats_ = 0;
};

}  // namespace helmsman
