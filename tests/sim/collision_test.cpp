// Collision geometry (thesis ch. 2.2.4): ship rectangles, coastline segments,
// area border, and the cheap pre-checks never deciding a case.
#include "sim_process/collision.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace helmsman;

namespace {
OrientedRect hull(Vec2 c, double psi, double l = 20.0, double b = 5.0) { return OrientedRect{c, psi, l, b}; }
}  // namespace

TEST_CASE("ship-ship: oriented rectangles", "[sim][collision]") {
  SECTION("touching end to end counts, a millimetre apart does not") {
    CHECK(overlapping_pairs({hull({0, 0}, 0.0), hull({20, 0}, 0.0)}) == std::vector<ShipPair>{{0, 1}});
    CHECK(overlapping_pairs({hull({0, 0}, 0.0), hull({20.001, 0}, 0.0)}).empty());
  }
  SECTION("touching side by side counts") {
    CHECK(overlapping_pairs({hull({0, 0}, 0.0), hull({5, 5}, 0.0)}).size() == 1);
    CHECK(overlapping_pairs({hull({0, 0}, 0.0), hull({5, 5.001}, 0.0)}).empty());
  }
  SECTION("rotated near miss that the bounding boxes call a hit") {
    // Two 40 x 4 hulls at 45 deg, side by side: centres 15 sqrt 2 = 21.2 m
    // apart across their axes, far more than the half beams (2 + 2 m).
    const OrientedRect a = hull({0, 0}, kPi / 4, 40.0, 4.0);
    const OrientedRect b = hull({15, -15}, kPi / 4, 40.0, 4.0);
    CHECK(bounding_box(a).overlaps(bounding_box(b)));  // the pre-check alone would be wrong
    CHECK_FALSE(rects_overlap(a, b));
    CHECK(overlapping_pairs({a, b}).empty());
    // Moved 19 m closer across the axis (centre gap 2.2 m < 4 m): a hit.
    const double shift = 19.0 / std::sqrt(2.0);
    CHECK(overlapping_pairs({a, hull({15 - shift, -15 + shift}, kPi / 4, 40.0, 4.0)}).size() == 1);
  }
  SECTION("crossing at right angles (T-bone)") {
    CHECK(overlapping_pairs({hull({0, 0}, 0.0), hull({0, 12}, kPi / 2)}).size() == 1);
    CHECK(overlapping_pairs({hull({0, 0}, 0.0), hull({0, 12.6}, kPi / 2)}).empty());
  }
  SECTION("pairs are sorted and complete among many ships") {
    // A column of hulls 25 m apart along y, two of them overlapping pairs.
    std::vector<OrientedRect> r;
    for (int i = 0; i < 10; ++i) r.push_back(hull({0, 25.0 * i}, 0.0));
    r.push_back(hull({5, 50}, 0.1));   // 10 overlaps 2
    r.push_back(hull({3, 200}, 0.0));  // 11 overlaps 8
    CHECK(overlapping_pairs(r) == std::vector<ShipPair>{{2, 10}, {8, 11}});
  }
}

TEST_CASE("segment against a ship rectangle", "[sim][collision]") {
  const OrientedRect r = hull({0, 0}, 0.0);  // x in [-10, 10], y in [-2.5, 2.5]
  SECTION("segment fully inside the rectangle") { CHECK(segment_intersects_rect({-1, 0}, {1, 1}, r)); }
  SECTION("segment crossing the rectangle, both ends outside") {
    CHECK(segment_intersects_rect({0, -10}, {0, 10}, r));
  }
  SECTION("segment through the corner (10, 2.5) only, and just past it") {
    CHECK(segment_intersects_rect({8, 4.5}, {12, 0.5}, r));        // x + y = 12.5: touches the corner
    CHECK_FALSE(segment_intersects_rect({8, 4.51}, {12, 0.51}, r));  // x + y = 12.51: misses
    CHECK(segment_intersects_rect({8, 4}, {12, 0}, r));            // x + y = 12: cuts the corner
  }
  SECTION("segment alongside, clear of the hull") { CHECK_FALSE(segment_intersects_rect({-20, 3}, {20, 3}, r)); }
  SECTION("rotated hull: a segment inside the axis-aligned box but clear of the hull") {
    const OrientedRect d = hull({0, 0}, kPi / 4, 40.0, 4.0);
    CHECK(bounding_box(d).overlaps(Aabb{{10, -12}, {12, -10}}));
    CHECK_FALSE(segment_intersects_rect({10, -12}, {12, -10}, d));
  }
}

TEST_CASE("land model: coastline edges, land interior, area border", "[sim][collision]") {
  const Polygon island{{100, 100}, {200, 100}, {200, 200}, {100, 200}};
  const LandModel land(1000.0, 600.0, {island});
  SECTION("a hull crossing the coast hits land") { CHECK(land.hits_land(hull({95, 150}, 0.0))); }
  SECTION("a hull touching the coast hits land") { CHECK(land.hits_land(hull({90, 150}, 0.0))); }
  SECTION("a hull 1 cm off the coast does not") { CHECK_FALSE(land.hits_land(hull({89.99, 150}, 0.0))); }
  SECTION("a hull wholly inside the island hits land (no edge touches it)") {
    CHECK(land.hits_land(hull({150, 150}, 0.3)));
  }
  SECTION("a tiny islet wholly under the hull hits it") {
    const LandModel rock(1000.0, 600.0, {{{-1, -1}, {1, -1}, {0, 1}}});
    CHECK(rock.hits_land(hull({0, 0}, 0.0)));
  }
  SECTION("moving test: a small fast hull cannot tunnel through a thin spit between ticks") {
    // A 1 m wide spit at x in [300, 301]; a 2 m x 1 m hull jumps 10 m per tick
    // from x = 296 to 306: neither hull touches the spit, the path crosses it.
    const LandModel spit(1000.0, 600.0, {{{300, -50}, {301, -50}, {301, 50}, {300, 50}}});
    const OrientedRect after = hull({306, 0}, 0.0, 2.0, 1.0);
    CHECK_FALSE(spit.hits_land(after));
    CHECK_FALSE(spit.hits_land(hull({296, 0}, 0.0, 2.0, 1.0)));
    CHECK(spit.hits_land_moving(after, {296, 0}));
    CHECK_FALSE(spit.hits_land_moving(after, {304, 0}));  // moved 2 m, clear of the spit
    CHECK(spit.hits_land_moving(hull({300.5, 0}, 0.0, 2.0, 1.0), {299, 0}));  // on it
  }
  SECTION("leaving the area: bow beyond the border, touching it, inside") {
    // Area x in [-500, 500], y in [-300, 300]; hull 20 m long heading east.
    CHECK_FALSE(land.leaves_area(hull({489.9, 0}, 0.0)));
    CHECK(land.leaves_area(hull({490, 0}, 0.0)));   // bow on the border
    CHECK(land.leaves_area(hull({495, 0}, 0.0)));
    CHECK(land.leaves_area(hull({0, -298}, 0.0)));  // beam over the southern border
    CHECK(land.leaves_area(hull({0, 299}, kPi / 2)));
  }
}

TEST_CASE("land model chunks agree with testing every edge", "[sim][collision]") {
  // A 720-edge wavy coastline (45 chunks in 3 groups), a spatially coherent
  // polygon like a real coast, and a 5-edge islet inside its bay. Every hull
  // on a grid must get the brute-force answer.
  Polygon coast;
  for (int i = 0; i < 720; ++i) {
    const double phi = 2.0 * kPi * i / 720.0;
    const double rad = 300.0 + 20.0 * std::sin(12.0 * phi);
    coast.emplace_back(rad * std::cos(phi), rad * std::sin(phi));
  }
  const Polygon islet{{350, 0}, {380, 10}, {390, 40}, {360, 50}, {345, 30}};
  const std::vector<Polygon> polys{coast, islet};
  const LandModel land(2000.0, 2000.0, polys);
  REQUIRE(land.num_edges() == 725);
  int hits = 0, misses = 0, moving_hits = 0;
  for (double x = -400; x <= 400; x += 13.7) {
    for (double y = -400; y <= 400; y += 17.3) {
      const OrientedRect r = hull({x, y}, 0.01 * x);
      const Vec2 from = r.center_m - Vec2(30.0, 0.0);  // moving test: from 30 m further west
      bool brute = false, brute_moving = false;
      for (const Polygon& p : polys) {
        brute = brute || point_in_polygon(r.center_m, p);
        for (std::size_t e = 0; e < p.size(); ++e) {
          const Vec2& a = p[e];
          const Vec2& b = p[(e + 1) % p.size()];
          const bool touch = segment_intersects_rect(a, b, r);
          brute = brute || touch;
          brute_moving = brute_moving || touch || segments_intersect(from, r.center_m, a, b);
        }
      }
      REQUIRE(land.hits_land(r) == brute);
      REQUIRE(land.hits_land_moving(r, from) == brute_moving);
      (brute ? hits : misses) += 1;
      moving_hits += brute_moving ? 1 : 0;
    }
  }
  CHECK(hits > 100);  // both outcomes exercised
  CHECK(misses > 100);
  CHECK(moving_hits > hits / 10);
}
