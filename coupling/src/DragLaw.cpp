#include "coupling/DragLaw.hpp"

#include <cmath>
#include <stdexcept>

namespace ligfoam::coupling {

namespace {
constexpr double pi = 3.14159265358979323846;
}

void BeetstraDragLaw::particleDragCoefficients(const double* solidsFraction, const double* slipSpeed,
                                               const double* particleDiameter, const GasProperties& gas, double* beta,
                                               std::size_t n) const {
    beetstraParticleDragCoefficients(solidsFraction, slipSpeed, particleDiameter, gas, beta, n);
}

void GidaspowDragLaw::particleDragCoefficients(const double* solidsFraction, const double* slipSpeed,
                                               const double* particleDiameter, const GasProperties& gas, double* beta,
                                               std::size_t n) const {
    const double mu = gas.dynamicViscosity, rho = gas.density;
    for (std::size_t i = 0; i < n; ++i) {
        const double phi = solidsFraction[i], eps = 1.0 - phi, slip = slipSpeed[i], d = particleDiameter[i];
        const double volume = pi * d * d * d / 6.0;
        double kPerPhi;   // K / phi [kg/(m^3 s)]
        if (eps < 0.8) {
            kPerPhi = 150.0 * phi * mu / (eps * d * d) + 1.75 * rho * slip / d;
        } else {
            // 3/4 C_D eps rho |u - v| / d eps^-2.65 with C_D Re_s written out (finite at slip 0)
            const double res = eps * rho * d * slip / mu;
            const double cdRes = res < 1000.0 ? 24.0 * (1.0 + 0.15 * std::pow(res, 0.687)) : 0.44 * res;
            kPerPhi = 0.75 * cdRes * mu / (d * d) * std::pow(eps, -2.65);
        }
        beta[i] = kPerPhi * volume;
    }
}

void DiFeliceDragLaw::particleDragCoefficients(const double* solidsFraction, const double* slipSpeed,
                                               const double* particleDiameter, const GasProperties& gas, double* beta,
                                               std::size_t n) const {
    const double mu = gas.dynamicViscosity, rho = gas.density;
    for (std::size_t i = 0; i < n; ++i) {
        const double eps = 1.0 - solidsFraction[i], d = particleDiameter[i];
        const double re = eps * rho * d * slipSpeed[i] / mu;
        const double logRe = re > 0.0 ? std::log10(re) : -HUGE_VAL;   // chi -> 3.7 as Re -> 0
        const double chi = 3.7 - 0.65 * std::exp(-0.5 * (1.5 - logRe) * (1.5 - logRe));
        const double c = 0.63 * std::sqrt(re) + 4.8;   // sqrt(C_D Re)
        beta[i] = pi / 8.0 * mu * d * std::pow(eps, 1.0 - chi) * c * c;
    }
}

void BeetstraPolydisperseDragLaw::particleDragCoefficients(const double* solidsFraction, const double* slipSpeed,
                                                           const double* particleDiameter, const GasProperties& gas,
                                                           double* beta, std::size_t n) const {
    beetstraParticleDragCoefficients(solidsFraction, slipSpeed, particleDiameter, gas, beta, n);
}

void BeetstraPolydisperseDragLaw::particleDragCoefficients(const double* solidsFraction, const double* slipSpeed,
                                                           const double* particleDiameter,
                                                           const double* localSauterDiameter, const GasProperties& gas,
                                                           double* beta, std::size_t n) const {
    if (localSauterDiameter == nullptr) {
        throw std::invalid_argument("BeetstraPolydisperse drag: no local Sauter mean diameter given");
    }
    for (std::size_t i = 0; i < n; ++i) {
        const double phi = solidsFraction[i], eps = 1.0 - phi, d = particleDiameter[i], d32 = localSauterDiameter[i];
        const double re32 = superficialSlipReynolds(eps, slipSpeed[i], d32, gas);
        beta[i] = 3.0 * pi * gas.dynamicViscosity * d * eps * beetstraPolydisperseDimensionlessDrag(phi, re32, d / d32);
    }
}

std::shared_ptr<const DragLaw> makeDragLaw(std::string_view name) {
    if (name == "Beetstra") return std::make_shared<BeetstraDragLaw>();
    if (name == "Gidaspow") return std::make_shared<GidaspowDragLaw>();
    if (name == "DiFelice") return std::make_shared<DiFeliceDragLaw>();
    if (name == "BeetstraPolydisperse") return std::make_shared<BeetstraPolydisperseDragLaw>();
    return nullptr;
}

const std::vector<std::string>& dragLawNames() {
    static const std::vector<std::string> names{"Beetstra", "Gidaspow", "DiFelice", "BeetstraPolydisperse"};
    return names;
}

}  // namespace ligfoam::coupling
