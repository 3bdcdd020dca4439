#include "common/scenario.h"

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

Polygon Tsa::outline() const {
  const Vec2 along = heading_vector(angle_rad) * (0.5 * length_m);
  const Vec2 across = heading_vector(angle_rad + 0.5 * kPi) * (0.5 * width_m);
  return {center_m - along - across, center_m + along - across, center_m + along + across,
          center_m - along + across};
}

Polygon Scenario::area_polygon() const {
  const double hx = 0.5 * area_length_m, hy = 0.5 * area_width_m;
  return {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
}

}  // namespace helmsman
