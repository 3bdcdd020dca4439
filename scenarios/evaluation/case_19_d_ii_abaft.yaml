# COLREG rule 19(d)(ii) (restricted visibility, a vessel abaft the beam), new
# beside the thesis's cases. Fog: sight ratio 0.3 (rule 6: 5.1 m/s of 10). A
# faster power-driven vessel, seen on radar only, comes up from 118 deg on
# the starboard quarter on a converging course (CPA 17 m in 76 s). In sight
# she would be the overtaking vessel and keep clear (rule 13); in fog own
# must avoid close quarters herself, and not by an alteration towards a
# vessel abaft the beam: the starboard turn of rule 8 practice would run
# into her. Map "Evaluation".
name: case_19_d_ii_abaft
description: Fog (sight 0.3). Own at (-400, 0) heading 0 at 5 m/s, goal (400, 0); other power-driven (-600, -380) heading 0.6 at 9 m/s.
map:
  area: {length_m: 6000, width_m: 4000}
  navmesh: auto
environment:
  sight_ratio: 0.3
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
    speed_mps: 5
    control: autonomous
    task: {goal: [400, 0]}
  - name: other
    class: machine
    position_m: [-600, -380]
    heading_rad: 0.6
    speed_mps: 9
    control: course_keeping
run:
  duration_s: 400
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[-400, 0], [-250, 80], [0, 150], [250, 80], [400, 0]]}
  - {kind: no_collision, reason: "rule 19(d): avoiding action must avoid collision"}
  - {kind: no_turn_towards, other: other, max_deg: 5,
     reason: "rule 19(d)(ii): no alteration towards a vessel abaft the beam (she is on the starboard quarter)"}
  - {kind: first_turn, direction: port, min_deg: 20,
     reason: "rule 19(d)(ii): away from her, that is to port; a starboard turn would close her"}
  - {kind: min_hull_distance, other: other, min_lengths: 3,
     reason: "rule 19(d): she is faster and converging; opening to three lengths (90 m) keeps clear of close quarters' worst"}
  - {kind: goal_reached, within_s: 360, reason: "800 m at 5.1 m/s is 160 s; twice that for the detour and stopping"}
