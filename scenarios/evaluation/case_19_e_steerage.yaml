# COLREG rule 19(e) (restricted visibility, close quarters that cannot be
# avoided), new beside the thesis's cases. Fog: sight ratio 0.3 (rule 6:
# 5.1 m/s of 10). A power-driven vessel, seen on radar only, is already
# 244 m off, 35 deg on the starboard bow, crossing from starboard to port on
# a collision course (the crossing point 150 m ahead of own in 30 s). No
# alteration can open the CPA to the close-quarters distance in time: own
# must reduce to the minimum speed at which she can be kept on her course
# (steerage way, 2 m/s = 0.2 v_max) and navigate with extreme caution, and
# still not alter to port for a vessel forward of the beam (19(d)(i)).
# Map "Evaluation".
name: case_19_e_steerage
description: Fog (sight 0.3). Own at (-400, 0) heading 0 at 5 m/s, goal (400, 0); other power-driven (-201, -142) heading 1.9 at 5 m/s.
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
    position_m: [-201, -142]
    heading_rad: 1.9
    speed_mps: 5
    control: course_keeping
run:
  duration_s: 400
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[-400, 0], [-330, 0], [400, 0]]}
  - {kind: no_collision, reason: "rule 19(e): extreme caution, no collision"}
  - {kind: max_speed_within, other: other, range_m: 300, max_mps: 2.1, settle_s: 6,
     reason: "rule 19(e): steerage way (2 m/s) while she is within close quarters; 5 to 2 m/s at 1 m/s² takes 3 s, plus the reaction"}
  - {kind: no_port_turn, other: other, max_deg: 5,
     reason: "rule 19(d)(i): no alteration to port for a vessel forward of the beam, even when slowing"}
  - {kind: min_hull_distance, other: other, min_lengths: 2,
     reason: "she crosses ahead of the slowed ship: at least two lengths between the hulls"}
  - {kind: goal_reached, within_s: 360, reason: "800 m, the first part at steerage way; 360 s leaves room for it"}
