# Thesis case 5.1.11 "Regel 17: Manoever des letzten Augenblicks" (action by
# the stand-on vessel), SPEC section 5: the mirror of 5.1.10. A power-driven
# vessel crosses from port and does not give way (course keeping). Own stands
# on, then acts at the last moment, never turning to port for a vessel on its
# port side (rule 17(c)). The thesis passed too close. Map "Evaluation".
name: case_5_1_11_rule17
description: Own at (-400, 0) heading 0 at 10 m/s, goal (400, 0); other power-driven (100, 300) heading -2.0 at 10 m/s.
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
    speed_mps: 10
    control: autonomous
    task: {goal: [400, 0]}
  - name: other
    class: machine
    position_m: [100, 300]
    heading_rad: -2.0
    speed_mps: 10
    control: course_keeping
run:
  duration_s: 300
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[-400, 0], [-200, 0], [-100, -40], [0, -120], [150, -100], [400, 0]]}
  - {kind: no_collision, reason: "rule 8: the manoeuvre must avoid collision"}
  - {kind: stand_on, other: other, until_tcpa_s: 20, heading_tol_deg: 5, speed_tol_frac: 0.05,
     reason: "rule 17(a)(i): keep course and speed while the give-way vessel can still act alone (a 90° turn takes her 16 s)"}
  - {kind: no_port_turn, other: other, max_deg: 5, reason: "rule 17(c): do not alter to port for a vessel on your own port side"}
  - {kind: min_hull_distance, other: other, min_lengths: 2, reason: "open water: at least two ship lengths between hulls"}
  - {kind: returns_to_goal, within_s: 30, max_deg: 10, reason: "rule 8(d): once past and clear (300 m astern in 30 s) resume the passage"}
  - {kind: no_snaking, max_reversals: 2, reason: "one alteration out and one back (2 reversals); more is the thesis's snaking"}
  - {kind: goal_reached, within_s: 180, reason: "800 m at 10 m/s is 80 s; x1.5 for the detour, +60 s to stop"}
