// Captures every message on the bus into a standard LCM log file (readable by
// lcm-logplayer, lcm-spy's log mode and tools/helmsman_export_csv).
// Each event is flushed to the kernel as it is written, so a logger that is
// killed leaves every completed event readable; SIGINT / SIGTERM close the
// file cleanly.
#pragma once

#include "common/lcm_guard.h"

#include <lcm/eventlog.h>
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <map>
#include <string>

namespace helmsman {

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
  const std::map<std::string, int64_t>& counts() const { return counts_; }
  // Set when an EVENTS message of kind RUN_END was logged.
  bool run_ended() const { return run_ended_; }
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
};

}  // namespace helmsman
