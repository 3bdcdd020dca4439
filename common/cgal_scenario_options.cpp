// Part of helmsman_navmesh_gen (file name cgal_*), but includes no CGAL
// header itself: it only hands the generator to the scenario loader.
#include "common/navmesh_generator.h"
#include "common/scenario_options.h"

namespace helmsman {

LoadOptions scenario_load_options() {
  LoadOptions o;
  o.navmesh_generator = [](const Polygon& area, const std::vector<Polygon>& land, double clearance_m) {
    NavMeshGenConfig cfg;
    cfg.clearance_m = clearance_m;
    return generate_navmesh(area, land, cfg);
  };
  return o;
}

}  // namespace helmsman
