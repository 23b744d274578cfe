#pragma once
// The calibration's exact alpha_s kernel: a unit ball split by at most one plane per axis.
//
// A sphere narrower than a calibration cell straddles at most one cell face in x and one in y,
// so it lies in at most 2 x 2 x-y cells; across z only the planes 0, D, Z - D and Z bound the
// column and wall regions. With the plane distances from the centre a, b, c >= 0 (in radii),
// every piece of the ball is a sum of the three "beyond" volumes
//   cap(a)          = { x >= a }
//   wedge(a, b)     = { x >= a, y >= b }
//   corner(a, b, c) = { x >= a, y >= b, z >= c }
// by inclusion-exclusion, so the four x-y quarters of the ball (or of its part beyond a z plane)
// cost one cap each, plus one wedge (plus one corner) when both faces are cut, instead of the
// eight signed orthant values per box of coupling::sphereBoxVolume. A distance >= 1 is a plane
// that misses the ball: its far side is empty and every volume beyond it is 0.
//
// The closed forms are those of coupling/SphereBoxVolume.cpp (for non-negative offsets, where
// no sign recursion is needed) with an inline, branch-free first-quadrant arctangent in place of
// libm's atan2 (below 4e-16 relative error instead of 1e-16; a wedge costs about 40 ns instead of
// 48). The unit tests check every function against coupling::unit_ball and sphereBoxVolume.
#include <algorithm>

#include "coupling/UnitBallPrimitives.hpp"

namespace ligfoam::analysis::ball_quarters {

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double ballVolume = 4.0 * pi / 3.0;

// atan2(y, x) for y, x >= 0, relative error below 4e-16: the one copy in
// coupling/UnitBallPrimitives.hpp (the coupling core's fast path uses it too).
using coupling::unit_ball_primitives::atan2FirstQuadrant;

// { x >= a } for a in [0, 1] (0 at a = 1).
inline double cap(double a) {
    const double t = 1.0 - a;
    return pi / 3.0 * t * t * (2.0 + a);
}
// { x >= a, y >= b } and { x >= a, y >= b, z >= c } for non-negative distances (any >= 1 gives 0).
double wedge(double a, double b);
double corner(double a, double b, double c);

// Four pieces of a solid split at an x face and a y face: first index the x side, second the y
// side; near = the side of the face that holds the ball's centre, far = the other. When an axis
// has no cut (distance 1) its far pieces are 0.
struct Quarters {
    double nearNear = 0.0, farNear = 0.0, nearFar = 0.0, farFar = 0.0;
};

// The whole unit ball's quarters (they sum to ballVolume).
inline Quarters wholeQuarters(double a, double b, bool bothCut) {
    const double ka = cap(a), kb = cap(b);
    const double w = bothCut ? wedge(a, b) : 0.0;
    return Quarters{ballVolume - ka - kb + w, ka - w, kb - w, w};
}

// The quarters of the part of the unit ball beyond a z plane at distance c in [0, 1).
inline Quarters beyondQuarters(double a, double b, double c, bool cutX, bool cutY) {
    const double kc = cap(c);
    const double wac = cutX ? wedge(a, c) : 0.0;
    const double wbc = cutY ? wedge(b, c) : 0.0;
    const double q = cutX && cutY ? corner(a, b, c) : 0.0;
    return Quarters{kc - wac - wbc + q, wac - q, wbc - q, q};
}

// Elementwise helpers of the region arithmetic (the regions are sums and differences of pieces).
inline Quarters operator-(const Quarters& p, const Quarters& q) {
    return Quarters{p.nearNear - q.nearNear, p.farNear - q.farNear, p.nearFar - q.nearFar, p.farFar - q.farFar};
}
inline Quarters operator*(const Quarters& p, double s) {
    return Quarters{p.nearNear * s, p.farNear * s, p.nearFar * s, p.farFar * s};
}

}  // namespace ligfoam::analysis::ball_quarters
