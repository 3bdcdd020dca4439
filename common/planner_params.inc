// {key, default, min, max, unit, doc},  -- one line per planner tunable.
// Filled by the autonomy process's modules (issue: autonomy).
