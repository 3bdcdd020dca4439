# Integration test: two course-keeping ships on reciprocal courses collide
# bow to bow; dynamics stop on collision.
name: collision
map:
  area: {length_m: 2000, width_m: 1000}
  land:
    - [[400, -100], [600, -100], [600, 100], [400, 100]]
  navmesh:
    - [[-1000, -500], [400, -500], [400, -100], [400, 100], [400, 500], [-1000, 500]]
    - [[400, -500], [600, -500], [600, -100], [400, -100]]
    - [[400, 100], [600, 100], [600, 500], [400, 500]]
    - [[600, -500], [1000, -500], [1000, 500], [600, 500], [600, 100], [600, -100]]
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
ships:
  - {name: west, class: coaster, position_m: [-300, 200], heading_rad: 0, speed_mps: 5, control: course_keeping}
  - {name: east, class: coaster, position_m: [300, 200], heading_rad: 3.141592653589793, speed_mps: 5, control: course_keeping}
  - {name: grounder, class: coaster, position_m: [200, 0], heading_rad: 0, speed_mps: 5, control: course_keeping}
run:
  duration_s: 80
