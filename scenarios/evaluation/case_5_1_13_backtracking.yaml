# Thesis case 5.1.13 "Backtracking", SPEC section 5: the entry of a narrow
# traffic separation scheme lies just north of own's track and a sailing
# vessel lies stopped in it, so the entry is blocked (rule 18: keep out of
# her way). Own goes past the scheme to its goal (alg. 8 backtracking).
# Map "BT2": a 460 m wide strait; the scheme's lanes are 45 m wide.
name: case_5_1_13_backtracking
description: Own at (-500, 250) heading 0 at rest, goal (700, 300); sailing vessel stopped at (-275, 375) in the eastbound lane's entry.
map:
  area: {length_m: 2000, width_m: 1200}
  land:
    - [[-1000, 540], [-300, 560], [300, 530], [1000, 550], [1000, 600], [-1000, 600]]
    - [[-1000, 60], [-400, 80], [200, 40], [1000, 70], [1000, -600], [-1000, -600]]
  navmesh: auto
tsas:
  - {name: tss_narrow, center_m: [225, 400], angle_rad: 0.0, length_m: 1000, width_m: 120, separation_width_m: 30}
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
  yacht:                    # a 14 m sailing yacht
    type: sailing
    length_m: 14
    beam_m: 4.5
    height_m: 18
    v_min_mps: -1
    v_max_mps: 6
    a_max_mps2: 0.3
    a_min_mps2: -0.5
    omega_max_radps: 0.2      # turning radius 30 m at 6 m/s
    tau_wind: 0.0
    tau_current: 1.0
ships:
  - name: own
    class: machine
    position_m: [-500, 250]
    heading_rad: 0
    speed_mps: 0
    control: autonomous
    task: {goal: [700, 300]}
  - name: sailor
    class: yacht
    position_m: [-275, 375]
    heading_rad: 0
    speed_mps: 0
    control: course_keeping
run:
  duration_s: 400
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[-500, 250], [-275, 262], [700, 300]]}
  - {kind: no_collision, reason: "rule 8: the manoeuvre must avoid collision, with ships and the coast"}
  - {kind: min_hull_distance, other: sailor, min_lengths: 2, reason: "open water: at least two ship lengths between hulls"}
  - {kind: tsa_avoided, tsa: tss_narrow, reason: "rule 10(h): with the entry blocked, pass the scheme and keep clear of it"}
  - {kind: speed_kept, min_frac: 0.5, reason: "rule 8(e): there is room to pass south of the scheme; no slowing below half speed"}
  - {kind: no_astern, reason: "rule 8: going astern is neither needed with this sea room nor apparent to others"}
  - {kind: no_snaking, max_reversals: 2, reason: "a straight passage south of the scheme: at most 2 reversals"}
  - {kind: goal_reached, within_s: 240, reason: "1.2 km at 10 m/s is 120 s; x1.5 for the detour, +60 s to speed up and stop"}
