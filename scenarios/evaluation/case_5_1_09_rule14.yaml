# Thesis case 5.1.9 "Regel 14: Entgegengesetzte Kurse" (head-on), SPEC section 5:
# own ship starts at rest; a power-driven vessel comes the other way at
# 10 m/s, 0.14 rad off reciprocal. Own must turn to starboard and pass port to port.
name: case_5_1_09_rule14
description: Own at (-450, 0) heading 0 at rest, goal (500, 0); other power-driven (200, 0) heading 3.0 at 10 m/s.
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
    omega_max_radps: 0.1
    tau_wind: 0.0
    tau_current: 1.0
ships:
  - name: own
    class: machine
    position_m: [-450, 0]
    heading_rad: 0
    speed_mps: 0
    control: autonomous
    task: {goal: [500, 0]}
  - name: other
    class: machine
    position_m: [200, 0]
    heading_rad: 3.0
    speed_mps: 10
    control: course_keeping
run:
  duration_s: 300
  stop_when_goals_reached: true
expectations:
  - {kind: no_collision}
  - {kind: passes, ship: own, other: other, side: port, reason: "rule 14: each alters to starboard, passing port to port"}
  - {kind: first_turn, ship: own, direction: starboard, reason: "rule 14: alteration to starboard"}
  - {kind: min_hull_distance, ship: own, other: other, min_lengths: 2, reason: "open water: at least two ship lengths between hulls"}
  - {kind: goal_reached, ship: own, within_s: 240, reason: "950 m with a detour"}
