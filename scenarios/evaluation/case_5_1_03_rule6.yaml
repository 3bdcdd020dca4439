# Thesis case 5.1.3 "Regel 6: Sichere Geschwindigkeit" (safe speed), SPEC
# section 5: visibility 50 % gives v = 7.5 m/s (eq. 4.11, v_max 10); about
# half way the sight ratio drops to 25 % and the ship slows to 4.375 m/s.
# Map "Evaluation": open water.
name: case_5_1_03_rule6
description: Own at (-300, 0) heading 0 at rest, goal (300, 0); sight ratio 0.5, 0.25 from 45 s (about half way).
map:
  area: {length_m: 6000, width_m: 4000}
  navmesh: auto
environment:
  sight_ratio: 0.5
  changes:
    - {t_s: 45, sight_ratio: 0.25}   # ~300 m run: 15 s to reach 7.5 m/s, then 33 s at 7.5 m/s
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
    position_m: [-300, 0]
    heading_rad: 0
    speed_mps: 0
    control: autonomous
    task: {goal: [300, 0]}
run:
  duration_s: 300
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[-300, 0], [300, 0]]}
  - {kind: no_collision, reason: "open water: nothing to hit"}
  - {kind: rule6_speed, settle_s: 10, tolerance_frac: 0.03,
     reason: "rule 6(a)(i): speed set by visibility, eq. 4.11; 10 s to slow 3 m/s at 1 m/s² plus the reaction ('nach kurzer Verzögerung')"}
  - {kind: goal_reached, within_s: 150, reason: "300 m at 7.5 m/s and 300 m at 4.375 m/s take 109 s; plus speeding up and stopping"}
  - {kind: no_astern, reason: "a straight run needs no sternway"}
