#include "common/geometry.h"
#include "common/geometry_tolerances.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <set>

namespace helmsman {

double normalize_angle(double a_rad) {
  double a = std::fmod(a_rad, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  if (a > kPi) a -= 2.0 * kPi;
  return a;
}

double nautical_deg_to_heading_rad(double course_deg) { return normalize_angle((90.0 - course_deg) * kPi / 180.0); }

double heading_rad_to_nautical_deg(double heading_rad) {
  double deg = std::fmod(90.0 - heading_rad * 180.0 / kPi, 360.0);
  if (deg < 0) deg += 360.0;
  return deg >= 360.0 ? 0.0 : deg;
}

std::string format_nautical_course(double heading_rad) {
  // Rounded to 0.1 deg first, so that 359.96 reads "000", not "360".
  double deg = std::round(heading_rad_to_nautical_deg(heading_rad) * 10.0) / 10.0;
  if (deg >= 360.0) deg -= 360.0;
  char buf[16];
  if (deg == std::floor(deg))
    std::snprintf(buf, sizeof buf, "%03d", static_cast<int>(deg));
  else
    std::snprintf(buf, sizeof buf, "%05.1f", deg);
  return buf;
}

Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

double distance_point_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (p - closest_point_on_segment(p, a, b)).norm();
}

namespace {
// Orientation of (a, b, c): > 0 left turn, < 0 right turn, 0 collinear.
double orient(const Vec2& a, const Vec2& b, const Vec2& c) { return cross(b - a, c - a); }

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}
}  // namespace

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d);
  const double o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  if (o1 == 0 && on_segment(a, b, c)) return true;
  if (o2 == 0 && on_segment(a, b, d)) return true;
  if (o3 == 0 && on_segment(c, d, a)) return true;
  if (o4 == 0 && on_segment(c, d, b)) return true;
  return false;
}

double signed_area(const Polygon& poly) {
  double a = 0.0;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) a += cross(poly[i], poly[(i + 1) % n]);
  return 0.5 * a;
}

bool point_in_polygon(const Vec2& p, const Polygon& poly) {
  const size_t n = poly.size();
  if (n < 3) return false;
  bool inside = false;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if (orient(a, b, p) == 0.0 && on_segment(a, b, p)) return true;  // on the boundary
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

bool is_convex(const Polygon& poly) {
  const size_t n = poly.size();
  if (n < 3) return false;
  int sign = 0;
  for (size_t i = 0; i < n; ++i) {
    const double c = orient(poly[i], poly[(i + 1) % n], poly[(i + 2) % n]);
    if (c == 0.0) continue;  // collinear points are allowed
    const int s = c > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    else if (s != sign) return false;
  }
  return sign != 0;
}

Vec2 centroid(const Polygon& poly) {
  const double a = signed_area(poly);
  if (std::abs(a) < tol::kCentroidArea_m2) {
    Vec2 m = Vec2::Zero();
    for (const Vec2& p : poly) m += p;
    return poly.empty() ? m : Vec2(m / static_cast<double>(poly.size()));
  }
  Vec2 c = Vec2::Zero();
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % n];
    c += (p + q) * cross(p, q);
  }
  return c / (6.0 * a);
}

namespace {

// Exact sign of cross(b - a, c - a) for finite doubles (Shewchuk 1997,
// "Adaptive precision floating-point arithmetic and fast robust geometric
// predicates"): the plain double result when it is larger than its error
// bound, else the exact value as a sum of non-overlapping doubles.
void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}
void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double bv = a - x;
  const double av = x + bv;
  y = (a - av) + (bv - b);
}

int orientation_sign(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double left = (a.x() - c.x()) * (b.y() - c.y());
  const double right = (a.y() - c.y()) * (b.x() - c.x());
  const double det = left - right;
  // Shewchuk's ccwerrboundA = (3 + 16 eps) eps, eps = 2^-53.
  const double bound = 3.3306690738754716e-16 * (std::abs(left) + std::abs(right));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  if (left == 0.0 && right == 0.0) return 0;
  // Exact: each difference is hi + lo exactly, each product of two doubles
  // hi + lo exactly (fma), and the 16 products are summed into an expansion.
  double d[4][2];
  two_diff(a.x(), c.x(), d[0][0], d[0][1]);  // acx
  two_diff(b.y(), c.y(), d[1][0], d[1][1]);  // bcy
  two_diff(a.y(), c.y(), d[2][0], d[2][1]);  // acy
  two_diff(b.x(), c.x(), d[3][0], d[3][1]);  // bcx
  double e[40];
  int n = 0;
  auto add = [&](double t) {  // grow_expansion (Shewchuk, theorem 10)
    double q = t;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      double h;
      two_sum(q, e[i], q, h);
      if (h != 0.0) e[m++] = h;  // zero elimination keeps the expansion short
    }
    if (q != 0.0) e[m++] = q;
    n = m;
  };
  for (int s = 0; s < 2; ++s) {
    const double(&x)[2] = s == 0 ? d[0] : d[2];
    const double(&y)[2] = s == 0 ? d[1] : d[3];
    const double sign = s == 0 ? 1.0 : -1.0;
    for (double xi : x)
      for (double yi : y) {
        const double hi = xi * yi;
        const double lo = std::fma(xi, yi, -hi);
        add(sign * hi);
        add(sign * lo);
      }
  }
  if (n == 0) return 0;
  return e[n - 1] > 0.0 ? 1 : (e[n - 1] < 0.0 ? -1 : 0);
}

bool lex_less(const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); }

// p on the closed segment [a, b], given that the three are collinear.
bool within_box(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

// Closed segments [a, b] and [c, d] share a point (exact).
bool segments_meet_exact(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = orientation_sign(a, b, c), o2 = orientation_sign(a, b, d);
  const int o3 = orientation_sign(c, d, a), o4 = orientation_sign(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within_box(a, b, c)) || (o2 == 0 && within_box(a, b, d)) ||
         (o3 == 0 && within_box(c, d, a)) || (o4 == 0 && within_box(c, d, b));
}

// An edge with its end points in sweep order (lexicographic: x, then y).
struct SweepEdge {
  Vec2 l, r;
};

}  // namespace

std::optional<std::string> polygon_simplicity_problem(const Polygon& poly) {
  const size_t n = poly.size();
  if (n < 3) return "fewer than 3 points";
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(poly[i].x()) || !std::isfinite(poly[i].y())) return "point " + std::to_string(i) + " is not finite";
  // Repeated points: a simple polygon visits each point once.
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return lex_less(poly[a], poly[b]) || (poly[a] == poly[b] && a < b);
  });
  for (size_t k = 0; k + 1 < n; ++k)
    if (poly[order[k]] == poly[order[k + 1]])
      return "points " + std::to_string(order[k]) + " and " + std::to_string(order[k + 1]) + " coincide";

  std::vector<SweepEdge> edges(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    edges[i] = lex_less(a, b) ? SweepEdge{a, b} : SweepEdge{b, a};
  }
  // Status: edges cut by the sweep line, bottom to top. Before the first
  // forbidden contact no two of them cross, so comparing a new edge's end
  // points against an edge already in the set orders them consistently.
  auto below = [&](size_t s, size_t t) {
    if (s == t) return false;
    const SweepEdge& S = edges[s];
    const SweepEdge& T = edges[t];
    if (S.l == T.l) {
      const int o = orientation_sign(S.l, S.r, T.r);
      return o != 0 ? o > 0 : s < t;
    }
    if (lex_less(S.l, T.l)) {
      int o = orientation_sign(S.l, S.r, T.l);
      if (o == 0) o = orientation_sign(S.l, S.r, T.r);
      return o != 0 ? o > 0 : s < t;
    }
    int o = orientation_sign(T.l, T.r, S.l);
    if (o == 0) o = orientation_sign(T.l, T.r, S.r);
    return o != 0 ? o < 0 : s < t;
  };
  using Status = std::set<size_t, decltype(below)>;
  Status status(below);
  std::vector<Status::iterator> where(n, status.end());

  // The contact between two edges that is not allowed, if any.
  auto problem = [&](size_t s, size_t t) -> std::optional<std::string> {
    const size_t i = std::min(s, t), j = std::max(s, t);
    const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
    if (neighbours) {
      // They share one vertex; they only meet elsewhere when they fold back
      // over each other along one line.
      const size_t shared = j == i + 1 ? j : 0;
      const Vec2& v = poly[shared];
      const Vec2& a = poly[(shared + n - 1) % n];
      const Vec2& b = poly[(shared + 1) % n];
      if (orientation_sign(v, a, b) == 0 && lex_less(a, v) == lex_less(b, v))
        return "edge " + std::to_string(i) + " overlaps edge " + std::to_string(j);
      return std::nullopt;
    }
    const Vec2 &a = poly[i], &b = poly[(i + 1) % n], &c = poly[j], &d = poly[(j + 1) % n];
    if (!segments_meet_exact(a, b, c, d)) return std::nullopt;
    const bool proper = orientation_sign(a, b, c) * orientation_sign(a, b, d) < 0 &&
                        orientation_sign(c, d, a) * orientation_sign(c, d, b) < 0;
    return "edge " + std::to_string(i) + (proper ? " crosses" : " touches") + " edge " + std::to_string(j);
  };

  // Events at each vertex in sweep order: the edges ending there leave the
  // status first (so neighbours meeting at their shared vertex never compare
  // as crossing), then the edges starting there enter. Every pair of edges
  // that becomes adjacent in the status is checked; the leftmost forbidden
  // contact is always between two edges that were adjacent just before it.
  for (size_t k = 0; k < n; ++k) {
    const size_t v = order[k];
    const size_t incident[2] = {(v + n - 1) % n, v};
    for (size_t e : incident) {
      if (edges[e].r != poly[v]) continue;
      auto it = where[e];
      auto above = std::next(it);
      const bool has_below = it != status.begin();
      auto under = has_below ? std::prev(it) : status.end();
      status.erase(it);
      if (has_below && above != status.end())
        if (auto p = problem(*under, *above)) return p;
    }
    for (size_t e : incident) {
      if (edges[e].l != poly[v]) continue;
      const auto it = status.insert(e).first;
      where[e] = it;
      if (it != status.begin())
        if (auto p = problem(*std::prev(it), e)) return p;
      if (auto next = std::next(it); next != status.end())
        if (auto p = problem(e, *next)) return p;
    }
  }
  return std::nullopt;
}

std::array<Vec2, 4> OrientedRect::corners() const {
  const Vec2 ax = heading_vector(heading_rad) * (0.5 * length_m);
  const Vec2 ay = Vec2(-std::sin(heading_rad), std::cos(heading_rad)) * (0.5 * beam_m);
  return {center_m + ax - ay, center_m + ax + ay, center_m - ax + ay, center_m - ax - ay};
}

namespace {
// Projection interval of points onto axis.
template <typename Points>
void project(const Points& pts, const Vec2& axis, double& lo, double& hi) {
  lo = hi = pts[0].dot(axis);
  for (const Vec2& p : pts) {
    const double d = p.dot(axis);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
}
}  // namespace

bool rects_overlap(const OrientedRect& a, const OrientedRect& b) {
  const auto ca = a.corners();
  const auto cb = b.corners();
  const Vec2 axes[4] = {heading_vector(a.heading_rad), heading_vector(a.heading_rad + 0.5 * kPi),
                        heading_vector(b.heading_rad), heading_vector(b.heading_rad + 0.5 * kPi)};
  for (const Vec2& axis : axes) {
    double lo_a, hi_a, lo_b, hi_b;
    project(ca, axis, lo_a, hi_a);
    project(cb, axis, lo_b, hi_b);
    if (hi_a < lo_b || hi_b < lo_a) return false;
  }
  return true;
}

bool segment_intersects_rect(const Vec2& a, const Vec2& b, const OrientedRect& r) {
  const auto c = r.corners();
  const Polygon poly(c.begin(), c.end());
  if (point_in_polygon(a, poly) || point_in_polygon(b, poly)) return true;
  for (int i = 0; i < 4; ++i)
    if (segments_intersect(a, b, c[i], c[(i + 1) % 4])) return true;
  return false;
}

}  // namespace helmsman
