# Integration test: one ship under manual control (helmsman_ctl manual).
name: manual
map:
  area: {length_m: 4000, width_m: 4000}
  navmesh:
    - [[-2000, -2000], [2000, -2000], [2000, 2000], [-2000, 2000]]
vessel_classes:
  coaster:
    type: power_driven
    length_m: 40
    beam_m: 8
    v_min_mps: -2
    v_max_mps: 10
    a_max_mps2: 0.5
    a_min_mps2: -0.5
    omega_max_radps: 0.1
ships:
  - {name: trainee, class: coaster, position_m: [0, 0], heading_rad: 1.5707963267948966, speed_mps: 3, control: manual}
run:
  duration_s: 120
