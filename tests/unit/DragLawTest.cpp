// The drag laws against their closed forms, written here from the papers' own variables (the
// two-fluid K of each law, or the dimensionless F of Beetstra), at a grid of (phi, Re) points.
#include "coupling/DragLaw.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace lc = ligfoam::coupling;

namespace {
constexpr double pi = 3.14159265358979323846;
const lc::GasProperties air{1.2, 1.8e-5};
constexpr double d = 1.14e-3;

double beta(const lc::DragLaw& law, double phi, double slip) {
    double out = 0.0;
    law.particleDragCoefficients(&phi, &slip, &d, air, &out, 1);
    return out;
}

// Gidaspow (1994) as usually printed: the Ergun K below eps = 0.8, Wen & Yu's with C_D above.
double gidaspowK(double phi, double slip) {
    const double eps = 1.0 - phi, rho = air.density, mu = air.dynamicViscosity;
    if (eps < 0.8) return 150.0 * phi * phi * mu / (eps * d * d) + 1.75 * phi * rho * slip / d;
    const double re = rho * d * slip / mu;  // on the interstitial slip, no eps
    const double res = eps * re;
    const double cd = res < 1000.0 ? 24.0 / res * (1.0 + 0.15 * std::pow(res, 0.687)) : 0.44;
    return 0.75 * cd * phi * eps * rho * slip / d * std::pow(eps, -2.65);
}
}  // namespace

// Reynolds numbers rho d |u - v| / mu from creeping to past Wen-Yu's C_D switch (Re_s = 1000).
const std::vector<double> reynolds{0.01, 1.0, 10.0, 100.0, 500.0, 2000.0};

TEST(DragLaw, GidaspowIsItsClosedFormOnBothSidesOfTheSwitch) {
    const lc::GidaspowDragLaw law;
    const double volume = pi * d * d * d / 6.0;
    for (double phi : {0.01, 0.1, 0.19, 0.21, 0.4, 0.6}) {
        for (double re : reynolds) {
            const double slip = re * air.dynamicViscosity / (air.density * d);
            // beta_p = K V_p / phi; 1e-13: the two are the same products in another order
            EXPECT_NEAR(beta(law, phi, slip) / (gidaspowK(phi, slip) * volume / phi), 1.0, 1e-13)
                << "phi " << phi << ", Re " << re;
        }
    }
}

TEST(DragLaw, GidaspowGoesToSchillerNaumannForASingleSphere) {
    // phi -> 0: 3 pi mu d (1 + 0.15 Re^0.687), the single sphere's drag (Schiller & Naumann)
    const lc::GidaspowDragLaw law;
    for (double re : {0.01, 1.0, 100.0}) {
        const double slip = re * air.dynamicViscosity / (air.density * d);
        const double stokes = 3.0 * pi * air.dynamicViscosity * d * (1.0 + 0.15 * std::pow(re, 0.687));
        EXPECT_NEAR(beta(law, 1e-12, slip) / stokes, 1.0, 1e-10) << re;
    }
}

TEST(DragLaw, BeetstraIsTheBeetstraFunction) {
    const lc::BeetstraDragLaw law;
    for (double phi : {0.0, 0.2, 0.6}) {
        for (double re : reynolds) {
            const double slip = re * air.dynamicViscosity / (air.density * d);
            EXPECT_EQ(beta(law, phi, slip), lc::beetstraParticleDragCoefficient(phi, slip, d, air)) << phi << " " << re;
        }
    }
}

TEST(DragLaw, LawsAreChosenByName) {
    EXPECT_EQ(lc::makeDragLaw("Beetstra")->name(), "Beetstra");
    EXPECT_EQ(lc::makeDragLaw("Gidaspow")->name(), "Gidaspow");
    EXPECT_EQ(lc::makeDragLaw("gidaspow"), nullptr);
    EXPECT_EQ(lc::dragLawNames(), (std::vector<std::string>{"Beetstra", "Gidaspow"}));
}
