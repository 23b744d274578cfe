#pragma once
// Batch means over frames for A and B: split the frames into K consecutive batches of L frames,
// fit each batch on its own, and take the spread of the K fits. A cross-check of the block
// bootstrap that needs no resampling: with batches longer than the frames' correlation the K
// fits are nearly independent, and mean +- t(K-1) SD/sqrt(K) is a confidence interval whose
// width carries the uncertainty of estimating the spread from K values.
#include "analysis/BlockBootstrap.hpp"
#include "analysis/SlipRegression.hpp"

#include <string>
#include <vector>

namespace ligfoam::analysis {

struct BatchFit {
    long firstFrame = 0;   // index into the calibrated frames
    long frames = 0;
    double A = 0.0, B = 0.0;
};

struct BatchMeansResult {
    bool done = false;
    int batchFrames = 0;
    std::vector<BatchFit> batches;   // in time order; the last holds the F mod L frames left over
    double meanA = 0.0, meanB = 0.0;
    double standardErrorA = 0.0, standardErrorB = 0.0;   // SD of the batch fits / sqrt(K)
    double lowerA = 0.0, upperA = 0.0, lowerB = 0.0, upperB = 0.0;
    int degreesOfFreedom = 0;   // K - 1
    std::string note;
};

// Student's t quantile: P(T <= t) = p for T with `degreesOfFreedom` >= 1, 0.5 <= p < 1.
double studentTQuantile(double p, int degreesOfFreedom);

// perFrameBins[f][k]: sums of frame f in bin k. Not done (with a note saying why) when
// batchFrames is 0, when the frames hold fewer than two batches, or when a batch has fewer than
// 3 usable bins (leaving that batch out would select the batches).
BatchMeansResult batchMeans(const std::vector<std::vector<RegressionSums>>& perFrameBins, int batchFrames,
                            double confidenceLevel, long minPointsPerBin, double bedThickness);
// The same with the noise-corrected estimator's sums and fit (its bins' rule is the fitter's).
BatchMeansResult batchMeans(const std::vector<std::vector<NoiseCorrectedSums>>& perFrameBins, int batchFrames,
                            double confidenceLevel, long minPointsPerBin, const NoiseCorrectedFitter& fit);

}  // namespace ligfoam::analysis
