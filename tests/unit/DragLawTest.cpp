// The drag laws against their closed forms, written here from the papers' own variables (the
// two-fluid K of each law, or the dimensionless F of Beetstra), at a grid of (phi, Re) points.
#include "coupling/DragLaw.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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

// Di Felice (1994) as printed: F_d = C_D rho pi d^2/8 (eps |u - v|)^2 eps^-chi, per unit slip.
double diFeliceBeta(double phi, double slip) {
    const double eps = 1.0 - phi, rho = air.density, mu = air.dynamicViscosity;
    const double re = eps * rho * d * slip / mu;
    const double cd = std::pow(0.63 + 4.8 / std::sqrt(re), 2);
    const double chi = 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(re), 2) / 2.0);
    return cd * rho * pi * d * d / 8.0 * eps * eps * slip * std::pow(eps, -chi);
}

TEST(DragLaw, DiFeliceIsItsClosedForm) {
    const lc::DiFeliceDragLaw law;
    for (double phi : {0.0, 0.1, 0.3, 0.6}) {
        for (double re : reynolds) {
            const double slip = re * air.dynamicViscosity / (air.density * d * (1.0 - phi));  // Re as Di Felice's
            EXPECT_NEAR(beta(law, phi, slip) / diFeliceBeta(phi, slip), 1.0, 1e-13) << "phi " << phi << ", Re " << re;
        }
    }
    // Re -> 0: C_D -> 23.04 / Re (Dallavalle), chi -> 3.7: beta = 23.04 pi / 8 mu d eps^-2.7
    EXPECT_NEAR(beta(law, 0.3, 0.0) / (23.04 * pi / 8.0 * air.dynamicViscosity * d * std::pow(0.7, -2.7)), 1.0, 1e-14);
}

// Homogeneous fluidization with the model-A drag: at superficial U the drag carries eps times the
// buoyant weight, F_d(eps, U / eps) = eps (rho_s - rho) g V_p, and the single sphere's terminal
// U_t has F_d(1, U_t) = (rho_s - rho) g V_p. The exponent n of U / U_t = eps^n is then the law's
// Richardson & Zaki exponent, which Di Felice's voidage function was built to reproduce: 4.65 in
// the viscous limit (Re_t < 0.2), 2.39 in the inertial one (Re_t > 500); +-0.1 and +-0.15
// because the function fits these data, it does not contain them.
double richardsonZakiExponent(const lc::DragLaw& law, double diameter, double solidsDensity, double eps) {
    const double weight = (solidsDensity - air.density) * 9.81 * pi * diameter * diameter * diameter / 6.0;
    auto superficialAt = [&](double voidFraction, double load) {
        double lo = 0.0, hi = 100.0;   // the drag grows with U: bisection
        for (int i = 0; i < 200; ++i) {
            const double u = 0.5 * (lo + hi), phi = 1.0 - voidFraction, slip = u / voidFraction;
            double b = 0.0;
            law.particleDragCoefficients(&phi, &slip, &diameter, air, &b, 1);
            (b * slip < load ? lo : hi) = u;
        }
        return 0.5 * (lo + hi);
    };
    const double ut = superficialAt(1.0, weight);
    return std::log(superficialAt(eps, eps * weight) / ut) / std::log(eps);
}

TEST(DragLaw, DiFeliceGivesRichardsonZakisExponents) {
    const lc::DiFeliceDragLaw law;
    // 20 um glass in air: Re_t ~ 3e-3; 10 mm steel: Re_t ~ 1e4
    for (double eps : {0.5, 0.7, 0.9}) {
        const double viscous = richardsonZakiExponent(law, 20e-6, 2500.0, eps);
        const double inertial = richardsonZakiExponent(law, 10e-3, 7800.0, eps);
        std::printf("Di Felice at eps %.1f: n = %.3f (viscous), %.3f (inertial)\n", eps, viscous, inertial);
        EXPECT_NEAR(viscous, 4.65, 0.1) << eps;
        EXPECT_NEAR(inertial, 2.39, 0.15) << eps;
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
    EXPECT_EQ(lc::makeDragLaw("DiFelice")->name(), "DiFelice");
    EXPECT_EQ(lc::makeDragLaw("gidaspow"), nullptr);
    EXPECT_EQ(lc::makeDragLaw("BeetstraPolydisperse")->name(), "BeetstraPolydisperse");
    EXPECT_EQ(lc::dragLawNames(), (std::vector<std::string>{"Beetstra", "Gidaspow", "DiFelice", "BeetstraPolydisperse"}));
}
