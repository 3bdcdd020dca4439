// Loads a scenario YAML file (format: scenarios/FORMAT.md) into the model.
// Every error names the file, the line and the field, e.g.
//   scenarios/x.yaml:12:7: ships[1].speed_mps: expected a number, got 'fast'
#pragma once

#include "common/scenario.h"

#include <stdexcept>
#include <string>

namespace helmsman {

struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws ScenarioError. Validates ranges, references (class names, unique
// ship names), polygons (>= 3 points, simple) and hand-drawn navmeshes
// (via NavMesh); generates navmeshes for `navmesh: auto` when the CGAL
// generator is linked in (see navmesh_generator.h).
Scenario load_scenario(const std::string& path);
Scenario load_scenario_from_string(const std::string& yaml_text, const std::string& name_for_errors);

}  // namespace helmsman
