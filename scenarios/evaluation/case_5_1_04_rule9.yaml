# Thesis case 5.1.4 "Regel 9: Enge Fahrwasser" (narrow channel), SPEC
# section 5: own runs from the north-west basin through a 200 m wide
# diagonal channel to the south-east basin while two power-driven vessels
# come the other way, each keeping to its own starboard side. Own keeps to
# the starboard (south-west) side of the channel (rule 9(a)). The inbound
# ships (2 and 3 m/s) stay clear of each other and of the coast for the
# whole run.
# Map "Rule9": two land masses leave the channel x + y in (-140, 140).
name: case_5_1_04_rule9
description: Own at (-800, 800) heading 0 at rest, goal (800, -800) through the channel; two ships inbound (heading 2.356) on their starboard side.
map:
  area: {length_m: 2400, width_m: 2400}
  land:
    - [[-430, 570], [570, -430], [1200, -430], [1200, 1200], [-430, 1200]]       # north-east shore: x + y = 140
    - [[-570, 430], [-1200, 430], [-1200, -1200], [430, -1200], [430, -570]]     # south-west shore: x + y = -140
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
    position_m: [-800, 800]
    heading_rad: 0
    speed_mps: 0
    control: autonomous
    task: {goal: [800, -800]}
  - name: inbound1              # 200 m inside the north-west mouth, 50 m north-east of the axis
    class: machine
    position_m: [-323.2, 394.0]
    heading_rad: 2.356
    speed_mps: 2
    control: course_keeping
  - name: inbound2              # 900 m down the channel, 50 m north-east of the axis
    class: machine
    position_m: [171.8, -101.0]
    heading_rad: 2.356
    speed_mps: 3
    control: course_keeping
run:
  duration_s: 420
  stop_when_goals_reached: true
expectations:
  - {kind: expected_path, points: [[-800, 800], [-660, 770], [-560, 500], [-535, 465], [465, -535], [800, -800]]}
  - {kind: no_collision, reason: "rule 8: the manoeuvre must avoid collision, with ships and the coast"}
  - {kind: keeps_starboard, centreline: [[-500, 500], [500, -500]], end_margin_lengths: 4, min_offset_beams: 0.5,
     reason: "rule 9(a): keep to the starboard half, the whole hull out of the middle; 4 lengths to turn in and out (radius 100 m)"}
  - {kind: passes, other: inbound1, side: port, reason: "rule 9(a): both keep to starboard, so they pass port to port"}
  - {kind: passes, other: inbound2, side: port, reason: "rule 9(a): both keep to starboard, so they pass port to port"}
  - {kind: min_hull_distance, other: inbound1, min_lengths: 2, reason: "each in her own half of a 200 m channel: two ship lengths between hulls"}
  - {kind: min_hull_distance, other: inbound2, min_lengths: 2, reason: "each in her own half of a 200 m channel: two ship lengths between hulls"}
  - {kind: no_astern, reason: "rule 8: going astern is neither needed with this sea room nor apparent to others"}
  - {kind: no_snaking, max_reversals: 2, reason: "into the channel, settle in the starboard half, out again: at most 2 reversals; the thesis snaked here"}
  - {kind: goal_reached, within_s: 400, reason: "2.3 km of route at 10 m/s is 226 s; x1.5 for the turns and traffic, +60 s to speed up and stop"}
