// SVG chart of a recorded run: area, land, navmesh, TSAs (rule 10), each
// ship's track with its hull at the history points (every 5 s of sim time,
// thesis ch. 5), start and goal markers, the latest route, collisions, and
// optionally the local planner's chosen plan at given times (alg. 8).
// Legend, scale bar, north arrow and title included. World y is north, so y
// is flipped; every stroke and font size is in pixels, independent of the
// map scale, so maps of 2 km and of 100 km read the same.
#pragma once

#include "tools/lib/run_log.h"

#include <string>
#include <utility>
#include <vector>

namespace helmsman {

// A polyline drawn under the tracks, wide and pale: e.g. the path a COLREG
// expert expects (thesis ch. 5, the evaluation's expected_path).
struct PlotOverlay {
  std::string ship;  // its colour; empty or unknown: grey
  std::vector<Vec2> points_m;
  std::string label;  // legend text; empty: "expected path"
};

struct PlotOptions {
  // [s] sim times at which to draw each ship's chosen local plan (the plan of
  // the tick nearest each time); empty: none. Needs RunLog::plans.
  std::vector<double> plan_times_s;
  // [s] > 0: hull outlines along the track at multiples of this sim time;
  // the thesis's history points come every 5 s (ch. 5). scenario_t does not
  // carry RunSettings::history_interval_s, hence the option.
  double history_interval_s = 5.0;
  // [px] > 0: the longer side of the map drawing; the legend comes on top.
  double map_size_px = 1000.0;
  // [px] >= 0: a hull shorter than this on the plot also gets a dot marker.
  double tiny_hull_px = 4.0;
  // Title; empty: the scenario name (or "run <run_id>" without a scenario).
  std::string title;
  // Overlays, in order; the legend gets one row per distinct label.
  std::vector<PlotOverlay> overlays;
  // true: the map shows the tracks, goals and overlays with a margin rather
  // than the whole area (a 1 km manoeuvre in a 6 km area stays readable).
  bool fit_to_tracks = false;
};

// Scale-bar length: the largest 1, 2 or 5 x 10^k not above max_value (> 0).
double round_scale_length(double max_value);

// A standalone SVG 1.1 document. Throws std::invalid_argument when the log
// has neither a scenario nor any world state (nothing to draw).
std::string render_svg(const RunLog& log, const PlotOptions& options = {});

// ---- line charts (benchmark figures: a cost against a size) ----

struct LineSeries {
  std::string label;                          // legend text
  std::vector<std::pair<double, double>> xy;  // points in x order; non-finite y (or y <= 0 on a log axis) left out
};

struct LineChart {
  std::string title;
  std::string x_label, y_label;  // axis titles, with units
  bool log_y = false;            // log10 y axis (decades), for costs spanning orders of magnitude
  std::vector<LineSeries> series;
  double width_px = 480.0, height_px = 320.0;  // > 0: one chart's box
};

// Charts side by side in one standalone SVG 1.1 document: axes with round
// ticks, one coloured polyline with point markers per series, a legend per
// chart. Throws std::invalid_argument when there is no chart or a chart has
// no drawable point.
std::string render_line_charts(const std::vector<LineChart>& charts, const std::string& title = "");

}  // namespace helmsman
