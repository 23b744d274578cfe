#include "analysis/BedMetrics.hpp"

#include "analysis/CompareError.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ligfoam::analysis {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double pi = 3.14159265358979323846;
}  // namespace

FieldAverager::FieldAverager(const PlaneGrid& grid)
    : grid_(grid), sumAlpha_(grid.cells()), sumAlphaSquared_(grid.cells()), sumFluxX_(grid.cells()),
      sumFluxY_(grid.cells()) {}

void FieldAverager::add(const PlaneFrame& frame) {
    for (std::size_t c = 0; c < grid_.cells(); ++c) {
        const double a = frame.solidsFraction[c];
        sumAlpha_[c] += a;
        sumAlphaSquared_[c] += a * a;
        sumFluxX_[c] += a * frame.velocityX[c];
        sumFluxY_[c] += a * frame.velocityY[c];
    }
    ++frames_;
}

std::vector<double> FieldAverager::meanSolidsFraction() const {
    std::vector<double> m(sumAlpha_);
    for (double& v : m) v = frames_ > 0 ? v / static_cast<double>(frames_) : nan;
    return m;
}

std::vector<double> FieldAverager::solidsFractionVariance() const {
    std::vector<double> v(grid_.cells());
    const double n = static_cast<double>(frames_);
    for (std::size_t c = 0; c < v.size(); ++c) {
        const double mean = sumAlpha_[c] / n;
        // the difference of two sums: >= 0 up to round-off, which a constant cell would show as -1e-17
        v[c] = frames_ > 0 ? std::max(0.0, sumAlphaSquared_[c] / n - mean * mean) : nan;
    }
    return v;
}

std::vector<double> FieldAverager::meanVelocityX() const {
    std::vector<double> m(grid_.cells());
    for (std::size_t c = 0; c < m.size(); ++c) m[c] = sumAlpha_[c] > 0.0 ? sumFluxX_[c] / sumAlpha_[c] : nan;
    return m;
}

std::vector<double> FieldAverager::meanVelocityY() const {
    std::vector<double> m(grid_.cells());
    for (std::size_t c = 0; c < m.size(); ++c) m[c] = sumAlpha_[c] > 0.0 ? sumFluxY_[c] / sumAlpha_[c] : nan;
    return m;
}

std::vector<double> holdUpProfile(const PlaneGrid& grid, const std::vector<double>& solidsFraction) {
    std::vector<double> profile(static_cast<std::size_t>(grid.ny), 0.0);
    for (int iy = 0; iy < grid.ny; ++iy) {
        double sum = 0.0;
        for (int ix = 0; ix < grid.nx; ++ix) sum += solidsFraction[grid.cell(ix, iy)];
        profile[static_cast<std::size_t>(iy)] = sum / grid.nx;
    }
    return profile;
}

int rowAtHeight(const PlaneGrid& grid, double height) {
    if (!(height > 0.0 && height < grid.height())) {
        throw CompareError(fmt::format("profile height {} m: must be inside the bed (0, {}) m", height, grid.height()));
    }
    return std::min(grid.ny - 1, static_cast<int>(height / grid.dy));
}

std::vector<double> rowValues(const PlaneGrid& grid, const std::vector<double>& field, int row) {
    std::vector<double> v(static_cast<std::size_t>(grid.nx));
    for (int ix = 0; ix < grid.nx; ++ix) v[static_cast<std::size_t>(ix)] = field[grid.cell(ix, row)];
    return v;
}

int convectionCellCount(const std::vector<double>& verticalVelocity, double deadBand) {
    int changes = 0;
    int lastSign = 0;
    for (const double v : verticalVelocity) {
        if (std::isnan(v) || std::abs(v) <= deadBand) continue;
        const int sign = v > 0.0 ? 1 : -1;
        if (lastSign != 0 && sign != lastSign) ++changes;
        lastSign = sign;
    }
    return changes;
}

double surfaceHeight(const PlaneGrid& grid, const std::vector<double>& holdUp, double level) {
    for (int iy = grid.ny - 2; iy >= 0; --iy) {
        const double lo = holdUp[static_cast<std::size_t>(iy)], hi = holdUp[static_cast<std::size_t>(iy) + 1];
        if (lo >= level && hi < level) {
            const double f = (lo - level) / (lo - hi);
            return grid.centreY(iy) + f * grid.dy;
        }
    }
    return nan;
}

std::vector<Bubble> findBubbles(const PlaneGrid& grid, const std::vector<double>& solidsFraction,
                                const BubbleOptions& options) {
    const std::size_t n = grid.cells();
    std::vector<int> label(n, -1);   // -1: unvisited or emulsion
    std::vector<std::size_t> stack, region;
    std::vector<Bubble> bubbles;
    const int neighbours = options.connectivity == 8 ? 8 : 4;
    static const int offsets[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
    int next = 0;
    for (std::size_t start = 0; start < n; ++start) {
        if (label[start] >= 0 || !(solidsFraction[start] < options.threshold)) continue;
        region.clear();
        stack.assign(1, start);
        label[start] = next;
        bool touchesTop = false;
        while (!stack.empty()) {
            const std::size_t c = stack.back();
            stack.pop_back();
            region.push_back(c);
            const int ix = static_cast<int>(c % grid.nx), iy = static_cast<int>(c / grid.nx);
            if (iy == grid.ny - 1) touchesTop = true;
            for (int k = 0; k < neighbours; ++k) {
                const int jx = ix + offsets[k][0], jy = iy + offsets[k][1];
                if (jx < 0 || jy < 0 || jx >= grid.nx || jy >= grid.ny) continue;
                const std::size_t d = grid.cell(jx, jy);
                if (label[d] >= 0 || !(solidsFraction[d] < options.threshold)) continue;
                label[d] = next;
                stack.push_back(d);
            }
        }
        ++next;
        if (touchesTop || static_cast<int>(region.size()) < options.minCells) continue;
        double sx = 0.0, sy = 0.0;
        for (const std::size_t c : region) {
            sx += grid.centreX(static_cast<int>(c % grid.nx));
            sy += grid.centreY(static_cast<int>(c / grid.nx));
        }
        const double count = static_cast<double>(region.size());
        const double area = count * grid.dx * grid.dy;
        bubbles.push_back(Bubble{area, std::sqrt(4.0 * area / pi), sx / count, sy / count,
                                 static_cast<int>(region.size())});
    }
    return bubbles;
}

std::vector<BubbleTrack> trackBubbles(const std::vector<Bubble>& before, const std::vector<Bubble>& after,
                                      double dt, const TrackOptions& options) {
    std::vector<BubbleTrack> tracks;
    for (const auto& [i, j] : pairBubbles(before, after, dt, options)) {
        tracks.push_back(BubbleTrack{0.5 * (before[i].diameter + after[j].diameter),
                                     0.5 * (before[i].centroidY + after[j].centroidY),
                                     (after[j].centroidY - before[i].centroidY) / dt});
    }
    return tracks;
}

std::vector<std::pair<std::size_t, std::size_t>> pairBubbles(const std::vector<Bubble>& before,
                                                             const std::vector<Bubble>& after, double dt,
                                                             const TrackOptions& options) {
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    if (!(dt > 0.0)) return pairs;
    const double reach2 = std::pow(options.maxSpeed * dt, 2);
    auto nearest = [](const Bubble& b, const std::vector<Bubble>& others) {
        std::size_t best = others.size();
        double bestD2 = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < others.size(); ++j) {
            const double d2 = std::pow(others[j].centroidX - b.centroidX, 2) + std::pow(others[j].centroidY - b.centroidY, 2);
            if (d2 < bestD2) {
                bestD2 = d2;
                best = j;
            }
        }
        return std::make_pair(best, bestD2);
    };
    for (std::size_t i = 0; i < before.size(); ++i) {
        const auto [j, d2] = nearest(before[i], after);
        if (j == after.size() || d2 > reach2) continue;
        if (nearest(after[j], before).first != i) continue;   // not mutual
        const double ratio = std::max(before[i].area, after[j].area) / std::min(before[i].area, after[j].area);
        if (ratio > options.maxAreaRatio) continue;
        pairs.emplace_back(i, j);
    }
    return pairs;
}

BinStatistics binStatistics(const std::vector<double>& keys, const std::vector<double>& values,
                            const std::vector<double>& edges) {
    BinStatistics s;
    s.edges = edges;
    const std::size_t bins = edges.size() > 1 ? edges.size() - 1 : 0;
    std::vector<double> sum(bins, 0.0), sum2(bins, 0.0);
    s.count.assign(bins, 0);
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const auto it = std::upper_bound(edges.begin(), edges.end(), keys[i]);
        if (it == edges.begin() || it == edges.end()) continue;
        const std::size_t b = static_cast<std::size_t>(it - edges.begin()) - 1;
        sum[b] += values[i];
        ++s.count[b];
    }
    s.mean.assign(bins, nan);
    s.stdDev.assign(bins, nan);
    for (std::size_t b = 0; b < bins; ++b) {
        if (s.count[b] > 0) s.mean[b] = sum[b] / static_cast<double>(s.count[b]);
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {   // second pass: no cancellation
        const auto it = std::upper_bound(edges.begin(), edges.end(), keys[i]);
        if (it == edges.begin() || it == edges.end()) continue;
        const std::size_t b = static_cast<std::size_t>(it - edges.begin()) - 1;
        sum2[b] += std::pow(values[i] - s.mean[b], 2);
    }
    for (std::size_t b = 0; b < bins; ++b) {
        if (s.count[b] > 1) s.stdDev[b] = std::sqrt(sum2[b] / static_cast<double>(s.count[b] - 1));
    }
    return s;
}

std::vector<double> uniformEdges(double lo, double hi, double width) {
    if (!(width > 0.0) || !(hi > lo)) {
        throw CompareError(fmt::format("bins from {} to {} by {}: need hi > lo and width > 0", lo, hi, width));
    }
    std::vector<double> edges;
    for (int i = 0;; ++i) {
        const double e = lo + i * width;
        edges.push_back(e);
        if (e >= hi - 1e-12 * width) break;
    }
    return edges;
}

double riseCoefficient(const std::vector<BubbleTrack>& tracks, double gravity) {
    double num = 0.0, den = 0.0;
    for (const BubbleTrack& t : tracks) {
        const double s = std::sqrt(gravity * t.diameter);
        num += s * t.riseVelocity;
        den += s * s;
    }
    return den > 0.0 ? num / den : nan;
}

}  // namespace ligfoam::analysis
