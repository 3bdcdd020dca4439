# Scale check (scenarios/scale/): rule 14 between two 150 m ships at 10 kn,
# first seen 6 NM apart on reciprocal courses, 100 m apart sideways. Only own
# is autonomous; the other holds course and speed, so own alone must open the
# passing distance (d_cpa_max = max(3 x (150 + 150) m, 1 NM) = 1852 m, passing 2.2 km).
name: scale_head_on
description: Two 150 m ships at 10 kn meet head-on from 6 NM; the other keeps her course.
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
    position_m: [-5556, 0]
    heading_rad: 0
    speed_mps: 5.14
    control: autonomous
    task: {goal: [9000, 0]}
  - name: other
    class: ship150
    position_m: [5556, 100]
    heading_rad: 3.1416
    speed_mps: 5.14
    control: course_keeping
run:
  duration_s: 4000
  stop_when_goals_reached: true
expectations:
  - {kind: no_collision, reason: "rule 8"}
  - {kind: passes, other: other, side: port, reason: "rule 14(a): alter to starboard, pass port to port"}
  - {kind: first_turn, direction: starboard, reason: "rule 14(a)"}
  - {kind: early_action, other: other, min_change_deg: 30, min_tcpa_s: 800,
     reason: "rules 8(a,b), 16: 30 deg takes 30/0.573 = 52 s at omega_max, the new course opens 1 NM in 1852 / (5.14 sin 30) = 721 s: the latest substantial action is at t_cpa 773 s; begun by 800 s"}
  - {kind: min_hull_distance, other: other, min_m: 1500, reason: "open water, deep-sea ships: a CPA of at least 1 NM (situation.deep_sea_cpa_m) less the hulls and the turn"}
  - {kind: speed_kept, min_frac: 0.9, reason: "rule 8(c): with sea room an alteration of course alone"}
  - {kind: no_astern, reason: "rule 8"}
  - {kind: returns_to_goal, within_s: 600, max_deg: 10, reason: "rule 8(d): once past and clear, back to the track (10 min at 10 kn)"}
  - {kind: no_snaking, max_reversals: 2, reason: "one alteration out, one back: at most 2 reversals"}
  - {kind: goal_reached, within_s: 3400, reason: "14.6 km at 10 kn is 2840 s; +20 % for the manoeuvre and stopping"}
