# Thesis case 5.1.15 "Testfall B: Ueberholen und entgegengesetzte Kurse",
# SPEC section 5: a slow power-driven vessel ahead (overtaking, rule 13) and
# a fast one coming the other way north of the track (head-on, rule 14).
# Expected: overtake on the south side, passing both with them to port. The
# thesis stopped dead until the oncoming ship had passed (FAILED).
# Map "Evaluation": open water.
name: case_5_1_15_case_b
description: Own at (-400, 0) heading 0 at rest, goal (500, 0); power-driven (-100, -50) heading 0 at 2 m/s; power-driven (350, 50) heading 3.14 at 10 m/s.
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
ships:
  - name: own
    class: machine
    position_m: [-400, 0]
    heading_rad: 0
    speed_mps: 0
    control: autonomous
    task: {goal: [500, 0]}
  - name: other1
    class: machine
    position_m: [-100, -50]
    heading_rad: 0
    speed_mps: 2
    control: course_keeping
  - name: other2
    class: machine
    position_m: [350, 50]
    heading_rad: 3.14
    speed_mps: 10
    control: course_keeping
run:
  duration_s: 300
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[-400, 0], [-250, -10], [-120, -110], [80, -140], [280, -90], [500, 0]]}
  - {kind: no_collision, reason: "rule 8: the manoeuvre must avoid collision"}
  - {kind: passes, other: other1, side: port, reason: "overtake on the south side: the oncoming vessel north of the track leaves no room there"}
  - {kind: passes, other: other2, side: port, reason: "rule 14(a): port to port with the oncoming vessel"}
  - {kind: first_turn, direction: starboard, reason: "rule 14(a): the alteration is to starboard"}
  - {kind: early_action, other: other1, min_change_deg: 20, min_tcpa_s: 25,
     reason: "rules 8(b), 16: a 20° alteration begun at t_cpa >= 25 s is apparent before the last-moment phase (20 s)"}
  - {kind: early_action, other: other2, min_change_deg: 20, min_tcpa_s: 25,
     reason: "rules 8(b), 16: a 20° alteration begun at t_cpa >= 25 s is apparent before the last-moment phase (20 s)"}
  - {kind: min_hull_distance, min_lengths: 2, reason: "open water: at least two ship lengths between hulls"}
  - {kind: speed_kept, min_frac: 0.5, reason: "rule 8(e): with sea room a course change suffices; no slowing below half speed"}
  - {kind: no_astern, reason: "rule 8: going astern is neither needed in open water nor apparent to the other"}
  - {kind: returns_to_goal, within_s: 30, max_deg: 10, reason: "rule 8(d): once past and clear (300 m astern in 30 s) resume the passage"}
  - {kind: no_snaking, max_reversals: 2, reason: "one alteration out and one back (2 reversals); more is the thesis's snaking"}
  - {kind: goal_reached, within_s: 200, reason: "900 m at 10 m/s is 90 s; x1.5 for the detour, +60 s to speed up and stop"}
