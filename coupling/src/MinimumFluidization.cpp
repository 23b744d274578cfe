#include "coupling/MinimumFluidization.hpp"

#include "coupling/SphereBoxVolume.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace ligfoam::coupling {

double bedDragGradient(const DragLaw& law, double solidsFraction, double superficialVelocity, double diameter,
                       const GasProperties& gas) {
    const double eps = 1.0 - solidsFraction;
    const double slip = superficialVelocity / eps;
    double beta = 0.0;
    law.particleDragCoefficients(&solidsFraction, &slip, &diameter, gas, &beta, 1);
    const double perVolume = solidsFraction / sphereVolume(0.5 * diameter);
    return perVolume * beta * superficialVelocity / (eps * eps);
}

double minimumFluidizationVelocity(const DragLaw& law, double solidsFraction, double diameter,
                                   double particleDensity, const GasProperties& gas, double gravity) {
    if (!(solidsFraction > 0.0 && solidsFraction < 1.0)) {
        throw std::invalid_argument(fmt::format("solids fraction {}: must be in (0, 1)", solidsFraction));
    }
    if (!(diameter > 0.0)) throw std::invalid_argument(fmt::format("diameter {} m: must be > 0", diameter));
    if (!(particleDensity > gas.density)) {
        throw std::invalid_argument(fmt::format("particle density {} kg/m^3: must exceed the gas's {}",
                                                particleDensity, gas.density));
    }
    const double weight = solidsFraction * (particleDensity - gas.density) * gravity;
    const auto short_ = [&](double u) { return bedDragGradient(law, solidsFraction, u, diameter, gas) < weight; };
    double lo = 0.0, hi = 1.0;
    while (short_(hi)) hi *= 2.0;
    while (hi - lo > 1e-9 * hi) {
        const double mid = 0.5 * (lo + hi);
        (short_(mid) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace ligfoam::coupling
