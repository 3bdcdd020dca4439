// Load options for programs that may meet `navmesh: auto`: wires the CGAL
// navmesh generator into the scenario loader. Implemented in
// common/cgal_scenario_options.cpp, i.e. in helmsman_navmesh_gen: link that.
#pragma once

#include "common/scenario_loader.h"

namespace helmsman {
LoadOptions scenario_load_options();
}  // namespace helmsman
