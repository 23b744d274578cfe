// Beetstra drag against independent references: analytic limits, and the numbers of
// docs/physics.md §2 (fixed-bed pressure gradient, U_mf, terminal velocity), which
// were computed there independently of this code.
#include "coupling/BeetstraDrag.hpp"
#include "coupling/BeetstraDragLanes.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cstdio>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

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
    // docs/physics.md §2: alpha_s = 0.6, U = 0.3 m/s gives 5526 Pa/m (stated to 4 digits: 0.01 %).
    EXPECT_NEAR(fixedBedPressureGradient(0.6, 0.3), 5526.0, 0.6);
}

TEST(BeetstraDrag, MinimumFluidizationVelocityMatchesReference) {
    // docs/physics.md §1: U_mf = 0.621 m/s at 0.60, 0.703 at 0.58, 0.545 at 0.62, from the balance of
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
    // docs/physics.md §2: 6.04 m/s at phi -> 0 (3 digits: +-0.005 m/s).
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

// ---- the vectorised batch (beetstraParticleDragCoefficients, coupling/BeetstraDragLanes.hpp) ----

namespace {
// Distance in units in the last place between two finite doubles of the same sign.
double ulpsApart(double a, double b) {
    return std::abs(a - b) / (std::nextafter(std::abs(b), INFINITY) - std::abs(b));
}
}  // namespace

TEST(BeetstraDragBatch, ExpAndLogLanesAreWithinAnUlpOfLibm) {
    // fdlibm's polynomials claim < 1 ulp; against glibc's (also < 1 ulp, correctly rounded in
    // most cases) the two may differ by 1 ulp, never more. Over the arguments the drag takes:
    // exp of -240 .. 708 (Re^-0.343 and the denominator's power), log of 1e-300 .. 1e12.
    double worstExp = 0, worstLog = 0;
    for (double x = -708.0; x <= 708.0; x += 0.01234567) {
        worstExp = std::max(worstExp, ulpsApart(lc::beetstra_lanes::expLane(x), std::exp(x)));
    }
    for (double e = -300.0; e <= 12.0; e += 0.0012345) {
        const double x = std::pow(10.0, e);
        worstLog = std::max(worstLog, ulpsApart(lc::beetstra_lanes::logLane(x), std::log(x)));
    }
    for (double x = 0.5; x <= 2.0; x += 1e-5) {   // around 1 and sqrt(2), where the reduction switches
        worstLog = std::max(worstLog, ulpsApart(lc::beetstra_lanes::logLane(x), std::log(x)));
    }
    EXPECT_LE(worstExp, 1.0);
    EXPECT_LE(worstLog, 1.0);
    EXPECT_EQ(lc::beetstra_lanes::logLane(1.0), 0.0);
    EXPECT_EQ(lc::beetstra_lanes::expLane(0.0), 1.0);
    // clamped, finite: e^708 and e^-708 for arguments beyond
    EXPECT_EQ(lc::beetstra_lanes::expLane(1e6), lc::beetstra_lanes::expLane(708.0));
    EXPECT_EQ(lc::beetstra_lanes::expLane(-1e6), lc::beetstra_lanes::expLane(-708.0));
    EXPECT_TRUE(std::isfinite(lc::beetstra_lanes::expLane(708.0)));
}

TEST(BeetstraDragBatch, MatchesTheScalarDragCoefficientToRoundOff) {
    // The same operations except exp and log, each within an ulp of libm's (test above). Where the
    // inertial term matters (Re above ~1, up to 1e4 here) |ln Re| <= 9.3, whose ulp is 1.8e-15; the
    // powers multiply a log's error by their exponents (0.343, and 0.5 (1 + 4 alpha_s) <= 1.9), so
    // exp(a ln Re) may move by 3.4e-15 relative, and with the exps' own ulp by 4e-15. At small Re,
    // where |ln Re| is larger, the inertial term is negligible against the viscous one. Over
    // alpha_s up to the 0.7 clip, slips 1e-12 .. 100 m/s. (Measured worst, printed below: 4.3e-16
    // when this was written.)
    std::vector<double> phi, slip, diameter, beta;
    for (double p = 0.0; p <= 0.7 + 1e-12; p += 0.01) {
        for (double e = -12.0; e <= 2.0 + 1e-12; e += 0.05) {
            phi.push_back(p);
            slip.push_back(std::pow(10.0, e));
            diameter.push_back(particleDiameter);
        }
    }
    beta.assign(phi.size(), -1.0);
    lc::beetstraParticleDragCoefficients(phi.data(), slip.data(), diameter.data(), air, beta.data(), phi.size());
    double worst = 0;
    for (std::size_t i = 0; i < phi.size(); ++i) {
        const double expected = lc::beetstraParticleDragCoefficient(phi[i], slip[i], diameter[i], air);
        worst = std::max(worst, std::abs(beta[i] - expected) / expected);
        ASSERT_NEAR(beta[i], expected, 4e-15 * expected) << "phi " << phi[i] << " slip " << slip[i];
    }
    std::printf("worst relative difference from the scalar beta: %.2e\n", worst);
    // Re -> 0 (slip 0, and below the 1e-300 threshold): the viscous limit, as the scalar's Re = 0
    for (double s : {0.0, 1e-310}) {
        double b = 0, p = 0.6, d = particleDiameter;
        lc::beetstraParticleDragCoefficients(&p, &s, &d, air, &b, 1);
        EXPECT_NEAR(b, lc::beetstraParticleDragCoefficient(0.6, 0.0, d, air), 1e-15 * b) << "slip " << s;
    }
}

TEST(BeetstraDragBatch, EveryCloneRoundsAsTheScalarLaneForAnyCount) {
    // The library picks the widest clone of the CPU (AVX-512 or AVX2 if present); with no fused
    // multiply-add (-ffp-contract=off) it must give the lane's own roundings bit for bit, here
    // compiled for the baseline in this test; counts that are not a multiple of any vector width,
    // 0 and 1 (the loop's remainder paths).
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> phiDist(0.0, 0.7), logSlip(-14.0, 2.0);
    for (std::size_t n : {0u, 1u, 3u, 7u, 8u, 9u, 31u, 256u, 1001u}) {
        std::vector<double> phi(n), slip(n), diameter(n, particleDiameter), beta(n + 1, -1.0);
        for (std::size_t i = 0; i < n; ++i) {
            phi[i] = phiDist(rng);
            slip[i] = std::pow(10.0, logSlip(rng));
        }
        lc::beetstraParticleDragCoefficients(phi.data(), slip.data(), diameter.data(), air, beta.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            const double lane = lc::beetstra_lanes::particleDragCoefficient(
                phi[i], slip[i], diameter[i], air.density, air.dynamicViscosity);
            ASSERT_EQ(beta[i], lane) << "n " << n << " i " << i;
        }
        EXPECT_EQ(beta[n], -1.0) << "wrote past n = " << n;
    }
}

TEST(BeetstraDragBatch, ExtremeInputsStayFiniteUnderFpeTraps) {
    // The solver runs with OpenFOAM's floating-point traps: no lane may divide by zero, take a
    // log of 0 or overflow, whatever the slip (0, subnormal, huge) or the packing (0 .. 0.95).
    const std::vector<double> phi{0.0, 0.0, 0.95, 0.7, 0.3, 0.95, 0.0, 0.5, 0.6};
    const std::vector<double> slip{0.0, 5e-324, 0.0, 1e-300, 1e8, 1e300, 1e-20, 2.0, 0.0};
    const std::vector<double> diameter(phi.size(), particleDiameter);
    std::vector<double> beta(phi.size());
    feclearexcept(FE_ALL_EXCEPT);
    feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
    lc::beetstraParticleDragCoefficients(phi.data(), slip.data(), diameter.data(), air, beta.data(), phi.size());
    fedisableexcept(FE_ALL_EXCEPT);
    for (std::size_t i = 0; i < beta.size(); ++i) {
        EXPECT_TRUE(std::isfinite(beta[i]) && beta[i] > 0.0) << "phi " << phi[i] << " slip " << slip[i];
    }
}
