# Thesis scale: a 40 m ship at 10 m/s; a 20 m power-driven ship comes from
# fine on the port bow (15 deg) on a crossing course (150 deg off own's),
# both due at the origin after 60 s (1160 m apart). She is the give-way
# vessel (rule 15) but holds course and speed. Own stands on while she can
# still act alone, then makes one decisive starboard manoeuvre (17(a)(ii),
# 17(c)) and keeps making way: stopping in her path is no manoeuvre.
name: close_quarters
description: A 20 m ship from fine on the port bow crosses a 40 m ship's course and does not give way; own acts once, to starboard.
map:
  area: {length_m: 6000, width_m: 4000}
  navmesh:
    - [[-2800, -1800], [2800, -1800], [2800, 1800], [-2800, 1800]]
vessel_classes:
  ship40:                   # a 40 m coaster: 10 m/s, turning radius 125 m (3.1 lengths)
    type: power_driven
    length_m: 40
    beam_m: 9
    height_m: 10
    v_min_mps: -2
    v_max_mps: 10
    a_max_mps2: 0.4
    a_min_mps2: -0.8
    omega_max_radps: 0.08   # 30 deg in 6.5 s
    tau_wind: 0.0
    tau_current: 1.0
  ship20:
    type: power_driven
    length_m: 20
    beam_m: 6
    height_m: 6
    v_min_mps: -2
    v_max_mps: 10
    a_max_mps2: 0.5
    a_min_mps2: -1.0
    omega_max_radps: 0.12
    tau_wind: 0.0
    tau_current: 1.0
ships:
  - name: own
    class: ship40
    position_m: [-600, 0]
    heading_rad: 0
    speed_mps: 10
    control: autonomous
    task: {goal: [1200, 0]}
  - name: other
    class: ship20
    position_m: [520, 300]
    heading_rad: -2.6180
    speed_mps: 10
    control: course_keeping
run:
  duration_s: 400
  stop_when_goals_reached: true
expectations:
  - {kind: no_collision, reason: "rule 17(b)"}
  - {kind: no_port_turn, other: other, max_deg: 5, reason: "rule 17(c): no alteration to port for a vessel on own's port side"}
  - {kind: first_turn, direction: starboard, min_deg: 10, reason: "rule 17(c) practice"}
  - {kind: stand_on, other: other, until_tcpa_s: 45, heading_tol_deg: 5, speed_tol_frac: 0.05,
     reason: "rule 17(a)(i): she had 3 x 30 deg / omega = 20 s (t_cpa 60 -> 40 s) to show she acts; keep course and speed until then"}
  - {kind: early_action, other: other, min_change_deg: 30, min_tcpa_s: 25,
     reason: "rule 17(a)(ii): a decisive alteration (>= 30 deg) begun before 17(b) (2 / omega_max = 25 s)"}
  - {kind: no_snaking, max_reversals: 2, reason: "one decisive manoeuvre: one alteration out, one back"}
  - {kind: speed_kept, min_frac: 0.5, reason: "own keeps making way: stopped in her path own could not get out of it"}
  - {kind: no_astern, reason: "rule 8"}
  - {kind: min_hull_distance, other: other, min_lengths: 2, reason: "open water: at least two own lengths between hulls"}
  - {kind: returns_to_goal, within_s: 60, max_deg: 10, reason: "rule 8(d): back to the track once past and clear"}
  - {kind: goal_reached, within_s: 300, reason: "1.8 km at 10 m/s is 180 s; +60 % for the manoeuvre and stopping"}
