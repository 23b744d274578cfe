#include "analysis/SlipRegression.hpp"

#include <cassert>
#include <cmath>

namespace ligfoam::analysis {

void RegressionSums::add(double x, double y, double alpha) {
    n += 1.0;
    const double dx = x - meanX;
    const double dy = y - meanY;
    meanX += dx / n;
    meanY += dy / n;
    meanAlpha += (alpha - meanAlpha) / n;
    sxx += dx * (x - meanX);
    syy += dy * (y - meanY);
    sxy += dx * (y - meanY);
}

std::vector<RegressionSums> binSumsOfFrames(const std::vector<std::vector<RegressionSums>>& perFrameBins,
                                            std::size_t first, std::size_t end) {
    std::vector<RegressionSums> sums(perFrameBins.empty() ? 0 : perFrameBins.front().size());
    for (std::size_t f = first; f < end; ++f) {
        for (std::size_t k = 0; k < sums.size(); ++k) sums[k].merge(perFrameBins[f][k]);
    }
    return sums;
}

void RegressionSums::merge(const RegressionSums& o) {
    if (o.n == 0.0) return;
    if (n == 0.0) {
        *this = o;
        return;
    }
    const double total = n + o.n;
    const double dx = o.meanX - meanX;
    const double dy = o.meanY - meanY;
    const double f = n * o.n / total;
    sxx += o.sxx + dx * dx * f;
    syy += o.syy + dy * dy * f;
    sxy += o.sxy + dx * dy * f;
    meanX += dx * o.n / total;
    meanY += dy * o.n / total;
    meanAlpha += (o.meanAlpha - meanAlpha) * o.n / total;
    n = total;
}

LineFit ordinaryLeastSquares(const RegressionSums& s) {
    LineFit fit;
    fit.points = std::lround(s.n);
    if (s.n < 3.0 || !(s.sxx > 0.0)) {
        return fit;
    }
    fit.slope = s.sxy / s.sxx;
    fit.intercept = s.meanY - fit.slope * s.meanX;
    const double residual = std::max(0.0, s.syy - fit.slope * s.sxy);
    fit.slopeStandardError = std::sqrt(residual / (s.n - 2.0) / s.sxx);
    fit.rSquared = s.syy > 0.0 ? s.sxy * s.sxy / (s.sxx * s.syy) : 0.0;
    fit.valid = true;
    return fit;
}

AlphaBins AlphaBins::fromRange(double low, double high, double width) {
    AlphaBins bins;
    bins.low = low;
    bins.width = width;
    bins.count = static_cast<int>(std::lround((high - low) / width));
    return bins;
}

int AlphaBins::index(double alpha) const {
    // Edges are decimal numbers (0.05, 0.10, ...) that binary floating point cannot hold, so
    // (alpha - low) / width lands a few ulps below an integer for alpha on an edge: a value
    // within 1e-9 bin widths below an edge counts as on it (so 0.15 is in [0.15, 0.20)).
    const double q = (alpha - low) / width + 1e-9;
    if (!(q >= 0.0)) return -1;
    const double k = std::floor(q);
    return k < count ? static_cast<int>(k) : -1;
}

LogLawFit fitLogLaw(const std::vector<BinPoint>& points) {
    assert(points.size() >= 3);
    double sw = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
    for (const BinPoint& p : points) {
        assert(p.standardError > 0.0 && p.meanAlpha > 0.0);
        const double w = 1.0 / (p.standardError * p.standardError);
        const double x = std::log(p.meanAlpha);
        sw += w;
        sx += w * x;
        sy += w * p.normalizedSlip;
        sxx += w * x * x;
        sxy += w * x * p.normalizedSlip;
    }
    const double det = sw * sxx - sx * sx;
    LogLawFit fit;
    fit.A = (sw * sxy - sx * sy) / det;
    fit.B = (sxx * sy - sx * sxy) / det;
    fit.standardErrorA = std::sqrt(sw / det);
    fit.standardErrorB = std::sqrt(sxx / det);
    fit.covarianceAB = -sx / det;
    for (const BinPoint& p : points) {
        const double r = (p.normalizedSlip - fit.A * std::log(p.meanAlpha) - fit.B) / p.standardError;
        fit.chiSquared += r * r;
    }
    fit.bins = static_cast<int>(points.size());
    fit.degreesOfFreedom = fit.bins - 2;
    return fit;
}

BinnedFit fitBins(const std::vector<RegressionSums>& binSums, long minPoints, double bedThickness) {
    BinnedFit result;
    std::vector<BinPoint> points;
    for (const RegressionSums& s : binSums) {
        const LineFit line = ordinaryLeastSquares(s);
        const bool use = line.valid && line.points >= minPoints && line.slopeStandardError > 0.0;
        result.lines.push_back(line);
        result.used.push_back(use);
        if (use) {
            points.push_back(
                BinPoint{s.meanAlpha, line.slope * bedThickness, line.slopeStandardError * bedThickness});
        }
    }
    if (points.size() >= 3) {
        result.fit = fitLogLaw(points);
        result.fitted = true;
    }
    return result;
}

}  // namespace ligfoam::analysis
