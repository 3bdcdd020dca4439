// Rule configs read from a class's params. Defaults, ranges and the reading
// of every key of every config: tests/autonomy/planner_params_test.cpp.
#include "autonomy_process/local_planner/rules/rule06_safe_speed.h"
#include "autonomy_process/local_planner/rules/rule08_manoeuvre.h"
#include "autonomy_process/local_planner/rules/rule09_narrow_channel.h"
#include "autonomy_process/local_planner/rules/rule10_tsa.h"
#include "autonomy_process/local_planner/rules/rule12_sailing.h"
#include "autonomy_process/local_planner/rules/rule13_overtaking.h"
#include "autonomy_process/local_planner/rules/rule14_head_on.h"
#include "autonomy_process/local_planner/rules/rule15_crossing.h"
#include "autonomy_process/local_planner/rules/rule17_stand_on.h"
#include "autonomy_process/local_planner/rules/rule18_responsibilities.h"
#include "autonomy_process/local_planner/rules/rule19_restricted_visibility.h"
#include "autonomy_process/planner_params.h"

#include <catch2/catch.hpp>

#include <map>
#include <string>

using namespace helmsman;

// Fields that take another module's key: their initializer must equal the
// owner's default, and they follow the owner's key.
TEST_CASE("Rule configs that share another module's key", "[rules][config]") {
  CHECK(Rule06Config{}.v_stopped_mps == SituationConfig{}.v_stopped_mps);
  CHECK(Rule10Config{}.stopped_mps == SituationConfig{}.v_stopped_mps);
  CHECK(Rule15Config{}.abaft_beam_rad == Rule13Config{}.abaft_beam_rad);
  CHECK(Rule17Config{}.abaft_beam_rad == Rule13Config{}.abaft_beam_rad);
  CHECK(Rule19Config{}.overtaking_abaft_beam_rad == Rule13Config{}.abaft_beam_rad);
  CHECK(Rule17Config{}.phi_head_on_rad == Rule15Config{}.phi_threshold_rad);
  const std::map<std::string, double> p = {
      {"situation.v_stopped_mps", 0.5}, {"rule13.abaft_beam_rad", 0.3}, {"rule15.phi_threshold_rad", 0.2}};
  CHECK(Rule06Config::from_params(p).v_stopped_mps == 0.5);
  CHECK(Rule10Config::from_params(p).stopped_mps == 0.5);
  CHECK(Rule15Config::from_params(p).abaft_beam_rad == 0.3);
  CHECK(Rule17Config::from_params(p).abaft_beam_rad == 0.3);
  CHECK(Rule19Config::from_params(p).overtaking_abaft_beam_rad == 0.3);
  CHECK(Rule17Config::from_params(p).phi_head_on_rad == 0.2);
}

TEST_CASE("Rule params are read from the class params", "[rules][config]") {
  const std::map<std::string, double> p = {{"situation.t_max_s", 300.0},
                                           {"rule14.phi_threshold_rad", 0.1},
                                           {"situation.starboard_bias", 0.0}};
  CHECK(SituationConfig::from_params(p).t_max_s == 300.0);
  CHECK_FALSE(SituationConfig::from_params(p).starboard_bias);
  CHECK(Rule14Config::from_params(p).phi_threshold_rad == 0.1);
  CHECK(Rule14Config::from_params(p).situation.t_max_s == 300.0);
}
