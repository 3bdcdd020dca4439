#include "autonomy_process/local_planner/rules/rule12_sailing.h"
#include "rule_test_world.h"

#include <catch2/catch.hpp>

using namespace helmsman;
using namespace helmsman::test;

TEST_CASE("Rule 12 wind sides (wind = where the air moves to)", "[rule12]") {
  const Rule12Config cfg;
  const Vec2 southward(0, -2);  // blows towards the south: comes from the north
  SECTION("heading east, wind from the north = over the port side: port tack") {
    CHECK(tack_of(0.0, southward, cfg) == Tack::port);
  }
  SECTION("heading west: wind over the starboard side: starboard tack") {
    CHECK(tack_of(kPi, southward, cfg) == Tack::starboard);
  }
  SECTION("scenario 5.1.7: the other heading 2.8 rad has the wind to starboard") {
    CHECK(tack_of(2.8, Vec2(0, -2), cfg) == Tack::starboard);
  }
  SECTION("head to wind or dead before it: cannot tell") {
    CHECK(tack_of(0.5 * kPi, southward, cfg) == Tack::unknown);
    CHECK(tack_of(-0.5 * kPi, southward, cfg) == Tack::unknown);
    CHECK(tack_of(0.5 * kPi + deg(4.0), southward, cfg) == Tack::unknown);
    CHECK(tack_of(0.5 * kPi + deg(6.0), southward, cfg) == Tack::starboard);  // wind just right of the bow
    CHECK(tack_of(0.5 * kPi - deg(6.0), southward, cfg) == Tack::port);
  }
  SECTION("calm: cannot tell") { CHECK(tack_of(0.0, Vec2(0, -0.3), cfg) == Tack::unknown); }
}

TEST_CASE("Rule 12 who gives way", "[rule12]") {
  const Rule12Config cfg;
  const Vec2 wind(0, -2);  // from the north
  SECTION("different sides: the port-tack vessel gives way") {
    const ShipSnapshot port = ship("p", 0, 0, 0.0, 4, VesselType::sailing);
    const ShipSnapshot stbd = ship("s", 100, 0, kPi, 4, VesselType::sailing);
    CHECK(rule12_own_gives_way(port, stbd, wind, cfg));
    CHECK_FALSE(rule12_own_gives_way(stbd, port, wind, cfg));
  }
  SECTION("same side: the windward vessel gives way, the leeward stands on") {
    const ShipSnapshot windward = ship("w", 0, 50, 0.2, 4, VesselType::sailing);
    const ShipSnapshot leeward = ship("l", 0, 0, -0.2, 4, VesselType::sailing);
    REQUIRE(tack_of(0.2, wind, cfg) == Tack::port);
    REQUIRE(tack_of(-0.2, wind, cfg) == Tack::port);
    CHECK(rule12_own_gives_way(windward, leeward, wind, cfg));
    CHECK_FALSE(rule12_own_gives_way(leeward, windward, wind, cfg));
  }
  SECTION("same side, starboard tack: still windward gives way") {
    const ShipSnapshot windward = ship("w", 0, 50, kPi - 0.2, 4, VesselType::sailing);
    const ShipSnapshot leeward = ship("l", 0, 0, kPi + 0.2, 4, VesselType::sailing);
    CHECK(rule12_own_gives_way(windward, leeward, wind, cfg));
    CHECK_FALSE(rule12_own_gives_way(leeward, windward, wind, cfg));
  }
  SECTION("the other's tack unknown: give way (12(a)(iii))") {
    const ShipSnapshot own = ship("o", 0, 0, kPi, 4, VesselType::sailing);  // starboard tack
    const ShipSnapshot running = ship("r", 100, 100, -0.5 * kPi, 4, VesselType::sailing);
    CHECK(rule12_own_gives_way(own, running, wind, cfg));
  }
}

TEST_CASE("Rule 12 start", "[rule12]") {
  const Rule12Sailing r;
  SECTION("scenario 5.1.7: own has the wind on port and gives way") {
    TestWorld w(ship("own", -400, 0, 0.0, 4.0, VesselType::sailing),
                {ship("other", 300, -100, 2.8, 6.0, VesselType::sailing)});
    w.view.environment.wind_mps = heading_vector(-1.57) * 2.0;
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::give_way);
  }
  SECTION("roles swapped: own on starboard tack stands on") {
    TestWorld w(ship("own", 300, -100, 2.8, 6.0, VesselType::sailing),
                {ship("other", -400, 0, 0.0, 4.0, VesselType::sailing)});
    w.view.environment.wind_mps = heading_vector(-1.57) * 2.0;
    const auto s = r.start(w.view, w.other());
    REQUIRE(s);
    CHECK(s->role == Role::stand_on);
  }
  SECTION("only between two sailing vessels") {
    TestWorld w(ship("own", -400, 0, 0.0, 4.0, VesselType::sailing), {ship("other", 300, -100, 2.8, 6.0)});
    w.view.environment.wind_mps = Vec2(0, -2);
    CHECK_FALSE(r.start(w.view, w.other()));
  }
}
