// Regression sums, OLS, bins, the log-law fit, Johnson & Jackson, SHA-256 and option errors.
#include "analysis/CalibrationError.hpp"
#include "analysis/CalibrationOptions.hpp"
#include "analysis/JohnsonJackson.hpp"
#include "analysis/NoiseCorrectedSlip.hpp"
#include "analysis/Sha256.hpp"
#include "analysis/SlipRegression.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace ligfoam::analysis;

TEST(RegressionSums, mergingEqualsAddingOneByOne) {
    RegressionSums all, left, right;
    for (int i = 0; i < 50; ++i) {
        const double x = std::sin(i) + 3.0, y = 2.0 * x + std::cos(3 * i), a = 0.01 * i;
        all.add(x, y, a);
        (i < 17 ? left : right).add(x, y, a);
    }
    left.merge(right);
    // 1e-12 relative: the pairwise update is exact up to round-off
    EXPECT_NEAR(left.n, all.n, 0.0);
    EXPECT_NEAR(left.sxy, all.sxy, 1e-12 * std::abs(all.sxy));
    EXPECT_NEAR(left.sxx, all.sxx, 1e-12 * all.sxx);
    EXPECT_NEAR(left.meanAlpha, all.meanAlpha, 1e-14);
}

TEST(OrdinaryLeastSquares, matchesAHandComputedExample) {
    // x = 0..4, y = 1, 3, 2, 5, 4: slope 0.8, intercept 1.4, residual SS 3.6 over 3 dof,
    // Sxx = 10 -> SE = sqrt(1.2/10); R^2 = 64/(10 x 10) = 0.64
    RegressionSums s;
    const double ys[] = {1, 3, 2, 5, 4};
    for (int i = 0; i < 5; ++i) s.add(i, ys[i], 0.3);
    const LineFit f = ordinaryLeastSquares(s);
    ASSERT_TRUE(f.valid);
    EXPECT_NEAR(f.slope, 0.8, 1e-14);
    EXPECT_NEAR(f.intercept, 1.4, 1e-14);
    EXPECT_NEAR(f.slopeStandardError, std::sqrt(0.12), 1e-14);
    EXPECT_NEAR(f.rSquared, 0.64, 1e-14);
    RegressionSums two;
    two.add(0, 0, 0.1);
    two.add(1, 1, 0.1);
    EXPECT_FALSE(ordinaryLeastSquares(two).valid);   // no standard error with n - 2 = 0
}

TEST(AlphaBins, edgesBelongToTheUpperBinDespiteRoundOff) {
    const AlphaBins b = AlphaBins::fromRange(0.05, 0.65, 0.05);
    EXPECT_EQ(b.count, 12);
    EXPECT_EQ(b.index(0.05), 0);
    EXPECT_EQ(b.index(0.1), 1);
    EXPECT_EQ(b.index(0.15), 2);
    EXPECT_EQ(b.index(0.3), 5);
    EXPECT_EQ(b.index(0.6499999), 11);
    EXPECT_EQ(b.index(0.65), -1);
    EXPECT_EQ(b.index(0.0499), -1);
}

TEST(LogLawFit, recoversExactPointsAndWeights) {
    std::vector<BinPoint> pts;
    for (double a : {0.07, 0.12, 0.2, 0.33, 0.5, 0.6}) pts.push_back({a, -0.5 * std::log(a) - 0.2, 0.01});
    const LogLawFit f = fitLogLaw(pts);
    EXPECT_NEAR(f.A, -0.5, 1e-12);   // exact data: round-off only
    EXPECT_NEAR(f.B, -0.2, 1e-12);
    EXPECT_NEAR(f.chiSquared, 0.0, 1e-12);
    EXPECT_EQ(f.degreesOfFreedom, 4);
    // an outlier with a huge error does not move the fit
    pts.push_back({0.4, 10.0, 1e6});
    const LogLawFit g = fitLogLaw(pts);
    EXPECT_NEAR(g.A, -0.5, 1e-9);
}

TEST(JohnsonJackson, isIndependentOfGranularTemperatureAndMatchesTheFormula) {
    const KineticTheoryClosures k{0.9, 0.62, 0.5, 1.14e-3, ViscosityModel::Gidaspow, RadialModel::SinclairJackson};
    const double pi = 3.14159265358979323846;
    // Independent transcription with Theta kept: h = pi sqrt(3) phi' alpha rho g0 sqrt(Theta) /
    // (6 alphaMax mu_s), mu_s = rho nu(Gidaspow); Theta = 0.01 and 1 must agree (1e-12: the
    // only difference is round-off in sqrt(Theta)).
    for (double alpha : {0.1, 0.3, 0.55}) {
        double h[2];
        int i = 0;
        for (double theta : {0.01, 1.0}) {
            const double rho = 2500.0, e = 0.9, dp = 1.14e-3;
            const double g0 = 1.0 / (1.0 - std::cbrt(std::min(alpha, 0.5) / 0.62));
            const double nu = dp * std::sqrt(theta)
                              * (4.0 / 5.0 * alpha * alpha * g0 * (1 + e) / std::sqrt(pi)
                                 + std::sqrt(pi) / 15.0 * g0 * (1 + e) * alpha * alpha + std::sqrt(pi) / 6.0 * alpha
                                 + 10.0 / 96.0 * std::sqrt(pi) / ((1 + e) * g0));
            h[i++] = pi * std::sqrt(3.0) * 0.005 * alpha * rho * g0 * std::sqrt(theta) / (6.0 * 0.62 * rho * nu) * 0.01;
        }
        EXPECT_NEAR(h[0], h[1], 1e-12 * h[1]);
        EXPECT_NEAR(johnsonJacksonNormalizedSlip(alpha, 0.005, 0.01, k), h[1], 1e-12 * h[1]);
        EXPECT_GT(h[1], 0.0);   // JJ always retards the particles
    }
    EXPECT_NEAR(sinclairJacksonRadialDistribution(0.6, k), sinclairJacksonRadialDistribution(0.5, k), 0.0);
}

TEST(JohnsonJackson, syamlalCarnahanStarlingMatchesTheFormulaOfTheTfmCase) {
    // The TFM case's closures (cases/tfm: Syamlal viscosity, CarnahanStarling g0, alphaMax 0.63),
    // transcribed from v1912's SyamlalViscosity.C and CarnahanStarlingRadial.C with Theta kept.
    const KineticTheoryClosures k;  // the defaults are the TFM case's
    ASSERT_EQ(k.viscosity, ViscosityModel::Syamlal);
    ASSERT_EQ(k.alphaMax, 0.63);
    const double pi = 3.14159265358979323846, e = 0.9, dp = 1.14e-3, theta = 0.04;
    for (double alpha : {0.1, 0.3, 0.55}) {
        const double g0 = 1.0 / (1.0 - alpha) + 3.0 * alpha / (2.0 * std::pow(1.0 - alpha, 2))
                          + alpha * alpha / (2.0 * std::pow(1.0 - alpha, 3));
        const double nu = dp * std::sqrt(theta)
                          * (4.0 / 5.0 * alpha * alpha * g0 * (1 + e) / std::sqrt(pi)
                             + std::sqrt(pi) / 15.0 * g0 * (1 + e) * (3 * e - 1) * alpha * alpha / (3 - e)
                             + std::sqrt(pi) / 6.0 * alpha / (3 - e));
        const double h = pi * alpha * g0 * 0.005 * std::sqrt(3.0 * theta) / (6.0 * nu * 0.63) * 0.01;
        EXPECT_NEAR(johnsonJacksonNormalizedSlip(alpha, 0.005, 0.01, k), h, 1e-12 * h);  // round-off
    }
}

TEST(Sha256, matchesTheFipsTestVectors) {
    EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(CalibrationOptions, errorsNameTheOptionAndWhatIsAllowed) {
    try {
        parseWallAlphaRegion("two-wall-slab", "--alpha-region");
        FAIL() << "no error";
    } catch (const CalibrationError& e) {
        EXPECT_STREQ(e.what(), "--alpha-region: unknown wall alpha region 'two-wall-slab'; allowed: two-wall-slabs, "
                               "wall-slab; did you mean 'two-wall-slabs'?");
    }
    EXPECT_EQ(parseWallAlphaRegion("wall-slab", "x"), WallAlphaRegion::wallSlabOnly);
    CalibrationOptions o;
    o.binLow = 0.0;
    try {
        validateOptions(o);
        FAIL() << "no error";
    } catch (const CalibrationError& e) {
        EXPECT_STREQ(e.what(), "calibration option bin-low: 0 is not allowed; allowed: > 0 (the fit takes ln alpha_s)");
    }
    EXPECT_NO_THROW(validateOptions(CalibrationOptions{}));
}

}  // namespace

// The noise-corrected sums: frames merge by addition and a frame leaves by subtraction (the
// jackknife's), and the line of exact, noise-free wall faces is their profile's h_w.
TEST(NoiseCorrectedSums, mergeSubtractAndTheNoiseFreeLine) {
    const double delta = 0.01 / 6.0, h = 80.0;   // h_w [1/m]
    NoiseCorrectedSums all, first, second;
    for (int i = 0; i < 40; ++i) {
        const double vw = 0.05 * std::sin(0.7 * i) - 0.01, da = 0.6e-3 + 1e-5 * (i % 7), db = 2.4e-3 - 2e-5 * (i % 5);
        WallSlabStats a{2 + i % 3, vw * (1 + h * da), 1e-4 * (1 + i % 2), da};
        WallSlabStats b{3, vw * (1 + h * db), 2e-4, db};
        all.add(a, b, 0.3, delta);
        (i < 25 ? first : second).add(a, b, 0.3, delta);
    }
    NoiseCorrectedSums merged = first;
    merged += second;
    EXPECT_NEAR(merged.uw, all.uw, 1e-15);
    EXPECT_NEAR(merged.known.xx, all.known.xx, 1e-18);
    EXPECT_DOUBLE_EQ(merged.wallDof, all.wallDof);
    merged -= second;
    EXPECT_NEAR(merged.ww, first.ww, 1e-15);
    EXPECT_DOUBLE_EQ(merged.n, first.n);
    // noise-free velocities: no variance, so the corrected line is the profile's slope exactly
    NoiseCorrectedSums exact;
    for (int i = 0; i < 40; ++i) {
        const double vw = 0.05 * std::sin(0.7 * i) - 0.01, da = 0.6e-3 + 1e-5 * (i % 7), db = 2.4e-3 - 2e-5 * (i % 5);
        exact.add(WallSlabStats{2, vw * (1 + h * da), 0.0, da}, WallSlabStats{2, vw * (1 + h * db), 0.0, db}, 0.3, delta);
    }
    const CorrectedLine line = noiseCorrectedLine(exact);
    ASSERT_TRUE(line.valid);
    EXPECT_NEAR(line.slope, h, 1e-9 * h);
    EXPECT_NEAR(line.intercept, 0.0, 1e-9);
    EXPECT_NEAR(line.signalShare, 1.0, 1e-12);
    // a slab cell of one particle with no cell of two in its bin: no variance to take off, not valid
    NoiseCorrectedSums lonely;
    for (int i = 0; i < 5; ++i) {
        lonely.add(WallSlabStats{1, 0.01 * i, 0.0, 1e-3}, WallSlabStats{1, 0.02 * i, 0.0, 2.5e-3}, 0.1, delta);
    }
    EXPECT_FALSE(noiseCorrectedLine(lonely).valid);
}
