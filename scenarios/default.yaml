# The default scenario of the README's quick start: open water with an island,
# a traffic separation area, two autonomous power-driven ships meeting head-on,
# traffic in the TSA, and a sailing vessel crossing.
name: default
description: >
  Two autonomous coasters meet head-on north of a TSA (rule 14) while a
  course-keeping coaster follows the TSA's eastbound lane and a sailing vessel
  crosses from the south. An island lies north of the meeting point.

map:
  area: {length_m: 4000, width_m: 3000}
  land:
    - [[-400, 600], [200, 600], [200, 1100], [-400, 1100]]   # island
  # Hand-drawn convex navmesh: a 3 x 3 grid without the island's cell.
  navmesh:
    - [[-2000, -1500], [-400, -1500], [-400, 600], [-2000, 600]]
    - [[-400, -1500], [200, -1500], [200, 600], [-400, 600]]
    - [[200, -1500], [2000, -1500], [2000, 600], [200, 600]]
    - [[-2000, 600], [-400, 600], [-400, 1100], [-2000, 1100]]
    - [[200, 600], [2000, 600], [2000, 1100], [200, 1100]]
    - [[-2000, 1100], [-400, 1100], [-400, 1500], [-2000, 1500]]
    - [[-400, 1100], [200, 1100], [200, 1500], [-400, 1500]]
    - [[200, 1100], [2000, 1100], [2000, 1500], [200, 1500]]

tsas:
  - name: south_tsa
    center_m: [0, -800]
    angle_rad: 0.0          # lane south of the centre line runs east, the northern one west
    length_m: 2600
    width_m: 500
    separation_width_m: 100

environment:
  wind: {direction_rad: -1.5708, speed_mps: 4}   # blowing towards the south
  current: {direction_rad: 0.0, speed_mps: 0.0}
  sight_ratio: 1.0

vessel_classes:
  coaster:
    type: power_driven
    length_m: 40
    beam_m: 8
    height_m: 10
    v_min_mps: -2
    v_max_mps: 10
    a_max_mps2: 0.3
    a_min_mps2: -0.4
    omega_max_radps: 0.06     # turning circle radius 167 m at 10 m/s
    tau_wind: 0.0
    tau_current: 1.0
  yacht:
    type: sailing
    length_m: 15
    beam_m: 4
    height_m: 18
    v_min_mps: 0
    v_max_mps: 5
    a_max_mps2: 0.2
    a_min_mps2: -0.3
    omega_max_radps: 0.12
    tau_wind: 0.02
    tau_current: 1.0

ships:
  - name: alpha
    class: coaster
    position_m: [-1800, 0]
    heading_rad: 0.0
    speed_mps: 8
    control: autonomous
    task: {goal: [1800, 60]}
  - name: bravo
    class: coaster
    position_m: [1800, 40]
    heading_rad: 3.1416
    speed_mps: 8
    control: autonomous
    task: {goal: [-1800, -20]}
  - name: charlie
    class: coaster
    position_m: [-1700, -920]
    heading_rad: 0.0
    speed_mps: 6
    control: course_keeping
  - name: delta
    class: yacht
    position_m: [900, -1400]
    heading_rad: 2.2
    speed_mps: 3
    control: course_keeping

run:
  duration_s: 500
  stop_when_goals_reached: true
  clock: lockstep
