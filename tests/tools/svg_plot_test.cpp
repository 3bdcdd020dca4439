#include "tools/lib/svg_plot.h"

#include "tools/lib/scale_report.h"

#include "tools/log_fixture.h"

#include <catch2/catch.hpp>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

using namespace helmsman;
using namespace helmsman::test;

namespace {

// A minimal well-formedness check: one root element, every tag closed in
// order, attributes quoted, no duplicate attribute, no raw '<' or stray '&'
// in text or attribute values. Returns "" when fine, else what is wrong.
std::string xml_problem(const std::string& doc) {
  std::vector<std::string> stack;
  size_t i = 0;
  int roots = 0;
  auto entity_ok = [&](size_t amp) {
    const size_t semi = doc.find(';', amp);
    if (semi == std::string::npos || semi - amp > 8) return false;
    const std::string e = doc.substr(amp + 1, semi - amp - 1);
    return e == "amp" || e == "lt" || e == "gt" || e == "quot" || e == "apos" || (!e.empty() && e[0] == '#');
  };
  if (doc.compare(0, 5, "<?xml") == 0) {
    i = doc.find("?>");
    if (i == std::string::npos) return "unterminated XML declaration";
    i += 2;
  }
  while (i < doc.size()) {
    if (doc[i] != '<') {
      if (doc[i] == '&' && !entity_ok(i)) return "bad entity at " + std::to_string(i);
      if (stack.empty() && !std::isspace(static_cast<unsigned char>(doc[i])))
        return "text outside the root at " + std::to_string(i);
      ++i;
      continue;
    }
    if (doc.compare(i, 4, "<!--") == 0) {
      const size_t e = doc.find("-->", i);
      if (e == std::string::npos) return "unterminated comment";
      i = e + 3;
      continue;
    }
    const bool closing = i + 1 < doc.size() && doc[i + 1] == '/';
    size_t j = i + (closing ? 2 : 1);
    const size_t name_start = j;
    while (j < doc.size() && (std::isalnum(static_cast<unsigned char>(doc[j])) || doc[j] == ':' || doc[j] == '-' ||
                              doc[j] == '_'))
      ++j;
    const std::string name = doc.substr(name_start, j - name_start);
    if (name.empty()) return "tag without name at " + std::to_string(i);
    std::vector<std::string> attrs;
    bool self_closing = false;
    for (;;) {
      while (j < doc.size() && std::isspace(static_cast<unsigned char>(doc[j]))) ++j;
      if (j >= doc.size()) return "unterminated tag " + name;
      if (doc[j] == '>') {
        ++j;
        break;
      }
      if (doc.compare(j, 2, "/>") == 0 && !closing) {
        self_closing = true;
        j += 2;
        break;
      }
      if (closing) return "attribute in closing tag " + name;
      const size_t a0 = j;
      while (j < doc.size() && doc[j] != '=' && !std::isspace(static_cast<unsigned char>(doc[j])) && doc[j] != '>')
        ++j;
      const std::string attr = doc.substr(a0, j - a0);
      if (attr.empty() || j >= doc.size() || doc[j] != '=') return "attribute without value in " + name;
      for (const std::string& a : attrs)
        if (a == attr) return "duplicate attribute " + attr + " in " + name;
      attrs.push_back(attr);
      ++j;
      if (j >= doc.size() || (doc[j] != '"' && doc[j] != '\'')) return "unquoted attribute " + attr;
      const char q = doc[j];
      const size_t e = doc.find(q, j + 1);
      if (e == std::string::npos) return "unterminated attribute " + attr;
      for (size_t k = j + 1; k < e; ++k) {
        if (doc[k] == '<') return "'<' in attribute " + attr;
        if (doc[k] == '&' && !entity_ok(k)) return "bad entity in attribute " + attr;
      }
      j = e + 1;
    }
    if (closing) {
      if (stack.empty() || stack.back() != name) return "unbalanced </" + name + ">";
      stack.pop_back();
    } else {
      if (stack.empty() && ++roots > 1) return "second root element " + name;
      if (!self_closing) stack.push_back(name);
    }
    i = j;
  }
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  if (roots != 1) return "no root element";
  return "";
}

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// From the first `begin` to the next `end` after it.
std::string first_section(const std::string& s, const std::string& begin, const std::string& end) {
  const size_t b = s.find(begin);
  REQUIRE(b != std::string::npos);
  const size_t e = s.find(end, b + begin.size());
  REQUIRE(e != std::string::npos);
  return s.substr(b, e - b);
}

// The points="..." of the first <polygon> after `anchor`.
std::vector<Vec2> first_polygon_after(const std::string& svg, const std::string& anchor) {
  const size_t a = svg.find(anchor);
  REQUIRE(a != std::string::npos);
  const size_t p = svg.find("<polygon points=\"", a);
  REQUIRE(p != std::string::npos);
  const size_t s = p + std::strlen("<polygon points=\"");
  std::istringstream in(svg.substr(s, svg.find('"', s) - s));
  std::vector<Vec2> pts;
  double x = 0, y = 0;
  char comma = 0;
  while (in >> x >> comma >> y) pts.emplace_back(x, y);
  return pts;
}

RunLog write_and_read(const std::string& path, double area_m, bool collide) {
  const double s = area_m / 2000.0;
  {
    LogWriter w(path);
    w.write("SCENARIO", make_scenario("r1", area_m, area_m / 2));
    for (int64_t k = 0; k <= 600; k += 10) {  // 60 s of sim time, every 10th tick logged
      const double t = 0.1 * static_cast<double>(k);
      w.write("WORLD_STATE", make_world_state("r1", k, {make_ship("alpha", (-800 + 10 * t) * s, 0, 0, 10 * s),
                                                       make_ship("bravo", 0, (-300 + 4 * t) * s, kPi / 2, 4 * s,
                                                                 collide && k >= 600)}));
      if (k == 300)
        w.write("PLANNER_DEBUG_alpha",
                make_planner_debug("r1", k, "alpha",
                                   {make_node(-1, 0, -500 * s, 0, true), make_node(0, 10, -400 * s, 30 * s, true),
                                    make_node(1, 20, -300 * s, 40 * s, true),
                                    make_node(0, 10, -400 * s, -30 * s, false)}));
    }
    w.write("ROUTE_alpha", make_route("r1", 0, "alpha", {{-800 * s, 0}, {-100 * s, 100 * s}, {900 * s, 0}}));
    w.write("TASK_alpha", make_task("r1", 1000000, "alpha", 950 * s, -50 * s));
    if (collide) {
      w.write("EVENTS", make_event("r1", event_t::KIND_COLLISION, 60000000, "alpha", "bravo", -200 * s, -60 * s));
      w.write("EVENTS", make_event("r1", event_t::KIND_COLLISION, 60000000, "bravo", "alpha", -200 * s, -60 * s));
    }
  }
  return read_run_log(path);
}

}  // namespace

TEST_CASE("round_scale_length: 1, 2 or 5 times a power of ten", "[tools][plot]") {
  CHECK(round_scale_length(450.0) == 200.0);
  CHECK(round_scale_length(530.0) == 500.0);
  CHECK(round_scale_length(999.0) == 500.0);
  CHECK(round_scale_length(1000.0) == 1000.0);
  CHECK(round_scale_length(26500.0) == 20000.0);
  CHECK(round_scale_length(7.0) == 5.0);
  CHECK(round_scale_length(0.3) == Approx(0.2));
  CHECK(round_scale_length(14.3) == 10.0);
}

TEST_CASE("the self-test XML checker finds broken documents", "[tools][plot]") {
  CHECK(xml_problem("<a><b x=\"1\"/>t &amp; u</a>").empty());
  CHECK_FALSE(xml_problem("<a><b></a></b>").empty());
  CHECK_FALSE(xml_problem("<a x=1/>").empty());
  CHECK_FALSE(xml_problem("<a>x & y</a>").empty());
  CHECK_FALSE(xml_problem("<a/><b/>").empty());
  CHECK_FALSE(xml_problem("<a x=\"1\" x=\"2\"/>").empty());
  CHECK_FALSE(xml_problem("<a>").empty());
}

TEST_CASE("plot of a 2 km map", "[tools][plot]") {
  TempFile f("plot2km.lcmlog");
  const RunLog log = write_and_read(f.path, 2000.0, true);
  PlotOptions o;
  o.plan_times_s = {30.0};
  const std::string svg = render_svg(log, o);
  INFO(svg.substr(0, 2000));
  CHECK(xml_problem(svg).empty());
  CHECK(svg.compare(0, 5, "<?xml") == 0);
  SECTION("ship names, types and the title") {
    CHECK(count(svg, ">alpha<") >= 2);  // label at the start and legend
    CHECK(count(svg, ">bravo<") >= 2);
    CHECK(svg.find("cargo, power_driven, 100 x 20 m") != std::string::npos);
    CHECK(svg.find("yacht, sailing, 12 x 4 m") != std::string::npos);
    CHECK(svg.find(">test_strait<") != std::string::npos);
    CHECK(svg.find("60.0 s sim time") != std::string::npos);
  }
  SECTION("the land is a filled polygon, with y flipped (north up)") {
    const size_t g = svg.find("<g id=\"land\" fill=\"");
    REQUIRE(g != std::string::npos);
    CHECK(svg.compare(g + 19, 4, "none") != 0);
    // Land square (500, 200) (800, 200) (800, 450) (500, 450), counter-clockwise.
    const std::vector<Vec2> px = first_polygon_after(svg, "<g id=\"land\"");
    REQUIRE(px.size() == 4);
    CHECK(px[1].x() > px[0].x());            // east is right
    CHECK(px[2].y() < px[1].y());            // north is up
    CHECK(px[1].x() - px[0].x() == Approx(300.0 * 1000.0 / 2120.0).margin(0.01));  // 1000 px for 2000 m + 6 %
  }
  SECTION("navmesh, TSA, route, goals, history hulls, collision, plan") {
    CHECK(count(first_section(svg, "<g id=\"navmesh\"", "</g>"), "<polygon") == 2);
    CHECK(svg.find("<g id=\"tsas\">") != std::string::npos);
    CHECK(svg.find("fill=\"url(#hatch)\"") != std::string::npos);
    CHECK(svg.find("stroke-dasharray=\"7 5\"") != std::string::npos);  // route
    // alpha: scenario goal (900, 0) and TASK_ goal (950, -50), bravo: 2 waypoints.
    CHECK(count(first_section(svg, "<g id=\"markers\">", "<g id=\"collisions\">"), "<circle") == 4 + 2);
    // 60 s, history every 5 s: 13 hulls + the final one, per ship, + one per ship for --at.
    CHECK(count(first_section(svg, "<g id=\"ship-alpha\">", "</g>"), "<polygon") == 14);
    CHECK(count(first_section(svg, "<g id=\"ship-alpha\">", "</g>"), "<circle") == 13);  // not tiny at 47 px
    CHECK(count(svg, "collision alpha x bravo at 60.0 s") == 1);
    CHECK(svg.find("<g id=\"plans\">") != std::string::npos);
    CHECK(svg.find("500 m") != std::string::npos);  // scale bar
    CHECK(svg.find(" NM<") == std::string::npos);   // no NM bar below 1 NM
  }
}

TEST_CASE("plot of a 100 km map reads the same", "[tools][plot]") {
  TempFile f("plot100km.lcmlog");
  const RunLog log = write_and_read(f.path, 100000.0, false);
  const std::string svg = render_svg(log);
  CHECK(xml_problem(svg).empty());
  CHECK(svg.find(">20 km<") != std::string::npos);
  CHECK(svg.find(">10 NM<") != std::string::npos);
  // 100 m hulls are ~1 px here: each of the 14 gets a dot marker, on top of
  // the 13 history-point dots.
  CHECK(count(first_section(svg, "<g id=\"ship-alpha\">", "</g>"), "<circle") == 14 + 13);
  CHECK(svg.find("<g id=\"collisions\">") == std::string::npos);
  CHECK(svg.find("<g id=\"plans\">") == std::string::npos);
}

TEST_CASE("plot escapes names and titles", "[tools][plot]") {
  RunLog log;
  log.run_id = "r<1>";
  log.world_states.push_back(make_world_state("r<1>", 0, {make_ship("a&b \"c\"", 0, 0)}));
  PlotOptions o;
  o.title = "<script>&";
  const std::string svg = render_svg(log, o);
  CHECK(xml_problem(svg).empty());
  CHECK(svg.find("a&amp;b &quot;c&quot;") != std::string::npos);
  CHECK(svg.find("&lt;script&gt;&amp;") != std::string::npos);
  CHECK_THROWS_AS(render_svg(RunLog{}), std::invalid_argument);
}

TEST_CASE("plot draws per-class navmeshes and the last valid route", "[tools][plot]") {
  RunLog log;
  log.run_id = "r1";
  log.scenario = from_message(make_scenario("r1"));
  log.scenario->navmesh.clear();
  log.scenario->classes.at("yacht").navmesh = {{{-900, -400}, {900, -400}, {900, 400}},
                                                {{-900, -400}, {900, 400}, {-900, 400}}};
  log.world_states.push_back(make_world_state("r1", 0, {make_ship("alpha", 0, 0), make_ship("bravo", 10, 10)}));
  log.routes.push_back(make_route("r1", 0, "alpha", {{0, 0}, {123, 0}, {900, 0}}));
  route_t done = make_route("r1", 100000, "alpha", {});
  done.valid = false;
  done.reason = "no goal";
  log.routes.push_back(done);
  const std::string svg = render_svg(log);
  CHECK(xml_problem(svg).empty());
  // alpha (cargo) has no class mesh, bravo (yacht) has: the first ship in
  // scenario order whose class has one.
  CHECK(count(first_section(svg, "<g id=\"navmesh\"", "</g>"), "<polygon") == 2);
  CHECK(svg.find("navigation mesh polygon (yacht)") != std::string::npos);
  const std::string routes = first_section(svg, "<g id=\"routes\">", "</g>");
  CHECK(count(routes, "<polyline") == 1);
  CHECK(log.latest_route("alpha") == &log.routes[1]);
  CHECK(log.latest_route("alpha", true) == &log.routes[0]);
}

TEST_CASE("line charts: axes, one polyline per series, legend, log axis", "[tools][plot]") {
  LineChart c;
  c.title = "ticks & cost";
  c.x_label = "ships N";
  c.y_label = "ticks / s";
  c.log_y = true;
  c.series = {{"sea", {{1, 1500}, {10, 200}, {50, 14}}}, {"coast <TSA>", {{1, 1100}, {10, 80}, {50, 0}}}};
  const std::string svg = render_line_charts({c, c}, "Scale");
  INFO(svg);
  CHECK(xml_problem(svg).empty());
  size_t polylines = 0;
  for (size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++polylines;
  CHECK(polylines == 4);  // 2 series x 2 charts
  size_t circles = 0;
  for (size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) ++circles;
  CHECK(circles == 2 * 5);  // y = 0 has no place on a log axis
  CHECK(svg.find("coast &lt;TSA&gt;") != std::string::npos);
  CHECK(svg.find("ticks &amp; cost") != std::string::npos);
  // decades 10 .. 10000 on the log axis, round steps on x
  for (const char* tick : {">10<", ">100<", ">1000<", ">10000<", ">0<", ">20<", ">40<"})
    CHECK(svg.find(tick) != std::string::npos);
  CHECK(svg.find("(log scale)") != std::string::npos);
}

TEST_CASE("line charts refuse nothing to draw", "[tools][plot]") {
  CHECK_THROWS_AS(render_line_charts({}), std::invalid_argument);
  LineChart c;
  c.title = "empty";
  c.series = {{"none", {}}};
  CHECK_THROWS_WITH(render_line_charts({c}), Catch::Contains("no drawable point"));
  c.series = {{"nan", {{1, std::nan("")}}}};
  CHECK_THROWS_WITH(render_line_charts({c}), Catch::Contains("no drawable point"));
}

TEST_CASE("the scale plot: ticks/s and CPU per tick against N for both settings", "[tools][plot][scale]") {
  std::vector<ScaleRow> rows;
  for (const char* setting : {"sea", "coast"})
    for (int n : {1, 10, 50}) {
      ScaleRow r;
      r.setting = setting;
      r.ships = n;
      r.ticks = 1000;
      r.sim_s = 100;
      r.wall_s = 1.0 * n;
      r.cpu_autonomy_s = 0.5 * n;
      r.cpu_sim_s = 0.1;
      r.cpu_logger_s = 0.2;
      r.pingpong_rtps = 20000;
      rows.push_back(r);
    }
  const std::string svg = scale_svg(rows, "Scale");
  CHECK(xml_problem(svg).empty());
  for (const char* label : {"sea: run", "coast: bare LCM ping-pong", "sea: CPU bound (all cores)",
                            "coast: per autonomy process", "sea: sim_process", "coast: logger"})
    CHECK(svg.find(label) != std::string::npos);
}
