#pragma once
// The whole calibration over a stream of frames: binning, per-bin regressions, the log-law fit,
// the block bootstrap and the Johnson & Jackson curve (no I/O; the frames come from a reader).
#include "analysis/BatchMeans.hpp"
#include "analysis/BlockBootstrap.hpp"
#include "analysis/CalibrationOptions.hpp"
#include "analysis/SlabGrid.hpp"
#include "analysis/SlipRegression.hpp"
#include "analysis/WallSampler.hpp"

#include <array>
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
    double rSquared;          // the paper's OLS; for the noise-corrected bins, their signal share
    bool usedInFit;
};

// What the particles' own velocity noise does in a bin (docs/calibration.md).
struct BinNoise {
    double wallVelocitySD = -1.0;    // within-cell SD of V_y in the wall slab, pooled [m/s]; -1: no cell of two
    double innerVelocitySD = -1.0;   // the same in the next slab
    std::array<double, slabCountClasses> wallCountShare{}, innerCountShare{};   // cells of 1, 2, 3, 4, 5+ centres
    bool paperBiasKnown = false;
    double paperNoiseBias = 0.0;     // the noise's bias of the paper's h_w Z
    double signalShare = 0.0;        // of V_wall's spread, in the noise-corrected fit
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
    std::vector<BinSummary> bins;      // the chosen estimator's (options.estimator): the fit's
    std::vector<BinSummary> paperBins, noiseCorrectedBins;   // both, side by side
    std::vector<BinNoise> noise;
    double binIntervalT = 0.0;   // t(F - 1) of the noise-corrected bins' jackknife interval, +- t SE
    LogLawFit fit;
    BootstrapResult bootstrap;
    std::vector<BlockLengthSpread> blockSweep;        // the bootstrap's spread against block length
    BatchMeansResult batchMeans;                       // the bootstrap's cross-check
    std::vector<ScatterPoint> scatter;                 // reservoir subsample
    std::vector<std::pair<double, double>> johnsonJackson;   // (alpha_s, h_JJ Z)
    std::vector<std::string> warnings;
};

struct CorrectedBins;

class CalibrationAccumulator {
public:
    CalibrationAccumulator(const SlabGrid& grid, const CalibrationOptions& options);

    void addFrame(const ParticleFrameView& frame);

    // Throws CalibrationError if fewer than 3 bins have enough points (it lists every bin with
    // its count and the minimum).
    CalibrationResult finish() const;

private:
    // The block bootstrap, its block-length sweep and the batch means of the chosen estimator.
    void resampleLaw(const CorrectedBins& corrected, CalibrationResult& r) const;

    CalibrationOptions options_;
    WallSampler sampler_;
    AlphaBins bins_;
    std::vector<std::vector<RegressionSums>> perFrame_;   // the paper's estimator
    std::vector<std::vector<NoiseCorrectedSums>> perFrameCorrected_;
    std::vector<ScatterPoint> scatter_;
    long seen_ = 0;   // samples offered to the reservoir
    long outside_ = 0;
    std::mt19937_64 reservoirRng_;
};

}  // namespace ligfoam::analysis
