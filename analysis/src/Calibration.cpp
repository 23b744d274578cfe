#include "analysis/Calibration.hpp"

#include "analysis/CalibrationError.hpp"
#include "analysis/JohnsonJackson.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace ligfoam::analysis {

CalibrationAccumulator::CalibrationAccumulator(const SlabGrid& grid, const CalibrationOptions& options)
    : options_(options),
      sampler_(grid, options),
      bins_(AlphaBins::fromRange(options.binLow, options.binHigh, options.binWidth)),
      reservoirRng_(options.bootstrapSeed + 1) {
    validateOptions(options);
}

void CalibrationAccumulator::addFrame(const ParticleFrameView& frame) {
    const long frameIndex = static_cast<long>(perFrame_.size());
    std::vector<RegressionSums> sums(static_cast<std::size_t>(bins_.count));
    for (const WallSample& s : sampler_.sampleFrame(frame)) {
        const int k = bins_.index(s.solidsFraction);
        if (k < 0) {
            ++outside_;
            continue;
        }
        sums[static_cast<std::size_t>(k)].add(s.wallVelocity, s.wallGradient, s.solidsFraction);
        // reservoir sampling (Vitter's algorithm R) of the scatter
        const ScatterPoint p{s.solidsFraction, s.wallVelocity, s.wallGradient, k, frameIndex, s.wall};
        ++seen_;
        if (static_cast<long>(scatter_.size()) < options_.scatterPoints) {
            scatter_.push_back(p);
        } else if (options_.scatterPoints > 0) {
            std::uniform_int_distribution<long> pick(0, seen_ - 1);
            const long j = pick(reservoirRng_);
            if (j < options_.scatterPoints) scatter_[static_cast<std::size_t>(j)] = p;
        }
    }
    perFrame_.push_back(std::move(sums));
}

CalibrationResult CalibrationAccumulator::finish() const {
    CalibrationResult r;
    r.options = options_;
    r.grid = sampler_.grid();
    r.frames = static_cast<long>(perFrame_.size());
    r.exclusions = sampler_.exclusions();
    r.samplesOutsideBins = outside_;
    if (perFrame_.empty()) {
        throw CalibrationError("calibration: no frames were added");
    }
    const std::vector<RegressionSums> total = binSumsOfFrames(perFrame_, 0, perFrame_.size());
    const double z = r.grid.bed.thickness;
    const BinnedFit binned = fitBins(total, options_.minPointsPerBin, z);
    std::string table;
    for (int k = 0; k < bins_.count; ++k) {
        const LineFit& line = binned.lines[static_cast<std::size_t>(k)];
        const bool used = binned.used[static_cast<std::size_t>(k)];
        r.bins.push_back(BinSummary{bins_.lower(k), bins_.upper(k), total[static_cast<std::size_t>(k)].meanAlpha,
                                    line.points, line.slope * z, line.slopeStandardError * z, line.intercept,
                                    line.rSquared, used});
        table += fmt::format("\n  [{:.3f}, {:.3f}): {} points{}", bins_.lower(k), bins_.upper(k), line.points,
                             used ? "" : (line.points < options_.minPointsPerBin ? " (too few)" : " (degenerate)"));
        if (!used) {
            r.warnings.push_back(fmt::format("alpha_s bin [{:.3f}, {:.3f}) left out of the fit: {} points{}",
                                             bins_.lower(k), bins_.upper(k), line.points,
                                             line.points < options_.minPointsPerBin
                                                 ? fmt::format(", fewer than the minimum {}", options_.minPointsPerBin)
                                                 : ", no spread in V_wall"));
        }
    }
    if (!binned.fitted) {
        const long usable = std::count(binned.used.begin(), binned.used.end(), true);
        throw CalibrationError(fmt::format(
            "calibration: only {} alpha_s bin(s) have at least {} points (minimum points per bin); the fit of "
            "A ln alpha_s + B needs 3. Points per bin over {} frame(s):{}\nHint: more frames, wider bins "
            "(--bin-width) or a lower --min-bin-points.",
            usable, options_.minPointsPerBin, r.frames, table));
    }
    r.fit = binned.fit;
    BootstrapSettings bs;
    bs.blockFrames = options_.bootstrapBlockFrames;
    bs.resamples = options_.bootstrapResamples;
    bs.confidenceLevel = options_.confidenceLevel;
    bs.seed = options_.bootstrapSeed;
    bs.minPointsPerBin = options_.minPointsPerBin;
    bs.bedThickness = z;
    r.bootstrap = blockBootstrap(perFrame_, bs);
    if (!r.bootstrap.done) r.warnings.push_back(r.bootstrap.note);
    // Whether the block outlasts the frames' correlation: the spread at shorter and longer blocks
    // (at most a fifth of the resamples each, enough for a spread to a few per cent).
    bs.resamples = std::min(options_.bootstrapResamples, 200);
    if (bs.resamples > 0) r.blockSweep = blockLengthSweep(perFrame_, bs, {1, 5, 10, 25, 50, 100});
    r.batchMeans = batchMeans(perFrame_, options_.batchFrames, options_.confidenceLevel, options_.minPointsPerBin, z);
    if (!r.batchMeans.done) r.warnings.push_back(r.batchMeans.note);
    r.scatter = scatter_;

    KineticTheoryClosures closures{options_.restitution, options_.alphaMax, options_.alphaMinFriction,
                                   options_.particleDiameter};
    if (options_.gidaspowSinclairJackson) {
        closures.viscosity = ViscosityModel::Gidaspow;
        closures.radial = RadialModel::SinclairJackson;
    }
    const double top = std::min(options_.binHigh, options_.alphaMax - 1e-3);
    const int n = 61;
    for (int i = 0; i < n; ++i) {
        const double a = options_.binLow + (top - options_.binLow) * i / (n - 1);
        r.johnsonJackson.emplace_back(a, johnsonJacksonNormalizedSlip(a, options_.specularity, z, closures));
    }
    return r;
}

}  // namespace ligfoam::analysis
