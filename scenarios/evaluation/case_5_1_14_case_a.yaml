# Thesis case 5.1.14 "Testfall A: Kreuzende Kurse und anderer Schiffstyp",
# SPEC section 5: a power-driven vessel crossing from starboard (own gives
# way, rule 15) and a sailing vessel crossing from port (own gives way,
# rule 18). Expected: alter to starboard, pass astern of the power-driven
# vessel and ahead of the slower sailing vessel. The thesis went astern
# (FAILED). Map "Evaluation": open water.
name: case_5_1_14_case_a
description: Own at (-400, 0) heading 0 at rest, goal (400, 0); power-driven (100, -300) heading 2.0 at 10 m/s; sailing (100, 150) heading -2.3 at 5 m/s.
map:
  area: {length_m: 6000, width_m: 4000}
  navmesh: auto
vessel_classes:
  machine:
    type: power_driven
    length_m: 30
    beam_m: 8
    height_m: 8
    v_min_mps: -2
    v_max_mps: 10
    a_max_mps2: 0.5
    a_min_mps2: -1.0
    omega_max_radps: 0.1      # turning radius 100 m at 10 m/s
    tau_wind: 0.0
    tau_current: 1.0
  yacht:                    # a 14 m sailing yacht
    type: sailing
    length_m: 14
    beam_m: 4.5
    height_m: 18
    v_min_mps: -1
    v_max_mps: 6
    a_max_mps2: 0.3
    a_min_mps2: -0.5
    omega_max_radps: 0.2      # turning radius 30 m at 6 m/s
    tau_wind: 0.0
    tau_current: 1.0
ships:
  - name: own
    class: machine
    position_m: [-400, 0]
    heading_rad: 0
    speed_mps: 0
    control: autonomous
    task: {goal: [400, 0]}
  - name: other1
    class: machine
    position_m: [100, -300]
    heading_rad: 2.0
    speed_mps: 10
    control: course_keeping
  - name: other2
    class: yacht
    position_m: [100, 150]
    heading_rad: -2.3
    speed_mps: 5
    control: course_keeping
run:
  duration_s: 300
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[-400, 0], [-250, -10], [-130, -90], [0, -170], [180, -110], [400, 0]]}
  - {kind: no_collision, reason: "rule 8: the manoeuvre must avoid collision"}
  - {kind: passes_astern, other: other1, reason: "rule 15: the give-way vessel shall avoid crossing ahead of the power-driven vessel"}
  - {kind: first_turn, direction: starboard, reason: "rule 15 practice: alter to starboard to pass astern of a vessel crossing from starboard"}
  - {kind: early_action, other: other1, min_change_deg: 20, min_tcpa_s: 25,
     reason: "rules 8(b), 16: a 20° alteration begun at t_cpa >= 25 s is apparent before the last-moment phase (20 s)"}
  - {kind: early_action, other: other2, min_change_deg: 20, min_tcpa_s: 25,
     reason: "rules 8(b), 16: a 20° alteration begun at t_cpa >= 25 s is apparent before the last-moment phase (20 s)"}
  - {kind: min_hull_distance, min_lengths: 2, reason: "open water: at least two ship lengths between hulls"}
  - {kind: speed_kept, min_frac: 0.5, reason: "rule 8(e): with sea room a course change suffices; no slowing below half speed"}
  - {kind: no_astern, reason: "rule 8: going astern is neither needed in open water nor apparent to the other"}
  - {kind: returns_to_goal, within_s: 30, max_deg: 10, reason: "rule 8(d): once past and clear (300 m astern in 30 s) resume the passage"}
  - {kind: no_snaking, max_reversals: 2, reason: "one alteration out and one back (2 reversals); more is the thesis's snaking"}
  - {kind: goal_reached, within_s: 180, reason: "800 m at 10 m/s is 80 s; x1.5 for the detour, +60 s to speed up and stop"}
