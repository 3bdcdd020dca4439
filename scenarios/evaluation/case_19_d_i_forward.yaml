# COLREG rule 19(d)(i) (restricted visibility, a vessel forward of the beam),
# new beside the thesis's cases (it had no rule 19 module). Fog: sight ratio
# 0.3 (rule 6: 5.1 m/s of 10). A power-driven vessel, seen on radar only,
# closes from 30 deg on the port bow on a crossing course (CPA 39 m in 90 s).
# In sight this would be a crossing in which own stands on (rule 15, 17); in
# fog there is no stand-on vessel: own must avoid the close-quarters
# situation herself, and not by an alteration to port for a vessel forward
# of the beam (the instinctive "pass astern of her" turn). Map "Evaluation".
name: case_19_d_i_forward
description: Fog (sight 0.3). Own at (-400, 0) heading 0 at 5 m/s, goal (400, 0); other power-driven (300, 400) heading -2.2 at 5 m/s.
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
    position_m: [300, 400]
    heading_rad: -2.2
    speed_mps: 5
    control: course_keeping
run:
  duration_s: 400
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[-400, 0], [-250, -60], [0, -250], [250, -150], [400, 0]]}
  - {kind: no_collision, reason: "rule 19(d): avoiding action must avoid collision"}
  - {kind: no_port_turn, other: other, max_deg: 5, past_m: 360, clear_m: 360,
     reason: "rule 19(d)(i): no alteration to port for a vessel forward of the beam (she is 30° on the port bow),
       until she is past: a later approach that keeps rule 19's end distance (end_clear_ratio x d_cq = 1.2 x
       300 m) develops no close quarters"}
  - {kind: first_turn, direction: starboard, min_deg: 20,
     reason: "rule 19(d), 8(b): a substantial alteration, and to starboard, since port is barred"}
  - {kind: early_action, other: other, min_change_deg: 20, min_tcpa_s: 45,
     reason: "rule 19(d) 'in ample time': on radar she is 800 m off, 90 s to the CPA; alter in the first half of it"}
  - {kind: min_hull_distance, other: other, min_lengths: 5,
     reason: "rule 19(d): avoid close quarters in fog, well beyond the two lengths of clear weather (150 m)"}
  - {kind: goal_reached, within_s: 360, reason: "800 m at 5.1 m/s is 160 s; twice that for the detour round her and stopping"}
