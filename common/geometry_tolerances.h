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

// A parameter along a segment within this of [0, 1] is on the segment, its
// ends included, so a crossing exactly at a vertex is not missed [-].
inline constexpr double kSegmentParam = 1e-9;
// Two points (waypoints, polyline or coast vertices) closer than this are
// one [m]. 1 um: far below any ship, far above the rounding at 100 km.
inline constexpr double kPoint_m = 1e-6;
// A point within this fraction of a rectangle's size from its edge is on
// the edge (clipping a coast to the sea rectangle) [-].
inline constexpr double kEdgeRelative = 1e-6;
// A polygon with |area| below this has no area centroid; the mean of its
// vertices stands in [m^2].
inline constexpr double kCentroidArea_m2 = 1e-12;
// Two times closer than this are the same [s] (1 ns): times of a log, a
// scenario or a tick count, compared after sums of steps that round.
inline constexpr double kSimTime_s = 1e-9;
// Two ratios (or lengths relative to each other) within this are a tie [-].
inline constexpr double kRelativeTie = 1e-9;
// A velocity difference with a squared norm below this is none: two ships
// on the same velocity have no closest approach [m^2/s^2].
inline constexpr double kVelocitySq_m2ps2 = 1e-12;

// Slack of a time taken from a utime [s]: utimes round tick * dt to the
// microsecond, so a time 1 us short of a multiple still reaches it.
inline constexpr double kUtimeRounding_s = 1e-6;

}  // namespace helmsman::tol
