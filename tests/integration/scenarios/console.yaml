# Integration test of helmsman_ctl's answers and status: one autonomous ship
# with a goal (no autonomy process is started: lock-step waits for it, and
# the simulator must still answer) and one ship under manual control.
name: console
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
  - {name: alpha, class: coaster, position_m: [-1000, 0], heading_rad: 0, speed_mps: 5, task: {goal: [1500, 200]}}
  - {name: trainee, class: coaster, position_m: [0, -1000], heading_rad: 1.5707963267948966, speed_mps: 3, control: manual}
run:
  duration_s: 600
  startup_timeout_s: 0.5
  autonomy_lost_s: 300
