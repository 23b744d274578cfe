#pragma once
// Moving-block bootstrap over frames for A and B (frames are correlated in time): resample
// ceil(F / L) blocks of L consecutive frames with replacement, refit bins and log law, and take
// the percentile interval. Deterministic for a given seed.
#include "analysis/SlipRegression.hpp"

#include <cstdint>
#include <vector>

namespace ligfoam::analysis {

struct BootstrapSettings {
    int blockFrames = 25;
    int resamples = 1000;
    double confidenceLevel = 0.95;
    std::uint64_t seed = 1;
    long minPointsPerBin = 30;
    double bedThickness = 0.01;
};

struct BootstrapResult {
    bool done = false;
    int resamples = 0;     // resamples that gave a fit
    int discarded = 0;     // resamples with fewer than 3 usable bins
    int blockFrames = 0;
    double lowerA = 0.0, upperA = 0.0, lowerB = 0.0, upperB = 0.0;
    double standardErrorA = 0.0, standardErrorB = 0.0;   // spread of the resampled A, B
    // the zero crossing alpha_0 = exp(-B / A) of the resampled laws (an A of 0 gives inf or 0)
    double lowerZeroCrossing = 0.0, upperZeroCrossing = 0.0;
    const char* note = "";
};

// The bootstrap spread of A and B for one block length: it grows with the length while blocks
// are shorter than the frames' correlation and levels off beyond it.
struct BlockLengthSpread {
    int blockFrames = 0;
    int resamples = 0;
    double standardErrorA = 0.0, standardErrorB = 0.0;
};

// The sample standard deviation (over n - 1) of at least two values
double sampleStandardDeviation(const std::vector<double>& values);

// alpha_0 = exp(-B / A), where h_w Z changes sign
double zeroCrossing(double a, double b);

// perFrameBins[f][k]: sums of frame f in bin k.
BootstrapResult blockBootstrap(const std::vector<std::vector<RegressionSums>>& perFrameBins,
                               const BootstrapSettings& settings);

// blockBootstrap's spread for each of `blockFrames` that leaves at least two blocks.
std::vector<BlockLengthSpread> blockLengthSweep(const std::vector<std::vector<RegressionSums>>& perFrameBins,
                                                BootstrapSettings settings, const std::vector<int>& blockFrames);

}  // namespace ligfoam::analysis
