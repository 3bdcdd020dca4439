# Scale check: rule 13, a 150 m ship at 10 kn overtakes a 150 m ship at 5 kn
# from 2 NM astern, 50 m to port of her track. The overtaken ship holds
# course and speed; own keeps out of her way on either side.
name: scale_overtaking
description: A 150 m ship at 10 kn overtakes one at 5 kn from 2 NM astern; the other keeps her course.
map:
  area: {length_m: 32000, width_m: 20000}
  # Open sea: one convex polygon 1 km inside the area.
  navmesh:
    - [[-15000, -9000], [15000, -9000], [15000, 9000], [-15000, 9000]]
vessel_classes:
  ship150:                  # a 150 m coaster / feeder: 10 kn service speed, turning radius 514 m (3.4 lengths)
    type: power_driven
    length_m: 150
    beam_m: 25
    height_m: 30
    v_min_mps: -1.5
    v_max_mps: 5.14         # 10 kn
    a_max_mps2: 0.02        # 4.3 min from rest to 10 kn
    a_min_mps2: -0.03       # stops from 10 kn in 440 m (3 lengths) at full astern power
    omega_max_radps: 0.01   # 0.57 deg/s: 30 deg in 52 s
    tau_wind: 0.0
    tau_current: 1.0
ships:
  - name: own
    class: ship150
    position_m: [-10000, 50]
    heading_rad: 0
    speed_mps: 5.14
    control: autonomous
    task: {goal: [9000, 50]}
  - name: other
    class: ship150
    position_m: [-6296, 0]
    heading_rad: 0
    speed_mps: 2.57
    control: course_keeping
run:
  duration_s: 5000
  stop_when_goals_reached: true
expectations:
  - {kind: no_collision, reason: "rule 8"}
  - {kind: early_action, other: other, min_change_deg: 30, min_tcpa_s: 800, reason: "rules 8(a,b), 16: 30 deg takes 30/0.573 = 52 s at omega_max, the new course opens 1 NM in 1852 / (5.14 sin 30) = 721 s: the latest substantial action is at t_cpa 773 s; begun by 800 s"}
  - {kind: min_hull_distance, other: other, min_m: 1500, reason: "open water, deep-sea ships: a CPA of at least 1 NM (situation.deep_sea_cpa_m) less the hulls and the turn"}
  - {kind: speed_kept, min_frac: 0.9, reason: "rule 8(c): overtake by a course change, not by slowing down"}
  - {kind: no_astern, reason: "rule 8"}
  - {kind: returns_to_goal, within_s: 900, max_deg: 10, reason: "rule 13(d): finally past and clear, back to the track"}
  - {kind: no_snaking, max_reversals: 2, reason: "one alteration out, one back"}
  - {kind: goal_reached, within_s: 4500, reason: "19 km at 10 kn is 3700 s; +20 %"}
