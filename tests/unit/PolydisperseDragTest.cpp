// The polydisperse Beetstra law (BeetstraPolydisperseDragLaw) against its closed form, its limits
// (equal sizes: the monodisperse law; an isolated sphere: Stokes), the identity that makes y_i =
// d_i / d_32 the right ratio, and, through the exchange, the local Sauter mean it is given.
#include "coupling/DragLaw.hpp"
#include "coupling/ParticleCellExchange.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace lc = ligfoam::coupling;

namespace {
constexpr double pi = 3.14159265358979323846;
const lc::GasProperties air{1.2, 1.8e-5};
constexpr double d = 1.14e-3;
const lc::BeetstraPolydisperseDragLaw poly;
const lc::BeetstraDragLaw mono;

double polyBeta(double phi, double slip, double diameter, double sauter) {
    double out = 0.0;
    poly.particleDragCoefficients(&phi, &slip, &diameter, &sauter, air, &out, 1);
    return out;
}

// Yin & Sundaresan (2009), eq. for F_i in their variables: F_i = 1/(1-phi) + (F - 1/(1-phi))
// (a y_i + (1 - a) y_i^2), a = 1 - 2.66 phi + 9.096 phi^2 - 11.338 phi^3, with Beetstra's F at
// Re on d_32 (Holloway et al. 2010); beta_i = 3 pi mu d_i (1 - phi) F_i.
double closedFormBeta(double phi, double slip, double di, double d32) {
    const double eps = 1.0 - phi;
    const double a = 1.0 - 2.66 * phi + 9.096 * phi * phi - 11.338 * phi * phi * phi;
    const double y = di / d32;
    const double re = eps * air.density * slip * d32 / air.dynamicViscosity;
    const double f = lc::beetstraDimensionlessDrag(phi, re);
    const double fi = 1.0 / eps + (f - 1.0 / eps) * (a * y + (1.0 - a) * y * y);
    return 3.0 * pi * air.dynamicViscosity * di * eps * fi;
}
}  // namespace

TEST(PolydisperseDrag, IsItsClosedFormOnAGridOfPhiReAndSizeRatio) {
    for (double phi : {0.01, 0.2, 0.4, 0.6}) {
        for (double re : {0.01, 1.0, 10.0, 100.0, 500.0}) {
            for (double y : {0.5, 0.8, 1.25, 2.0}) {
                const double d32 = d / y;
                const double slip = re * air.dynamicViscosity / (air.density * (1.0 - phi) * d32);
                // 1e-14: the same products in another order
                EXPECT_NEAR(polyBeta(phi, slip, d, d32) / closedFormBeta(phi, slip, d, d32), 1.0, 1e-14)
                    << "phi " << phi << ", Re " << re << ", y " << y;
            }
        }
    }
}

TEST(PolydisperseDrag, EqualSizesGiveTheMonodisperseLawToRoundOff) {
    for (double phi : {0.0, 0.2, 0.45, 0.6}) {
        for (double slip : {0.0, 0.01, 0.3, 2.0, 10.0}) {
            double b = 0.0;
            mono.particleDragCoefficients(&phi, &slip, &d, air, &b, 1);
            // 2e-15: a few roundings (a + (1 - a), 1/eps + (F - 1/eps)), and the monodisperse
            // batch is within a few 1e-16 of the scalar F the polydisperse law uses
            EXPECT_NEAR(polyBeta(phi, slip, d, d) / b, 1.0, 2e-15) << phi << " " << slip;
            // and without d_32 the law is the monodisperse one
            double withoutSauter = 0.0;
            poly.particleDragCoefficients(&phi, &slip, &d, air, &withoutSauter, 1);
            EXPECT_EQ(withoutSauter, b);
        }
    }
}

TEST(PolydisperseDrag, AnIsolatedSphereHasStokesDragWhateverItsSizeRatio) {
    // phi -> 0, Re -> 0: 3 pi mu d_i, the sphere does not see the others (1e-5: phi = 1e-12
    // leaves 1.5 sqrt(phi) = 1.5e-6 in F, which the size factor scales by at most 4 here)
    for (double y : {0.5, 1.0, 2.0}) {
        EXPECT_NEAR(polyBeta(1e-12, 0.0, d, d / y) / (3.0 * pi * air.dynamicViscosity * d), 1.0, 1e-5) << y;
    }
}

// Why y_i = d_i / d_32: summed over a mixture, the size factor a y_i + (1 - a) y_i^2 weighted as
// the drag per volume (phi_i / d_i^2) is exactly the monodisperse bed of d_32's, so the mixture's
// drag beyond the 1/eps part is that bed's: Σ phi_i (beta_i - beta_i,1/eps) / V_i = the d_32
// bed's. A number-mean or mass-mean d would fail it.
TEST(PolydisperseDrag, TheMixturesDragBeyondTheStokesPartIsThatOfItsSauterMeanBed) {
    const double d1 = 1.0e-3, d2 = 2.5e-3;
    for (double share : {0.2, 0.5, 0.8}) {           // volume share of the small spheres
        for (double phi : {0.3, 0.6}) {
            const double phi1 = share * phi, phi2 = phi - phi1;
            const double d32 = phi / (phi1 / d1 + phi2 / d2);
            const double slip = 0.5;
            // phi_i (beta_i - 3 pi mu d_i) / V_i: 3 pi mu d_i is the 1/eps part of beta_i
            auto excessPerVolume = [&](double di, double phii) {
                return phii * (polyBeta(phi, slip, di, d32) - 3.0 * pi * air.dynamicViscosity * di) /
                       (pi * di * di * di / 6.0);
            };
            const double mixture = excessPerVolume(d1, phi1) + excessPerVolume(d2, phi2);
            const double sauterBed = phi * (polyBeta(phi, slip, d32, d32) - 3.0 * pi * air.dynamicViscosity * d32) /
                                     (pi * d32 * d32 * d32 / 6.0);
            EXPECT_NEAR(mixture / sauterBed, 1.0, 1e-13) << share << " " << phi;
        }
    }
}

TEST(PolydisperseDrag, IsChosenByNameAndAsksForTheLocalSauterDiameter) {
    const auto law = lc::makeDragLaw("BeetstraPolydisperse");
    ASSERT_NE(law, nullptr);
    EXPECT_TRUE(law->usesLocalSauterDiameter());
    EXPECT_FALSE(lc::makeDragLaw("Beetstra")->usesLocalSauterDiameter());
    double phi = 0.5, slip = 0.1, beta = 0.0;
    EXPECT_THROW(law->particleDragCoefficients(&phi, &slip, &d, nullptr, air, &beta, 1), std::invalid_argument);
}

namespace {
// One cell, 1 cm across, with spheres well inside it: every weight is 1, so alpha_s and d_32 at
// each particle are the cell's, Σ V_i / V_c and Σ d_i^3 / Σ d_i^2.
struct OneCell {
    lc::CartesianGrid grid{{0, 0, 0}, {0.01, 0.01, 0.01}, {1, 1, 1}};
    lc::GridMeshQuery mesh{grid};
    lc::ParticleBatch particles;
    explicit OneCell(const std::vector<double>& diameters) {
        particles.resize(diameters.size());
        for (std::size_t i = 0; i < diameters.size(); ++i) {
            particles.id[i] = static_cast<std::int64_t>(i + 1);
            particles.diameter[i] = diameters[i];
            const double x = 0.003 + 0.004 * static_cast<double>(i % 2);
            const double y = 0.003 + 0.002 * static_cast<double>(i / 2 % 3);
            const double z = 0.003 + 0.004 * static_cast<double>(i / 6 % 2);
            particles.position[3 * i] = x;
            particles.position[3 * i + 1] = y;
            particles.position[3 * i + 2] = z;
            for (int k = 0; k < 3; ++k) particles.velocity[3 * i + k] = 0.0;
        }
    }
};
}  // namespace

TEST(PolydisperseDrag, TheExchangeGivesEachParticleItsCellsSauterMean) {
    const std::vector<double> diameters{1.0e-3, 2.0e-3, 1.0e-3, 1.5e-3, 1.0e-3, 2.0e-3};
    OneCell cell(diameters);
    const auto w = lc::computeExchangeWeights(cell.mesh, cell.particles);
    std::vector<double> alpha, perDiameter, velocity;
    lc::accumulateSolidsFractionAndVelocity(w, cell.particles, cell.mesh, alpha, velocity);
    lc::accumulateSolidsPerDiameter(w, cell.particles, cell.mesh, perDiameter);
    double volume = 0.0, d3 = 0.0, d2 = 0.0;
    for (double di : diameters) {
        volume += pi * di * di * di / 6.0;
        d3 += di * di * di;
        d2 += di * di;
    }
    const double phi = volume / 1e-6, d32 = d3 / d2;
    ASSERT_NEAR(alpha[0], phi, 1e-14 * phi);
    EXPECT_NEAR(alpha[0] / perDiameter[0], d32, 1e-15 * 4 * d32);

    lc::DragSettings settings;
    settings.law = std::make_shared<lc::BeetstraPolydisperseDragLaw>();
    const std::vector<double> gas{0.0, 0.8, 0.0};
    lc::ParticleFluidForces forces;
    lc::GasMomentumExchange exchange;
    lc::computeDragAndGasMomentum(w, cell.particles, alpha, gas, settings, cell.mesh, forces, exchange, perDiameter);
    for (std::size_t i = 0; i < diameters.size(); ++i) {
        EXPECT_NEAR(forces.dragCoefficient[i] / closedFormBeta(phi, 0.8, diameters[i], d32), 1.0, 1e-13) << i;
    }
    // Without the cells' alpha_s / d_32 the law cannot run: a clear error, not the wrong drag.
    EXPECT_THROW(lc::computeDragAndGasMomentum(w, cell.particles, alpha, gas, settings, cell.mesh, forces, exchange),
                 std::invalid_argument);
}

TEST(PolydisperseDrag, OneSizeThroughTheExchangeIsTheMonodisperseLaw) {
    OneCell cell(std::vector<double>(12, d));
    const auto w = lc::computeExchangeWeights(cell.mesh, cell.particles);
    std::vector<double> alpha, perDiameter, velocity;
    lc::accumulateSolidsFractionAndVelocity(w, cell.particles, cell.mesh, alpha, velocity);
    lc::accumulateSolidsPerDiameter(w, cell.particles, cell.mesh, perDiameter);
    const std::vector<double> gas{0.1, 0.5, 0.0};
    lc::DragSettings polySettings, monoSettings;
    polySettings.law = std::make_shared<lc::BeetstraPolydisperseDragLaw>();
    lc::ParticleFluidForces polyForces, monoForces;
    lc::GasMomentumExchange polyGas, monoGas;
    lc::computeDragAndGasMomentum(w, cell.particles, alpha, gas, polySettings, cell.mesh, polyForces, polyGas,
                                  perDiameter);
    lc::computeDragAndGasMomentum(w, cell.particles, alpha, gas, monoSettings, cell.mesh, monoForces, monoGas);
    for (std::size_t i = 0; i < cell.particles.size(); ++i) {
        // round-off: d_32 = alpha_s / (alpha_s / d) within an ulp or two of d, then as above
        EXPECT_NEAR(polyForces.dragCoefficient[i] / monoForces.dragCoefficient[i], 1.0, 2e-15) << i;
    }
}
