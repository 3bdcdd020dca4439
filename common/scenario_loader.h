// Loads a scenario YAML file (format: scenarios/FORMAT.md) into the model.
// Every error names the file, the line and the field, e.g.
//   scenarios/x.yaml:12:7: ships[1].speed_mps: expected a number, got 'fast'
#pragma once

#include "common/scenario.h"

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace helmsman {

struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Makes a navmesh of convex polygons for the water of `area` minus `land`
// grown by clearance_m. The CGAL generator (navmesh_generator.h) has this shape.
using NavMeshGeneratorFn = std::function<std::vector<Polygon>(
    const Polygon& area, const std::vector<Polygon>& land, double clearance_m)>;

struct LoadOptions {
  // Needed for `navmesh: auto`; without it such a file is an error.
  NavMeshGeneratorFn navmesh_generator;
  // Also plan a route (NavMesh::plan on the ship's class mesh) from each
  // autonomous ship's start through its task points, in order; every point
  // no route reaches is an error unless the task says `unreachable:
  // expected` (and then at least one must be out of reach). All such points
  // are reported, one line each. `helmsman_scenario check` turns this on.
  bool check_routes = false;
  // The autonomy's parameter registry and combiner names, injected so that
  // common/ knows neither (autonomy_process/planner_params.h:
  // with_planner_params() fills both). check_autonomy_param returns empty
  // for an acceptable key and value, else the reason. Without it, a class
  // with `autonomy:` keys is an error; without combiner_names, one with
  // `combiner:` is. The first name is the default of a class without one.
  std::function<std::optional<std::string>(const std::string& key, double value)> check_autonomy_param;
  std::vector<std::string> combiner_names;
};

// Throws ScenarioError. Rejects duplicate keys and a second YAML document.
// Validates ranges (scenario_limits in scenario.h), references (class names, unique
// ship names), polygons (>= 3 points, simple) and hand-drawn navmeshes
// (via NavMesh); for `navmesh: auto` generates one mesh per vessel class with
// clearance beam/2 + clearance_margin_m.
Scenario load_scenario(const std::string& path, const LoadOptions& options = {});
Scenario load_scenario_from_string(const std::string& yaml_text, const std::string& name_for_errors,
                                   const LoadOptions& options = {});

}  // namespace helmsman
