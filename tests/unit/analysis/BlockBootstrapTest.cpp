// The moving-block bootstrap on frames correlated in runs: the spread it reports against block
// length, and the interval of the zero crossing alpha_0 = exp(-B / A).
#include "analysis/BlockBootstrap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

namespace {

using namespace ligfoam::analysis;

constexpr double thickness = 0.01;   // Z [m]
constexpr double trueA = 0.5, trueB = 0.7;
const double alphas[] = {0.1, 0.2, 0.35, 0.5};

// Frames in runs of `run` frames that share one perturbation of every bin's slope (drawn anew
// per run), so frames are correlated over `run` frames and independent across runs. The
// perturbation (0.2 in h_w Z) dwarfs the within-frame scatter, so the runs set the spread.
std::vector<std::vector<RegressionSums>> correlatedFrames(int frames, int run, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> shift(0.0, 0.2 / thickness), x(0.0, 0.3), noise(0.0, 0.01);
    std::vector<std::vector<RegressionSums>> perFrame(frames, std::vector<RegressionSums>(4));
    std::vector<double> delta(4);
    for (int f = 0; f < frames; ++f) {
        if (f % run == 0) {
            for (double& d : delta) d = shift(rng);
        }
        for (int k = 0; k < 4; ++k) {
            const double h = (trueA * std::log(alphas[k]) + trueB) / thickness + delta[k];
            for (int p = 0; p < 50; ++p) {
                const double v = x(rng);
                perFrame[f][k].add(v, h * v + noise(rng), alphas[k]);
            }
        }
    }
    return perFrame;
}

BootstrapSettings settings() {
    BootstrapSettings s;
    s.resamples = 400;
    s.seed = 7;
    s.bedThickness = thickness;
    return s;
}

TEST(BlockBootstrap, SpreadGrowsWithTheBlockUntilItOutlastsTheCorrelation) {
    // 100 independent runs of 10 frames. Blocks of 1 frame treat the 1000 frames as independent:
    // their spread is that of a mean of 1000 draws where there are 100. Moving blocks of 10 or 25
    // frames hold whole runs, but a block that straddles two runs averages them, which lowers
    // its spread: counting the runs' shares of every block start gives SE(1)/SE(10) = 0.386 and
    // SE(25)/SE(10) = 1.14 (for a bootstrap that ignored the order of frames both would be 1).
    // Each spread is estimated from 100 runs (about 7 %) and 400 resamples (3.5 %); accepted
    // within 25 %: [0.29, 0.48] and [0.85, 1.45] (seeds 11-15 gave 0.38-0.43 and 1.04-1.16).
    const auto frames = correlatedFrames(1000, 10, 11);
    const auto sweep = blockLengthSweep(frames, settings(), {1, 10, 25, 600});
    ASSERT_EQ(sweep.size(), 3u);   // 600 frames leave fewer than two blocks: left out
    EXPECT_EQ(sweep[0].blockFrames, 1);
    EXPECT_EQ(sweep[1].blockFrames, 10);
    EXPECT_EQ(sweep[2].blockFrames, 25);
    const double shortToRun = sweep[0].standardErrorA / sweep[1].standardErrorA;
    const double longToRun = sweep[2].standardErrorA / sweep[1].standardErrorA;
    std::cout << "SE(A) at 1, 10, 25 frames: " << sweep[0].standardErrorA << ", " << sweep[1].standardErrorA << ", "
              << sweep[2].standardErrorA << " (ratios " << shortToRun << ", " << longToRun << ")\n";
    EXPECT_GT(shortToRun, 0.29);
    EXPECT_LT(shortToRun, 0.48);
    EXPECT_GT(longToRun, 0.85);
    EXPECT_LT(longToRun, 1.45);
}

TEST(BlockBootstrap, ZeroCrossingIntervalHoldsTheTruthAndTheFit) {
    // alpha_0 = exp(-B/A) = exp(-1.4) = 0.247 for the law the frames were drawn from. The
    // resampled laws' alpha_0 bracket the fit's, and a 95 % interval from 100 independent runs
    // holds the truth (a 1-in-20 miss at this seed would show as a failure that stays: the
    // seeds are fixed).
    const auto frames = correlatedFrames(1000, 10, 15);
    BootstrapSettings s = settings();
    s.blockFrames = 10;
    const BootstrapResult r = blockBootstrap(frames, s);
    ASSERT_TRUE(r.done);
    std::vector<RegressionSums> all(4);
    for (const auto& f : frames) {
        for (int k = 0; k < 4; ++k) all[k].merge(f[k]);
    }
    const BinnedFit fit = fitBins(all, s.minPointsPerBin, thickness);
    ASSERT_TRUE(fit.fitted);
    const double fitted = zeroCrossing(fit.fit.A, fit.fit.B);
    EXPECT_LT(r.lowerZeroCrossing, fitted);
    EXPECT_GT(r.upperZeroCrossing, fitted);
    EXPECT_LT(r.lowerZeroCrossing, std::exp(-trueB / trueA));
    EXPECT_GT(r.upperZeroCrossing, std::exp(-trueB / trueA));
}

}  // namespace
