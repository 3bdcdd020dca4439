# Scale check: rule 15 between two 150 m ships at 10 kn, 6 NM apart, on
# courses that meet at the origin at the same time (collision course). The
# other comes from own's starboard side and holds course and speed: own gives
# way, alters to starboard and passes astern of her.
name: scale_crossing
description: A 150 m ship at 10 kn crosses from starboard on a collision course from 6 NM; own gives way.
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
    position_m: [-7857, 0]
    heading_rad: 0
    speed_mps: 5.14
    control: autonomous
    task: {goal: [7000, 0]}
  - name: other
    class: ship150
    position_m: [0, -7857]
    heading_rad: 1.5708
    speed_mps: 5.14
    control: course_keeping
run:
  duration_s: 4000
  stop_when_goals_reached: true
expectations:
  - {kind: no_collision, reason: "rule 8"}
  - {kind: passes_astern, other: other, reason: "rule 15: the give-way vessel avoids crossing ahead"}
  - {kind: first_turn, direction: starboard, reason: "rule 15 with 17(c) practice: alter to starboard for a vessel on the starboard side"}
  - {kind: early_action, other: other, min_change_deg: 30, min_tcpa_s: 800, reason: "rules 8(a,b), 16: 30 deg takes 30/0.573 = 52 s at omega_max, the new course opens 1 NM in 1852 / (5.14 sin 30) = 721 s: the latest substantial action is at t_cpa 773 s; begun by 800 s"}
  - {kind: min_hull_distance, other: other, min_m: 1500, reason: "open water, deep-sea ships: a CPA of at least 1 NM (situation.deep_sea_cpa_m) less the hulls and the turn"}
  - {kind: speed_kept, min_frac: 0.9, reason: "rule 8(c)"}
  - {kind: no_astern, reason: "rule 8"}
  - {kind: returns_to_goal, within_s: 600, max_deg: 10, reason: "rule 8(d)"}
  - {kind: no_snaking, max_reversals: 2, reason: "one alteration out, one back"}
  - {kind: goal_reached, within_s: 3500, reason: "14.9 km at 10 kn is 2890 s; +20 %"}
