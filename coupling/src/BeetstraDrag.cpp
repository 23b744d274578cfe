#include "coupling/BeetstraDrag.hpp"

#include <cassert>
#include <cmath>

namespace ligfoam::coupling {

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double ln10 = 2.30258509299404568402;
}

double beetstraDimensionlessDrag(double solidsFraction, double particleReynolds) {
    const double phi = solidsFraction;
    const double re = particleReynolds;
    assert(phi >= 0.0 && phi < 1.0 && "solids fraction outside [0, 1)");
    assert(re >= 0.0 && "negative Reynolds number");
    const double eps = 1.0 - phi;
    const double eps2 = eps * eps;
    const double viscous = 10.0 * phi / eps2 + eps2 * (1.0 + 1.5 * std::sqrt(phi));
    if (re == 0.0) {
        // Re * Re^-0.343 -> 0 and the denominator -> infinity: the inertial term vanishes.
        return viscous;
    }
    // One logarithm and two exponentials for the three powers: Re^-0.343 = exp(-0.343 ln Re),
    // 10^(3 phi) Re^(-(1 + 4 phi)/2) = exp(3 phi ln 10 - (1 + 4 phi)/2 ln Re). The same values to
    // a few ulps (|exponent| <~ 10 here); an overflow (Re < 1e-160) gives the Re -> 0 limit as before.
    const double logRe = std::log(re);
    const double numerator = 1.0 / eps + 3.0 * eps * phi + 8.4 * std::exp(-0.343 * logRe);
    const double denominator = 1.0 + std::exp(3.0 * ln10 * phi - 0.5 * (1.0 + 4.0 * phi) * logRe);
    return viscous + 0.413 * re / (24.0 * eps2) * numerator / denominator;
}

double beetstraPolydisperseDimensionlessDrag(double solidsFraction, double sauterReynolds, double diameterRatio) {
    const double phi = solidsFraction, y = diameterRatio;
    assert(y > 0.0 && "diameter ratio not positive");
    const double a = 1.0 - phi * (2.66 - phi * (9.096 - 11.338 * phi));
    const double stokesPart = 1.0 / (1.0 - phi);
    return stokesPart + (beetstraDimensionlessDrag(phi, sauterReynolds) - stokesPart) * (a * y + (1.0 - a) * y * y);
}

double superficialSlipReynolds(double voidFraction, double slipSpeed, double particleDiameter,
                               const GasProperties& gas) {
    return voidFraction * gas.density * std::abs(slipSpeed) * particleDiameter / gas.dynamicViscosity;
}

double beetstraParticleDragCoefficient(double solidsFraction, double slipSpeed,
                                       double particleDiameter, const GasProperties& gas) {
    const double eps = 1.0 - solidsFraction;
    const double re = superficialSlipReynolds(eps, slipSpeed, particleDiameter, gas);
    return 3.0 * pi * gas.dynamicViscosity * particleDiameter * eps
           * beetstraDimensionlessDrag(solidsFraction, re);
}

std::array<double, 3> beetstraDragForce(double solidsFraction, const std::array<double, 3>& gasVelocity,
                                        const std::array<double, 3>& particleVelocity,
                                        double particleDiameter, const GasProperties& gas) {
    const std::array<double, 3> slip{gasVelocity[0] - particleVelocity[0],
                                     gasVelocity[1] - particleVelocity[1],
                                     gasVelocity[2] - particleVelocity[2]};
    const double slipSpeed = std::sqrt(slip[0] * slip[0] + slip[1] * slip[1] + slip[2] * slip[2]);
    const double beta = beetstraParticleDragCoefficient(solidsFraction, slipSpeed, particleDiameter, gas);
    return {beta * slip[0], beta * slip[1], beta * slip[2]};
}

}  // namespace ligfoam::coupling
