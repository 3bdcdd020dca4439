# The default scenario of the README's quick start: a stretch of coast with a
# headland, a bay with a small port, an island and a traffic separation area.
# Two autonomous coasters meet head-on (rule 14), a third autonomous coaster
# shuttles between the port and an anchorage behind the island, a
# course-keeping coaster follows the TSA's eastbound lane and a sailing yacht
# crosses from the south (rule 18: power-driven vessels keep out of her way).
name: default
description: >
  Coast, island and TSA with three autonomous coasters (head-on meeting and a
  shuttle service round a headland), TSA traffic and a crossing sailing yacht.

map:
  area: {length_m: 6000, width_m: 4000}
  land:
    # northern coast: a headland at x = -450 and a bay with a port at x = 1000
    - [[-3000, 2000], [-3000, 1400], [-2300, 1300], [-1500, 1450], [-900, 1350], [-650, 1050],
       [-450, 900], [-250, 1050], [0, 1350], [600, 1450], [750, 1750], [1250, 1750], [1400, 1450],
       [2200, 1400], [3000, 1300], [3000, 2000]]
    # island
    - [[-1800, 300], [-1500, 150], [-1200, 250], [-1150, 550], [-1450, 700], [-1750, 600]]
  navmesh: auto            # per vessel class, clearance beam/2 + clearance_margin_m

tsas:
  - name: south_tsa
    center_m: [500, -1200]
    angle_rad: 0.0          # the southern lane runs east, the northern one west
    length_m: 3000
    width_m: 600
    separation_width_m: 150

environment:
  wind: {direction_rad: -1.5708, speed_mps: 4}   # blowing towards the south
  current: {direction_rad: 0.0, speed_mps: 0.2}  # setting east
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
    clearance_margin_m: 30    # keeps 34 m from the coast
    # Rule 9 measures channel widths in the water, not on the polygons: the
    # generated mesh of this open map has thin fan triangles that the
    # thesis's polygon measure took for a narrow channel at echo's
    # anchorage (echo swung north and circled there).
    autonomy: {rule09.measure_water: 1}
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
    clearance_margin_m: 10

ships:
  - name: alpha
    class: coaster
    position_m: [-2700, -200]
    heading_rad: 0.0
    speed_mps: 8
    control: autonomous
    task: {goal: [2700, -100]}
  - name: bravo
    class: coaster
    position_m: [2700, -50]
    heading_rad: 3.1416
    speed_mps: 8
    control: autonomous
    task: {goal: [-2700, -300]}
  - name: echo
    class: coaster
    position_m: [1000, 1550]
    heading_rad: -1.5708
    speed_mps: 0
    control: autonomous
    task: {shuttle: [[1000, 1550], [-2300, 850]], dwell_s: 30}
  - name: charlie
    class: coaster
    position_m: [-2800, -1390]
    heading_rad: 0.0
    speed_mps: 6
    control: course_keeping
  - name: delta
    class: yacht
    position_m: [1200, -1500]
    heading_rad: 1.8
    speed_mps: 3
    control: course_keeping

run:
  duration_s: 900
  stop_when_goals_reached: false   # echo shuttles for the whole run
  clock: lockstep
