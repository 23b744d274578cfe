#include "analysis/BlockBootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace ligfoam::analysis {

namespace {

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    const double pos = p * static_cast<double>(v.size() - 1);
    const auto i = static_cast<std::size_t>(std::floor(pos));
    const std::size_t j = std::min(i + 1, v.size() - 1);
    return v[i] + (pos - static_cast<double>(i)) * (v[j] - v[i]);
}

void mergeInto(RegressionSums& sum, const RegressionSums& part) { sum.merge(part); }
void mergeInto(NoiseCorrectedSums& sum, const NoiseCorrectedSums& part) { sum += part; }

}  // namespace

double sampleStandardDeviation(const std::vector<double>& v) {
    double mean = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    double s = 0.0;
    for (double x : v) s += (x - mean) * (x - mean);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double zeroCrossing(double a, double b) { return std::exp(-b / a); }

namespace {

template <typename Sums, typename Fitter>
BootstrapResult resample(const std::vector<std::vector<Sums>>& perFrameBins, const BootstrapSettings& s,
                         const Fitter& fitLaw) {
    BootstrapResult result;
    result.blockFrames = s.blockFrames;
    const std::size_t frames = perFrameBins.size();
    const std::size_t block = static_cast<std::size_t>(s.blockFrames);
    if (s.resamples == 0) {
        result.note = "bootstrap switched off (0 resamples)";
        return result;
    }
    if (frames < 2 * block) {
        result.note = "fewer frames than two bootstrap blocks: no confidence interval";
        return result;
    }
    const std::size_t binCount = perFrameBins.front().size();
    // Sums of every block of L consecutive frames (moving blocks), built once.
    const std::size_t starts = frames - block + 1;
    std::vector<std::vector<Sums>> blockSums;
    blockSums.reserve(starts);
    for (std::size_t b = 0; b < starts; ++b) blockSums.push_back(binSumsOfFrames(perFrameBins, b, b + block));
    const std::size_t blocksPerResample = (frames + block - 1) / block;
    std::mt19937_64 rng(s.seed);
    std::uniform_int_distribution<std::size_t> pick(0, starts - 1);
    std::vector<double> as, bs, zeros;
    for (int r = 0; r < s.resamples; ++r) {
        std::vector<Sums> sums(binCount);
        for (std::size_t b = 0; b < blocksPerResample; ++b) {
            const std::size_t start = pick(rng);
            for (std::size_t k = 0; k < binCount; ++k) mergeInto(sums[k], blockSums[start][k]);
        }
        const std::optional<LogLawFit> fit = fitLaw(sums);
        if (!fit) {
            ++result.discarded;
            continue;
        }
        as.push_back(fit->A);
        bs.push_back(fit->B);
        zeros.push_back(zeroCrossing(fit->A, fit->B));
    }
    if (as.size() < 2) {
        result.note = "fewer than two resamples gave a fit";
        return result;
    }
    const double tail = 0.5 * (1.0 - s.confidenceLevel);
    result.done = true;
    result.resamples = static_cast<int>(as.size());
    result.lowerA = percentile(as, tail);
    result.upperA = percentile(as, 1.0 - tail);
    result.lowerB = percentile(bs, tail);
    result.upperB = percentile(bs, 1.0 - tail);
    result.standardErrorA = sampleStandardDeviation(as);
    result.standardErrorB = sampleStandardDeviation(bs);
    result.lowerZeroCrossing = percentile(zeros, tail);
    result.upperZeroCrossing = percentile(zeros, 1.0 - tail);
    return result;
}

template <typename Sums, typename Fitter>
std::vector<BlockLengthSpread> sweep(const std::vector<std::vector<Sums>>& perFrameBins, BootstrapSettings settings,
                                     const std::vector<int>& blockFrames, const Fitter& fitLaw) {
    std::vector<BlockLengthSpread> spreads;
    for (const int length : blockFrames) {
        if (length < 1 || perFrameBins.size() < 2 * static_cast<std::size_t>(length)) continue;
        settings.blockFrames = length;
        const BootstrapResult r = resample(perFrameBins, settings, fitLaw);
        if (r.done) spreads.push_back({length, r.resamples, r.standardErrorA, r.standardErrorB});
    }
    return spreads;
}

auto paperFitter(const BootstrapSettings& s) {
    return [&s](const std::vector<RegressionSums>& sums) -> std::optional<LogLawFit> {
        const BinnedFit fit = fitBins(sums, s.minPointsPerBin, s.bedThickness);
        if (!fit.fitted) return std::nullopt;
        return fit.fit;
    };
}

}  // namespace

BootstrapResult blockBootstrap(const std::vector<std::vector<RegressionSums>>& perFrameBins,
                               const BootstrapSettings& settings) {
    return resample(perFrameBins, settings, paperFitter(settings));
}

BootstrapResult blockBootstrap(const std::vector<std::vector<NoiseCorrectedSums>>& perFrameBins,
                               const BootstrapSettings& settings, const NoiseCorrectedFitter& fit) {
    return resample(perFrameBins, settings, fit);
}

std::vector<BlockLengthSpread> blockLengthSweep(const std::vector<std::vector<RegressionSums>>& perFrameBins,
                                                BootstrapSettings settings, const std::vector<int>& blockFrames) {
    const BootstrapSettings fixed = settings;
    return sweep(perFrameBins, settings, blockFrames, paperFitter(fixed));
}

std::vector<BlockLengthSpread> blockLengthSweep(const std::vector<std::vector<NoiseCorrectedSums>>& perFrameBins,
                                                BootstrapSettings settings, const std::vector<int>& blockFrames,
                                                const NoiseCorrectedFitter& fit) {
    return sweep(perFrameBins, settings, blockFrames, fit);
}

}  // namespace ligfoam::analysis
