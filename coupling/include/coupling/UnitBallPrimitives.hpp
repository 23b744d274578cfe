#pragma once
// The closed forms of the unit ball's wedge { y >= b, z >= c } and corner { x >= a, y >= b,
// z >= c } for non-negative offsets (a^2 + b^2 + c^2 < 1), derived in SphereBoxVolume.cpp. They
// are templates on the arctangent: the coupling core's reference paths (sphereBoxVolume and the
// block kernel) use std::atan2; its per-CFD-step fast path for spheres narrower than the cells
// and the calibration's kernels use atan2FirstQuadrant below. Every arctangent here has
// non-negative arguments. Header-only so all of them inline them.
#include <algorithm>
#include <cmath>

namespace ligfoam::coupling::unit_ball_primitives {

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double unitBallVolume = 4.0 * pi / 3.0;

// atan2(y, x) for y, x >= 0 (0 when both are 0), relative error below 4e-16 (unit test against
// long-double atan2, tests/unit/analysis/BallQuartersTest.cpp). Branch-free selects: the
// arguments fall on either side of the reductions at random, and a mispredicted branch costs as
// much as the polynomial (a wedge costs about 40 ns with it instead of 48 with libm's atan2).
// Reductions: t = min/max in [0, 1] (atan2 = pi/2 - atan(t) when y > x), then t > tan(pi/8) is
// moved to |t'| <= tan(pi/8) by atan(t) = pi/4 + atan((t - 1)/(t + 1)), written as one division
// of the operands. On |t'| < 7/16 the odd polynomial is fdlibm's (s_atan.c, error < 1 ulp).
//
// `quotient(num, den)` is the one step callers do differently: den = 0 only when x = y = 0, where
// num = 0 and the result is 0 whatever the quotient returns that is 0. The scalar function
// branches; the vectorised lanes (UnitBallBatch.cpp) must not divide 0 / 0 in any lane (FE_INVALID
// traps under OpenFOAM's FOAM_SIGFPE) and add 1 to a zero divisor instead.
template <class Quotient>
[[gnu::always_inline]] inline double atan2FirstQuadrantWith(double y, double x, Quotient quotient) {
    constexpr double aT[11] = {3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
                               -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
                               6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
                               -3.65315727442169155270e-02, 1.62858201153657823623e-02};
    constexpr double tanEighthPi = 0.41421356237309504880;
    // f* are 0 or 1: each product below is exact, so the sums equal the selected operand.
    const double fSwap = static_cast<double>(y > x);
    const double lo = std::min(x, y), hi = std::max(x, y);
    const double fMid = static_cast<double>(lo > tanEighthPi * hi);
    const double num = lo - fMid * hi;
    const double den = hi + fMid * lo;
    const double t = quotient(num, den);
    const double z = t * t, w = z * z;
    // even and odd coefficients as two independent chains (fdlibm's split)
    const double s1 = z * (aT[0] + w * (aT[2] + w * (aT[4] + w * (aT[6] + w * (aT[8] + w * aT[10])))));
    const double s2 = w * (aT[1] + w * (aT[3] + w * (aT[5] + w * (aT[7] + w * aT[9]))));
    const double angle = fMid * (0.25 * pi) + (t - t * (s1 + s2));
    return fSwap * (0.5 * pi) + (1.0 - 2.0 * fSwap) * angle;
}

inline double atan2FirstQuadrant(double y, double x) {
    return atan2FirstQuadrantWith(y, x, [](double num, double den) { return den > 0.0 ? num / den : 0.0; });
}

// The arctangents as types of their own (not function pointers), so the compiler inlines them
// into the primitives below.
inline constexpr auto stdAtan2 = [](double y, double x) { return std::atan2(y, x); };
inline constexpr auto firstQuadrantAtan2 = [](double y, double x) { return atan2FirstQuadrant(y, x); };

inline double cubicP(double z) { return z - z * z * z / 3.0; }

struct DiscCutTerms {
    double g;   // atan2(a, s)
    double G;   // int (1 - z^2) g dz
    double H;   // int s dz
};

// Primitives in z for the cut line at offset a >= 0 (k^2 = 1 - a^2, s = sqrt(k^2 - z^2)).
template <class Atan2>
DiscCutTerms discCutTerms(double a, double z, Atan2 atan2) {
    const double k2 = 1.0 - a * a;
    const double s = std::sqrt(std::max(0.0, k2 - z * z));
    const double asinZOverK = atan2(z, s);  // asin(z/k), accurate where s -> 0
    const double g = atan2(a, s);
    DiscCutTerms t{};
    t.g = g;
    t.G = cubicP(z) * g - (a / 3.0) * ((0.5 * k2 - 2.0) * asinZOverK - 0.5 * z * s)
          - (2.0 / 3.0) * atan2(a * z, s);
    t.H = 0.5 * (z * s + k2 * asinZOverK);
    return t;
}

template <class Atan2>
double cornerPrimitive(double a, double b, double z, Atan2 atan2) {
    const DiscCutTerms ta = discCutTerms(a, z, atan2);
    const DiscCutTerms tb = discCutTerms(b, z, atan2);
    return 0.25 * pi * cubicP(z) - 0.5 * (ta.G + tb.G) - 0.5 * (a * ta.H + b * tb.H) + a * b * z;
}

template <class Atan2>
double wedgePrimitive(double b, double z, Atan2 atan2) {
    const DiscCutTerms tb = discCutTerms(b, z, atan2);
    return 0.25 * pi * cubicP(z) - 0.5 * tb.G - 0.5 * b * tb.H;
}

// wedgePrimitive(b, z) at the top z = k = sqrt(1 - b^2), where s = 0 and the arctangents are
// pi/2 (b > 0) or 0 (b = 0): no transcendental function needed.
inline double wedgePrimitiveTop(double b) {
    const double k2 = 1.0 - b * b;
    const double k = std::sqrt(k2);
    const double halfPi = 0.5 * pi;
    const double G = b > 0.0 ? cubicP(k) * halfPi - (b / 3.0) * (0.5 * k2 - 2.0) * halfPi - (2.0 / 3.0) * halfPi : 0.0;
    const double H = 0.5 * k2 * halfPi;
    return 0.25 * pi * cubicP(k) - 0.5 * G - 0.5 * b * H;
}

// Volume of { x >= a, y >= b, z >= c }, a, b, c >= 0.
template <class Atan2>
double cornerPositive(double a, double b, double c, Atan2 atan2) {
    const double r2 = a * a + b * b;
    if (r2 + c * c >= 1.0) return 0.0;
    const double zm = std::sqrt(1.0 - r2);
    return std::max(0.0, cornerPrimitive(a, b, zm, atan2) - cornerPrimitive(a, b, c, atan2));
}

// Volume of { y >= b, z >= c }, b, c >= 0.
template <class Atan2>
double wedgePositive(double b, double c, Atan2 atan2) {
    if (b * b + c * c >= 1.0) return 0.0;
    return std::max(0.0, 2.0 * (wedgePrimitiveTop(b) - wedgePrimitive(b, c, atan2)));
}

// { z >= c } for c in [0, 1] (0 at c = 1).
inline double capPositive(double c) {
    const double u = 1.0 - c;
    return pi / 3.0 * u * u * (2.0 + c);
}

// The unit ball cut by at most one plane per axis, at distances d[a] in [0, 1] from the centre
// (1: no cut): the eight pieces piece[fx + 2 fy + 4 fz], f = 1 on the far side of that axis'
// plane, by inclusion-exclusion from one cap per cut, one wedge per pair of cuts and one corner
// if all three cut (the volumes beyond the cuts; no sign recursion). They sum to the ball's
// volume up to round-off.
// The eight pieces piece[fx + 2 fy + 4 fz] from the volumes beyond the cuts: one cap per axis, one
// wedge per pair of axes (01, 02, 12) and the corner, by inclusion-exclusion (0 for what is not
// cut). Shared by splitPieces and the exchange weights' vectorised blocks (NarrowSphereBlock.cpp),
// which must round alike.
[[gnu::always_inline]] inline void piecesFromCuts(double cap0, double cap1, double cap2, double w01, double w02,
                                                 double w12, double k012, double piece[8]) {
    piece[7] = k012;
    piece[3] = w01 - k012;
    piece[5] = w02 - k012;
    piece[6] = w12 - k012;
    piece[1] = cap0 - w01 - w02 + k012;
    piece[2] = cap1 - w01 - w12 + k012;
    piece[4] = cap2 - w02 - w12 + k012;
    piece[0] = unitBallVolume - cap0 - cap1 - cap2 + w01 + w02 + w12 - k012;
}

template <class Atan2>
void splitPieces(const double d[3], double piece[8], Atan2 atan2) {
    const bool cut[3] = {d[0] < 1.0, d[1] < 1.0, d[2] < 1.0};
    // capPositive(1) = 0 exactly: no branch (a third of the axes are cut, at random)
    const double cap0 = capPositive(d[0]), cap1 = capPositive(d[1]), cap2 = capPositive(d[2]);
    const double w01 = cut[0] && cut[1] ? wedgePositive(d[0], d[1], atan2) : 0.0;
    const double w02 = cut[0] && cut[2] ? wedgePositive(d[0], d[2], atan2) : 0.0;
    const double w12 = cut[1] && cut[2] ? wedgePositive(d[1], d[2], atan2) : 0.0;
    const double k012 = cut[0] && cut[1] && cut[2] ? cornerPositive(d[0], d[1], d[2], atan2) : 0.0;
    piecesFromCuts(cap0, cap1, cap2, w01, w02, w12, k012, piece);
}

}  // namespace ligfoam::coupling::unit_ball_primitives
