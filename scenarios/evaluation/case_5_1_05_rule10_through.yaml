# Thesis case 5.1.5 "Regel 10: Verkehrstrennungsgebiete (Durchfahrt)", SPEC
# section 5: own is bound east along the strait; it follows the eastbound
# lane of the traffic separation scheme although that is a little longer
# (rule 10(b)), and never enters the separation zone.
name: case_5_1_05_rule10_through
description: Own at (-600, -500) heading 0 at rest, goal (600, -400); the eastbound lane is y -350..-230.
# Map "Rule10": a 1.35 km wide strait between two coasts with a traffic
# separation scheme along it (x -450..1100, y -350..-50: lanes 120 m, zone
# 60 m). The eastbound lane is the southern one (starboard-hand traffic).
# The scheme is long enough that going round its ends is no real option for
# a vessel crossing the strait (rule 10(c)).
map:
  area: {length_m: 2400, width_m: 1600}
  land:
    - [[-1200, 620], [-600, 680], [0, 640], [600, 700], [1200, 650], [1200, 800], [-1200, 800]]
    - [[-1200, -720], [-500, -690], [200, -740], [1200, -700], [1200, -800], [-1200, -800]]
  navmesh: auto
tsas:
  - {name: tss_strait, center_m: [325, -200], angle_rad: 0.0, length_m: 1550, width_m: 300, separation_width_m: 60}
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
    position_m: [-600, -500]
    heading_rad: 0
    speed_mps: 0
    control: autonomous
    task: {goal: [600, -400]}
run:
  duration_s: 400
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[-600, -500], [-480, -330], [-400, -290], [520, -290], [600, -400]]}
  - {kind: no_collision, reason: "rule 8: the manoeuvre must avoid collision, with ships and the coast"}
  - {kind: tsa_lane, tsa: tss_strait, max_deg: 30, min_fraction: 0.75,
     reason: "rule 10(b)(i),(iii): with the flow in the eastbound lane, joined and left near its ends at a small angle"}
  - {kind: tsa_zone, tsa: tss_strait, reason: "rule 10(b)(ii): keep clear of the separation zone"}
  - {kind: no_astern, reason: "rule 8: going astern is neither needed with this sea room nor apparent to others"}
  - {kind: no_snaking, max_reversals: 2, reason: "up into the lane, along it, down to the goal: at most 2 reversals; the thesis snaked here"}
  - {kind: goal_reached, within_s: 240, reason: "1.2 km at 10 m/s is 120 s; x1.5 for the lane, +60 s to speed up and stop"}
