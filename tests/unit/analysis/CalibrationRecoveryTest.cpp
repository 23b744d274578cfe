// End to end on synthetic snapshots: the calibration recovers the A and B it was given.
#include "SyntheticBed.hpp"
#include "analysis/CalibrateSnapshots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using namespace ligfoam::analysis;
using ligfoam::analysis::testing::SyntheticBedSpec;

std::string outputPath(const std::string& name) { return std::string(LIGFOAM_TEST_OUTPUT_DIR) + "/" + name; }

// Tolerances, from the noise of SyntheticBed (sigma per particle, s spread of V_wall,
// Delta = Z/6, n1 and n2 particles in the two wall slabs, N points in a bin):
//  * the slab means carry noise e_k ~ N(0, sigma^2/n_k); x = V_wall = V_w + 1.5 e1 - 0.5 e2 and
//    y = dV/dn = h V_w + (e2 - e1)/Delta, so the OLS slope has
//      SE(h) = sqrt(sigma^2 (1/n1 + 1/n2)) / Delta / (sqrt(N) s)
//    and, because x carries noise correlated with y's (errors in variables), a bias
//      b = [cov(ex, ey) - h var(ex)] / (s^2 + var(ex)),
//      cov = -(1.5 sigma^2/n1 + 0.5 sigma^2/n2)/Delta,  var(ex) = 2.25 sigma^2/n1 + 0.25 sigma^2/n2;
//    the worst case is n1 = 1, n2 = 2 and the largest |h|: |b| <= (1.75 sigma^2/Delta + |h|max
//    2.375 sigma^2) / s^2 (about 5e-4 in h_w Z for sigma = 3 mm/s, s = 0.5 m/s).
//  * A per-bin estimate is accepted within 5 SE + |b| Z (5 sigma: a false alarm is < 1e-6).
//  * A and B are linear in the bin values, A = sum c_k y_k; their SE comes from the fit and the
//    bias adds at most sum |c_k| |b| Z, with sum |c_k| < 3 for these bins (ln alpha_s spans
//    [-2.8, -0.5]), so A and B are accepted within 5 SE + 3 |b| Z.
double biasBound(const SyntheticBedSpec& s) {
    const double delta = s.bed.thickness / 6.0;
    const double sigma2 = s.velocityNoise * s.velocityNoise;
    double hMax = 0.0;
    for (int n : s.particlesPerWallCell) {
        const double a = ligfoam::analysis::testing::wallCellSolidsFraction(s, n);
        hMax = std::max(hMax, std::abs(s.A * std::log(a) + s.B) / s.bed.thickness);
    }
    const double b = (1.75 * sigma2 / delta + hMax * 2.375 * sigma2) / (s.wallVelocitySpread * s.wallVelocitySpread);
    return b * s.bed.thickness;
}

// The paper's estimator: the tolerances above are its own (SyntheticBed's wall slab of the
// dilute bin holds one particle in every cell, so the noise-corrected estimator, which measures
// the noise from cells of two, rightly leaves that bin out; NoiseBiasTest covers it).
CalibrationOptions fastOptions() {
    CalibrationOptions o;
    o.estimator = SlipEstimator::paper;
    o.bootstrapBlockFrames = 1;   // synthetic frames are independent
    o.bootstrapResamples = 300;
    return o;
}

void expectRecovery(const SyntheticBedSpec& spec, const CalibrationResult& r) {
    const double bias = biasBound(spec);
    ASSERT_EQ(r.fit.bins, 12);
    for (const BinSummary& b : r.bins) {
        const double truth = spec.A * std::log(b.meanAlpha) + spec.B;
        EXPECT_NEAR(b.normalizedSlip, truth, 5.0 * b.standardError + bias) << "bin [" << b.lower << ", " << b.upper << ")";
        // the paper's sign pattern
        EXPECT_EQ(b.normalizedSlip > 0.0, b.meanAlpha > 0.25) << "bin mean alpha " << b.meanAlpha;
    }
    EXPECT_NEAR(r.fit.A, spec.A, 5.0 * r.fit.standardErrorA + 3.0 * bias);
    EXPECT_NEAR(r.fit.B, spec.B, 5.0 * r.fit.standardErrorB + 3.0 * bias);
}

TEST(CalibrationRecovery, recoversAAndBWithBothWalls) {
    SyntheticBedSpec spec;
    const std::string path = outputPath("synthetic_both_walls.h5");
    ligfoam::analysis::testing::writeSyntheticBed(path, spec);
    const SnapshotReader reader(path);
    const CalibrationResult r = calibrateSnapshots(reader, fastOptions());
    expectRecovery(spec, r);
    std::cout << "recovered A = " << r.fit.A << " +- " << r.fit.standardErrorA << " (truth " << spec.A
              << "), B = " << r.fit.B << " +- " << r.fit.standardErrorB << " (truth " << spec.B << ")\n";

    // The reported bin errors are the predicted ones: SE(h_w Z) = Z sigma sqrt(1/n1 + 1/n2) /
    // (Delta sqrt(N) s). 25 %: the sample variance of N >= 1000 residuals and the sample S_xx
    // are each within 5 sqrt(2/N) < 23 % of their expectations at 5 sigma.
    const double delta = spec.bed.thickness / 6.0;
    for (std::size_t k = 0; k < r.bins.size(); ++k) {
        const int n = spec.particlesPerWallCell[k];
        const int n1 = n / 2, n2 = n - n / 2;
        ASSERT_GE(r.bins[k].points, 1000);
        const double predicted = spec.bed.thickness * spec.velocityNoise * std::sqrt(1.0 / n1 + 1.0 / n2) / delta
                                 / (std::sqrt(static_cast<double>(r.bins[k].points)) * spec.wallVelocitySpread);
        EXPECT_NEAR(r.bins[k].standardError / predicted, 1.0, 0.25) << "bin " << k;
    }
    // The bootstrap sees the same spread: its SE of A within [0.5, 1.5] of the fit's (30 frames
    // resampled one by one: the bootstrap SE itself scatters by about 1/sqrt(2 x 30) = 13 %).
    ASSERT_TRUE(r.bootstrap.done);
    EXPECT_NEAR(r.bootstrap.standardErrorA / r.fit.standardErrorA, 1.0, 0.5);
    EXPECT_NEAR(r.bootstrap.standardErrorB / r.fit.standardErrorB, 1.0, 0.5);
    EXPECT_LT(r.bootstrap.lowerA, r.fit.A);
    EXPECT_GT(r.bootstrap.upperA, r.fit.A);
}

TEST(CalibrationRecovery, rearWallAloneGivesTheSameLaw) {
    // Only the rear wall has particles: its normal points to -z, and a positive h_w means V_y
    // grows into the bed, i.e. towards smaller z. A sign slip would flip A and B.
    SyntheticBedSpec spec;
    spec.front = false;
    spec.frames = 40;
    const std::string path = outputPath("synthetic_rear_wall.h5");
    ligfoam::analysis::testing::writeSyntheticBed(path, spec);
    const SnapshotReader reader(path);
    const CalibrationResult r = calibrateSnapshots(reader, fastOptions());
    expectRecovery(spec, r);
    EXPECT_GT(r.exclusions.fewParticles, 0);   // every front face: empty wall slabs
}

TEST(CalibrationRecovery, noiseFreeSamplesLieOnTheLaw) {
    // Without noise every accepted wall face satisfies dV/dn = h_w(alpha_s) V_wall exactly (up
    // to round-off: 1e-9 relative to |h_w V_wall|, from V ~ 1 m/s differenced over Delta).
    SyntheticBedSpec spec;
    spec.velocityNoise = 0.0;
    const auto frame = ligfoam::analysis::testing::makeSyntheticFrame(spec, 0);
    const SlabGrid grid = SlabGrid::fromBed(spec.bed, CalibrationOptions{}.nominalCellSize, 6);
    WallSampler sampler(grid, CalibrationOptions{});
    const auto& samples = sampler.sampleFrame(
        ParticleFrameView{frame.position.data(), frame.velocity.data(), frame.diameter.data(), frame.diameter.size()});
    ASSERT_GT(samples.size(), 500u);
    for (const WallSample& s : samples) {
        const double h = (spec.A * std::log(s.solidsFraction) + spec.B) / spec.bed.thickness;
        EXPECT_NEAR(s.wallGradient, h * s.wallVelocity, 1e-9 * (1.0 + std::abs(h * s.wallVelocity)));
    }
}

}  // namespace
