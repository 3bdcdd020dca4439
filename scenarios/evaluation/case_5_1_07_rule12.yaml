# Thesis case 5.1.7 "Regel 12: Segelfahrzeuge" (sailing vessels), SPEC
# section 5: wind towards -1.57 rad (from the north) at 2 m/s. Own yacht
# heading east has the wind on its port side, the other (heading 2.8 rad)
# on its starboard side: own keeps out of the way (rule 12(a)(i)).
# Map "Evaluation": open water.
name: case_5_1_07_rule12
description: Own sailing (-400, 0) heading 0 at rest, goal (400, 0); other sailing (300, -100) heading 2.8 at 6 m/s; wind towards -1.57 rad at 2 m/s.
map:
  area: {length_m: 6000, width_m: 4000}
  navmesh: auto
environment:
  wind: {direction_rad: -1.57, speed_mps: 2}
vessel_classes:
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
    class: yacht
    position_m: [-400, 0]
    heading_rad: 0
    speed_mps: 0
    control: autonomous
    task: {goal: [400, 0]}
  - name: other
    class: yacht
    position_m: [300, -100]
    heading_rad: 2.8
    speed_mps: 6
    control: course_keeping
run:
  duration_s: 400
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[-400, 0], [-200, -5], [-80, -60], [80, -70], [250, -30], [400, 0]]}
  - {kind: no_collision, reason: "rule 8: the manoeuvre must avoid collision"}
  - {kind: min_hull_distance, other: other, min_lengths: 2, reason: "open water: at least two ship lengths between hulls"}
  - {kind: early_action, other: other, min_change_deg: 20, min_tcpa_s: 25,
     reason: "rules 8(b), 16: a 20° alteration begun at t_cpa >= 25 s is apparent before the last-moment phase (20 s)"}
  - {kind: speed_kept, min_frac: 0.5, reason: "rule 8(e): with sea room a course change suffices; no slowing below half speed"}
  - {kind: no_astern, reason: "rule 8: going astern is neither needed in open water nor apparent to the other"}
  - {kind: returns_to_goal, within_s: 30, max_deg: 10, reason: "rule 8(d): once past and clear (300 m astern in 30 s) resume the passage"}
  - {kind: no_snaking, max_reversals: 2, reason: "one alteration out and one back (2 reversals); more is the thesis's snaking"}
  - {kind: goal_reached, within_s: 260, reason: "800 m at 6 m/s is 133 s; x1.5 for the detour, +60 s to speed up and stop"}
