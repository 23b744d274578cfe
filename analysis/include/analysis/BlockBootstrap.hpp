#pragma once
// Moving-block bootstrap over frames for A and B (frames are correlated in time): resample
// ceil(F / L) blocks of L consecutive frames with replacement, refit bins and log law, and take
// the percentile interval. Deterministic for a given seed.
#include "analysis/NoiseCorrectedSlip.hpp"
#include "analysis/SlipRegression.hpp"

#include <cstdint>
#include <functional>
#include <optional>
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

// The log-law fit of a set of bin sums, empty with fewer than 3 usable bins: what resampling
// needs of an estimator.
using NoiseCorrectedFitter = std::function<std::optional<LogLawFit>(const std::vector<NoiseCorrectedSums>&)>;

// perFrameBins[f][k]: sums of frame f in bin k. The paper's estimator (fitBins with the
// settings' minimum points and thickness), or the noise-corrected one through `fit`.
BootstrapResult blockBootstrap(const std::vector<std::vector<RegressionSums>>& perFrameBins,
                               const BootstrapSettings& settings);
BootstrapResult blockBootstrap(const std::vector<std::vector<NoiseCorrectedSums>>& perFrameBins,
                               const BootstrapSettings& settings, const NoiseCorrectedFitter& fit);

// blockBootstrap's spread for each of `blockFrames` that leaves at least two blocks.
std::vector<BlockLengthSpread> blockLengthSweep(const std::vector<std::vector<RegressionSums>>& perFrameBins,
                                                BootstrapSettings settings, const std::vector<int>& blockFrames);
std::vector<BlockLengthSpread> blockLengthSweep(const std::vector<std::vector<NoiseCorrectedSums>>& perFrameBins,
                                                BootstrapSettings settings, const std::vector<int>& blockFrames,
                                                const NoiseCorrectedFitter& fit);

}  // namespace ligfoam::analysis
