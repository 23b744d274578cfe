#include "analysis/BallQuarters.hpp"

#include <cmath>

#include "coupling/UnitBallPrimitives.hpp"

// The closed forms are coupling/UnitBallPrimitives.hpp's (derivation in SphereBoxVolume.cpp), with
// this header's first-quadrant arctangent in place of std::atan2. For the cut line at
// offset a >= 0 of the disc at height z, with k^2 = 1 - a^2 and s = sqrt(k^2 - z^2),
//   G_a(z) = P g - a/3 [ (k^2/2 - 2) asin(z/k) - z s/2 ] - 2/3 atan2(a z, s),  g = atan2(a, s)
//   H_a(z) = 1/2 [ z s + k^2 asin(z/k) ],   P(z) = z - z^3/3,
//   corner = [ pi/4 P - G_a/2 - G_b/2 - a H_a/2 - b H_b/2 + a b z ]_c^zm,  zm = sqrt(1 - a^2 - b^2)
//   wedge(b, c) = 2 corner(0, b, c).
// Every arctangent there has non-negative arguments, which is what atan2FirstQuadrant serves.

namespace ligfoam::analysis::ball_quarters {

using coupling::unit_ball_primitives::firstQuadrantAtan2;

double wedge(double a, double b) {
    return coupling::unit_ball_primitives::wedgePositive(a, b, firstQuadrantAtan2);
}

double corner(double a, double b, double c) {
    return coupling::unit_ball_primitives::cornerPositive(a, b, c, firstQuadrantAtan2);
}

}  // namespace ligfoam::analysis::ball_quarters
