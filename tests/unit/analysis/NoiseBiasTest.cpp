// The two slip estimators on noisy synthetic wall frames (NoisyWallBed) with a known law: the
// noise-corrected one recovers it, its per-bin intervals cover the truth, and the paper's shows
// the bias its pair's shared noise predicts.
#include "NoisyWallBed.hpp"
#include "analysis/BatchMeans.hpp"
#include "analysis/Calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace {

using namespace ligfoam::analysis;
using ligfoam::analysis::testing::NoisyWallBedSpec;
namespace synthetic = ligfoam::analysis::testing;

CalibrationOptions optionsFor(SlipEstimator estimator, int resamples) {
    CalibrationOptions o;
    o.estimator = estimator;
    o.distributorExclusion = 0.0;   // the synthetic cells are all bed: none is near a real distributor or surface
    o.surfaceExclusion = 0.0;
    o.bootstrapBlockFrames = 1;     // synthetic frames are independent
    o.bootstrapResamples = resamples;
    o.batchFrames = 0;
    o.scatterPoints = 0;
    return o;
}

CalibrationResult calibrate(const NoisyWallBedSpec& spec, SlipEstimator estimator, int resamples = 0) {
    const CalibrationOptions o = optionsFor(estimator, resamples);
    CalibrationAccumulator acc(SlabGrid::fromBed(spec.bed, o.nominalCellSize, o.slabCount), o);
    for (int f = 0; f < spec.frames; ++f) {
        const synthetic::NoisyFrame frame = synthetic::makeNoisyFrame(spec, f);
        acc.addFrame(ParticleFrameView{frame.position.data(), frame.velocity.data(), frame.diameter.data(),
                                       frame.diameter.size()});
    }
    return acc.finish();
}

double truthOf(const NoisyWallBedSpec& spec, std::size_t bin) {
    return synthetic::noisyBedTrueSlip(spec, synthetic::noisyBedSolidsFraction(spec, spec.spheresPerWallCell[bin]));
}

// One seed, noise up to twice the DEM's dilute 0.06 m/s: the law h_w Z = 0.4 ln alpha_s + 1.2 is
// positive above alpha_s = 0.05. 4 SE per bin: twelve bins all inside by chance with
// probability 1 - 12 * 6e-5; the zero crossing is tested against the paper's 0.25.
TEST(NoiseCorrectedEstimator, recoversAPositiveEverywhereLaw) {
    NoisyWallBedSpec spec;
    const CalibrationResult r = calibrate(spec, SlipEstimator::noiseCorrected, 300);
    ASSERT_EQ(r.fit.bins, 12);
    for (std::size_t k = 0; k < r.bins.size(); ++k) {
        EXPECT_NEAR(r.bins[k].normalizedSlip, truthOf(spec, k), 4.0 * r.bins[k].standardError)
            << "bin " << k << " alpha " << r.bins[k].meanAlpha;
    }
    ASSERT_TRUE(r.bootstrap.done);
    EXPECT_NEAR(r.fit.A, spec.A, 4.0 * r.bootstrap.standardErrorA);
    EXPECT_NEAR(r.fit.B, spec.B, 4.0 * r.bootstrap.standardErrorB);
    EXPECT_LT(zeroCrossing(r.fit.A, r.fit.B), 0.12);
    std::cout << "noise-corrected: A = " << r.fit.A << " +- " << r.bootstrap.standardErrorA << ", B = " << r.fit.B
              << " +- " << r.bootstrap.standardErrorB << ", alpha_0 = " << zeroCrossing(r.fit.A, r.fit.B) << '\n';

    // the same frames through the paper's estimator: the sign change the data do not have
    const CalibrationResult paper = calibrate(spec, SlipEstimator::paper);
    EXPECT_LT(paper.bins.front().normalizedSlip, 0.0);
    EXPECT_GT(zeroCrossing(paper.fit.A, paper.fit.B), 0.15);
    std::cout << "paper: A = " << paper.fit.A << ", B = " << paper.fit.B
              << ", alpha_0 = " << zeroCrossing(paper.fit.A, paper.fit.B) << '\n';
}

// Without noise the corrected estimate is the law itself (the centres' own distances, no
// attenuation) but for one second-order term: the profile's own spread across a slab,
// (h_w V_w)^2 var(d) in a cell, is counted as noise and taken off (here about 1e-5 of V_w^2,
// 0.2-0.4 % of h_w Z; docs/calibration.md), hence 1 % and a signal share within 1e-3 of 1. The
// paper's keeps the bias of its slab mid-plane geometry only, which the generator predicts.
TEST(NoiseCorrectedEstimator, isExactWithoutNoise) {
    NoisyWallBedSpec spec;
    spec.sigmaDilute = spec.sigmaDense = 0.0;
    spec.frames = 4;
    const CalibrationResult r = calibrate(spec, SlipEstimator::noiseCorrected);
    for (std::size_t k = 0; k < r.noiseCorrectedBins.size(); ++k) {
        EXPECT_NEAR(r.noiseCorrectedBins[k].normalizedSlip, truthOf(spec, k), 0.01 * std::abs(truthOf(spec, k)))
            << "bin " << k;
        EXPECT_NEAR(r.noiseCorrectedBins[k].rSquared, 1.0, 1e-3) << "signal share, bin " << k;
        // the noise-free paper pair: its cells' slopes spread with their centres (4 of its SEs), and
        // 0.005 covers the Monte Carlo error of the prediction
        EXPECT_NEAR(r.paperBins[k].normalizedSlip, synthetic::paperExpectedSlip(spec, spec.spheresPerWallCell[k], false),
                    4.0 * r.paperBins[k].standardError + 0.005)
            << "paper, bin " << k;
    }
}

// The paper's estimate converges to the ratio of its pair's expected covariance and variance,
// noise included (the generator's own prediction). Tolerance 4 of its OLS SEs plus 0.01 for the
// prediction's Monte Carlo error. The diagnostics: the pooled within-cell SD is the generator's
// sigma (3 %: the profile's spread across a slab adds (h V_w dd)^2 ~ 1e-6 of it), and the
// estimated noise bias is the prediction's with noise minus without, within 4 SEs of the
// noise-corrected estimate of the bin (the bias is the paper's estimate minus its own
// noise-corrected value, which carries that estimate's sampling error) plus 0.01.
TEST(PaperEstimator, showsThePredictedNoiseBias) {
    NoisyWallBedSpec spec;
    spec.frames = 60;
    spec.seed = 7;
    const CalibrationResult r = calibrate(spec, SlipEstimator::paper);
    for (std::size_t k = 0; k < r.bins.size(); ++k) {
        const int spheres = spec.spheresPerWallCell[k];
        const double withNoise = synthetic::paperExpectedSlip(spec, spheres, true);
        const double noiseFree = synthetic::paperExpectedSlip(spec, spheres, false);
        EXPECT_NEAR(r.bins[k].normalizedSlip, withNoise, 4.0 * r.bins[k].standardError + 0.01) << "bin " << k;
        const double sigma = synthetic::noisyBedNoise(spec, synthetic::noisyBedSolidsFraction(spec, spheres));
        const BinNoise& n = r.noise[k];
        EXPECT_NEAR(n.wallVelocitySD, sigma, 0.03 * sigma) << "bin " << k;
        EXPECT_NEAR(n.innerVelocitySD, sigma, 0.03 * sigma) << "bin " << k;
        ASSERT_TRUE(n.paperBiasKnown);
        const double predictedBias = withNoise - noiseFree;
        EXPECT_NEAR(n.paperNoiseBias, predictedBias, 4.0 * r.noiseCorrectedBins[k].standardError + 0.01) << "bin " << k;
        double shares = 0.0;
        for (double s : n.wallCountShare) shares += s;
        EXPECT_NEAR(shares, 1.0, 1e-12);
    }
    // the dilute bins' bias is the size of the law itself (truth 0.09 at alpha_s 0.063)
    EXPECT_LT(r.noise.front().paperNoiseBias, -0.5);
}

// Per-bin 95 % intervals (+- t(F-1) jackknife SE) over 200 seeds, at the DEM's dilute noise and at
// twice it: each bin's coverage in [0.90, 0.99]. For a true 95 % the chance that a bin falls
// outside is 7e-4 (binomial 200, 0.95), about 2 % for the 24 bins together. The paper's OLS
// intervals on the same frames miss in the dilute bins: the test can fail.
class Coverage : public ::testing::TestWithParam<double> {};

TEST_P(Coverage, noiseCorrectedBinIntervalsHoldTheTruth) {
    const int seeds = 200;
    NoisyWallBedSpec spec;
    spec.sigmaDilute = GetParam();
    spec.frames = 20;
    std::vector<int> covered(spec.spheresPerWallCell.size(), 0), paperCovered(covered);
    for (int seed = 1; seed <= seeds; ++seed) {
        spec.seed = static_cast<std::uint64_t>(seed) + 1000;
        const CalibrationResult r = calibrate(spec, SlipEstimator::noiseCorrected);
        const double paperT = studentTQuantile(0.975, 1000);
        for (std::size_t k = 0; k < covered.size(); ++k) {
            const BinSummary& b = r.noiseCorrectedBins[k];
            covered[k] += std::abs(b.normalizedSlip - truthOf(spec, k)) <= r.binIntervalT * b.standardError;
            const BinSummary& p = r.paperBins[k];
            paperCovered[k] += std::abs(p.normalizedSlip - truthOf(spec, k)) <= paperT * p.standardError;
        }
    }
    for (std::size_t k = 0; k < covered.size(); ++k) {
        const double c = static_cast<double>(covered[k]) / seeds;
        std::cout << "bin " << k << ": coverage " << c << " (paper " << static_cast<double>(paperCovered[k]) / seeds
                  << ")\n";
        EXPECT_GE(c, 0.90) << "bin " << k;
        EXPECT_LE(c, 0.99) << "bin " << k;
    }
    EXPECT_LT(static_cast<double>(paperCovered[0]) / seeds, 0.5);
}

INSTANTIATE_TEST_SUITE_P(DemNoiseAndTwice, Coverage, ::testing::Values(0.06, 0.12));

}  // namespace
