# Thesis case 5.1.2 "Zielortannaeherung" (approach to the goal), SPEC section 5:
# own ship at rest heading south must turn round and stop at the goal to its
# north-north-east. Map "Evaluation": open water.
name: case_5_1_02_approach
description: Own power-driven vessel at (0, -300) heading -1.57 rad at rest; goal (100, 200).
map:
  area: {length_m: 6000, width_m: 4000}
  navmesh: auto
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
ships:
  - name: own
    class: machine
    position_m: [0, -300]
    heading_rad: -1.57
    speed_mps: 0
    control: autonomous
    task: {goal: [100, 200]}
run:
  duration_s: 300
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[0, -300], [-20, -360], [-80, -370], [-100, -300], [-40, -120], [100, 200]]}
  - {kind: no_collision, reason: "open water: nothing to hit"}
  - {kind: goal_reached, within_s: 240, reason: "600 m at up to 10 m/s plus a turn round and a stop"}
  - {kind: no_astern, reason: "in open water a ship turns round ahead; sternway is neither needed nor seamanlike"}
  - {kind: no_snaking, max_reversals: 1, reason: "one turn round, at most one steadying onto the goal; more is snaking"}
