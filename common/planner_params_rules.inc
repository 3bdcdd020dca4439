// {key, default, min, max, unit, doc},  one line per tunable of the rule
// modules and the situation framework ("situation.*", "rule06.*" ... "rule18.*").
