// The config structs' member defaults must equal the registry defaults
// (common/planner_params_rules.inc), and every value must be read back.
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
#include "common/planner_params.h"

#include <catch2/catch.hpp>

#include <cstring>

using namespace helmsman;

TEST_CASE("Rule config defaults equal the registry", "[rules][config]") {
  const std::map<std::string, double> none;
  SECTION("situation") {
    const SituationConfig a, b = SituationConfig::from_params(none);
    CHECK(a.t_max_s == b.t_max_s);
    CHECK(a.d_cpa_max_sizes == b.d_cpa_max_sizes);
    CHECK(a.deep_sea_cpa_m == b.deep_sea_cpa_m);
    CHECK(a.deep_sea_length_m == b.deep_sea_length_m);
    CHECK(a.d_ofs_sizes == b.d_ofs_sizes);
    CHECK(a.end_clear_ratio == b.end_clear_ratio);
    CHECK(a.reaim_speed_ratio == b.reaim_speed_ratio);
    CHECK(a.v_stopped_mps == b.v_stopped_mps);
    CHECK(a.d_side_sizes == b.d_side_sizes);
    CHECK(a.give_way_line_factor == b.give_way_line_factor);
    CHECK(a.give_way_range_sizes == b.give_way_range_sizes);
    CHECK(a.starboard_bias == b.starboard_bias);
    CHECK(a.stand_on_line_s == b.stand_on_line_s);
    CHECK(a.stand_on_line_min_lengths == b.stand_on_line_min_lengths);
    CHECK(a.stand_on_strength_sizes == b.stand_on_strength_sizes);
  }
  SECTION("rule 8") {
    const Rule08Config a, b = Rule08Config::from_params(none);
    CHECK(a.max_alteration_rad == b.max_alteration_rad);
    CHECK(a.alteration_step_rad == b.alteration_step_rad);
    CHECK(a.port_penalty == b.port_penalty);
    CHECK(a.slow_speed_ratio == b.slow_speed_ratio);
    CHECK(a.attract_strength_lengths == b.attract_strength_lengths);
    CHECK(a.open_rate_frac == b.open_rate_frac);
    CHECK(a.change_penalty == b.change_penalty);
  }
  SECTION("rule 6") {
    const Rule06Config a, b = Rule06Config::from_params(none);
    CHECK(a.density_horizon_s == b.density_horizon_s);
    CHECK(a.density_min_lengths == b.density_min_lengths);
    CHECK(a.b_lower == b.b_lower);
    CHECK(a.b_upper == b.b_upper);
    CHECK(a.v_density_min_ratio == b.v_density_min_ratio);
    CHECK(a.v_stopped_mps == b.v_stopped_mps);
  }
  SECTION("rule 9") {
    const Rule09Config a, b = Rule09Config::from_params(none);
    CHECK(a.gate_max_lengths == b.gate_max_lengths);
    CHECK(a.poly_max_lengths == b.poly_max_lengths);
    CHECK(a.strength_width_ratio == b.strength_width_ratio);
    CHECK(a.measure_water == b.measure_water);
    CHECK(a.chord_max_tilt_rad == b.chord_max_tilt_rad);
    CHECK(a.chord_tilt_steps == b.chord_tilt_steps);
  }
  SECTION("rule 10") {
    const Rule10Config a, b = Rule10Config::from_params(none);
    CHECK(a.through_max_angle_rad == b.through_max_angle_rad);
    CHECK(a.join_angle_rad == b.join_angle_rad);
    CHECK(a.go_round_ratio == b.go_round_ratio);
    CHECK(a.attract_strength_lengths == b.attract_strength_lengths);
    CHECK(a.repulse_lane_ratio == b.repulse_lane_ratio);
    CHECK(a.block_strength_lengths == b.block_strength_lengths);
    CHECK(a.approach_radii == b.approach_radii);
    CHECK(a.end_margin_lengths == b.end_margin_lengths);
  }
  SECTION("rules 12-18") {
    const Rule12Config a12, b12 = Rule12Config::from_params(none);
    CHECK(a12.phi_wind_unknown_rad == b12.phi_wind_unknown_rad);
    CHECK(a12.wind_min_mps == b12.wind_min_mps);
    CHECK(Rule13Config().abaft_beam_rad == Rule13Config::from_params(none).abaft_beam_rad);
    CHECK(Rule14Config().phi_threshold_rad == Rule14Config::from_params(none).phi_threshold_rad);
    const Rule15Config a15, b15 = Rule15Config::from_params(none);
    CHECK(a15.phi_threshold_rad == b15.phi_threshold_rad);
    CHECK(a15.abaft_beam_rad == b15.abaft_beam_rad);
    const Rule17Config a17, b17 = Rule17Config::from_params(none);
    CHECK(a17.d_safety_sizes == b17.d_safety_sizes);
    CHECK(a17.turn_time_factor == b17.turn_time_factor);
    CHECK(a17.phi_same_course_rad == b17.phi_same_course_rad);
    CHECK(a17.range_distance_ratio == b17.range_distance_ratio);
    CHECK(a17.not_acting_turns == b17.not_acting_turns);
    CHECK(a17.not_acting_time_factor == b17.not_acting_time_factor);
    CHECK(a17.not_acting_course_rad == b17.not_acting_course_rad);
    CHECK(a17.not_acting_speed_frac == b17.not_acting_speed_frac);
    CHECK(a17.manoeuvre == b17.manoeuvre);
    CHECK(a17.phi_head_on_rad == b17.phi_head_on_rad);
    CHECK(a17.abaft_beam_rad == b17.abaft_beam_rad);
    const Rule18Config a18, b18 = Rule18Config::from_params(none);
    CHECK(a18.lane_priority == b18.lane_priority);
    CHECK(a18.lane_angle_rad == b18.lane_angle_rad);
  }
  SECTION("rule 19") {
    const Rule19Config a, b = Rule19Config::from_params(none);
    CHECK(a.restricted_sight_ratio == b.restricted_sight_ratio);
    CHECK(a.clear_visibility_m == b.clear_visibility_m);
    CHECK(a.sight_hysteresis_ratio == b.sight_hysteresis_ratio);
    CHECK(a.close_quarters_sizes == b.close_quarters_sizes);
    CHECK(a.close_quarters_time_s == b.close_quarters_time_s);
    CHECK(a.abeam_sector_rad == b.abeam_sector_rad);
    CHECK(a.avoid_alteration_rad == b.avoid_alteration_rad);
    CHECK(a.steerage_speed_frac == b.steerage_speed_frac);
    CHECK(a.overtaking_abaft_beam_rad == b.overtaking_abaft_beam_rad);
  }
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

TEST_CASE("Rule registry entries are well-formed", "[rules][config]") {
  int n = 0;
  for (const PlannerParamSpec& s : planner_param_specs()) {
    const std::string k = s.key;
    if (k.rfind("situation.", 0) != 0 && k.rfind("rule", 0) != 0) continue;
    ++n;
    INFO(k);
    CHECK(s.min_value <= s.default_value);
    CHECK(s.default_value <= s.max_value);
    CHECK(std::strlen(s.doc) > 20);
    CHECK(std::strlen(s.unit) > 0);
  }
  CHECK(n == 71);
}
