#pragma once
// Exact volume of the intersection of a sphere with an axis-aligned box (closed form, no
// quadrature, no sampling). Used by the void fraction (particle volume shared over the cells it
// overlaps) and by the wall calibration (alpha_s of 3.3 mm slab cells).
//
// Method. With the sphere centre at the origin and lengths in units of the radius R, let
//   F(u, v, w) = volume of { |p| <= 1, x <= u, y <= v, z <= w }      (an "orthant" of the ball)
// (u, v or w = +infinity drops that constraint). The box [x0,x1] x [y0,y1] x [z0,z1] is then the
// inclusion-exclusion sum  sum_{i,j,k in {0,1}} (-1)^(i+j+k+1) F(x_i, y_j, z_k)  (times R^3).
// Because neighbouring boxes share corner values, the volumes of any tiling of space by boxes
// telescope to the sphere volume: sum over the tiling = 4/3 pi R^3 up to summation round-off.
// F reduces by the ball's symmetry to three closed forms for non-negative offsets a, b, c:
//   cap(c)          = { z >= c }                     = pi (1 - c)^2 (2 + c) / 3
//   wedge(b, c)     = { y >= b, z >= c }
//   corner(a, b, c) = { x >= a, y >= b, z >= c }
// each the integral over z of the exact area of a disc cut by one or two lines, integrated in
// closed form (arctangents and square roots; derivation in SphereBoxVolume.cpp).
// Round-off: absolute error a few 1e-16 R^3 for any box; relative error of a box volume grows
// only for boxes much smaller than R^3 that the sphere surface cuts.
#include <array>

#include "coupling/UnitBallPrimitives.hpp"

namespace ligfoam::coupling {

using Point3 = std::array<double, 3>;

// Axis-aligned box [lower, upper] (lower <= upper componentwise) [m].
struct AxisAlignedBox {
    Point3 lower;
    Point3 upper;
};

// radius > 0 everywhere (asserted).
// 4/3 pi R^3 [m^3]; inline: the exchange's loops call it once per particle.
inline double sphereVolume(double radius) { return unit_ball_primitives::unitBallVolume * radius * radius * radius; }

// Volume [m^3] of { |p - centre| <= radius, p <= corner componentwise }. A corner component of
// +infinity (or anything >= centre + radius) drops that constraint; -infinity gives 0.
double sphereOrthantVolume(const Point3& centre, double radius, const Point3& corner);

// Volume [m^3] of the intersection of the sphere with the box. Empty or inverted boxes give 0.
double sphereBoxVolume(const Point3& centre, double radius, const AxisAlignedBox& box);

// The volumes of the sphere's intersections with every box of a rectilinear block, in one call.
// Along axis a the block has boxes[a] >= 1 boxes between boxes[a] + 1 increasing plane
// coordinates planes[a][0 .. boxes[a]]; box (i, j, k) is [planes[0][i], planes[0][i + 1]] x
// [planes[1][j], planes[1][j + 1]] x [planes[2][k], planes[2][k + 1]] and its volume goes to
// volumes[i + boxes[0] (j + boxes[1] k)].
// Each volume is bit for bit sphereBoxVolume of its box (the same terms summed in the same order);
// what differs is the cost: the orthant values F at the block's grid points, which up to eight
// neighbouring boxes share, are evaluated once each. A sphere cutting one grid vertex of a
// 2 x 2 x 2 block needs one corner and six wedge closed forms instead of eight corners and
// thirty-six wedges. Blocks of more than sphereBlockMaxBoxes boxes along an axis are evaluated box
// by box (same results).
constexpr int sphereBlockMaxBoxes = 4;
void sphereBlockVolumes(const Point3& centre, double radius, const double* const planes[3], const int boxes[3],
                        double* volumes);

// The fast case of sphereBlockVolumes: a block of at most 2 boxes per axis in which at most one
// plane per axis cuts the sphere (a sphere narrower than the cells: one cell face, or a domain
// wall, per axis). The sphere's pieces on either side of the (up to three) cut planes are sums of
// one cap per cut, one wedge per pair of cuts and one corner if all three cut, all at
// non-negative offsets (no sign recursion), instead of the eight signed orthant values per box.
// Returns false, leaving `volumes` untouched, for any other block. Each volume agrees with
// sphereBoxVolume of its box to a few 1e-16 of the sphere volume (not bit for bit: other sums).
bool sphereSplitVolumes(const Point3& centre, double radius, const double* const planes[3], const int boxes[3],
                        double* volumes);

// The same in units of the radius, for a unit ball at the origin: the building blocks above,
// exposed for tests and for kernels that share corner values between neighbouring boxes.
namespace unit_ball {
double capVolume(double c);                          // { z >= c }, c in [-1, 1]
double wedgeVolume(double b, double c);              // { y >= b, z >= c }, any signs
double cornerVolume(double a, double b, double c);   // { x >= a, y >= b, z >= c }, any signs
}  // namespace unit_ball

}  // namespace ligfoam::coupling
