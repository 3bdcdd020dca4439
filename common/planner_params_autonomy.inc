// {key, default, min, max, unit, doc},  task planner and global planner.
{"task.arrival_radius_lengths", 0.25, 0.01, 10.0, "ship lengths",
 "a stopping goal is reached within this many own lengths (10 m for a 40 m coaster)"},
{"task.arrival_min_m", 3.0, 0.0, 1000.0, "m", "floor of the arrival radius, for small craft"},
{"task.stopped_speed_mps", 0.25, 0.01, 5.0, "m/s", "a ship slower than this through the water, or over the ground (through the water plus the drift of wind and current), counts as stopped at its goal"},
{"task.waypoint_radius_lengths", 2.0, 0.1, 50.0, "ship lengths",
 "a pass-through waypoint counts as passed within this many own lengths"},
