# Integration test: three course-keeping ships, no autonomy. Positions after
# t seconds are known in closed form (straight lines at constant speed).
name: course_keeping
map:
  area: {length_m: 2000, width_m: 2000}
  navmesh:
    - [[-1000, -1000], [1000, -1000], [1000, 1000], [-1000, 1000]]
environment:
  current: {direction_rad: 1.5707963267948966, speed_mps: 0.5}   # northwards
vessel_classes:
  coaster:
    type: power_driven
    length_m: 40
    beam_m: 8
    v_min_mps: -2
    v_max_mps: 10
    a_max_mps2: 0.3
    a_min_mps2: -0.4
    omega_max_radps: 0.06
    tau_current: 0.0
  drifter:
    type: not_under_command
    length_m: 20
    beam_m: 6
    v_min_mps: 0
    v_max_mps: 5
    a_max_mps2: 0.2
    a_min_mps2: -0.2
    omega_max_radps: 0.1
    tau_current: 1.0
ships:
  - {name: east, class: coaster, position_m: [-500, 0], heading_rad: 0, speed_mps: 5, control: course_keeping}
  - {name: north, class: coaster, position_m: [300, -600], heading_rad: 1.5707963267948966, speed_mps: 4, control: course_keeping}
  - {name: drift, class: drifter, position_m: [500, 500], heading_rad: 0, speed_mps: 0, control: course_keeping}
run:
  duration_s: 20
  clock: lockstep
