# Scale check: rule 18 between two 150 m ships at 10 kn. A vessel
# restricted in her ability to manoeuvre crosses from own's port side at
# own's speed on a course 37 deg off own's; both would meet at the origin
# after 2000 s. Own (power-driven) gives way by rule 18. A parallel course
# beside her only freezes the geometry (equal speeds: the range never
# opens); a seaman slows down or turns round her stern and passes astern.
name: scale_restricted_port
description: A restricted 150 m ship crosses from port at own's speed, 37 deg off own's course; own gives way and passes astern of her.
map:
  area: {length_m: 40000, width_m: 24000}
  # Open sea: one convex polygon 1 km inside the area.
  navmesh:
    - [[-19000, -11000], [19000, -11000], [19000, 11000], [-19000, 11000]]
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
  restricted150:
    type: restricted
    length_m: 150
    beam_m: 25
    height_m: 30
    v_min_mps: -1.5
    v_max_mps: 5.14
    a_max_mps2: 0.02
    a_min_mps2: -0.03
    omega_max_radps: 0.01
    tau_wind: 0.0
    tau_current: 1.0
ships:
  - name: own
    class: ship150
    position_m: [-10280, 0]
    heading_rad: 0
    speed_mps: 5.14
    control: autonomous
    task: {goal: [9000, 0]}
  - name: other
    class: restricted150
    position_m: [-8210, 6187]
    heading_rad: -0.6458
    speed_mps: 5.14
    control: course_keeping
run:
  duration_s: 6000
  stop_when_goals_reached: true
expectations:
  - {kind: no_collision, reason: "rule 18"}
  - {kind: passes_astern, other: other, reason: "rule 18 with 15 and 8: keep out of her way, do not cross ahead of a restricted vessel"}
  - {kind: min_hull_distance, other: other, min_m: 1500, reason: "open water, deep-sea ships: a CPA of at least 1 NM (situation.deep_sea_cpa_m) less the hulls and the turn"}
  - {kind: no_astern, reason: "rule 8"}
  - {kind: no_snaking, max_reversals: 2, reason: "one manoeuvre: one alteration out, one back"}
  - {kind: returns_to_goal, within_s: 1200, max_deg: 10, reason: "rule 8(d): resume the passage once she is clear ahead"}
  - {kind: goal_reached, within_s: 4900, reason: "19.3 km at 10 kn is 3750 s; +30 % for slowing or going round her (running alongside her took 5190 s)"}
