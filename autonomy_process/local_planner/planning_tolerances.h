// Named tolerances of the local planner (combiners, manoeuvre planning, rule
// modules), in SI units. Floors keep a division finite for a ship class that
// gives 0 (a ship that cannot turn or brake); ties make the choice between two
// equally good plans deterministic.
#pragma once

namespace helmsman::tol {

// Two plan costs closer than this are a tie: keep the first found [-].
inline constexpr double kCostTie = 1e-9;
// Two speeds closer than this are the same [m/s] (1 um/s).
inline constexpr double kSpeed_mps = 1e-6;
// Two times closer than this are the same [s].
inline constexpr double kTime_s = 1e-9;
// Floor of a turn rate used as a divisor [rad/s].
inline constexpr double kRateFloor_radps = 1e-9;
// Floor of an acceleration used as a divisor [m/s^2].
inline constexpr double kAccelFloor_mps2 = 1e-9;
// Floor of a speed used as a divisor or a length unit [m/s].
inline constexpr double kSpeedFloor_mps = 1e-3;
// Floor of an integration step [s].
inline constexpr double kStepFloor_s = 1e-3;
// A force (field gradient) with a squared norm below this is none [1/m^2].
inline constexpr double kForceSq = 1e-12;

// Floor of the alteration step of the rule-8 manoeuvre search [rad]: the
// candidate loop always advances.
inline constexpr double kAlterationStepFloor_rad = 1e-3;
// Floor of a distance used as a divisor, and the length below which a
// direction is undefined, in manoeuvre planning [m] (1 um).
inline constexpr double kDistanceFloor_m = 1e-6;
// A predicted heading within this of its course is steady on it [rad].
inline constexpr double kHeadingSettled_rad = 1e-6;
// The cross product of a unit direction and a velocity below this: the
// track and the motion are parallel (they never cross) [m/s].
inline constexpr double kParallelRate_mps = 1e-9;
// A component of a unit vector below this is none (a push neither to port
// nor to starboard) [-].
inline constexpr double kUnitComponent = 1e-6;

// A speed or velocity norm (own, drift, wind) below this is none: no
// direction can be taken from it [m/s].
inline constexpr double kSpeedZero_mps = 1e-9;
// Floor of the turn rate in the approach distance of a traffic separation
// scheme, coarser than kRateFloor_radps: a ship that cannot turn gets a
// finite, very long approach [rad/s].
inline constexpr double kApproachRateFloor_radps = 1e-6;
// Segment forces summing to less than this fraction of the source strength
// cancel: the probe has no direction (midway in a channel) [-].
inline constexpr double kForceCancel = 1e-12;
// A direction component of a segment below this is parallel to that axis
// of a rectangle (slab clipping) [m].
inline constexpr double kSlab_m = 1e-12;
// Two goals closer than this are the same goal (a route stays valid) [m].
inline constexpr double kGoalSame_m = 1e-3;
// A turn simulated step by step has reached its course within this [rad].
inline constexpr double kTurnDone_rad = 1e-3;
// The sine of an alteration below this is no alteration: it cannot open a
// passing distance sideways [-].
inline constexpr double kSineFloor = 1e-6;
// Relative stretch of a time before it is cut into periods, so that
// t = k * period stays in period k despite rounding (0.1 * 10) [-].
inline constexpr double kPeriodStretch = 1e-12;

// A dot product of two unit vectors (a heading and a line's normal) below
// this in size picks no side of the line [-].
inline constexpr double kSideOf = 1e-6;

// Two plan steps whose end speeds differ by less than this are the same
// step (a saturated branch repeats another) [m/s]. Finer than kSpeed_mps:
// the steps come out of the same arithmetic, only rounding separates them.
inline constexpr double kStepSpeed_mps = 1e-9;
// A normalised field penetration that falls by less than this has not
// fallen (the escape rule needs real progress out of a source) [-].
inline constexpr double kPenetration = 1e-9;
// Floors of the full-rate turn [rad] and speed change [m/s] of one plan
// step, used as divisors to normalise a step's deviation.
inline constexpr double kTurnStepFloor_rad = 1e-12;
inline constexpr double kSpeedStepFloor_mps = 1e-12;
// Smallest dedup bin of the search tree's heading [rad]; its speed bin
// uses kSpeed_mps.
inline constexpr double kHeadingBin_rad = 1e-6;

// A field force (sum or strongest repulsion) with a norm below this is
// none: no direction to turn away along [-].
inline constexpr double kForce = 1e-9;
// A squared relative speed below this is none: no closest approach [m^2/s^2].
inline constexpr double kSpeedSq_m2ps2 = 1e-12;
// A rate of change of an offset below this never closes it [m/s].
inline constexpr double kClosingSpeed_mps = 1e-9;

// Two plan steps whose heading changes differ by less than this turn the
// same (the alg. 8 correction or backtracking changed nothing) [rad].
inline constexpr double kStepTurn_rad = 1e-6;

}  // namespace helmsman::tol
