// Li & Benyahia's (2012) variable specularity (analysis/LiBenyahia.hpp), against properties
// that do not come from its own formulas: the small-friction limit, the wall stress's shape in
// the slip (rising while particles stick, Coulombic once they slide, joined smoothly), and the
// refusals.
#include "analysis/LiBenyahia.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using namespace ligfoam::analysis;
constexpr double pi = 3.14159265358979323846;

// JJ's wall shear stress per (rho_s alpha_s g0 / alphaMax): pi sqrt(3) phi sqrt(Theta) u / 6
double stress(double u, double theta, const LiBenyahiaWall& w) {
    return pi * std::sqrt(3.0) * liBenyahiaSpecularity(u, theta, w) * std::sqrt(theta) * u / 6.0;
}

// case 1's walls: mu_w = tan 30 deg, e_w = 0.9
LiBenyahiaWall caseOne() { return liBenyahiaWall(std::tan(pi / 6.0), 0.9); }

TEST(LiBenyahia, SmallFrictionLimitIsTwoKOverSevenPi) {
    // their analytic limit for a nearly frictionless wall, and the fit meeting it at k = 0.2
    // within 1.2 % (the published fit's own mismatch there: 0.018395 against 0.018189)
    for (double k : {1e-4, 0.05, 0.2}) EXPECT_DOUBLE_EQ(liBenyahiaSpecularityAtZeroSlip(k), 2.0 * k / (7.0 * pi));
    EXPECT_NEAR(liBenyahiaSpecularityAtZeroSlip(0.2 + 1e-12) / (0.4 / (7.0 * pi)), 1.0, 0.012);
}

TEST(LiBenyahia, ZeroSlipGivesPhiZeroAndNoFluctuationsGiveSliding) {
    const LiBenyahiaWall w = caseOne();
    EXPECT_DOUBLE_EQ(w.k, 3.5 * std::tan(pi / 6.0) * 1.9);
    EXPECT_DOUBLE_EQ(liBenyahiaSpecularity(0.0, 1e-3, w), w.specularityAtZeroSlip);
    EXPECT_DOUBLE_EQ(liBenyahiaSpecularity(0.1, 0.0, w), 0.0);
    EXPECT_GT(w.specularityAtZeroSlip, 0.1);  // a rough wall: far above JJ's usual 0.005
    EXPECT_LT(w.specularityAtZeroSlip, 0.13);
}

TEST(LiBenyahia, WallStressRisesWhileStickingAndIsCoulombicWhenSliding) {
    for (const LiBenyahiaWall& w : {caseOne(), liBenyahiaWall(0.1, 0.95), liBenyahiaWall(0.9, 0.7)}) {
        const double theta = 2e-3;
        const double uStar = liBenyahiaSlidingSlip(w) * std::sqrt(3.0 * theta);
        // the branches meet at half phi0
        EXPECT_NEAR(liBenyahiaSpecularity(uStar * (1 - 1e-12), theta, w), 0.5 * w.specularityAtZeroSlip, 1e-9);
        EXPECT_NEAR(liBenyahiaSpecularity(uStar * (1 + 1e-12), theta, w), 0.5 * w.specularityAtZeroSlip, 1e-9);
        // sticking: the stress rises with the slip, to a maximum at u*, with zero slope there (C1)
        double previous = 0.0;
        for (int i = 1; i <= 20; ++i) {
            const double s = stress(uStar * i / 20.0, theta, w);
            EXPECT_GT(s, previous);
            previous = s;
        }
        const double du = 1e-4 * uStar;
        EXPECT_NEAR((stress(uStar, theta, w) - stress(uStar - du, theta, w)) / du, 0.0,
                    1e-3 * stress(uStar, theta, w) / uStar);
        // sliding: independent of the slip and proportional to mu_w Theta (Coulomb friction with a
        // collisional normal stress): pi sqrt(3) / 6 * 2k sqrt(3) Theta / (7 sqrt(6 pi))
        const double coulomb = pi * w.k * theta / (7.0 * std::sqrt(6.0 * pi));
        for (double f : {1.0 + 1e-9, 2.0, 10.0, 1000.0})
            EXPECT_NEAR(stress(f * uStar, theta, w), coulomb, 1e-12 * coulomb);
    }
}

TEST(LiBenyahia, SlidingStressOverFrictionIsTheSameForEveryWall) {
    // in the sliding limit the stress is mu_w times a normal stress: doubling mu_w doubles it
    const double theta = 1e-3;
    const LiBenyahiaWall a = liBenyahiaWall(0.2, 0.9), b = liBenyahiaWall(0.4, 0.9);
    const double u = 100.0;  // far beyond both u*
    EXPECT_NEAR(stress(u, theta, b) / stress(u, theta, a), 2.0, 1e-12);
}

TEST(LiBenyahia, AGivenPhiZeroIsKept) {
    const LiBenyahiaWall w = liBenyahiaWall(0.5, 0.9, 0.25);
    EXPECT_DOUBLE_EQ(w.specularityAtZeroSlip, 0.25);
    EXPECT_DOUBLE_EQ(liBenyahiaSpecularity(0.0, 1e-3, w), 0.25);
}

TEST(LiBenyahia, OutOfRangeWallsAreRefusedWithTheValue) {
    auto message = [](double mu, double e, double phi0) {
        try {
            liBenyahiaWall(mu, e, phi0);
        } catch (const std::invalid_argument& x) {
            return std::string(x.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(message(0.0, 0.9, 0.0).find("wall friction coefficient 0"), std::string::npos);
    EXPECT_NE(message(-0.2, 0.9, 0.0).find("> 0"), std::string::npos);
    EXPECT_NE(message(std::nan(""), 0.9, 0.0).find("wall friction"), std::string::npos);
    EXPECT_NE(message(0.5, 1.2, 0.0).find("wall restitution coefficient 1.2"), std::string::npos);
    EXPECT_NE(message(0.5, 0.9, 1.5).find("specularity at zero slip 1.5"), std::string::npos);
    EXPECT_NE(message(1.5, 1.0, 0.0).find("up to 10"), std::string::npos);  // k = 10.5
    EXPECT_EQ(message(1.5, 1.0, 0.3), "accepted");                          // phi0 given: no fit
}

}  // namespace
