#pragma once
// The closed forms of the unit ball's wedge { y >= b, z >= c } and corner { x >= a, y >= b,
// z >= c } for non-negative offsets (a^2 + b^2 + c^2 < 1), derived in SphereBoxVolume.cpp. They
// are templates on the arctangent: the coupling core uses std::atan2, the calibration's kernels a
// faster first-quadrant arctangent (analysis/BallQuarters.hpp). Every arctangent here has
// non-negative arguments. Header-only so both inline them.
#include <algorithm>
#include <cmath>

namespace ligfoam::coupling::unit_ball_primitives {

inline constexpr double pi = 3.14159265358979323846;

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

}  // namespace ligfoam::coupling::unit_ball_primitives
