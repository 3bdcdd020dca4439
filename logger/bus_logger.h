// Captures every message on the bus into a standard LCM log file (readable by
// lcm-logplayer, lcm-spy's log mode and tools/helmsman_export_csv).
// Each event is flushed to the kernel as it is written, so a logger that is
// killed leaves every completed event readable; SIGINT / SIGTERM close the
// file cleanly.
#pragma once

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
  void enable_acks(const std::string& run_id) { ack_run_id_ = run_id; }
  void publish_heartbeat(int8_t state);
  ~BusLogger();
  BusLogger(const BusLogger&) = delete;
  BusLogger& operator=(const BusLogger&) = delete;

  int64_t events_written() const { return events_; }
  const std::map<std::string, int64_t>& counts() const { return counts_; }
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
  int64_t last_tick_ = -1;     // last WORLD_STATE tick of ack_run_id_ logged
  int64_t sim_heartbeats_ = 0;
};

}  // namespace helmsman
