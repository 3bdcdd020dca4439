# Scale check: rule 17 between two 150 m ships at 10 kn, 6 NM apart on
# courses that meet at the origin at the same time. The other comes from
# own's PORT side: she is the give-way vessel (rule 15) but holds course and
# speed. Own keeps course and speed (17(a)(i)) while she still has time to
# act alone, then, once it is apparent that she is not acting, makes one
# decisive manoeuvre (17(a)(ii)), never to port (17(c)).
name: scale_stand_on
description: A 150 m ship at 10 kn crosses from port on a collision course from 6 NM and does not give way; own stands on, then acts once.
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
  - name: other
    class: ship150
    position_m: [0, 7857]
    heading_rad: -1.5708
    speed_mps: 5.14
    control: course_keeping
run:
  duration_s: 5000
  stop_when_goals_reached: true
expectations:
  - {kind: no_collision, reason: "rule 17(b)"}
  - {kind: stand_on, other: other, until_tcpa_s: 780, heading_tol_deg: 5, speed_tol_frac: 0.05,
     reason: "rule 17(a)(i): keep course and speed while she can still act alone: she needs 30 deg / omega + 1 NM / (v sin 30 deg) = 52 + 721 = 773 s"}
  - {kind: early_action, other: other, min_change_deg: 30, min_tcpa_s: 600,
     reason: "rule 17(a)(ii): once she is clearly not acting, one decisive alteration (>= 30 deg) well before 17(b) (2 / omega_max = 200 s)"}
  - {kind: no_port_turn, other: other, max_deg: 5, reason: "rule 17(c): no alteration to port for a vessel on own's port side"}
  - {kind: first_turn, direction: starboard, min_deg: 10, reason: "rule 17(c) practice"}
  - {kind: no_snaking, max_reversals: 2, reason: "one decisive manoeuvre: one alteration out, one back"}
  - {kind: speed_kept, min_frac: 0.9, reason: "no speed oscillation: the manoeuvre is a course change"}
  - {kind: min_hull_distance, other: other, min_m: 1500, reason: "open water, deep-sea ships: a CPA of at least 1 NM (situation.deep_sea_cpa_m) less the hulls and the turn"}
  - {kind: returns_to_goal, within_s: 900, max_deg: 10, reason: "rule 8(d): back to the track once past and clear"}
  - {kind: goal_reached, within_s: 4600, reason: "16.9 km at 10 kn is 3280 s; +40 % for the manoeuvre and stopping"}
