#include "common/scenario.h"

#include <lcm/lcm.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace helmsman {

namespace {
struct TypeName {
  VesselType type;
  const char* name;
};
constexpr TypeName kTypeNames[] = {
    {VesselType::power_driven, "power_driven"},
    {VesselType::sailing, "sailing"},
    {VesselType::fishing, "fishing"},
    {VesselType::restricted, "restricted"},
    {VesselType::not_under_command, "not_under_command"},
    {VesselType::constrained_by_draught, "constrained_by_draught"},
};
}  // namespace

const char* to_string(VesselType t) {
  for (const auto& tn : kTypeNames)
    if (tn.type == t) return tn.name;
  return "unknown";
}

std::optional<VesselType> vessel_type_from_string(const std::string& s) {
  for (const auto& tn : kTypeNames)
    if (s == tn.name) return tn.type;
  if (s == "machine") return VesselType::power_driven;  // the thesis's word
  return std::nullopt;
}

const char* to_string(ControlMode m) {
  switch (m) {
    case ControlMode::autonomous: return "autonomous";
    case ControlMode::manual: return "manual";
    case ControlMode::course_keeping: return "course_keeping";
  }
  return "unknown";
}

std::optional<ControlMode> control_mode_from_string(const std::string& s) {
  if (s == "autonomous") return ControlMode::autonomous;
  if (s == "manual") return ControlMode::manual;
  if (s == "course_keeping") return ControlMode::course_keeping;
  return std::nullopt;
}

const char* to_string(TaskKind k) {
  switch (k) {
    case TaskKind::none: return "none";
    case TaskKind::move_to: return "goal";
    case TaskKind::waypoints: return "waypoints";
    case TaskKind::shuttle: return "shuttle";
  }
  return "unknown";
}

std::string describe_task(const Task& task) {
  auto point = [](const Vec2& p) {
    std::ostringstream os;
    os << "(" << std::round(p.x() * 10.0) / 10.0 << ", " << std::round(p.y() * 10.0) / 10.0 << ")";
    return os.str();
  };
  std::string s;
  switch (task.kind) {
    case TaskKind::none: return "none";
    case TaskKind::move_to: s = "move to"; break;
    case TaskKind::waypoints: s = "waypoints"; break;
    case TaskKind::shuttle: s = "shuttle"; break;
  }
  for (std::size_t i = 0; i < task.points_m.size(); ++i)
    s += (task.kind == TaskKind::shuttle && i > 0 ? " <-> " : " ") + point(task.points_m[i]);
  if (task.kind == TaskKind::waypoints && task.loop) s += " loop";
  if (task.dwell_s > 0.0) {
    std::ostringstream os;
    os << ", dwell " << task.dwell_s << " s";
    s += os.str();
  }
  return s;
}

Polygon Tsa::outline() const {
  const Vec2 along = heading_vector(angle_rad) * (0.5 * length_m);
  const Vec2 across = heading_vector(angle_rad + 0.5 * kPi) * (0.5 * width_m);
  return {center_m - along - across, center_m + along - across, center_m + along + across,
          center_m - along + across};
}

static_assert(kLcmMaxChannelLength == LCM_MAX_CHANNEL_NAME_LENGTH, "LCM's channel name limit changed");
static_assert([] {
  size_t longest = 0;
  for (const char* p : kShipChannelPrefixes) longest = std::max(longest, std::char_traits<char>::length(p));
  return kMaxShipNameLength + longest == kLcmMaxChannelLength;
}(), "kMaxShipNameLength must fill the channel name limit with the longest prefix");

namespace {
bool is_alnum(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) out += '?';
    else out += c;
    if (out.size() > 60) {
      out += "...";
      break;
    }
  }
  return out + "'";
}

std::optional<std::string> name_problem(const std::string& name, size_t max_length, const char* allowed_extra,
                                        const char* allowed_text) {
  if (name.empty()) return std::string("must not be empty");
  if (name.size() > max_length)
    return quoted(name) + " is " + std::to_string(name.size()) + " characters long, at most " +
           std::to_string(max_length) + " are allowed";
  if (!is_alnum(name[0])) return quoted(name) + " must start with a letter or a digit";
  for (char c : name)
    if (!is_alnum(c) && !std::strchr(allowed_extra, c))
      return quoted(name) + " contains '" + (static_cast<unsigned char>(c) < 0x20 ? std::string("?") : std::string(1, c)) +
             "': only " + allowed_text + " are allowed";
  return std::nullopt;
}

std::string point_text(const Vec2& p) {
  std::ostringstream os;
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}
}  // namespace

std::optional<std::string> ship_name_problem(const std::string& name) {
  auto p = name_problem(name, kMaxShipNameLength, "_-", "letters, digits, '_' and '-'");
  if (p && name.size() > kMaxShipNameLength)
    *p += " (the ship names LCM channels such as PLANNER_DEBUG_<name>, at most " +
          std::to_string(kLcmMaxChannelLength) + " characters)";
  else if (p && !name.empty())
    *p += " (the ship names LCM channels, which LCM reads as regular expressions)";
  return p;
}

std::optional<std::string> scenario_name_problem(const std::string& name) {
  auto p = name_problem(name, kMaxScenarioNameLength, "_.-", "letters, digits, '_', '.' and '-'");
  if (p && !name.empty()) *p += " (the scenario names its run folder)";
  return p;
}

std::optional<std::string> water_point_problem(const Scenario& sc, const Vec2& p) {
  if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return point_text(p) + " is not a finite point";
  const double hx = 0.5 * sc.area_length_m, hy = 0.5 * sc.area_width_m;
  if (std::abs(p.x()) > hx || std::abs(p.y()) > hy) return point_text(p) + " lies outside the area";
  for (size_t i = 0; i < sc.land.size(); ++i)
    if (point_in_polygon(p, sc.land[i])) return point_text(p) + " lies on land polygon " + std::to_string(i);
  return std::nullopt;
}

std::optional<std::string> task_problem(const Scenario& sc, const Task& task) {
  const size_t n = task.points_m.size();
  switch (task.kind) {
    case TaskKind::none:
      break;
    case TaskKind::move_to:
      if (n != 1) return "a goal needs exactly 1 point, got " + std::to_string(n);
      break;
    case TaskKind::waypoints:
      if (n < 1) return std::string("waypoints need at least 1 point, got none");
      break;
    case TaskKind::shuttle:
      if (n != 2) return "a shuttle needs exactly 2 ports, got " + std::to_string(n);
      break;
    default:
      return "unknown task kind " + std::to_string(static_cast<int>(task.kind));
  }
  for (size_t k = 0; k < n; ++k)
    if (auto p = water_point_problem(sc, task.points_m[k])) return "task point " + std::to_string(k) + " " + *p;
  if (!(task.dwell_s >= 0.0 && task.dwell_s <= scenario_limits::kMaxDuration_s)) {
    std::ostringstream os;
    os << "dwell_s must be in [0, " << scenario_limits::kMaxDuration_s << "], got " << task.dwell_s;
    return os.str();
  }
  return std::nullopt;
}

Polygon Scenario::area_polygon() const {
  const double hx = 0.5 * area_length_m, hy = 0.5 * area_width_m;
  return {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
}

}  // namespace helmsman
