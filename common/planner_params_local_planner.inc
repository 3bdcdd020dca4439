// {key, default, min, max, unit, doc},  one line per tunable of the general
// local-planner modules and the combiners ("route_bounds.*", "target.*",
// "combiner.*", "potential_field.*", ...).
