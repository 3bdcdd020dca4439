// Named tolerances of plane geometry, in SI units. A bare 1e-9 in code says
// nothing about what it compares; these say the unit and why the size is
// safe. Scale: the smallest ship is ~10 m, the largest sea ~100 km; doubles
// carry ~1e-16 relative, i.e. ~1e-11 m at 100 km.
#pragma once

namespace helmsman::tol {

// A length below this is zero: a direction cannot be taken from a shorter
// vector. 1 nm, far below any ship or drawing scale, far above rounding.
inline constexpr double kLength_m = 1e-9;
// The same for a squared length or a dot product of two lengths [m^2].
inline constexpr double kLengthSq_m2 = 1e-12;
// An area below this is zero (degenerate polygon or triangle) [m^2].
inline constexpr double kArea_m2 = 1e-9;
// A cross product of two unit vectors below this is parallel [-].
inline constexpr double kParallel = 1e-12;
// Two angles closer than this are equal [rad].
inline constexpr double kAngle_rad = 1e-9;
// A count of pieces ceil(x / step) treats x within this relative distance of
// a whole number as that number, so rounding does not add a piece [-].
inline constexpr double kCeilSlack = 1e-9;

}  // namespace helmsman::tol
