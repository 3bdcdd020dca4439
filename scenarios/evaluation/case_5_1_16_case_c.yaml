# Thesis case 5.1.16 "Testfall C: Stehendes Hindernis" (stationary
# obstacle), SPEC section 5: a sailing vessel lies stopped on the track.
# Expected: alter to starboard and pass south of it. The thesis braked and
# went astern (FAILED). Map "Evaluation": open water.
name: case_5_1_16_case_c
description: Own at (-400, 0) heading 0 at rest, goal (400, 0); sailing vessel stopped at (0, 0) heading 1.57.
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
  - name: sailor
    class: yacht
    position_m: [0, 0]
    heading_rad: 1.57
    speed_mps: 0
    control: course_keeping
run:
  duration_s: 300
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[-400, 0], [-250, 0], [-100, -70], [100, -70], [250, 0], [400, 0]]}
  - {kind: no_collision, reason: "rule 8: the manoeuvre must avoid collision"}
  - {kind: passes, other: sailor, side: port, reason: "alter to starboard and pass south of it, leaving it to port"}
  - {kind: first_turn, direction: starboard, reason: "rules 8, 18: a bold alteration to starboard, not braking"}
  - {kind: early_action, other: sailor, min_change_deg: 20, min_tcpa_s: 25,
     reason: "rules 8(b), 16: a 20° alteration begun at t_cpa >= 25 s is apparent before the last-moment phase (20 s)"}
  - {kind: min_hull_distance, other: sailor, min_lengths: 2, reason: "open water: at least two ship lengths between hulls"}
  - {kind: speed_kept, min_frac: 0.5, reason: "rule 8(e): with sea room a course change suffices; no slowing below half speed"}
  - {kind: no_astern, reason: "rule 8: going astern is neither needed in open water nor apparent to the other"}
  - {kind: returns_to_goal, within_s: 30, max_deg: 10, reason: "rule 8(d): once past and clear (300 m astern in 30 s) resume the passage"}
  - {kind: no_snaking, max_reversals: 2, reason: "one alteration out and one back (2 reversals); more is the thesis's snaking"}
  - {kind: goal_reached, within_s: 180, reason: "800 m at 10 m/s is 80 s; x1.5 for the detour, +60 s to speed up and stop"}
