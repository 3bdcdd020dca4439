# Thesis case 5.1.1 "Globaler Planer" (global planner), SPEC section 5: a
# fast ferry is routed 45 km down a coast with a headland, an island and two
# traffic separation schemes (a strait and the approach to the port), and
# follows the route through both schemes in their southbound lanes.
# Map "GlobalPlaner": 40 km x 100 km, land polygons, navmesh auto.
name: case_5_1_01_global_planner
description: Fast ferry at (1500, 0) heading -1.57 at rest, goal (-2000, -45000) through TSAs tss_strait and tss_approach.
map:
  area: {length_m: 40000, width_m: 100000}
  land:
    - [[-20000, 50000], [-9000, 50000], [-8500, 20000], [-9500, 5000], [-8000, -8000], [-7000, -18000],
       [-8500, -26000], [-7000, -32000], [-5000, -36000], [-5000, -41000], [-6500, -46000], [-7000, -50000],
       [-20000, -50000]]                                                          # west coast
    - [[20000, 50000], [9000, 50000], [8000, 20000], [6000, 5000], [7000, -8000], [3000, -15000],
       [-1000, -18000], [2500, -21000], [6000, -27000], [4000, -33000], [1000, -36000], [1000, -41000],
       [3000, -46000], [4000, -50000], [20000, -50000]]                           # east coast with the headland
    - [[-3500, -27000], [-500, -26500], [1000, -29000], [-500, -31500], [-3000, -31000]]   # island
  navmesh: auto
tsas:
  # Southbound lanes are the western halves (right of the centre line looking south).
  - {name: tss_strait, center_m: [-4000, -18000], angle_rad: -1.5708, length_m: 6000, width_m: 5000, separation_width_m: 600}
  - {name: tss_approach, center_m: [-2000, -38500], angle_rad: -1.5708, length_m: 5000, width_m: 5000, separation_width_m: 600}
vessel_classes:
  fast_ferry:
    type: power_driven
    length_m: 60
    beam_m: 12
    height_m: 15
    v_min_mps: -2
    v_max_mps: 15             # 29 kn
    a_max_mps2: 0.3
    a_min_mps2: -0.6
    omega_max_radps: 0.05     # turning radius 300 m at 15 m/s
    tau_wind: 0.0
    tau_current: 1.0
ships:
  - name: own
    class: fast_ferry
    position_m: [1500, 0]
    heading_rad: -1.57
    speed_mps: 0
    control: autonomous
    task: {goal: [-2000, -45000]}
run:
  duration_s: 4800
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[1500, 0], [-4800, -14500], [-4800, -21000], [-3000, -34500], [-3000, -41500], [-2000, -45000]]}
  - {kind: no_collision, reason: "the route keeps off the coast"}
  - {kind: route_found, reason: "the global planner finds a route round the headland and the island"}
  - {kind: tsa_lane, tsa: tss_strait, max_deg: 30, min_fraction: 0.75,
     reason: "rule 10(b)(i),(iii): through the strait in the southbound lane, joined and left near its ends"}
  - {kind: tsa_zone, tsa: tss_strait, reason: "rule 10(b)(ii): keep clear of the separation zone"}
  - {kind: tsa_lane, tsa: tss_approach, max_deg: 30, min_fraction: 0.75,
     reason: "rule 10(b)(i),(iii): into the port in the southbound lane, joined and left near its ends"}
  - {kind: tsa_zone, tsa: tss_approach, reason: "rule 10(b)(ii): keep clear of the separation zone"}
  - {kind: goal_reached, within_s: 4600, reason: "45 km at 15 m/s is 50 min; x1.5 for the route round the headland and the lanes, +60 s to stop"}
