#include "tools/view/page_commands.h"
#include "common/channels.h"

#include "tools/lib/control_messages.h"

#include "helmsman/ship_state_t.hpp"

// property_tree's JSON parser includes boost/bind.hpp, which prints a
// deprecation note about its global placeholders unless told to keep them.
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace helmsman::view {

namespace {

namespace pt = boost::property_tree;

struct BadCommand : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <typename T>
OutgoingMessage encode(const std::string& channel, const T& msg) {
  OutgoingMessage out{channel, std::vector<uint8_t>(static_cast<size_t>(msg.getEncodedSize()))};
  if (msg.encode(out.bytes.data(), 0, static_cast<int>(out.bytes.size())) < 0)
    throw BadCommand("message on " + channel + " does not encode");
  return out;
}

double number(const pt::ptree& tree, const std::string& key) {
  const auto v = tree.get_optional<std::string>(key);
  if (!v) throw BadCommand("missing field '" + key + "'");
  std::istringstream in(*v);
  double d = 0.0;
  if (!(in >> d) || !in.eof() || !std::isfinite(d))
    throw BadCommand("field '" + key + "': expected a number, got '" + *v + "'");
  return d;
}

std::string text(const pt::ptree& tree, const std::string& key) {
  const auto v = tree.get_optional<std::string>(key);
  if (!v || v->empty()) throw BadCommand("missing field '" + key + "'");
  return *v;
}

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

PageCommandResult page_command(const std::string& json, const std::string& run_id) {
  PageCommandResult r;
  try {
    pt::ptree tree;
    std::istringstream in(json);
    try {
      pt::read_json(in, tree);
    } catch (const pt::json_parser_error& e) {
      throw BadCommand(std::string("not a JSON object: ") + e.message());
    }
    const std::string cmd = text(tree, "cmd");
    if (cmd == "pause" || cmd == "resume" || cmd == "step" || cmd == "speed" || cmd == "seek") {
      sim_control_t sc = make_sim_control(run_id, sim_control_t::ACTION_PAUSE);
      r.summary = cmd;
      if (cmd == "resume") sc.action = sim_control_t::ACTION_RESUME;
      if (cmd == "step") {
        const double n = number(tree, "steps");
        if (n < 1 || n > 1e6 || n != std::floor(n)) throw BadCommand("field 'steps': expected an integer >= 1");
        sc.action = sim_control_t::ACTION_STEP;
        sc.steps = static_cast<int32_t>(n);
        r.summary += " " + fmt(n);
      }
      if (cmd == "speed") {
        sc.action = sim_control_t::ACTION_SET_SPEED_FACTOR;
        sc.speed_factor = number(tree, "factor");
        if (!(sc.speed_factor > 0)) throw BadCommand("field 'factor': must be > 0");
        r.summary += " " + fmt(sc.speed_factor);
      }
      if (cmd == "seek") {
        const double t_s = number(tree, "t_s");
        if (t_s < 0) throw BadCommand("field 't_s': must be >= 0");
        sc.action = sim_control_t::ACTION_SEEK;
        sc.utime = static_cast<int64_t>(std::llround(t_s * 1e6));
        r.summary += " " + fmt(t_s) + " s";
      }
      stamp_request(sc, kViewSender);
      r.messages.push_back(encode(channels::kSimControl, sc));
    } else if (cmd == "take" || cmd == "manual" || cmd == "handover") {
      const std::string ship = text(tree, "ship");
      control_handover_t h;
      if (cmd == "take") {
        h = make_handover(run_id, ship, ship_state_t::CONTROL_MANUAL);
        r.summary = "take " + ship + " into manual control";
      } else if (cmd == "manual") {
        const double course_deg = number(tree, "course_deg"), speed_mps = number(tree, "speed_mps");
        if (course_deg < 0 || course_deg > 360) throw BadCommand("field 'course_deg': expected 0 to 360");
        h = make_manual_order(run_id, ship, course_deg, speed_mps);
        r.summary = "manual " + ship + " course " + fmt(course_deg) + " deg, speed " + fmt(speed_mps) + " m/s";
      } else {
        const std::string mode = text(tree, "mode");
        const auto m = parse_control_mode(mode);
        if (!m) throw BadCommand("field 'mode': expected autonomous, manual or course_keeping, got '" + mode + "'");
        h = make_handover(run_id, ship, *m);
        r.summary = "handover " + ship + " to " + mode;
      }
      stamp_request(h, kViewSender);
      r.messages.push_back(encode(channels::kControlHandover, h));
    } else if (cmd == "goal") {
      const std::string ship = text(tree, "ship");
      const double x = number(tree, "x_m"), y = number(tree, "y_m");
      task_t t = make_task(run_id, ship, task_t::KIND_MOVE_TO, {x}, {y});
      stamp_request(t, kViewSender);
      r.messages.push_back(encode(task_channel(ship), t));
      r.summary = "goal " + ship + " (" + fmt(x) + ", " + fmt(y) + ")";
    } else {
      throw BadCommand("field 'cmd': unknown command '" + cmd + "'");
    }
    r.ok = true;
  } catch (const BadCommand& e) {
    r = PageCommandResult{};
    r.error = e.what();
  } catch (const std::exception& e) {
    r = PageCommandResult{};
    r.error = std::string("bad command: ") + e.what();
  }
  return r;
}

}  // namespace helmsman::view
