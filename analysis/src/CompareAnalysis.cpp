#include "analysis/CompareAnalysis.hpp"

#include "analysis/BubblePaths.hpp"
#include "analysis/CompareError.hpp"
#include "analysis/FieldSnapshotReader.hpp"
#include "analysis/SnapshotReader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ligfoam::analysis {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void require(bool ok, const char* option, double value, const char* allowed) {
    if (!ok) throw CompareError(fmt::format("option {} = {}: {}", option, value, allowed));
}

nlohmann::json windowJson(const TimeWindow& w) {
    auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    return {{"start_s", finite(w.start)}, {"end_s", finite(w.end)}};
}

double meanOf(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? nan : s / static_cast<double>(v.size());
}

double stdOf(const std::vector<double>& v) {
    if (v.size() < 2) return nan;
    const double m = meanOf(v);
    double s = 0.0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// Counts of each cell's alpha_s by height band and alpha_s bin.
void addAlphaCounts(const PlaneGrid& grid, const std::vector<double>& alpha, SourceMetrics& m) {
    const std::size_t bands = m.alphaCounts.size(), bins = m.alphaBinEdges.size() - 1;
    for (int iy = 0; iy < grid.ny; ++iy) {
        const auto band = static_cast<std::size_t>(grid.centreY(iy) / (m.alphaBandEdges[1] - m.alphaBandEdges[0]));
        if (band >= bands) continue;
        for (int ix = 0; ix < grid.nx; ++ix) {
            const double a = alpha[grid.cell(ix, iy)];
            const auto bin = static_cast<std::size_t>(
                std::upper_bound(m.alphaBinEdges.begin(), m.alphaBinEdges.end(), a) - m.alphaBinEdges.begin());
            m.alphaCounts[band][std::clamp<std::size_t>(bin, 1, bins) - 1] += 1;
        }
    }
}

// RMS over the bed's cells (time-averaged alpha_s > 0.05, or its mirror's) of the map minus its
// mirror image in x: 0 for a mirror-symmetric bed.
double mirrorAsymmetry(const PlaneGrid& grid, const std::vector<double>& alpha) {
    double sum = 0.0;
    long n = 0;
    for (int iy = 0; iy < grid.ny; ++iy) {
        for (int ix = 0; ix < grid.nx; ++ix) {
            const double a = alpha[grid.cell(ix, iy)], b = alpha[grid.cell(grid.nx - 1 - ix, iy)];
            if (!(a > 0.05 || b > 0.05)) continue;
            sum += (a - b) * (a - b);
            ++n;
        }
    }
    return n > 0 ? std::sqrt(sum / static_cast<double>(n)) : nan;
}

}  // namespace

void CompareOptions::validate() const {
    require(nominalCellSize > 0.0, "--cell-size", nominalCellSize, "must be > 0 m");
    require(fieldWindow.end >= fieldWindow.start, "--field-window end", fieldWindow.end, "must be >= its start");
    require(bubbleWindow.end >= bubbleWindow.start, "--bubble-window end", bubbleWindow.end, "must be >= its start");
    require(profileHeight > 0.0, "--profile-height", profileHeight, "must be > 0 m");
    require(signDeadBand >= 0.0, "--sign-dead-band", signDeadBand, "must be >= 0 m/s");
    require(surfaceHoldUp > 0.0 && surfaceHoldUp < 1.0, "--surface-holdup", surfaceHoldUp, "must be in (0, 1)");
    require(bubbles.threshold > 0.0 && bubbles.threshold < 1.0, "--bubble-threshold", bubbles.threshold,
            "must be in (0, 1)");
    require(bubbles.connectivity == 4 || bubbles.connectivity == 8, "--connectivity", bubbles.connectivity,
            "allowed: 4 or 8");
    require(bubbles.minCells >= 1, "--min-bubble-cells", bubbles.minCells, "must be >= 1");
    require(tracking.maxSpeed > 0.0, "--max-bubble-speed", tracking.maxSpeed, "must be > 0 m/s");
    require(tracking.maxAreaRatio >= 1.0, "--max-area-ratio", tracking.maxAreaRatio, "must be >= 1");
    require(tracking.minFrames >= 2, "--track-min-frames", tracking.minFrames, "must be >= 2 (a slope needs two frames)");
    require(maxFrameGap > 0.0, "--max-frame-gap", maxFrameGap, "must be > 0 s");
    require(heightBinWidth > 0.0, "--height-bin", heightBinWidth, "must be > 0 m");
    require(diameterBinWidth > 0.0, "--diameter-bin", diameterBinWidth, "must be > 0 m");
    require(diameterBinMax > diameterBinWidth, "--diameter-max", diameterBinMax, "must exceed --diameter-bin");
    require(gravity > 0.0, "--gravity", gravity, "must be > 0 m/s^2");
    require(alphaBandHeight > 0.0, "--alpha-band", alphaBandHeight, "must be > 0 m");
}

nlohmann::json CompareOptions::toJson() const {
    return {{"cellSize_m", nominalCellSize},
            {"fieldWindow", windowJson(fieldWindow)},
            {"bubbleWindow", windowJson(bubbleWindow)},
            {"profileHeight_m", profileHeight},
            {"signDeadBand_m_per_s", signDeadBand},
            {"surfaceHoldup", surfaceHoldUp},
            {"bubbleThreshold", bubbles.threshold},
            {"connectivity", bubbles.connectivity},
            {"minBubbleCells", bubbles.minCells},
            {"maxBubbleSpeed_m_per_s", tracking.maxSpeed},
            {"maxAreaRatio", tracking.maxAreaRatio},
            {"trackMinFrames", tracking.minFrames},
            {"maxFrameGap_s", maxFrameGap},
            {"heightBin_m", heightBinWidth},
            {"diameterBin_m", diameterBinWidth},
            {"diameterMax_m", diameterBinMax},
            {"gravity_m_per_s2", gravity},
            {"alphaBand_m", alphaBandHeight},
            {"velocityTimeAverage", "solids-weighted: sum_t alpha v / sum_t alpha"},
            {"thicknessAverage", "DEM: exact sphere-cell volumes; TFM: mean alpha, alpha-weighted U"}};
}

SourceMetrics analyseFrames(const PlaneGrid& grid, const std::vector<double>& frameTimes, const FrameLoader& load,
                            const CompareOptions& options) {
    options.validate();
    SourceMetrics m;
    m.grid = grid;
    FieldAverager averager(grid);
    PlaneFrame frame;
    BubblePaths paths(options.tracking);
    bool inBubbleRun = false;   // the previous frame was a bubble frame
    double previousTime = nan;
    std::vector<double> heights, diameters;
    double bubbleArea = 0.0, lowestSum = 0.0;
    long framesWithBubbles = 0;
    m.alphaBandEdges = uniformEdges(0.0, grid.height(), options.alphaBandHeight);
    m.alphaBinEdges = uniformEdges(0.0, 0.7, 0.05);
    m.alphaBinEdges.push_back(1.0);
    m.alphaCounts.assign(m.alphaBandEdges.size() - 1, std::vector<long>(m.alphaBinEdges.size() - 1, 0));
    for (std::size_t i = 0; i < frameTimes.size(); ++i) {
        const double t = frameTimes[i];
        const bool field = options.fieldWindow.contains(t), bubble = options.bubbleWindow.contains(t);
        if (!field && !bubble) {
            inBubbleRun = false;
            continue;
        }
        load(i, frame);
        if (field) {
            averager.add(frame);
            if (m.fieldFrames++ == 0) m.fieldFirst = t;
            m.fieldLast = t;
        }
        if (!bubble) {
            inBubbleRun = false;
            continue;
        }
        if (m.bubbleFrames++ == 0) m.bubbleFirst = t;
        m.bubbleLast = t;
        std::vector<Bubble> current = findBubbles(grid, frame.solidsFraction, options.bubbles);
        double lowest = std::numeric_limits<double>::infinity();
        for (const Bubble& b : current) {
            heights.push_back(b.centroidY);
            diameters.push_back(b.diameter);
            bubbleArea += b.area;
            lowest = std::min(lowest, b.centroidY);
        }
        if (!current.empty()) {
            lowestSum += lowest;
            ++framesWithBubbles;
        }
        addAlphaCounts(grid, frame.solidsFraction, m);
        const double dt = t - previousTime;
        if (!inBubbleRun || !(dt > 0.0) || dt > options.maxFrameGap) paths.breakPaths();
        paths.add(t, current);
        inBubbleRun = true;
        previousTime = t;
    }
    const std::vector<BubbleTrack>& tracks = paths.finish();
    std::vector<double> trackDiameters, trackVelocities;
    for (const BubbleTrack& track : tracks) {
        trackDiameters.push_back(track.diameter);
        trackVelocities.push_back(track.riseVelocity);
    }
    if (m.fieldFrames == 0) {
        throw CompareError(fmt::format("field window [{}, {}] s holds no frame (frames from {} to {} s)",
                                       options.fieldWindow.start, options.fieldWindow.end,
                                       frameTimes.empty() ? nan : frameTimes.front(),
                                       frameTimes.empty() ? nan : frameTimes.back()));
    }
    if (m.bubbleFrames == 0) {
        throw CompareError(fmt::format("bubble window [{}, {}] s holds no frame (frames from {} to {} s)",
                                       options.bubbleWindow.start, options.bubbleWindow.end,
                                       frameTimes.empty() ? nan : frameTimes.front(),
                                       frameTimes.empty() ? nan : frameTimes.back()));
    }
    m.meanSolidsFraction = averager.meanSolidsFraction();
    m.solidsFractionVariance = averager.solidsFractionVariance();
    m.varianceByRow = holdUpProfile(grid, m.solidsFractionVariance);   // the same mean over x
    m.meanVelocityX = averager.meanVelocityX();
    m.meanVelocityY = averager.meanVelocityY();
    m.holdUp = holdUpProfile(grid, m.meanSolidsFraction);
    m.surfaceHeight = surfaceHeight(grid, m.holdUp, options.surfaceHoldUp);
    m.solidsHeight = 0.0;
    for (double h : m.holdUp) m.solidsHeight += h * grid.dy;
    m.profileRow = rowAtHeight(grid, options.profileHeight);
    m.profileHeight = grid.centreY(m.profileRow);
    m.profileVelocityY = rowValues(grid, m.meanVelocityY, m.profileRow);
    m.convectionCells = convectionCellCount(m.profileVelocityY, options.signDeadBand);
    m.bubbleCount = static_cast<long>(diameters.size());
    m.meanDiameter = meanOf(diameters);
    m.stdDiameter = stdOf(diameters);
    m.diameterByHeight = binStatistics(heights, diameters, uniformEdges(0.0, grid.height(), options.heightBinWidth));
    const double frames = static_cast<double>(m.bubbleFrames);
    m.bubblesPerFrame = static_cast<double>(m.bubbleCount) / frames;
    m.bubbleAreaFraction = m.surfaceHeight > 0.0 ? bubbleArea / (frames * grid.width() * m.surfaceHeight) : nan;
    m.framesWithBubbles = static_cast<double>(framesWithBubbles) / frames;
    m.lowestBubbleHeight = framesWithBubbles > 0 ? lowestSum / static_cast<double>(framesWithBubbles) : nan;
    m.asymmetryRms = mirrorAsymmetry(grid, m.meanSolidsFraction);
    m.trackCount = static_cast<long>(tracks.size());
    m.meanRiseVelocity = meanOf(trackVelocities);
    m.riseCoefficient = riseCoefficient(tracks, options.gravity);
    m.riseVelocityByDiameter = binStatistics(trackDiameters, trackVelocities,
                                             uniformEdges(0.0, options.diameterBinMax, options.diameterBinWidth));
    return m;
}

SourceMetrics analyseDem(const SnapshotReader& reader, const CompareOptions& options) {
    const SlabGrid slabGrid = SlabGrid::fromBed(reader.bedSize(), options.nominalCellSize, 1);
    const ColumnBinner binner(slabGrid);
    std::vector<double> times(reader.frameCount());
    for (std::size_t i = 0; i < times.size(); ++i) times[i] = reader.frame(i).time;
    ParticleFrameBuffer buffer;
    SourceMetrics m = analyseFrames(
        binner.plane(), times,
        [&](std::size_t i, PlaneFrame& frame) {
            reader.readFrame(i, buffer);
            binner.bin(buffer.view(), reader.frame(i).time, frame);
        },
        options);
    m.path = reader.path();
    m.caseJson = reader.caseJson();
    return m;
}

SourceMetrics analyseTfm(const FieldSnapshotReader& reader, const CompareOptions& options) {
    const BedSize bed = reader.bedSize();
    const PlaneGrid grid{reader.nx(), reader.ny(), bed.width / reader.nx(), bed.height / reader.ny()};
    std::vector<double> times(reader.frameCount()), alpha, velocity;
    for (std::size_t i = 0; i < times.size(); ++i) times[i] = reader.frameTime(i);
    SourceMetrics m = analyseFrames(
        grid, times,
        [&](std::size_t i, PlaneFrame& frame) {
            reader.readFrame(i, alpha, velocity);
            thicknessAverage(grid, reader.nz(), alpha, velocity, reader.frameTime(i), frame);
        },
        options);
    m.path = reader.path();
    m.caseJson = reader.caseJson();
    return m;
}

nlohmann::json differenceFromReference(const SourceMetrics& ref, const SourceMetrics& s) {
    nlohmann::json d;
    d["source"] = s.label;
    d["reference"] = ref.label;
    const bool same = ref.grid.nx == s.grid.nx && ref.grid.ny == s.grid.ny
                      && std::abs(ref.grid.dx - s.grid.dx) < 1e-9 && std::abs(ref.grid.dy - s.grid.dy) < 1e-9;
    d["comparable"] = same;
    d["convectionCells"] = {{"source", s.convectionCells}, {"reference", ref.convectionCells}};
    d["surfaceHeight_m"] = {{"source", s.surfaceHeight}, {"reference", ref.surfaceHeight},
                             {"difference", s.surfaceHeight - ref.surfaceHeight}};
    d["meanBubbleDiameter_m"] = {{"source", s.meanDiameter}, {"reference", ref.meanDiameter},
                                   {"difference", s.meanDiameter - ref.meanDiameter}};
    d["riseCoefficient"] = {{"source", s.riseCoefficient}, {"reference", ref.riseCoefficient}};
    if (!same) return d;
    double sumAbs = 0.0, maxAbs = 0.0;
    for (std::size_t r = 0; r < ref.holdUp.size(); ++r) {
        const double e = std::abs(s.holdUp[r] - ref.holdUp[r]);
        sumAbs += e;
        maxAbs = std::max(maxAbs, e);
    }
    d["holdupMeanAbsDifference"] = sumAbs / static_cast<double>(ref.holdUp.size());
    d["holdupMaxAbsDifference"] = maxAbs;
    double sum2 = 0.0;
    long n = 0;
    for (std::size_t i = 0; i < ref.profileVelocityY.size(); ++i) {
        const double a = s.profileVelocityY[i], b = ref.profileVelocityY[i];
        if (std::isnan(a) || std::isnan(b)) continue;
        sum2 += (a - b) * (a - b);
        ++n;
    }
    d["profileVelocityRmsDifference_m_per_s"] = n > 0 ? std::sqrt(sum2 / static_cast<double>(n)) : nan;
    nlohmann::json byHeight = nlohmann::json::array();
    const BinStatistics& a = s.diameterByHeight;
    const BinStatistics& b = ref.diameterByHeight;
    for (std::size_t i = 0; i + 1 < a.edges.size() && i + 1 < b.edges.size(); ++i) {
        if (a.count[i] == 0 && b.count[i] == 0) continue;
        byHeight.push_back({{"heightLow_m", a.edges[i]}, {"heightHigh_m", a.edges[i + 1]},
                            {"source_m", a.mean[i]}, {"reference_m", b.mean[i]},
                            {"difference_m", a.mean[i] - b.mean[i]}});
    }
    d["bubbleDiameterByHeight"] = byHeight;
    return d;
}

}  // namespace ligfoam::analysis
