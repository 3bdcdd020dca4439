# Thesis case 5.1.12 "Regel 18: Verantwortlichkeiten der Fahrzeuge
# untereinander" (responsibilities), SPEC section 5: a power-driven vessel
# keeps out of the way of a vessel engaged in fishing (rule 18(a)(iii)).
# Map "Evaluation": open water.
name: case_5_1_12_rule18
description: Own at (-400, 0) heading 0 at rest, goal (400, 0); fishing vessel (100, 150) heading -2.3 at 5 m/s.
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
  trawler:                  # a 20 m fishing vessel
    type: fishing
    length_m: 20
    beam_m: 6
    height_m: 10
    v_min_mps: -1
    v_max_mps: 6
    a_max_mps2: 0.3
    a_min_mps2: -0.5
    omega_max_radps: 0.1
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
  - name: fisher
    class: trawler
    position_m: [100, 150]
    heading_rad: -2.3
    speed_mps: 5
    control: course_keeping
run:
  duration_s: 300
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[-400, 0], [-250, -10], [-120, -110], [60, -150], [220, -80], [400, 0]]}
  - {kind: no_collision, reason: "rule 8: the manoeuvre must avoid collision"}
  - {kind: min_hull_distance, other: fisher, min_lengths: 2, reason: "open water: at least two ship lengths between hulls"}
  - {kind: early_action, other: fisher, min_change_deg: 20, min_tcpa_s: 25,
     reason: "rules 8(b), 16: a 20° alteration begun at t_cpa >= 25 s is apparent before the last-moment phase (20 s)"}
  - {kind: speed_kept, min_frac: 0.5, reason: "rule 8(e): with sea room a course change suffices; no slowing below half speed"}
  - {kind: no_astern, reason: "rule 8: going astern is neither needed in open water nor apparent to the other"}
  - {kind: returns_to_goal, within_s: 30, max_deg: 10, reason: "rule 8(d): once past and clear (300 m astern in 30 s) resume the passage"}
  - {kind: no_snaking, max_reversals: 2, reason: "one alteration out and one back (2 reversals); more is the thesis's snaking"}
  - {kind: goal_reached, within_s: 180, reason: "800 m at 10 m/s is 80 s; x1.5 for the detour, +60 s to speed up and stop"}
