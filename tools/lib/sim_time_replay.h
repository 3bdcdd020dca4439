// Replay of a recorded run paced by simulation time (helmsman_replay).
//
// lcm-logplayer paces a log by the wall time it was recorded at, so a
// lock-step run (faster than real time) flashes past. Here every event gets
// the sim time of the last WORLD_STATE of the run at or before it in the log
// (a WORLD_STATE its own utime), and the replay publishes an event once the
// replay clock reaches that sim time: WORLD_STATE messages by their utime,
// everything else in log order between them.
//
// The replay clock is controlled with sim_control_t on SIM_CONTROL with the
// log's run id (the same messages and buttons as a live run):
//   ACTION_PAUSE / ACTION_RESUME     stop / restart the clock
//   ACTION_STEP (steps N)            play the next N world states, then pause
//   ACTION_SET_SPEED_FACTOR          sim seconds per wall second
//   ACTION_SEEK (utime)              jump to that sim time (forwards or back)
//   ACTION_STOP                      end the replay
// SIM_CONTROL messages recorded in the log are not replayed (a recorded
// pause would pause the replay).
#pragma once

#include "helmsman/sim_control_t.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace helmsman {

struct ReplayEvent {
  std::string channel;
  std::vector<uint8_t> data;
  int64_t sim_utime = 0;  // [us] when it is due
  int64_t tick = -1;      // WORLD_STATE of the run: its tick; -1 otherwise
};

struct ReplayLog {
  std::string run_id;
  std::vector<ReplayEvent> events;  // log order, SIM_CONTROL left out
  int64_t first_utime = 0;          // [us] first world state of the run
  int64_t last_utime = 0;           // [us] last world state of the run
};

// Reads the whole log. run_id empty: the first SCENARIO's (else the first
// WORLD_STATE's). Throws std::runtime_error starting with the file name when
// the file is not an LCM log or holds no world state of the run.
ReplayLog load_replay_log(const std::string& path, const std::string& run_id);

// Which events are due: a cursor in the log moved by sim time.
class ReplayCursor {
 public:
  explicit ReplayCursor(const ReplayLog& log) : log_(log) {}

  // Moves to sim time `utime` without playing what lies before it; returns
  // what a late joiner needs to see the world there: the last SCENARIO, the
  // last ROUTE_<ship> of each ship and the last WORLD_STATE before `utime`.
  std::vector<const ReplayEvent*> seek(int64_t utime);
  // The events due up to sim time `utime`, in log order; at most up to the
  // `max_world_states`-th world state (for single steps), -1: no limit.
  std::vector<const ReplayEvent*> advance(int64_t utime, int max_world_states = -1);
  bool done() const { return next_ >= log_.events.size(); }
  // [us] sim time of the next event (last_utime when done)
  int64_t next_utime() const;
  // The last WORLD_STATE played, or nullptr.
  const ReplayEvent* last_world() const { return last_world_; }

 private:
  const ReplayLog& log_;
  size_t next_ = 0;
  const ReplayEvent* last_world_ = nullptr;
};

// The replay clock: plays the cursor at `speed` sim seconds per wall second
// and obeys the SIM_CONTROL messages listed at the top. Wall time comes in as
// an argument (seconds of a steady clock), so the clock is a plain state
// machine; `publish` sends one encoded message.
class Replayer {
 public:
  using Publish = std::function<void(const std::string& channel, const std::vector<uint8_t>& data)>;

  // [s] wall time between two republications of the paused world state
  static constexpr double kPausedRepublishS = 1.0;

  Replayer(const ReplayLog& log, double speed, Publish publish);

  // Seeks to `utime` (clamped to the log's world states) and starts the clock there.
  void start(int64_t utime, bool paused, double now_s);
  // A SIM_CONTROL message; other runs' are ignored. Each is answered like
  // sim_process answers it (an EVENTS CONTROL_ACCEPTED / CONTROL_REJECTED,
  // source "helmsman_replay", common/control_ack.h); REMOVE and a STEP of
  // fewer than 1 or a speed factor <= 0 are rejected.
  void on_control(const sim_control_t& m, double now_s);
  // Plays what is due at wall time now_s; while paused republishes the last
  // world state with paused = true every kPausedRepublishS.
  void update(double now_s);
  // [s] how long the caller may wait for a control message before the next
  // update is due (<= 0.05 s while playing).
  double wait_s(double now_s) const;
  // At the end of the log: pause there (hold) instead of being done.
  void pause_at_end(double now_s);

  bool stopped() const { return stopped_; }
  bool paused() const { return paused_; }
  bool done() const { return cursor_.done(); }
  int64_t position_utime() const { return position_utime_; }
  const ReplayCursor& cursor() const { return cursor_; }

 private:
  void send(const std::vector<const ReplayEvent*>& events);
  void rebase(double now_s);
  void republish_paused();
  void answer(const sim_control_t& m, bool accepted, const std::string& detail);

  const ReplayLog& log_;
  ReplayCursor cursor_;
  Publish publish_;
  double speed_ = 1.0;
  bool paused_ = false;
  bool stopped_ = false;
  int pending_steps_ = 0;
  int64_t position_utime_ = 0;  // [us] replay clock
  double anchor_wall_s_ = 0.0;  // [s] wall time at which the clock was at anchor_utime_
  int64_t anchor_utime_ = 0;
  double next_paused_publish_s_ = 0.0;
};

}  // namespace helmsman
