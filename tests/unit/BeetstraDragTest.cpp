// Beetstra drag against independent references: analytic limits, and the numbers of
// ../shared/design/PHYSICS.md §2 (fixed-bed pressure gradient, U_mf, terminal velocity), which
// were computed there independently of this code.
#include "coupling/BeetstraDrag.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace lc = ligfoam::coupling;

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double g = 9.81;                 // [m/s^2]
constexpr double particleDiameter = 1.14e-3;  // [m]
constexpr double solidsDensity = 2500.0;   // [kg/m^3]
const lc::GasProperties air{1.2, 1.8e-5};
const double particleVolume = pi * std::pow(particleDiameter, 3) / 6.0;

// Dynamic pressure gradient -dp/dy [Pa/m] through a fixed bed at superficial velocity U:
// n F_d / eps with n = phi / V_p particles per volume and interstitial slip U / eps.
double fixedBedPressureGradient(double phi, double superficialVelocity) {
    const double eps = 1.0 - phi;
    const double beta = lc::beetstraParticleDragCoefficient(phi, superficialVelocity / eps,
                                                            particleDiameter, air);
    return phi / particleVolume * beta * (superficialVelocity / eps) / eps;
}

// Root of an increasing function by bisection on [lo, hi].
double bisect(const std::function<double(double)>& f, double lo, double hi) {
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) < 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
}  // namespace

TEST(BeetstraDrag, StokesLimitOfASingleSphereIsOne) {
    // Analytic: F -> 1 for phi -> 0, Re -> 0 (Stokes drag 3 pi mu d U). Exact arithmetic at 0.
    EXPECT_DOUBLE_EQ(lc::beetstraDimensionlessDrag(0.0, 0.0), 1.0);
    // Continuity of the Re -> 0 limit: the inertial term is O(Re^1.157) at phi = 0.
    EXPECT_NEAR(lc::beetstraDimensionlessDrag(0.0, 1e-8), 1.0, 1e-8);
}

TEST(BeetstraDrag, ViscousLimitMatchesTheClosedForm) {
    // Re = 0: F = 10 phi / eps^2 + eps^2 (1 + 1.5 sqrt(phi)); closed form, round-off only.
    for (double phi : {0.1, 0.3, 0.6}) {
        const double eps = 1.0 - phi;
        const double expected = 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * std::sqrt(phi));
        EXPECT_NEAR(lc::beetstraDimensionlessDrag(phi, 0.0), expected, 1e-14 * expected) << phi;
    }
}

TEST(BeetstraDrag, FixedBedPressureGradientMatchesReference) {
    // PHYSICS.md §2: alpha_s = 0.6, U = 0.3 m/s gives 5526 Pa/m (stated to 4 digits: 0.01 %).
    EXPECT_NEAR(fixedBedPressureGradient(0.6, 0.3), 5526.0, 0.6);
}

TEST(BeetstraDrag, MinimumFluidizationVelocityMatchesReference) {
    // PHYSICS.md §1: U_mf = 0.621 m/s at 0.60, 0.703 at 0.58, 0.545 at 0.62, from the balance of
    // drag and buoyant weight phi (rho_s - rho_g) g. References given to 3 digits: +-0.0005.
    const struct { double phi, umf; } cases[] = {{0.58, 0.703}, {0.60, 0.621}, {0.62, 0.545}};
    for (const auto& c : cases) {
        const double weight = c.phi * (solidsDensity - air.density) * g;
        const double umf = bisect([&](double u) { return fixedBedPressureGradient(c.phi, u) - weight; },
                                  0.01, 5.0);
        EXPECT_NEAR(umf, c.umf, 5e-4) << "alpha_s = " << c.phi;
    }
}

TEST(BeetstraDrag, SingleSphereTerminalVelocityMatchesReference) {
    // PHYSICS.md §2: 6.04 m/s at phi -> 0 (3 digits: +-0.005 m/s).
    const double buoyantWeight = particleVolume * (solidsDensity - air.density) * g;
    const double vt = bisect(
        [&](double u) {
            return lc::beetstraParticleDragCoefficient(0.0, u, particleDiameter, air) * u - buoyantWeight;
        },
        0.1, 20.0);
    EXPECT_NEAR(vt, 6.04, 5e-3);
}

TEST(BeetstraDrag, ForceIsAlignedWithTheSlipAndOddInIt) {
    const std::array<double, 3> u{0.3, 1.2, -0.1}, v{0.1, -0.2, 0.05};
    const auto f = lc::beetstraDragForce(0.4, u, v, particleDiameter, air);
    const auto fr = lc::beetstraDragForce(0.4, v, u, particleDiameter, air);
    const double slipSpeed = std::sqrt(0.2 * 0.2 + 1.4 * 1.4 + 0.15 * 0.15);
    const double beta = lc::beetstraParticleDragCoefficient(0.4, slipSpeed, particleDiameter, air);
    for (int k = 0; k < 3; ++k) {
        // 1e-14 relative: the same products in a different order.
        EXPECT_NEAR(f[k], beta * (u[k] - v[k]), 1e-14 * beta) << k;
        EXPECT_DOUBLE_EQ(fr[k], -f[k]) << k;
    }
}

TEST(BeetstraDrag, ExponentialFormMatchesThePowerForm) {
    // The kernel evaluates Re^-0.343 and 10^(3 phi) Re^(-(1 + 4 phi)/2) as exp(a ln Re) (one log,
    // two exp); against the textbook pow() form over the whole range the solver uses (alpha_s up
    // to the 0.7 clip, Re from creeping flow to beyond the bed's ~100): round-off only, 1e-14.
    const auto powForm = [](double phi, double re) {
        const double eps = 1.0 - phi;
        const double eps2 = eps * eps;
        const double viscous = 10.0 * phi / eps2 + eps2 * (1.0 + 1.5 * std::sqrt(phi));
        const double numerator = 1.0 / eps + 3.0 * eps * phi + 8.4 * std::pow(re, -0.343);
        const double denominator = 1.0 + std::pow(10.0, 3.0 * phi) * std::pow(re, -0.5 * (1.0 + 4.0 * phi));
        return viscous + 0.413 * re / (24.0 * eps2) * numerator / denominator;
    };
    for (double phi = 0.0; phi <= 0.7 + 1e-12; phi += 0.025) {
        for (double logRe = -8.0; logRe <= 4.0 + 1e-12; logRe += 0.1) {
            const double re = std::pow(10.0, logRe);
            const double expected = powForm(phi, re);
            EXPECT_NEAR(lc::beetstraDimensionlessDrag(phi, re), expected, 1e-14 * expected)
                << "phi " << phi << " Re " << re;
        }
    }
    // tiny Re: the inertial term vanishes continuously (no overflow to NaN)
    for (double re : {1e-200, 1e-300, 5e-324}) {
        EXPECT_NEAR(lc::beetstraDimensionlessDrag(0.6, re), lc::beetstraDimensionlessDrag(0.6, 0.0), 1e-12);
    }
}
