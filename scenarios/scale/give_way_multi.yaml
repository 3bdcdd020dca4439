# Scale check: three 150 m ships at 10 kn. Own gives way to `a`, crossing
# from starboard on a collision course (rule 15), and is the stand-on vessel
# for `b`, crossing from port a little later (rule 15, she gives way but
# holds course and speed). Rule 2(b): the give-way duty to `a` comes first,
# and the manoeuvre for `a` must not bring `b` into danger.
name: scale_give_way_multi
description: Own gives way to a ship from starboard while a second ship from port is due to give way to own.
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
ships:
  - name: own
    class: ship150
    position_m: [-7857, 0]
    heading_rad: 0
    speed_mps: 5.14
    control: autonomous
    task: {goal: [9000, 0]}
  - name: a
    class: ship150
    position_m: [0, -7857]
    heading_rad: 1.5708
    speed_mps: 5.14
    control: course_keeping
  - name: b
    class: ship150
    position_m: [4000, 10000]
    heading_rad: -1.5708
    speed_mps: 4.5
    control: course_keeping
run:
  duration_s: 5000
  stop_when_goals_reached: true
expectations:
  - {kind: no_collision, reason: "rule 8"}
  - {kind: passes_astern, other: a, reason: "rule 15: the give-way vessel avoids crossing ahead"}
  - {kind: first_turn, direction: starboard, reason: "rule 15: alter to starboard for a vessel on the starboard side"}
  - {kind: early_action, other: a, min_change_deg: 30, min_tcpa_s: 800,
     reason: "rules 8(a,b), 16: 30 deg takes 30/0.573 = 52 s at omega_max, the new course opens 1 NM in 1852 / (5.14 sin 30) = 721 s: the latest substantial action is at t_cpa 773 s; begun by 800 s"}
  - {kind: min_hull_distance, other: a, min_m: 1500, reason: "open water, deep-sea ships: a CPA of at least 1 NM (situation.deep_sea_cpa_m) less the hulls and the turn"}
  - {kind: min_hull_distance, other: b, min_m: 1500, reason: "open water, deep-sea ships: a CPA of at least 1 NM (situation.deep_sea_cpa_m) less the hulls and the turn"}
  - {kind: speed_kept, min_frac: 0.9, reason: "rule 8(c): with sea room a course change alone"}
  - {kind: no_snaking, max_reversals: 2, reason: "one alteration out, one back"}
  - {kind: goal_reached, within_s: 4600, reason: "16.9 km at 10 kn is 3280 s; +40 %"}
