// Navmesh generation's repair stage (navmesh_repair.h), in named stages.
#include "common/navmesh_repair.h"

#include "common/mesh_tolerances.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

namespace helmsman::navmesh_repair {

namespace {

// The NavMesh validation tolerance of the polygons' vertices (the mesh
// tolerance of their bounding box, as NavMesh computes it); 0 without any.
double validation_tolerance_m(const std::vector<std::vector<int>>& polys, const std::vector<Vec2>& vpos) {
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& p : polys)
    for (int id : p) lo = lo.cwiseMin(vpos[id]), hi = hi.cwiseMax(vpos[id]);
  if (!(lo.x() <= hi.x())) return 0.0;
  return tol::mesh_tolerance_m((hi - lo).norm());
}

// Repair stage 1, close vertices: near-sliver vertices closer than eps get
// one representative (the smallest id, moved nowhere) per chain of close
// vertices, found through a hash grid of cell eps. Guarantees the
// representatives are pairwise farther than eps apart, no polygon repeats
// a vertex in a row, and a polygon pinched at a vertex used twice is split
// into its loops.
void merge_close_vertices(std::vector<std::vector<int>>& polys, const std::vector<Vec2>& vpos,
                          const std::vector<char>& near_sliver, double eps0) {
  std::vector<int> used;
  for (const auto& p : polys)
    for (int id : p)
      if (near_sliver[id]) used.push_back(id);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::map<std::pair<int64_t, int64_t>, std::vector<int>> cells;
  auto cell = [&](const Vec2& p) {
    return std::make_pair(static_cast<int64_t>(std::floor(p.x() / eps0)),
                          static_cast<int64_t>(std::floor(p.y() / eps0)));
  };
  std::vector<int> rep(vpos.size());
  std::iota(rep.begin(), rep.end(), 0);
  bool any = false;
  for (int id : used) {
    const auto [cx, cy] = cell(vpos[id]);
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy) {
        auto it = cells.find({cx + dx, cy + dy});
        if (it == cells.end()) continue;
        for (int o : it->second)
          if ((vpos[o] - vpos[id]).norm() <= eps0) {
            const int ra = find_root(rep, o), rb = find_root(rep, id);
            if (ra != rb) rep[std::max(ra, rb)] = std::min(ra, rb);
            any = true;
          }
      }
    cells[{cx, cy}].push_back(id);
  }
  if (!any) return;
  std::vector<std::vector<int>> next;
  for (auto& p : polys) {
    std::vector<int> q;
    for (int id : p) {
      const int r = find_root(rep, id);
      if (q.empty() || q.back() != r) q.push_back(r);
    }
    while (q.size() > 1 && q.front() == q.back()) q.pop_back();
    // A vertex used twice pinches the polygon into loops: keep each loop.
    std::vector<int> stack;
    for (int id : q) {
      auto at = std::find(stack.begin(), stack.end(), id);
      if (at != stack.end()) {
        next.emplace_back(at, stack.end());
        stack.erase(at + 1, stack.end());
      } else {
        stack.push_back(id);
      }
    }
    next.push_back(std::move(stack));
  }
  polys.swap(next);
}

// Repair stage 2, thin polygons: guarantees every polygon left has >= 3
// vertices and passes the validator's width test (2 |A| / longest edge >
// eps, counter-clockwise); counts the dropped ones in *dropped.
void drop_thin_polygons(std::vector<std::vector<int>>& polys, const std::vector<Vec2>& vpos, double eps0,
                        std::size_t* dropped) {
  std::vector<std::vector<int>> kept;
  for (auto& p : polys) {
    if (p.size() >= 3) {
      double area2 = 0.0, longest = 0.0;
      for (size_t k = 0; k < p.size(); ++k) {
        const Vec2& a = vpos[p[k]];
        const Vec2& b = vpos[p[(k + 1) % p.size()]];
        area2 += cross(a, b);
        longest = std::max(longest, (b - a).norm());
      }
      if (area2 > 0.0 && area2 / longest > eps0) {
        kept.push_back(std::move(p));
        continue;
      }
    }
    if (dropped) ++*dropped;
  }
  polys.swap(kept);
}

// Repair stage 3, T-junctions: every near-sliver vertex within eps of the
// inside of another polygon's edge (found through a grid over those
// vertices) is inserted into that edge, in order along it. Guarantees
// neighbours share whole edges; a polygon stays convex within eps.
void insert_t_junction_vertices(std::vector<std::vector<int>>& polys, const std::vector<Vec2>& vpos,
                                const std::vector<char>& near_sliver, double eps) {
  std::vector<std::pair<int, int>> owner;  // (vertex id, polygon) of near-sliver vertices
  for (size_t i = 0; i < polys.size(); ++i)
    for (int id : polys[i])
      if (near_sliver[id]) owner.emplace_back(id, static_cast<int>(i));
  if (owner.empty()) return;
  std::sort(owner.begin(), owner.end());
  std::vector<int> ids;
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& [id, poly] : owner)
    if (ids.empty() || ids.back() != id) {
      ids.push_back(id);
      lo = lo.cwiseMin(vpos[id]), hi = hi.cwiseMax(vpos[id]);
    }
  const Vec2 size = (hi - lo).cwiseMax(Vec2::Constant(eps));
  const double cell_m = std::max(std::sqrt(size.x() * size.y() / static_cast<double>(ids.size())), 4.0 * eps);
  const int nx = std::max(1, std::min(1024, static_cast<int>(size.x() / cell_m) + 1));
  const int ny = std::max(1, std::min(1024, static_cast<int>(size.y() / cell_m) + 1));
  const double cx_m = size.x() / nx + eps, cy_m = size.y() / ny + eps;
  auto cell_x = [&](double x) { return static_cast<int>(std::floor((x - lo.x()) / cx_m)); };
  auto cell_y = [&](double y) { return static_cast<int>(std::floor((y - lo.y()) / cy_m)); };
  std::vector<std::vector<int>> grid(static_cast<size_t>(nx) * ny);
  for (int id : ids)
    grid[static_cast<size_t>(std::clamp(cell_y(vpos[id].y()), 0, ny - 1)) * nx +
         std::clamp(cell_x(vpos[id].x()), 0, nx - 1)]
        .push_back(id);
  auto in_polygon = [&](int id, int poly) {
    return std::binary_search(owner.begin(), owner.end(), std::make_pair(id, poly));
  };
  for (size_t i = 0; i < polys.size(); ++i) {
    std::vector<int>& p = polys[i];
    std::vector<int> out;
    bool changed = false;
    for (size_t k = 0; k < p.size(); ++k) {
      const int u = p[k], v = p[(k + 1) % p.size()];
      const Vec2 a = vpos[u], b = vpos[v];
      out.push_back(u);
      const int x0 = std::max(0, cell_x(std::min(a.x(), b.x()) - eps));
      const int x1 = std::min(nx - 1, cell_x(std::max(a.x(), b.x()) + eps));
      const int y0 = std::max(0, cell_y(std::min(a.y(), b.y()) - eps));
      const int y1 = std::min(ny - 1, cell_y(std::max(a.y(), b.y()) + eps));
      if (x0 > x1 || y0 > y1) continue;
      std::vector<std::pair<double, int>> inside;
      const Vec2 d = b - a;
      for (int gy = y0; gy <= y1; ++gy)
        for (int gx = x0; gx <= x1; ++gx)
          for (int w : grid[static_cast<size_t>(gy) * nx + gx]) {
            if (w == u || w == v || in_polygon(w, static_cast<int>(i))) continue;
            const Vec2& q = vpos[w];
            if (distance_point_segment(q, a, b) > eps) continue;
            if ((q - a).norm() <= eps || (q - b).norm() <= eps) continue;
            inside.emplace_back(d.dot(q - a), w);
          }
      std::sort(inside.begin(), inside.end());
      for (const auto& [t, w] : inside) out.push_back(w);
      changed = changed || !inside.empty();
    }
    if (changed) p.swap(out);
  }
}

}  // namespace

std::vector<std::vector<int>> repair_for_validation(std::vector<std::vector<int>> polys, const std::vector<Vec2>& vpos,
                                                    const std::vector<char>& near_sliver, std::size_t* dropped) {
  const double eps0 = validation_tolerance_m(polys, vpos);
  if (eps0 == 0.0) return polys;
  merge_close_vertices(polys, vpos, near_sliver, eps0);
  drop_thin_polygons(polys, vpos, eps0, dropped);
  // The dropped polygons may have shrunk the bounding box: the validator
  // sees the tolerance of what is left.
  const double eps = validation_tolerance_m(polys, vpos);
  if (eps == 0.0) return polys;
  insert_t_junction_vertices(polys, vpos, near_sliver, eps);
  return polys;
}

}  // namespace helmsman::navmesh_repair
