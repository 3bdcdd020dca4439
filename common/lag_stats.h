// Command lag of one ship over a run: at every tick the simulator computes,
// the tick it is at minus the tick the ship's latest command answered. In
// lock-step it is 0 for a ship that is waited for; in real time it grows
// when the autonomy cannot keep up. sim_process publishes it at the end of a
// run as an INFO event (source sim_process, field ship) whose text is
// format_lag_stats(); the run summary reads it back with parse_lag_stats().
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace helmsman {

struct LagStats {
  int64_t samples = 0;           // ticks measured
  double mean_ticks = 0.0;
  int64_t p95_ticks = 0;
  int64_t max_ticks = 0;
  // Over the last quarter of the samples: a backlog that grows with the run
  // shows in the mean (a single scheduling stall barely moves it) and the max.
  double last_quarter_mean_ticks = 0.0;
  int64_t last_quarter_max_ticks = 0;
};

inline constexpr const char* kLagStatsPrefix = "command lag [ticks]: ";

inline LagStats lag_stats_of(const std::vector<int32_t>& lags) {
  LagStats s;
  s.samples = static_cast<int64_t>(lags.size());
  if (lags.empty()) return s;
  double sum = 0.0;
  for (int32_t l : lags) sum += l;
  s.mean_ticks = sum / static_cast<double>(lags.size());
  const std::size_t quarter = (lags.size() + 3) / 4;
  double quarter_sum = 0.0;
  for (std::size_t i = lags.size() - quarter; i < lags.size(); ++i) {
    s.last_quarter_max_ticks = std::max<int64_t>(s.last_quarter_max_ticks, lags[i]);
    quarter_sum += lags[i];
  }
  s.last_quarter_mean_ticks = quarter_sum / static_cast<double>(quarter);
  std::vector<int32_t> sorted = lags;
  std::sort(sorted.begin(), sorted.end());
  s.p95_ticks = sorted[std::min(sorted.size() - 1, sorted.size() * 95 / 100)];
  s.max_ticks = sorted.back();
  return s;
}

inline std::string format_lag_stats(const LagStats& s) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%ssamples=%lld mean=%.2f p95=%lld max=%lld last_quarter_mean=%.2f last_quarter_max=%lld",
                kLagStatsPrefix, static_cast<long long>(s.samples), s.mean_ticks, static_cast<long long>(s.p95_ticks),
                static_cast<long long>(s.max_ticks), s.last_quarter_mean_ticks,
                static_cast<long long>(s.last_quarter_max_ticks));
  return buf;
}

// nullopt unless text is exactly what format_lag_stats() writes.
inline std::optional<LagStats> parse_lag_stats(const std::string& text) {
  const std::string prefix = kLagStatsPrefix;
  if (text.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  LagStats s;
  long long n = 0, p95 = 0, mx = 0, lq = 0;
  int used = 0;
  if (std::sscanf(text.c_str() + prefix.size(), "samples=%lld mean=%lf p95=%lld max=%lld last_quarter_mean=%lf last_quarter_max=%lld%n",
                  &n, &s.mean_ticks, &p95, &mx, &s.last_quarter_mean_ticks, &lq, &used) != 6 ||
      prefix.size() + static_cast<std::size_t>(used) != text.size())
    return std::nullopt;
  s.samples = n;
  s.p95_ticks = p95;
  s.max_ticks = mx;
  s.last_quarter_max_ticks = lq;
  return s;
}

}  // namespace helmsman
