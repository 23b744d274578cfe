#pragma once
// The whole calibration over a stream of frames: binning, per-bin regressions, the log-law fit,
// the block bootstrap and the Johnson & Jackson curve (no I/O; the frames come from a reader).
#include "analysis/BatchMeans.hpp"
#include "analysis/BlockBootstrap.hpp"
#include "analysis/CalibrationOptions.hpp"
#include "analysis/SlabGrid.hpp"
#include "analysis/SlipRegression.hpp"
#include "analysis/WallSampler.hpp"

#include <random>
#include <string>
#include <vector>

namespace ligfoam::analysis {

struct BinSummary {
    double lower, upper;      // [lower, upper) in alpha_s
    double meanAlpha;         // the bin's abscissa: mean alpha_s of its points
    long points;
    double normalizedSlip;    // h_w Z [-]
    double standardError;     // of h_w Z
    double interceptPerZ;     // regression intercept [1/s]
    double rSquared;
    bool usedInFit;
};

struct ScatterPoint {
    double solidsFraction, wallVelocity, wallGradient;
    int bin;
    long frame;
    Wall wall;
};

struct CalibrationResult {
    CalibrationOptions options;
    SlabGrid grid;
    long frames = 0;
    long samplesOutsideBins = 0;
    ExclusionCounts exclusions;
    std::vector<BinSummary> bins;
    LogLawFit fit;
    BootstrapResult bootstrap;
    std::vector<BlockLengthSpread> blockSweep;        // the bootstrap's spread against block length
    BatchMeansResult batchMeans;                       // the bootstrap's cross-check
    std::vector<ScatterPoint> scatter;                 // reservoir subsample
    std::vector<std::pair<double, double>> johnsonJackson;   // (alpha_s, h_JJ Z)
    std::vector<std::string> warnings;
};

class CalibrationAccumulator {
public:
    CalibrationAccumulator(const SlabGrid& grid, const CalibrationOptions& options);

    void addFrame(const ParticleFrameView& frame);

    // Throws CalibrationError if fewer than 3 bins have enough points (it lists every bin with
    // its count and the minimum).
    CalibrationResult finish() const;

private:
    CalibrationOptions options_;
    WallSampler sampler_;
    AlphaBins bins_;
    std::vector<std::vector<RegressionSums>> perFrame_;
    std::vector<ScatterPoint> scatter_;
    long seen_ = 0;   // samples offered to the reservoir
    long outside_ = 0;
    std::mt19937_64 reservoirRng_;
};

}  // namespace ligfoam::analysis
