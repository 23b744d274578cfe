#include "analysis/BatchMeans.hpp"

#include "analysis/BlockBootstrap.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace ligfoam::analysis {

namespace {

constexpr double pi = 3.14159265358979323846;

// P(|T| < t) for integer degrees of freedom, the closed forms of Abramowitz & Stegun 26.7.3/4
// in theta = atan(t / sqrt(nu)).
double studentTCentralProbability(double t, int nu) {
    const double theta = std::atan(t / std::sqrt(static_cast<double>(nu)));
    const double c2 = std::cos(theta) * std::cos(theta);
    double term = 1.0, sum = 1.0;
    if (nu % 2 == 0) {
        for (int k = 2; k <= nu - 2; k += 2) {
            term *= c2 * (k - 1) / k;
            sum += term;
        }
        return std::sin(theta) * sum;
    }
    if (nu == 1) return 2.0 * theta / pi;
    for (int k = 3; k <= nu - 2; k += 2) {
        term *= c2 * (k - 1) / k;
        sum += term;
    }
    return 2.0 / pi * (theta + std::sin(theta) * std::cos(theta) * sum);
}

}  // namespace

double studentTQuantile(double p, int nu) {
    if (nu < 1 || !(p >= 0.5 && p < 1.0)) {
        throw std::invalid_argument(fmt::format("studentTQuantile: p = {} with {} degrees of freedom; allowed: "
                                                "0.5 <= p < 1 and at least 1 degree of freedom", p, nu));
    }
    const double central = 2.0 * p - 1.0;   // P(|T| < t)
    double lo = 0.0, hi = 1.0;
    while (studentTCentralProbability(hi, nu) < central) hi *= 2.0;
    for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (studentTCentralProbability(mid, nu) < central ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

namespace {

template <typename Sums, typename Fitter>
BatchMeansResult batchMeansOf(const std::vector<std::vector<Sums>>& perFrameBins, int batchFrames,
                              double confidenceLevel, long minPointsPerBin, const Fitter& fitLaw) {
    BatchMeansResult r;
    r.batchFrames = batchFrames;
    const long frames = static_cast<long>(perFrameBins.size());
    if (batchFrames == 0) {
        r.note = "batch means switched off (0 frames per batch)";
        return r;
    }
    const long count = frames / batchFrames;
    if (count < 2) {
        r.note = fmt::format("{} frames hold fewer than two batches of {}: no batch means", frames, batchFrames);
        return r;
    }
    std::vector<double> as, bs;
    for (long b = 0; b < count; ++b) {
        const long first = b * batchFrames;
        const long end = b + 1 == count ? frames : first + batchFrames;
        const std::optional<LogLawFit> fit =
            fitLaw(binSumsOfFrames(perFrameBins, static_cast<std::size_t>(first), static_cast<std::size_t>(end)));
        if (!fit) {
            r.note = fmt::format("batch {} (frames {}-{}) has fewer than 3 bins with {} points: no batch means", b + 1,
                                 first, end - 1, minPointsPerBin);
            r.batches.clear();
            return r;
        }
        r.batches.push_back({first, end - first, fit->A, fit->B});
        as.push_back(fit->A);
        bs.push_back(fit->B);
    }
    const double k = static_cast<double>(count);
    for (std::size_t i = 0; i < as.size(); ++i) {
        r.meanA += as[i] / k;
        r.meanB += bs[i] / k;
    }
    r.standardErrorA = sampleStandardDeviation(as) / std::sqrt(k);
    r.standardErrorB = sampleStandardDeviation(bs) / std::sqrt(k);
    r.degreesOfFreedom = static_cast<int>(count - 1);
    const double t = studentTQuantile(0.5 * (1.0 + confidenceLevel), r.degreesOfFreedom);
    r.lowerA = r.meanA - t * r.standardErrorA;
    r.upperA = r.meanA + t * r.standardErrorA;
    r.lowerB = r.meanB - t * r.standardErrorB;
    r.upperB = r.meanB + t * r.standardErrorB;
    r.done = true;
    return r;
}

}  // namespace

BatchMeansResult batchMeans(const std::vector<std::vector<RegressionSums>>& perFrameBins, int batchFrames,
                            double confidenceLevel, long minPointsPerBin, double bedThickness) {
    const auto paper = [&](const std::vector<RegressionSums>& sums) -> std::optional<LogLawFit> {
        const BinnedFit fit = fitBins(sums, minPointsPerBin, bedThickness);
        if (!fit.fitted) return std::nullopt;
        return fit.fit;
    };
    return batchMeansOf(perFrameBins, batchFrames, confidenceLevel, minPointsPerBin, paper);
}

BatchMeansResult batchMeans(const std::vector<std::vector<NoiseCorrectedSums>>& perFrameBins, int batchFrames,
                            double confidenceLevel, long minPointsPerBin, const NoiseCorrectedFitter& fit) {
    return batchMeansOf(perFrameBins, batchFrames, confidenceLevel, minPointsPerBin, fit);
}

}  // namespace ligfoam::analysis
