// When the autonomy publishes its debug view: 1 Hz of sim time, and every
// cycle near closest approaches and situation changes.
#include "autonomy_process/debug_schedule.h"

#include <catch2/catch.hpp>

#include <vector>

using namespace helmsman;

namespace {
// Ticks of 0.1 s from 0 to t_end_s; returns the tick numbers due.
std::vector<int> due_ticks(DebugSchedule& s, int ticks, const std::vector<int>& change_ticks,
                           int cpa_tick = -1000000) {
  std::vector<int> out;
  for (int k = 0; k < ticks; ++k) {
    const double t = k * 0.1;
    bool changed = false;
    for (int c : change_ticks) changed |= c == k;
    std::vector<double> tcpa;
    if (cpa_tick > -1000000) tcpa.push_back((cpa_tick - k) * 0.1);
    if (s.due(t, changed, tcpa)) out.push_back(k);
  }
  return out;
}
}  // namespace

TEST_CASE("Debug schedule: once per second of sim time when nothing happens", "[debug_schedule]") {
  DebugSchedule s;
  const std::vector<int> due = due_ticks(s, 1001, {});
  // t = 0, 1, ..., 100 s: ticks 0, 10, ..., 1000 (no tick lost to rounding).
  REQUIRE(due.size() == 101);
  for (size_t i = 0; i < due.size(); ++i) CHECK(due[i] == static_cast<int>(10 * i));
}

TEST_CASE("Debug schedule: every tick from 30 s before to 30 s after a closest approach", "[debug_schedule]") {
  DebugSchedule s;
  // A situation is active from tick 0; its closest approach at 100 s.
  const std::vector<int> due = due_ticks(s, 2001, {}, 1000);
  std::vector<int> inside, outside;
  for (int k : due) (k >= 700 && k <= 1300 ? inside : outside).push_back(k);
  CHECK(inside.size() == 601);  // 70.0 .. 130.0 s, every tick
  for (int k : outside) CHECK(k % 10 == 0);
  CHECK(outside.size() == 70 + 70);  // 0..69 s and 131..200 s at 1 Hz
}

TEST_CASE("Debug schedule: every tick for 30 s after a situation change; period 0 is every tick",
          "[debug_schedule]") {
  DebugSchedule s;
  const std::vector<int> due = due_ticks(s, 1001, {505});
  int in_window = 0;
  for (int k : due) {
    if (k >= 505 && k <= 805) ++in_window;
    else CHECK(k % 10 == 0);
  }
  CHECK(in_window == 301);
  DebugScheduleConfig full;
  full.period_s = 0.0;
  DebugSchedule f(full);
  CHECK(due_ticks(f, 100, {}).size() == 100);
}
