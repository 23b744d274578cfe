#include "analysis/BallQuarters.hpp"

#include <cmath>

// The closed forms are coupling/SphereBoxVolume.cpp's (derivation there): for the cut line at
// offset a >= 0 of the disc at height z, with k^2 = 1 - a^2 and s = sqrt(k^2 - z^2),
//   G_a(z) = P g - a/3 [ (k^2/2 - 2) asin(z/k) - z s/2 ] - 2/3 atan2(a z, s),  g = atan2(a, s)
//   H_a(z) = 1/2 [ z s + k^2 asin(z/k) ],   P(z) = z - z^3/3,
//   corner = [ pi/4 P - G_a/2 - G_b/2 - a H_a/2 - b H_b/2 + a b z ]_c^zm,  zm = sqrt(1 - a^2 - b^2)
//   wedge(b, c) = 2 corner(0, b, c).
// Every arctangent there has non-negative arguments, which is what atan2FirstQuadrant serves.

namespace ligfoam::analysis::ball_quarters {

namespace {

double cubicP(double z) { return z - z * z * z / 3.0; }

struct DiscCutTerms {
    double G;   // int (1 - z^2) g dz
    double H;   // int s dz
};

DiscCutTerms discCutTerms(double a, double z) {
    const double k2 = 1.0 - a * a;
    const double s = std::sqrt(std::max(0.0, k2 - z * z));
    const double asinZOverK = atan2FirstQuadrant(z, s);
    const double g = atan2FirstQuadrant(a, s);
    return DiscCutTerms{cubicP(z) * g - (a / 3.0) * ((0.5 * k2 - 2.0) * asinZOverK - 0.5 * z * s)
                            - (2.0 / 3.0) * atan2FirstQuadrant(a * z, s),
                        0.5 * (z * s + k2 * asinZOverK)};
}

double cornerPrimitive(double a, double b, double z) {
    const DiscCutTerms ta = discCutTerms(a, z);
    const DiscCutTerms tb = discCutTerms(b, z);
    return 0.25 * pi * cubicP(z) - 0.5 * (ta.G + tb.G) - 0.5 * (a * ta.H + b * tb.H) + a * b * z;
}

double wedgePrimitive(double b, double z) {
    const DiscCutTerms tb = discCutTerms(b, z);
    return 0.25 * pi * cubicP(z) - 0.5 * tb.G - 0.5 * b * tb.H;
}

// wedgePrimitive at the top z = sqrt(1 - b^2), where s = 0 and the arctangents are pi/2 (b > 0)
// or 0 (b = 0).
double wedgePrimitiveTop(double b) {
    const double k2 = 1.0 - b * b;
    const double k = std::sqrt(k2);
    const double halfPi = 0.5 * pi;
    const double G = b > 0.0 ? cubicP(k) * halfPi - (b / 3.0) * (0.5 * k2 - 2.0) * halfPi - (2.0 / 3.0) * halfPi : 0.0;
    const double H = 0.5 * k2 * halfPi;
    return 0.25 * pi * cubicP(k) - 0.5 * G - 0.5 * b * H;
}

}  // namespace

double wedge(double a, double b) {
    if (a * a + b * b >= 1.0) return 0.0;
    return std::max(0.0, 2.0 * (wedgePrimitiveTop(a) - wedgePrimitive(a, b)));
}

double corner(double a, double b, double c) {
    const double r2 = a * a + b * b;
    if (r2 + c * c >= 1.0) return 0.0;
    const double zm = std::sqrt(1.0 - r2);
    return std::max(0.0, cornerPrimitive(a, b, zm) - cornerPrimitive(a, b, c));
}

}  // namespace ligfoam::analysis::ball_quarters
