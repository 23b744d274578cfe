#include "analysis/JohnsonJackson.hpp"

#include <algorithm>
#include <cmath>

namespace ligfoam::analysis {

namespace {
constexpr double pi = 3.14159265358979323846;
}

double sinclairJacksonRadialDistribution(double solidsFraction, const KineticTheoryClosures& k) {
    return 1.0 / (1.0 - std::cbrt(std::min(solidsFraction, k.alphaMinFriction) / k.alphaMax));
}

double carnahanStarlingRadialDistribution(double a) {
    return 1.0 / (1.0 - a) + 3.0 * a / (2.0 * (1.0 - a) * (1.0 - a)) + a * a / (2.0 * std::pow(1.0 - a, 3));
}

double johnsonJacksonNormalizedSlip(double solidsFraction, double specularity, double bedThickness,
                                    const KineticTheoryClosures& k) {
    const double a = solidsFraction;
    const double e = k.restitution;
    const double g0 = k.radial == RadialModel::CarnahanStarling ? carnahanStarlingRadialDistribution(a)
                                                                : sinclairJacksonRadialDistribution(a, k);
    const double sqrtPi = std::sqrt(pi);
    // nu / (d_p sqrt(Theta))
    const double viscosity =
        k.viscosity == ViscosityModel::Syamlal
            ? 0.8 * a * a * g0 * (1.0 + e) / sqrtPi + sqrtPi * g0 * (1.0 + e) * (3.0 * e - 1.0) * a * a / (15.0 * (3.0 - e))
                  + sqrtPi * a / (6.0 * (3.0 - e))
            : 0.8 * a * a * g0 * (1.0 + e) / sqrtPi + sqrtPi * g0 * (1.0 + e) * a * a / 15.0
                             + sqrtPi * a / 6.0 + 10.0 / 96.0 * sqrtPi / ((1.0 + e) * g0);
    const double c = pi * a * g0 * specularity * std::sqrt(3.0)
                     / (6.0 * viscosity * k.particleDiameter * k.alphaMax);   // [1/m]
    return c * bedThickness;
}

}  // namespace ligfoam::analysis
