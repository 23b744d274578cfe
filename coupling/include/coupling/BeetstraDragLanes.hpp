#pragma once
// Branch-free lanes of the Beetstra drag for beetstraParticleDragCoefficients (one particle per
// lane): exp and log as fdlibm's polynomials (e_exp.c, e_log.c; error below 1 ulp) with their
// range reductions done on the bits, so a loop over them vectorises (libm's exp and log are calls).
// Every lane computes finite values for any finite input (the solver runs under floating-point
// traps): arguments are clamped, and the Re -> 0 limit is a select. A NaN input may raise the
// invalid-operation flag (the vector compares are ordered, signalling ones), which the scalar
// function would not: the solver checks the gas and particle fields for NaN before the drag.
#include <cmath>
#include <cstdint>
#include <cstring>

namespace ligfoam::coupling::beetstra_lanes {

#define LIGFOAM_BEETSTRA_LANE inline __attribute__((always_inline))

LIGFOAM_BEETSTRA_LANE std::uint64_t bitsOf(double x) {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

LIGFOAM_BEETSTRA_LANE double fromBits(std::uint64_t u) {
    double x;
    std::memcpy(&x, &u, sizeof x);
    return x;
}

inline constexpr double ln2Hi = 6.93147180369123816490e-01;   // 32 significant bits: k ln2Hi exact
inline constexpr double ln2Lo = 1.90821492927058770002e-10;

// e^x for |x| <= 708 (clamped there: no overflow, no subnormal result). x = k ln2 + r, |r| <= ln2/2,
// k = round(x / ln2) from the 1.5 2^52 shifter, whose low mantissa bits then hold k: the
// scale 2^k is built from them (k + 1023 in [1, 2045]).
LIGFOAM_BEETSTRA_LANE double expLane(double x) {
    constexpr double invLn2 = 1.44269504088896338700e+00;
    constexpr double shifter = 6755399441055744.0;   // 1.5 * 2^52
    constexpr double P1 = 1.66666666666666019037e-01, P2 = -2.77777777770155933842e-03,
                     P3 = 6.61375632143793436117e-05, P4 = -1.65339022054652515390e-06,
                     P5 = 4.13813679705723846039e-08;
    const double xc = x < -708.0 ? -708.0 : (x > 708.0 ? 708.0 : x);
    const double t = xc * invLn2 + shifter;
    const double k = t - shifter;
    const double hi = xc - k * ln2Hi;
    const double lo = k * ln2Lo;
    const double r = hi - lo;
    const double r2 = r * r;
    const double c = r - r2 * (P1 + r2 * (P2 + r2 * (P3 + r2 * (P4 + r2 * P5))));
    const double y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
    return y * fromBits((bitsOf(t) + 1023u) << 52);
}

// ln x for a positive normal x (the caller clamps). x = 2^k (1 + f), sqrt(2)/2 <= 1 + f < sqrt(2):
// the mantissa's high bits decide whether 1 + f is halved (fdlibm's 0x95f64 test), and k comes
// out of the exponent bits as an exact double (OR-ed into 2^52).
LIGFOAM_BEETSTRA_LANE double logLane(double x) {
    constexpr double Lg1 = 6.666666666666735130e-01, Lg2 = 3.999999999940941908e-01,
                     Lg3 = 2.857142874366239149e-01, Lg4 = 2.222219843214978396e-01,
                     Lg5 = 1.818357216161805012e-01, Lg6 = 1.531383769920937332e-01,
                     Lg7 = 1.479819860511658591e-01;
    constexpr std::uint64_t mantissa = 0x000fffffffffffffu;
    constexpr std::uint64_t unitExponent = 0x3ff0000000000000u;
    constexpr std::uint64_t hidden = 0x0010000000000000u;
    constexpr double twoTo52 = 4503599627370496.0;
    const std::uint64_t u = bitsOf(x);
    const std::uint64_t m = u & mantissa;
    const std::uint64_t halve = (m + 0x00095f6400000000u) & hidden;    // 1 + f would be >= sqrt(2)
    const double f = fromBits(m | (halve ^ unitExponent)) - 1.0;
    const std::uint64_t biasedK = (u >> 52) + (halve >> 52);             // k + 1023, in [1, 2047]
    const double k = (fromBits(0x4330000000000000u | biasedK) - twoTo52) - 1023.0;
    const double s = f / (2.0 + f);
    const double z = s * s, w = z * z;
    const double t1 = w * (Lg2 + w * (Lg4 + w * Lg6));
    const double t2 = z * (Lg1 + w * (Lg3 + w * (Lg5 + w * Lg7)));
    const double R = t2 + t1;
    const double hfsq = 0.5 * f * f;
    return k * ln2Hi - ((hfsq - (s * (hfsq + R) + k * ln2Lo)) - f);
}

// beta = 3 pi mu d eps F(phi, Re), Re = eps rho |u - v| d / mu: BeetstraDrag.cpp's
// beetstraParticleDragCoefficient, operation for operation, with these exp and log; Re below
// 1e-300 (0 included) takes the Re -> 0 limit, where the inertial term is below 1e-150 of the
// viscous one.
LIGFOAM_BEETSTRA_LANE double particleDragCoefficient(double phi, double slip, double d, double rho, double mu) {
    constexpr double pi = 3.14159265358979323846;
    constexpr double ln10 = 2.30258509299404568402;
    const double eps = 1.0 - phi;
    const double eps2 = eps * eps;
    const double viscous = 10.0 * phi / eps2 + eps2 * (1.0 + 1.5 * std::sqrt(phi));
    const double re = eps * rho * std::abs(slip) * d / mu;
    const bool inertialFlow = re > 1e-300;
    const double logRe = logLane(inertialFlow ? re : 1.0);
    const double numerator = 1.0 / eps + 3.0 * eps * phi + 8.4 * expLane(-0.343 * logRe);
    const double denominator = 1.0 + expLane(3.0 * ln10 * phi - 0.5 * (1.0 + 4.0 * phi) * logRe);
    const double inertial = 0.413 * re / (24.0 * eps2) * numerator / denominator;
    const double F = viscous + (inertialFlow ? inertial : 0.0);
    return 3.0 * pi * mu * d * eps * F;
}

#undef LIGFOAM_BEETSTRA_LANE

}  // namespace ligfoam::coupling::beetstra_lanes
