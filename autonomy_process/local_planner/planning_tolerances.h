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

}  // namespace helmsman::tol
