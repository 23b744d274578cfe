#include "analysis/CompareSums.hpp"

#include "analysis/CompareError.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ligfoam::analysis {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

nlohmann::json analysisOptionsJson(const CompareOptions& options) {
    nlohmann::json j = options.toJson();
    j.erase("fieldWindow");
    j.erase("bubbleWindow");
    return j;
}

// Counts of each cell's alpha_s by height band and alpha_s bin.
void addAlphaCounts(const PlaneGrid& grid, const std::vector<double>& alpha, SourceSums& s) {
    const std::size_t bands = s.alphaCounts.size(), bins = s.alphaBinEdges.size() - 1;
    const double bandHeight = s.alphaBandEdges[1] - s.alphaBandEdges[0];
    for (int iy = 0; iy < grid.ny; ++iy) {
        const auto band = static_cast<std::size_t>(grid.centreY(iy) / bandHeight);
        if (band >= bands) continue;
        for (int ix = 0; ix < grid.nx; ++ix) {
            const double a = alpha[grid.cell(ix, iy)];
            const auto bin = static_cast<std::size_t>(
                std::upper_bound(s.alphaBinEdges.begin(), s.alphaBinEdges.end(), a) - s.alphaBinEdges.begin());
            s.alphaCounts[band][std::clamp<std::size_t>(bin, 1, bins) - 1] += 1;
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

// Mean and sample SD from count, sum and sum of squares (one pass: for bubble diameters and rise
// velocities the mean/SD ratio is below 10, so the cancellation costs under 1e-13).
double sdOf(long count, double sum, double squares) {
    if (count < 2) return nan;
    const double n = static_cast<double>(count);
    return std::sqrt(std::max(0.0, (squares - sum * sum / n) / (n - 1.0)));
}

BinStatistics binStatisticsOf(const BinSums& s, const std::vector<double>& edges) {
    BinStatistics b;
    b.edges = edges;
    b.count = s.count;
    for (std::size_t i = 0; i < s.count.size(); ++i) {
        b.mean.push_back(s.count[i] > 0 ? s.sum[i] / static_cast<double>(s.count[i]) : nan);
        b.stdDev.push_back(sdOf(s.count[i], s.sum[i], s.sumSquares[i]));
    }
    return b;
}

void addBins(BinSums& into, const BinSums& from) {
    for (std::size_t i = 0; i < into.count.size(); ++i) {
        into.count[i] += from.count[i];
        into.sum[i] += from.sum[i];
        into.sumSquares[i] += from.sumSquares[i];
    }
}

// The row below the bed surface (surfaceHeight()'s crossing), or -1.
int surfaceRow(const PlaneGrid& grid, const std::vector<double>& holdUp, double level) {
    for (int iy = grid.ny - 2; iy >= 0; --iy) {
        if (holdUp[static_cast<std::size_t>(iy)] >= level && holdUp[static_cast<std::size_t>(iy) + 1] < level) return iy;
    }
    return -1;
}

template <typename Get>
std::vector<double> perBatch(const std::vector<const BatchSums*>& batches, Get get) {
    std::vector<double> v;
    v.reserve(batches.size());
    for (const BatchSums* b : batches) v.push_back(static_cast<double>(get(*b)));
    return v;
}

}  // namespace

void BinSums::resize(std::size_t bins) {
    count.assign(bins, 0);
    sum.assign(bins, 0.0);
    sumSquares.assign(bins, 0.0);
}

void BinSums::add(const std::vector<double>& edges, double key, double value) {
    const auto it = std::upper_bound(edges.begin(), edges.end(), key);
    if (it == edges.begin() || it == edges.end()) return;
    const auto b = static_cast<std::size_t>(it - edges.begin()) - 1;
    ++count[b];
    sum[b] += value;
    sumSquares[b] += value * value;
}

long batchIndex(double time, double batchLength) { return static_cast<long>(std::floor(time / batchLength + 1e-6)); }

SumsBuilder::SumsBuilder(const PlaneGrid& grid, const CompareOptions& options)
    : options_(options), paths_(options.tracking) {
    options.validate();
    sums_.options = analysisOptionsJson(options);
    sums_.grid = grid;
    sums_.batchLength = options.batchLength;
    sums_.profileRow = rowAtHeight(grid, options.profileHeight);
    sums_.heightEdges = uniformEdges(0.0, grid.height(), options.heightBinWidth);
    sums_.diameterEdges = uniformEdges(0.0, options.diameterBinMax, options.diameterBinWidth);
    sums_.alphaBandEdges = uniformEdges(0.0, grid.height(), options.alphaBandHeight);
    sums_.alphaBinEdges = uniformEdges(0.0, 0.7, 0.05);
    sums_.alphaBinEdges.push_back(1.0);
    sums_.alphaCounts.assign(sums_.alphaBandEdges.size() - 1, std::vector<long>(sums_.alphaBinEdges.size() - 1, 0));
    for (auto* map : {&sums_.alpha, &sums_.alphaSquared, &sums_.fluxX, &sums_.fluxY}) map->assign(grid.cells(), ExactSum{});
}

void SumsBuilder::closeBatch() {
    if (!open_) return;
    BatchSums& b = sums_.batches.back();
    for (const BubbleTrack& track : paths_.finish()) {
        const double scale = std::sqrt(options_.gravity * track.diameter);
        ++b.tracks;
        b.riseVelocity += track.riseVelocity;
        b.riseScaled += track.riseVelocity * scale;
        b.scaleSquared += scale * scale;
        b.riseByDiameter.add(sums_.diameterEdges, track.diameter, track.riseVelocity);
    }
    open_ = false;
}

BatchSums& SumsBuilder::batchOf(double time) {
    const long index = batchIndex(time, sums_.batchLength);
    if (open_ && sums_.batches.back().index == index) return sums_.batches.back();
    if (!sums_.batches.empty() && index < sums_.batches.back().index) {
        throw CompareError(fmt::format("frame at t = {} s comes after a frame of batch {} (t >= {} s): frames must "
                                       "come in time order", time, sums_.batches.back().index,
                                       static_cast<double>(sums_.batches.back().index) * sums_.batchLength));
    }
    closeBatch();
    BatchSums b;
    b.index = index;
    b.rowSolidsFraction.assign(static_cast<std::size_t>(sums_.grid.ny), 0.0);
    b.profileSolids.assign(static_cast<std::size_t>(sums_.grid.nx), 0.0);
    b.profileFluxY.assign(static_cast<std::size_t>(sums_.grid.nx), 0.0);
    b.diameterByHeight.resize(sums_.heightEdges.size() - 1);
    b.riseByDiameter.resize(sums_.diameterEdges.size() - 1);
    sums_.batches.push_back(std::move(b));
    paths_ = BubblePaths(options_.tracking);   // paths end at a batch's edges
    inBubbleRun_ = false;
    open_ = true;
    return sums_.batches.back();
}

void SumsBuilder::skip() { inBubbleRun_ = false; }

void SumsBuilder::add(const PlaneFrame& frame, bool inFieldWindow, bool inBubbleWindow) {
    if (!inFieldWindow && !inBubbleWindow) {
        skip();
        return;
    }
    const PlaneGrid& grid = sums_.grid;
    const double t = frame.time;
    BatchSums& b = batchOf(t);
    if (inFieldWindow) {
        ++sums_.mapFrames;
        sums_.fieldFirst = std::min(sums_.fieldFirst, t);
        sums_.fieldLast = std::max(sums_.fieldLast, t);
        ++b.fieldFrames;
        for (std::size_t c = 0; c < grid.cells(); ++c) {
            const double a = frame.solidsFraction[c];
            sums_.alpha[c].add(a);
            sums_.alphaSquared[c].add(a * a);
            sums_.fluxX[c].add(a * frame.velocityX[c]);
            sums_.fluxY[c].add(a * frame.velocityY[c]);
        }
        for (int iy = 0; iy < grid.ny; ++iy) {
            double row = 0.0;
            for (int ix = 0; ix < grid.nx; ++ix) row += frame.solidsFraction[grid.cell(ix, iy)];
            b.rowSolidsFraction[static_cast<std::size_t>(iy)] += row / grid.nx;
        }
        for (int ix = 0; ix < grid.nx; ++ix) {
            const std::size_t c = grid.cell(ix, sums_.profileRow);
            b.profileSolids[static_cast<std::size_t>(ix)] += frame.solidsFraction[c];
            b.profileFluxY[static_cast<std::size_t>(ix)] += frame.solidsFraction[c] * frame.velocityY[c];
        }
    }
    if (!inBubbleWindow) {
        skip();
        return;
    }
    sums_.bubbleFirst = std::min(sums_.bubbleFirst, t);
    sums_.bubbleLast = std::max(sums_.bubbleLast, t);
    ++b.bubbleFrames;
    const std::vector<Bubble> bubbles = findBubbles(grid, frame.solidsFraction, options_.bubbles);
    double lowest = std::numeric_limits<double>::infinity();
    for (const Bubble& bubble : bubbles) {
        ++b.bubbles;
        b.bubbleArea += bubble.area;
        b.diameter += bubble.diameter;
        b.diameterSquared += bubble.diameter * bubble.diameter;
        b.diameterByHeight.add(sums_.heightEdges, bubble.centroidY, bubble.diameter);
        lowest = std::min(lowest, bubble.centroidY);
    }
    if (!bubbles.empty()) {
        ++b.framesWithBubbles;
        b.lowestHeight += lowest;
    }
    addAlphaCounts(grid, frame.solidsFraction, sums_);
    const double dt = t - previousTime_;
    if (!inBubbleRun_ || !(dt > 0.0) || dt > options_.maxFrameGap) paths_.breakPaths();
    paths_.add(t, bubbles);
    inBubbleRun_ = true;
    previousTime_ = t;
}

SourceSums SumsBuilder::finish() {
    closeBatch();
    return sums_;
}

SourceSums mergeSums(const SourceSums& a, const SourceSums& b) {
    const auto refuse = [&](const std::string& what) {
        throw CompareError(fmt::format("cannot merge the sums of '{}' and '{}': {}", a.path, b.path, what));
    };
    if (a.options != b.options) refuse("they were analysed with other options (all but the windows must agree)");
    if (a.grid.nx != b.grid.nx || a.grid.ny != b.grid.ny || a.grid.dx != b.grid.dx || a.grid.dy != b.grid.dy) {
        refuse(fmt::format("grids {} x {} and {} x {} differ", a.grid.nx, a.grid.ny, b.grid.nx, b.grid.ny));
    }
    if (a.caseJson != b.caseJson) refuse("their snapshot files describe different cases (not parts of one run)");
    SourceSums m = a;
    m.path = a.path == b.path ? a.path : a.path + " + " + b.path;
    m.mapFrames += b.mapFrames;
    for (std::size_t c = 0; c < m.alpha.size(); ++c) {
        m.alpha[c] += b.alpha[c];
        m.alphaSquared[c] += b.alphaSquared[c];
        m.fluxX[c] += b.fluxX[c];
        m.fluxY[c] += b.fluxY[c];
    }
    for (std::size_t i = 0; i < m.alphaCounts.size(); ++i) {
        for (std::size_t k = 0; k < m.alphaCounts[i].size(); ++k) m.alphaCounts[i][k] += b.alphaCounts[i][k];
    }
    m.fieldFirst = std::min(a.fieldFirst, b.fieldFirst);
    m.fieldLast = std::max(a.fieldLast, b.fieldLast);
    m.bubbleFirst = std::min(a.bubbleFirst, b.bubbleFirst);
    m.bubbleLast = std::max(a.bubbleLast, b.bubbleLast);
    m.batches.insert(m.batches.end(), b.batches.begin(), b.batches.end());
    std::stable_sort(m.batches.begin(), m.batches.end(),
                     [](const BatchSums& x, const BatchSums& y) { return x.index < y.index; });
    for (std::size_t i = 1; i < m.batches.size(); ++i) {
        if (m.batches[i].index == m.batches[i - 1].index) {
            const double start = static_cast<double>(m.batches[i].index) * m.batchLength;
            refuse(fmt::format("both hold frames of the batch t = {} .. {} s: parts must meet at a batch edge "
                               "(a multiple of --batch-length {} s; end the earlier part's windows just before it)",
                               start, start + m.batchLength, m.batchLength));
        }
    }
    return m;
}

SourceMetrics metricsFromSums(const SourceSums& s, const CompareOptions& options) {
    if (s.mapFrames == 0) throw CompareError(fmt::format("'{}': its field window holds no frame", s.path));
    const PlaneGrid& grid = s.grid;
    const double confidence = options.confidence;
    SourceMetrics m;
    m.path = s.path;
    m.caseJson = s.caseJson;
    m.grid = grid;
    m.fieldFrames = static_cast<std::size_t>(s.mapFrames);
    m.fieldFirst = s.fieldFirst;
    m.fieldLast = s.fieldLast;

    // totals of the batches, in index order (the same operations for a whole and a merged window)
    BatchSums total;
    total.diameterByHeight.resize(s.heightEdges.size() - 1);
    total.riseByDiameter.resize(s.diameterEdges.size() - 1);
    std::vector<const BatchSums*> fieldBatches, bubbleBatches;
    for (const BatchSums& b : s.batches) {
        if (b.fieldFrames > 0) fieldBatches.push_back(&b);
        if (b.bubbleFrames == 0) continue;
        bubbleBatches.push_back(&b);
        total.bubbleFrames += b.bubbleFrames;
        total.framesWithBubbles += b.framesWithBubbles;
        total.bubbles += b.bubbles;
        total.bubbleArea += b.bubbleArea;
        total.lowestHeight += b.lowestHeight;
        total.diameter += b.diameter;
        total.diameterSquared += b.diameterSquared;
        addBins(total.diameterByHeight, b.diameterByHeight);
        total.tracks += b.tracks;
        total.riseVelocity += b.riseVelocity;
        total.riseScaled += b.riseScaled;
        total.scaleSquared += b.scaleSquared;
        addBins(total.riseByDiameter, b.riseByDiameter);
    }
    if (total.bubbleFrames == 0) {   // e.g. the parts of a run summed before its bubble window (its last 25 s)
        throw CompareError(fmt::format("'{}': its bubble window holds no frame: its sums hold field frames of t = {} .. {} s "
                                       "and none from the bubble window, which began later when they were summed",
                                       s.path, s.fieldFirst, s.fieldLast));
    }
    m.bubbleFrames = static_cast<std::size_t>(total.bubbleFrames);
    m.bubbleFirst = s.bubbleFirst;
    m.bubbleLast = s.bubbleLast;

    // Figure 4: the time-averaged maps
    const double frames = static_cast<double>(s.mapFrames);
    for (std::size_t c = 0; c < grid.cells(); ++c) {
        const double sumAlpha = s.alpha[c].value(), mean = sumAlpha / frames;
        m.meanSolidsFraction.push_back(mean);
        // the difference of two sums: >= 0 up to round-off, which a constant cell would show as -1e-17
        m.solidsFractionVariance.push_back(std::max(0.0, s.alphaSquared[c].value() / frames - mean * mean));
        m.meanVelocityX.push_back(sumAlpha > 0.0 ? s.fluxX[c].value() / sumAlpha : nan);
        m.meanVelocityY.push_back(sumAlpha > 0.0 ? s.fluxY[c].value() / sumAlpha : nan);
    }
    m.varianceByRow = holdUpProfile(grid, m.solidsFractionVariance);   // the same mean over x
    // Figure 5
    m.holdUp = holdUpProfile(grid, m.meanSolidsFraction);
    m.surfaceHeight = surfaceHeight(grid, m.holdUp, options.surfaceHoldUp);
    m.solidsHeight = 0.0;
    for (double h : m.holdUp) m.solidsHeight += h * grid.dy;
    m.profileRow = s.profileRow;
    m.profileHeight = grid.centreY(s.profileRow);
    m.profileVelocityY = rowValues(grid, m.meanVelocityY, s.profileRow);
    m.convectionCells = convectionCellCount(m.profileVelocityY, options.signDeadBand);
    // Figure 6 and the bubbling
    const double bubbleFrames = static_cast<double>(total.bubbleFrames);
    m.bubbleCount = total.bubbles;
    m.meanDiameter = total.bubbles > 0 ? total.diameter / static_cast<double>(total.bubbles) : nan;
    m.stdDiameter = sdOf(total.bubbles, total.diameter, total.diameterSquared);
    m.diameterByHeight = binStatisticsOf(total.diameterByHeight, s.heightEdges);
    m.bubblesPerFrame = static_cast<double>(total.bubbles) / bubbleFrames;
    const double areaScale = grid.width() * m.surfaceHeight;   // the bed's area [m^2]
    m.bubbleAreaFraction = m.surfaceHeight > 0.0 ? total.bubbleArea / (bubbleFrames * areaScale) : nan;
    m.framesWithBubbles = static_cast<double>(total.framesWithBubbles) / bubbleFrames;
    m.lowestBubbleHeight =
        total.framesWithBubbles > 0 ? total.lowestHeight / static_cast<double>(total.framesWithBubbles) : nan;
    m.alphaBandEdges = s.alphaBandEdges;
    m.alphaBinEdges = s.alphaBinEdges;
    m.alphaCounts = s.alphaCounts;
    m.asymmetryRms = mirrorAsymmetry(grid, m.meanSolidsFraction);
    m.trackCount = total.tracks;
    m.meanRiseVelocity = total.tracks > 0 ? total.riseVelocity / static_cast<double>(total.tracks) : nan;
    m.riseCoefficient = total.scaleSquared > 0.0 ? total.riseScaled / total.scaleSquared : nan;
    m.riseVelocityByDiameter = binStatisticsOf(total.riseByDiameter, s.diameterEdges);

    // the intervals
    MetricIntervals& iv = m.intervals;
    iv.fieldBatches = static_cast<long>(fieldBatches.size());
    iv.bubbleBatches = static_cast<long>(bubbleBatches.size());
    const std::vector<double> fieldN = perBatch(fieldBatches, [](const BatchSums& b) { return b.fieldFrames; });
    std::vector<std::vector<double>> rowInfluence;
    for (int iy = 0; iy < grid.ny; ++iy) {
        const auto r = static_cast<std::size_t>(iy);
        rowInfluence.push_back(
            ratioInfluence(perBatch(fieldBatches, [r](const BatchSums& b) { return b.rowSolidsFraction[r]; }), fieldN));
        iv.holdUp.push_back(linearisedInterval(rowInfluence.back(), m.holdUp[r], confidence));
    }
    std::vector<double> solidsInfluence(fieldBatches.size(), 0.0), surfaceInfluence;
    for (const auto& e : rowInfluence) {
        for (std::size_t k = 0; k < e.size(); ++k) solidsInfluence[k] += grid.dy * e[k];
    }
    iv.solidsHeight = linearisedInterval(solidsInfluence, m.solidsHeight, confidence);
    // h = y_i + dy (lo - L) / (lo - hi) between the rows i, i + 1 around the crossing
    if (const int row = surfaceRow(grid, m.holdUp, options.surfaceHoldUp); row >= 0) {
        const double lo = m.holdUp[static_cast<std::size_t>(row)], hi = m.holdUp[static_cast<std::size_t>(row) + 1];
        const double level = options.surfaceHoldUp, d2 = (lo - hi) * (lo - hi);
        const auto& eLo = rowInfluence[static_cast<std::size_t>(row)];
        const auto& eHi = rowInfluence[static_cast<std::size_t>(row) + 1];
        for (std::size_t k = 0; k < eLo.size(); ++k) {
            surfaceInfluence.push_back(grid.dy * ((level - hi) / d2 * eLo[k] + (lo - level) / d2 * eHi[k]));
        }
        iv.surfaceHeight = linearisedInterval(surfaceInfluence, m.surfaceHeight, confidence);
    } else {
        iv.surfaceHeight.value = m.surfaceHeight;
    }
    for (int ix = 0; ix < grid.nx; ++ix) {
        const auto x = static_cast<std::size_t>(ix);
        iv.profileVelocityY.push_back(
            ratioInterval(perBatch(fieldBatches, [x](const BatchSums& b) { return b.profileFluxY[x]; }),
                          perBatch(fieldBatches, [x](const BatchSums& b) { return b.profileSolids[x]; }),
                          m.profileVelocityY[x], confidence));
    }
    std::vector<double> resolvedSigns;
    for (const Interval& p : iv.profileVelocityY) {
        if (p.lower > 0.0 || p.upper < 0.0) resolvedSigns.push_back(p.value);
    }
    iv.convectionCellsResolved = convectionCellCount(resolvedSigns, 0.0);

    const auto bubbleRatio = [&](auto y, auto n, double value) {
        return ratioInterval(perBatch(bubbleBatches, y), perBatch(bubbleBatches, n), value, confidence);
    };
    const auto perFrame = [](const BatchSums& b) { return b.bubbleFrames; };
    iv.bubblesPerFrame = bubbleRatio([](const BatchSums& b) { return b.bubbles; }, perFrame, m.bubblesPerFrame);
    // the bed's area is the field window's, taken as exact here: the interval is the bubbles' own spread
    iv.bubbleAreaFraction = m.surfaceHeight > 0.0
        ? bubbleRatio([areaScale](const BatchSums& b) { return b.bubbleArea / areaScale; }, perFrame,
                      m.bubbleAreaFraction)
        : Interval{};
    iv.framesWithBubbles =
        bubbleRatio([](const BatchSums& b) { return b.framesWithBubbles; }, perFrame, m.framesWithBubbles);
    iv.lowestBubbleHeight = bubbleRatio([](const BatchSums& b) { return b.lowestHeight; },
                                        [](const BatchSums& b) { return b.framesWithBubbles; }, m.lowestBubbleHeight);
    iv.meanDiameter = bubbleRatio([](const BatchSums& b) { return b.diameter; },
                                  [](const BatchSums& b) { return b.bubbles; }, m.meanDiameter);
    // each bin's mean: its sum over its count, batch by batch
    const auto binIntervals = [&](BinSums BatchSums::*bins, const BinStatistics& whole) {
        std::vector<Interval> v;
        for (std::size_t i = 0; i < whole.mean.size(); ++i) {
            v.push_back(bubbleRatio([bins, i](const BatchSums& b) { return (b.*bins).sum[i]; },
                                    [bins, i](const BatchSums& b) { return (b.*bins).count[i]; }, whole.mean[i]));
        }
        return v;
    };
    iv.diameterByHeight = binIntervals(&BatchSums::diameterByHeight, m.diameterByHeight);
    iv.meanRiseVelocity = bubbleRatio([](const BatchSums& b) { return b.riseVelocity; },
                                      [](const BatchSums& b) { return b.tracks; }, m.meanRiseVelocity);
    iv.riseCoefficient = bubbleRatio([](const BatchSums& b) { return b.riseScaled; },
                                     [](const BatchSums& b) { return b.scaleSquared; }, m.riseCoefficient);
    iv.riseVelocityByDiameter = binIntervals(&BatchSums::riseByDiameter, m.riseVelocityByDiameter);
    return m;
}

}  // namespace ligfoam::analysis
