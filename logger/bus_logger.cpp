#include "logger/bus_logger.h"
#include "common/channels.h"

#include "helmsman/event_t.hpp"
#include "helmsman/heartbeat_t.hpp"
#include "helmsman/scenario_t.hpp"
#include "helmsman/world_state_t.hpp"
#include "common/messages.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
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

void RunStatusFile::update(const LoggedRunStatus& s, clock::time_point now) {
  if (path_.empty()) return;
  if (!started_) {
    started_ = true;
    last_ = now;
    last_sim_s_ = s.sim_time_s;
    return;
  }
  const double wall_s = std::chrono::duration<double>(now - last_).count();
  if (wall_s < period_s_) return;
  const double speed = (s.sim_time_s - last_sim_s_) / wall_s;
  last_ = now;
  last_sim_s_ = s.sim_time_s;
  char line[256];
  std::snprintf(line, sizeof line,
                "sim %.1f s (tick %lld), %.1fx real time, %lld warnings, %lld errors, %lld collisions\n",
                s.sim_time_s, static_cast<long long>(s.tick), speed, static_cast<long long>(s.warnings),
                static_cast<long long>(s.errors), static_cast<long long>(s.collisions));
  const std::string tmp = path_ + ".tmp";
  {
    std::ofstream f(tmp);
    f << line;
  }
  std::rename(tmp.c_str(), path_.c_str());  // readers never see half a line
}

BusLogger::BusLogger(lcm::LCM& lcm, const std::string& path, const std::string& channel_regex)
    : lcm_(lcm),
      path_(path),
      guard_("helmsman_logger", [this](const std::string&, const std::string& text) {
        event_t e{};
        e.run_id = run_id_;
        e.kind = event_t::KIND_WARNING;
        e.source = "logger";
        e.text = text;
        lcm_.publish(channels::kEvents, &e);
      }) {
  log_ = lcm_eventlog_create(path.c_str(), "w");
  if (!log_) throw std::runtime_error(path + ": cannot open the log file for writing: " + std::strerror(errno));
  lcm::Subscription* sub = lcm_.subscribeFunction(channel_regex, &on_raw_message, this);
  if (!lcm_subscribed(sub)) {
    close();
    throw std::runtime_error("--channels '" + channel_regex + "' / --lcm-url: " + lcm_subscribe_error(channel_regex));
  }
  sub_ = sub;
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
  lcm_.publish(channels::kHeartbeat, &h);
}

void BusLogger::on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  if (!log_) return;
  if (!run_id_.empty()) {
    const std::optional<std::string> id = peek_run_id(rbuf->data, rbuf->data_size);
    if (id && *id != run_id_) {
      ++other_run_messages_;
      return;
    }
  }
  if (channel == channels::kScenario) {
    // Republished every wall second for late joiners; the log needs each
    // distinct scenario once (a changed one, another run's, is logged).
    // A copy differs only in its utime stamps: compare without them.
    scenario_t sc;
    if (guard_.decode(channel, rbuf->data, rbuf->data_size, sc)) {
      sc.utime = 0;
      for (auto& ship : sc.ships) ship.task.utime = 0;  // nested stamps too
      std::vector<uint8_t> bytes(static_cast<size_t>(sc.getEncodedSize()));
      sc.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
      if (bytes == last_scenario_) {
        ++scenario_copies_skipped_;
        return;
      }
      last_scenario_ = std::move(bytes);
    }  // else undecodable: logged as it came (the readers skip it)
  }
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
  if (channel == channels::kWorldState) {
    world_state_t ws;
    if (guard_.decode(channel, rbuf->data, rbuf->data_size, ws)) {
      status_.tick = ws.tick;
      status_.sim_time_s = to_seconds(ws.utime);
      if (!ack_run_id_.empty() && ws.run_id == ack_run_id_) {
        last_tick_ = ws.tick;
        publish_heartbeat(heartbeat_t::STATE_RUNNING);
      }
    }
  }
  if (channel == channels::kHeartbeat) {
    heartbeat_t h;
    try {  // any bytes may arrive: a message that does not decode is only logged
      if (h.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) > 0 && h.process == "sim_process" &&
          (ack_run_id_.empty() || h.run_id == ack_run_id_))
        ++sim_heartbeats_;
    } catch (const std::exception&) {
    }
  }
  if (channel == channels::kEvents) {
    event_t e;
    if (guard_.decode(channel, rbuf->data, rbuf->data_size, e) && (run_id_.empty() || e.run_id == run_id_)) {
      if (e.kind == event_t::KIND_RUN_END) run_ended_ = true;
      if (e.kind == event_t::KIND_WARNING) ++status_.warnings;
      if (e.kind == event_t::KIND_ERROR) ++status_.errors;
      if (e.kind == event_t::KIND_COLLISION) ++status_.collisions;
    }
  }
}

}  // namespace helmsman
