#include "analysis/Calibration.hpp"

#include "analysis/CalibrationError.hpp"
#include "analysis/JohnsonJackson.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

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
    std::vector<NoiseCorrectedSums> corrected(static_cast<std::size_t>(bins_.count));
    for (const WallSample& s : sampler_.sampleFrame(frame)) {
        const int k = bins_.index(s.solidsFraction);
        if (k < 0) {
            ++outside_;
            continue;
        }
        sums[static_cast<std::size_t>(k)].add(s.wallVelocity, s.wallGradient, s.solidsFraction);
        corrected[static_cast<std::size_t>(k)].add(s.wallSlab, s.innerSlab, s.solidsFraction, sampler_.grid().dz);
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
    perFrameCorrected_.push_back(std::move(corrected));
}

// The noise-corrected bins: their lines, jackknife errors, and whether each enters the fit.
struct CorrectedBins {
    std::vector<CorrectedLine> lines;
    std::vector<double> slopeErrors;   // [1/m], -1: none
    std::vector<bool> used;
};

namespace {

CorrectedBins correctedBins(const std::vector<std::vector<NoiseCorrectedSums>>& perFrame,
                            const std::vector<NoiseCorrectedSums>& total, long minPoints) {
    CorrectedBins c;
    c.slopeErrors = jackknifeSlopeErrors(perFrame, total);
    for (std::size_t k = 0; k < total.size(); ++k) {
        c.lines.push_back(noiseCorrectedLine(total[k]));
        c.used.push_back(c.lines.back().valid && c.lines.back().points >= minPoints && c.slopeErrors[k] > 0.0);
    }
    return c;
}

// The log law of resampled sums with the whole window's bins and weights (1 / jackknife SE^2):
// the weights are a choice of the fit, so resamples keep them and the spread is the estimate's.
NoiseCorrectedFitter correctedFitter(const CorrectedBins& full, long minPoints, double z) {
    return [&full, minPoints, z](const std::vector<NoiseCorrectedSums>& sums) -> std::optional<LogLawFit> {
        std::vector<BinPoint> points;
        for (std::size_t k = 0; k < sums.size(); ++k) {
            if (!full.used[k]) continue;
            const CorrectedLine line = noiseCorrectedLine(sums[k]);
            if (!line.valid || line.points < minPoints) continue;
            points.push_back(BinPoint{sums[k].meanAlpha(), line.slope * z, full.slopeErrors[k] * z});
        }
        if (points.size() < 3) return std::nullopt;
        return fitLogLaw(points);
    };
}

BinNoise binNoise(const NoiseCorrectedSums& s, const RegressionSums& paper, const CorrectedLine& line, double z) {
    BinNoise b;
    if (s.wallDof > 0.0) b.wallVelocitySD = std::sqrt(s.pooledWallVariance());
    if (s.innerDof > 0.0) b.innerVelocitySD = std::sqrt(s.pooledInnerVariance());
    for (std::size_t i = 0; i < slabCountClasses && s.n > 0.0; ++i) {
        b.wallCountShare[i] = s.wallCounts[i] / s.n;
        b.innerCountShare[i] = s.innerCounts[i] / s.n;
    }
    double bias = 0.0;
    b.paperBiasKnown = paperNoiseBias(s, paper.sxx, paper.sxy, bias);
    b.paperNoiseBias = bias * z;
    b.signalShare = line.signalShare;
    return b;
}

// h_JJ Z over the bins' range, with the TFM case's closures (61 points).
std::vector<std::pair<double, double>> johnsonJacksonCurve(const CalibrationOptions& o, double z) {
    KineticTheoryClosures closures{o.restitution, o.alphaMax, o.alphaMinFriction, o.particleDiameter};
    if (o.gidaspowSinclairJackson) {
        closures.viscosity = ViscosityModel::Gidaspow;
        closures.radial = RadialModel::SinclairJackson;
    }
    std::vector<std::pair<double, double>> curve;
    const double top = std::min(o.binHigh, o.alphaMax - 1e-3);
    const int n = 61;
    for (int i = 0; i < n; ++i) {
        const double a = o.binLow + (top - o.binLow) * i / (n - 1);
        curve.emplace_back(a, johnsonJacksonNormalizedSlip(a, o.specularity, z, closures));
    }
    return curve;
}

}  // namespace

void CalibrationAccumulator::resampleLaw(const CorrectedBins& corrected, CalibrationResult& r) const {
    const bool paper = options_.estimator == SlipEstimator::paper;
    const double z = r.grid.bed.thickness;
    BootstrapSettings bs;
    bs.blockFrames = options_.bootstrapBlockFrames;
    bs.resamples = options_.bootstrapResamples;
    bs.confidenceLevel = options_.confidenceLevel;
    bs.seed = options_.bootstrapSeed;
    bs.minPointsPerBin = options_.minPointsPerBin;
    bs.bedThickness = z;
    const NoiseCorrectedFitter fitCorrected = correctedFitter(corrected, options_.minPointsPerBin, z);
    r.bootstrap = paper ? blockBootstrap(perFrame_, bs) : blockBootstrap(perFrameCorrected_, bs, fitCorrected);
    if (!r.bootstrap.done) r.warnings.push_back(r.bootstrap.note);
    // Whether the block outlasts the frames' correlation: the spread at shorter and longer blocks
    // (at most a fifth of the resamples each, enough for a spread to a few per cent).
    bs.resamples = std::min(options_.bootstrapResamples, 200);
    const std::vector<int> lengths{1, 5, 10, 25, 50, 100};
    if (bs.resamples > 0) {
        r.blockSweep = paper ? blockLengthSweep(perFrame_, bs, lengths)
                             : blockLengthSweep(perFrameCorrected_, bs, lengths, fitCorrected);
    }
    r.batchMeans = paper ? batchMeans(perFrame_, options_.batchFrames, options_.confidenceLevel,
                                      options_.minPointsPerBin, z)
                         : batchMeans(perFrameCorrected_, options_.batchFrames, options_.confidenceLevel,
                                      options_.minPointsPerBin, fitCorrected);
    if (!r.batchMeans.done) r.warnings.push_back(r.batchMeans.note);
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
    const std::vector<NoiseCorrectedSums> correctedTotal = binSumsOfFrames(perFrameCorrected_, 0, perFrameCorrected_.size());
    const double z = r.grid.bed.thickness;
    const BinnedFit binned = fitBins(total, options_.minPointsPerBin, z);
    const CorrectedBins corrected = correctedBins(perFrameCorrected_, correctedTotal, options_.minPointsPerBin);
    r.binIntervalT = r.frames >= 2 ? studentTQuantile(0.5 * (1.0 + options_.confidenceLevel), static_cast<int>(r.frames - 1))
                                   : 0.0;
    const bool paper = options_.estimator == SlipEstimator::paper;
    std::string table;
    std::vector<BinPoint> correctedPoints;
    for (int k = 0; k < bins_.count; ++k) {
        const auto i = static_cast<std::size_t>(k);
        const LineFit& line = binned.lines[i];
        r.paperBins.push_back(BinSummary{bins_.lower(k), bins_.upper(k), total[i].meanAlpha, line.points,
                                         line.slope * z, line.slopeStandardError * z, line.intercept, line.rSquared,
                                         binned.used[i]});
        const CorrectedLine& c = corrected.lines[i];
        r.noiseCorrectedBins.push_back(BinSummary{bins_.lower(k), bins_.upper(k), correctedTotal[i].meanAlpha(), c.points,
                                                  c.slope * z, std::max(0.0, corrected.slopeErrors[i]) * z, c.intercept,
                                                  c.signalShare, corrected.used[i]});
        if (corrected.used[i]) {
            correctedPoints.push_back(BinPoint{correctedTotal[i].meanAlpha(), c.slope * z, corrected.slopeErrors[i] * z});
        }
        r.noise.push_back(binNoise(correctedTotal[i], total[i], c, z));
        const bool used = paper ? binned.used[i] : corrected.used[i];
        const long points = line.points;
        const std::string why = points < options_.minPointsPerBin ? fmt::format(", fewer than the minimum {}", options_.minPointsPerBin)
                                : paper                          ? std::string(", no spread in V_wall")
                                : !c.valid                       ? fmt::format(": {}", c.note)
                                                                 : std::string(": a leave-one-frame-out fit is not valid");
        table += fmt::format("\n  [{:.3f}, {:.3f}): {} points{}", bins_.lower(k), bins_.upper(k), points,
                             used ? "" : (points < options_.minPointsPerBin ? " (too few)" : " (degenerate)"));
        if (!used) {
            r.warnings.push_back(fmt::format("alpha_s bin [{:.3f}, {:.3f}) left out of the fit: {} points{}",
                                             bins_.lower(k), bins_.upper(k), points, why));
        }
    }
    r.bins = paper ? r.paperBins : r.noiseCorrectedBins;
    const bool fitted = paper ? binned.fitted : correctedPoints.size() >= 3;
    if (!fitted) {
        const long usable = std::count_if(r.bins.begin(), r.bins.end(), [](const BinSummary& b) { return b.usedInFit; });
        throw CalibrationError(fmt::format(
            "calibration: only {} alpha_s bin(s) have at least {} points (minimum points per bin); the fit of "
            "A ln alpha_s + B needs 3. Points per bin over {} frame(s):{}\nHint: more frames, wider bins "
            "(--bin-width) or a lower --min-bin-points.",
            usable, options_.minPointsPerBin, r.frames, table));
    }
    r.fit = paper ? binned.fit : fitLogLaw(correctedPoints);
    resampleLaw(corrected, r);
    r.scatter = scatter_;

    r.johnsonJackson = johnsonJacksonCurve(options_, z);
    return r;
}

}  // namespace ligfoam::analysis
