#include "tools/lib/scale_report.h"
#include "common/channels.h"

#include "tools/lib/svg_plot.h"

#include "helmsman/event_t.hpp"
#include "helmsman/world_state_t.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace helmsman {
namespace {

const char* const kHeader =
    "setting,ships,ticks,sim_s,wall_s,cycle_p50_ms,cycle_p99_ms,cpu_autonomy_s,cpu_sim_s,cpu_logger_s,log_bytes,"
    "pingpong_rtps,world_state_bytes,command_bytes,cores";

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string item; std::getline(ss, item, sep);) out.push_back(item);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

std::string g(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string fmt(double v, int decimals) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// 3 significant digits, no exponent for the magnitudes in the table.
std::string sig3(double v) {
  if (!std::isfinite(v)) return "-";
  const double a = std::fabs(v);
  if (a >= 100) return fmt(v, 0);
  if (a >= 10) return fmt(v, 1);
  if (a >= 1) return fmt(v, 2);
  return fmt(v, 3);
}

}  // namespace

double ScaleRow::cpu_bound_ticks_per_s() const {
  const double ms = autonomy_ms_per_ship_tick() * ships + sim_ms_per_tick() + logger_ms_per_tick();
  return ms > 0 ? cores * 1000 / ms : 0;
}

std::string scale_csv(const std::vector<ScaleRow>& rows) {
  std::ostringstream o;
  o << kHeader << "\n";
  for (const ScaleRow& r : rows)
    o << r.setting << "," << r.ships << "," << r.ticks << "," << g(r.sim_s) << "," << g(r.wall_s) << ","
      << g(r.cycle_p50_ms) << "," << g(r.cycle_p99_ms) << "," << g(r.cpu_autonomy_s) << "," << g(r.cpu_sim_s) << ","
      << g(r.cpu_logger_s) << "," << g(r.log_bytes) << "," << g(r.pingpong_rtps) << "," << r.world_state_bytes << ","
      << r.command_bytes << "," << g(r.cores) << "\n";
  return o.str();
}

std::vector<ScaleRow> parse_scale_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument("scale CSV: empty");
  const std::vector<std::string> head = split(line, ',');
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < head.size(); ++i) col[head[i]] = i;
  for (const std::string& name : split(kHeader, ','))
    if (!col.count(name)) throw std::invalid_argument("scale CSV: line 1: column '" + name + "' missing");
  std::vector<ScaleRow> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line, ',');
    auto field = [&](const std::string& name) -> const std::string& {
      const size_t i = col.at(name);
      if (i >= f.size())
        throw std::invalid_argument("scale CSV: line " + std::to_string(n) + ": column '" + name + "' missing");
      return f[i];
    };
    auto number = [&](const std::string& name) {
      const std::string& s = field(name);
      size_t used = 0;
      double v = std::numeric_limits<double>::quiet_NaN();
      try {
        v = std::stod(s, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (s.empty() || used != s.size())
        throw std::invalid_argument("scale CSV: line " + std::to_string(n) + ": " + name + ": expected a number, got '" +
                                    s + "'");
      return v;
    };
    ScaleRow r;
    r.setting = field("setting");
    r.ships = static_cast<int>(number("ships"));
    r.ticks = static_cast<long>(number("ticks"));
    r.sim_s = number("sim_s");
    r.wall_s = number("wall_s");
    r.cycle_p50_ms = number("cycle_p50_ms");
    r.cycle_p99_ms = number("cycle_p99_ms");
    r.cpu_autonomy_s = number("cpu_autonomy_s");
    r.cpu_sim_s = number("cpu_sim_s");
    r.cpu_logger_s = number("cpu_logger_s");
    r.log_bytes = number("log_bytes");
    r.pingpong_rtps = number("pingpong_rtps");
    r.world_state_bytes = static_cast<long>(number("world_state_bytes"));
    r.command_bytes = static_cast<long>(number("command_bytes"));
    r.cores = number("cores");
    rows.push_back(r);
  }
  return rows;
}

std::string scale_table(const std::vector<ScaleRow>& rows) {
  std::ostringstream o;
  o << "| setting | ships | sim s | wall s | sim s / wall s | ticks/s | ping-pong ticks/s | ticks/s vs ping-pong | "
       "cycle p50 ms | cycle p99 ms | autonomy CPU ms/tick/ship | sim CPU ms/tick | logger CPU ms/tick | "
       "CPU-bound ticks/s | log MB/sim-h |\n"
    << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const ScaleRow& r : rows)
    o << "| " << r.setting << " | " << r.ships << " | " << fmt(r.sim_s, 0) << " | " << sig3(r.wall_s) << " | "
      << sig3(r.sim_per_wall()) << " | " << sig3(r.ticks_per_s()) << " | " << sig3(r.pingpong_rtps) << " | "
      << (r.pingpong_rtps > 0 ? sig3(100 * r.ticks_per_s() / r.pingpong_rtps) + " %" : std::string("-")) << " | "
      << sig3(r.cycle_p50_ms) << " | " << sig3(r.cycle_p99_ms) << " | " << sig3(r.autonomy_ms_per_ship_tick()) << " | "
      << sig3(r.sim_ms_per_tick()) << " | " << sig3(r.logger_ms_per_tick()) << " | " << sig3(r.cpu_bound_ticks_per_s())
      << " | " << sig3(r.log_mb_per_sim_hour()) << " |\n";
  return o.str();
}

std::string scale_svg(const std::vector<ScaleRow>& rows, const std::string& title) {
  std::vector<std::string> settings;
  for (const ScaleRow& r : rows)
    if (std::find(settings.begin(), settings.end(), r.setting) == settings.end()) settings.push_back(r.setting);
  LineChart ticks, cpu;
  ticks.title = "lock-step ticks per second";
  ticks.x_label = "autonomous ships N";
  ticks.y_label = "ticks / s";
  ticks.log_y = true;
  cpu.title = "CPU per tick";
  cpu.x_label = "autonomous ships N";
  cpu.y_label = "CPU ms / tick";
  cpu.log_y = true;
  for (LineChart* c : {&ticks, &cpu}) {  // room for 3 legend rows per setting under the axes
    c->width_px = 560;
    c->height_px = 360 + 16.0 * 3 * static_cast<double>(settings.size());
  }
  for (const std::string& s : settings) {
    LineSeries run{s + ": run", {}}, pp{s + ": bare LCM ping-pong", {}}, bound{s + ": CPU bound (all cores)", {}};
    LineSeries per_ship{s + ": per autonomy process", {}}, sim{s + ": sim_process", {}}, logger{s + ": logger", {}};
    for (const ScaleRow& r : rows) {
      if (r.setting != s) continue;
      run.xy.emplace_back(r.ships, r.ticks_per_s());
      pp.xy.emplace_back(r.ships, r.pingpong_rtps);
      bound.xy.emplace_back(r.ships, r.cpu_bound_ticks_per_s());
      per_ship.xy.emplace_back(r.ships, r.autonomy_ms_per_ship_tick());
      sim.xy.emplace_back(r.ships, r.sim_ms_per_tick());
      logger.xy.emplace_back(r.ships, r.logger_ms_per_tick());
    }
    for (LineSeries* l : {&run, &pp, &bound}) std::sort(l->xy.begin(), l->xy.end());
    for (LineSeries* l : {&per_ship, &sim, &logger}) std::sort(l->xy.begin(), l->xy.end());
    ticks.series.insert(ticks.series.end(), {run, pp, bound});
    cpu.series.insert(cpu.series.end(), {per_ship, sim, logger});
  }
  return render_line_charts({ticks, cpu}, title);
}

LogRunStats log_run_stats(const std::string& path) {
  lcm::LogFile log(path, "r");
  if (!log.good()) throw std::runtime_error(path + ": cannot open as an LCM log: " + std::strerror(errno));
  LogRunStats st;
  bool any = false;
  int64_t first_wall = 0, last_wall = 0, first_utime = 0, last_utime = 0;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    st.bytes += ev->datalen + ev->channel.size() + 28;  // the log's event header
    if (channels::has_prefix(ev->channel, channels::kPlannerDebugPrefix)) st.planner_debug_bytes += ev->datalen + ev->channel.size() + 28;
    if (ev->channel == channels::kEvents) {
      event_t e;
      if (e.decode(ev->data, 0, ev->datalen) < 0) continue;
      st.warnings += e.kind == event_t::KIND_WARNING;
      st.collisions += e.kind == event_t::KIND_COLLISION;
      st.goals_reached += e.kind == event_t::KIND_GOAL_REACHED;
      continue;
    }
    if (ev->channel != channels::kWorldState) continue;
    world_state_t w;
    if (w.decode(ev->data, 0, ev->datalen) < 0) continue;
    if (!any) {
      any = true;
      st.first_tick = st.last_tick = w.tick;
      first_wall = last_wall = ev->timestamp;
      first_utime = last_utime = w.utime;
    } else if (w.tick > st.last_tick) {  // the first copy of each new tick (resends come later)
      st.last_tick = w.tick;
      last_wall = ev->timestamp;
      last_utime = w.utime;
    }
  }
  if (!any) throw std::runtime_error(path + ": no WORLD_STATE message");
  st.sim_s = static_cast<double>(last_utime - first_utime) / 1e6;
  st.wall_s = static_cast<double>(last_wall - first_wall) / 1e6;
  return st;
}

}  // namespace helmsman
