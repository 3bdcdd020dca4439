#include "logger/bus_logger.h"

#include "helmsman/event_t.hpp"
#include "helmsman/heartbeat_t.hpp"
#include "helmsman/world_state_t.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <unistd.h>

namespace helmsman {

namespace {
// A free function with a context pointer (subscribeFunction): LCM 1.3's
// member-pointer trampoline misbehaves under GCC's -fsanitize=vptr.
void on_raw_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel, BusLogger* logger) {
  logger->on_message(rbuf, channel);
}
// LCM queues 30 messages per subscription by default and drops the rest of
// a burst; the logger must keep everything.
constexpr int kQueueCapacity = 100000;
}  // namespace

BusLogger::BusLogger(lcm::LCM& lcm, const std::string& path, const std::string& channel_regex)
    : lcm_(lcm), path_(path) {
  log_ = lcm_eventlog_create(path.c_str(), "w");
  if (!log_) throw std::runtime_error(path + ": cannot open the log file for writing: " + std::strerror(errno));
  sub_ = lcm_.subscribeFunction(channel_regex, &on_raw_message, this);
  sub_->setQueueCapacity(kQueueCapacity);
}

BusLogger::~BusLogger() { close(); }

void BusLogger::close() {
  if (sub_) {
    lcm_.unsubscribe(sub_);
    sub_ = nullptr;
  }
  if (log_) {
    fflush(log_->f);
    fsync(fileno(log_->f));
    lcm_eventlog_destroy(log_);
    log_ = nullptr;
  }
}

void BusLogger::publish_heartbeat(int8_t state) {
  if (ack_run_id_.empty()) return;
  heartbeat_t h{};
  h.run_id = ack_run_id_;
  h.process = "logger";
  h.state = state;
  h.tick = last_tick_;
  lcm_.publish("HEARTBEAT", &h);
}

void BusLogger::on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  if (!log_) return;
  lcm_eventlog_event_t ev{};
  ev.eventnum = events_;
  ev.timestamp = rbuf->recv_utime;  // wall clock of reception: paces lcm-logplayer
  ev.channellen = static_cast<int32_t>(channel.size());
  ev.datalen = static_cast<int32_t>(rbuf->data_size);
  ev.channel = const_cast<char*>(channel.c_str());
  ev.data = rbuf->data;
  if (lcm_eventlog_write_event(log_, &ev) != 0) throw std::runtime_error(path_ + ": write failed");
  fflush(log_->f);  // a killed logger still leaves every completed event
  ++events_;
  ++counts_[channel];
  if (!ack_run_id_.empty() && channel == "WORLD_STATE") {
    world_state_t ws;
    if (ws.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) > 0 && ws.run_id == ack_run_id_) {
      last_tick_ = ws.tick;
      publish_heartbeat(heartbeat_t::STATE_RUNNING);
    }
  }
  if (channel == "HEARTBEAT") {
    heartbeat_t h;
    try {  // any bytes may arrive: a message that does not decode is only logged
      if (h.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) > 0 && h.process == "sim_process" &&
          (ack_run_id_.empty() || h.run_id == ack_run_id_))
        ++sim_heartbeats_;
    } catch (const std::exception&) {
    }
  }
  if (channel == "EVENTS") {
    event_t e;
    if (e.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) > 0 && e.kind == event_t::KIND_RUN_END)
      run_ended_ = true;
  }
}

}  // namespace helmsman
