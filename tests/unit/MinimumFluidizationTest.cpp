// U_mf of the drag laws: Gidaspow's dense branch (Ergun) against its closed form, a quadratic in U,
// and every law's drag carrying the bed's weight at its U_mf.
#include "coupling/DragLaw.hpp"
#include "coupling/MinimumFluidization.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <stdexcept>

namespace lc = ligfoam::coupling;

namespace {
const lc::GasProperties air{1.2, 1.8e-5};
constexpr double g = 9.81;
}  // namespace

// Ergun (eps < 0.8): 150 phi^2 mu U / (eps^3 d^2) + 1.75 phi rho U^2 / (eps^3 d) = phi (rho_s - rho) g.
// 1e-8: the bisection stops at 1e-9 of U.
TEST(MinimumFluidization, GidaspowDenseBranchIsTheErgunQuadratic) {
    const auto law = lc::makeDragLaw("Gidaspow");
    for (const auto& [phi, d, rhoS] : {std::tuple{0.6051, 1.14e-3, 2500.0}, std::tuple{0.55, 1.5e-3, 2600.0},
                                       std::tuple{0.62, 0.5e-3, 1500.0}}) {
        const double eps = 1.0 - phi, eps3 = eps * eps * eps;
        const double a = 1.75 * phi * air.density / (eps3 * d);
        const double b = 150.0 * phi * phi * air.dynamicViscosity / (eps3 * d * d);
        const double w = phi * (rhoS - air.density) * g;
        const double closed = (-b + std::sqrt(b * b + 4.0 * a * w)) / (2.0 * a);
        EXPECT_NEAR(lc::minimumFluidizationVelocity(*law, phi, d, rhoS, air) / closed, 1.0, 1e-8)
            << "phi " << phi << " d " << d;
    }
}

TEST(MinimumFluidization, EveryLawCarriesTheWeightAtItsUmf) {
    for (const char* name : {"Beetstra", "Gidaspow", "DiFelice", "BeetstraPolydisperse"}) {
        const auto law = lc::makeDragLaw(name);
        const double phi = 0.6051, d = 1.14e-3, rhoS = 2500.0;
        const double u = lc::minimumFluidizationVelocity(*law, phi, d, rhoS, air);
        const double w = phi * (rhoS - air.density) * g;
        // the gradient grows with U, so 1e-9 of U is at most a few 1e-9 of the weight
        EXPECT_NEAR(lc::bedDragGradient(*law, phi, u, d, air) / w, 1.0, 1e-8) << name;
        EXPECT_LT(lc::bedDragGradient(*law, phi, 0.99 * u, d, air), w) << name;
        EXPECT_GT(lc::bedDragGradient(*law, phi, 1.01 * u, d, air), w) << name;
    }
}

TEST(MinimumFluidization, BadInputsNameTheValue) {
    const auto law = lc::makeDragLaw("Beetstra");
    EXPECT_THROW(lc::minimumFluidizationVelocity(*law, 1.0, 1e-3, 2500.0, air), std::invalid_argument);
    EXPECT_THROW(lc::minimumFluidizationVelocity(*law, 0.6, 0.0, 2500.0, air), std::invalid_argument);
    try {
        lc::minimumFluidizationVelocity(*law, 0.6, 1e-3, 1.0, air);
        FAIL() << "a particle lighter than the gas was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "particle density 1 kg/m^3: must exceed the gas's 1.2");
    }
}
