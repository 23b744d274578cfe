#include "analysis/CalibrationOptions.hpp"

#include "analysis/CalibrationError.hpp"
#include "coupling/DidYouMean.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace ligfoam::analysis {

namespace {

void require(bool ok, std::string_view name, double value, std::string_view allowed) {
    if (!ok) {
        throw CalibrationError(fmt::format("calibration option {}: {} is not allowed; allowed: {}", name, value, allowed));
    }
}

template <typename Enum, std::size_t N>
std::string_view nameOf(const std::array<std::pair<Enum, std::string_view>, N>& table, Enum value) {
    for (const auto& [v, name] : table) {
        if (v == value) return name;
    }
    return "?";
}

template <typename Enum, std::size_t N>
Enum parseWord(const std::array<std::pair<Enum, std::string_view>, N>& table, std::string_view text,
               std::string_view where, std::string_view what) {
    std::string allowed;
    std::vector<std::string> names;
    for (const auto& [value, name] : table) {
        if (name == text) return value;
        allowed += (allowed.empty() ? "" : ", ") + std::string(name);
        names.emplace_back(name);
    }
    const std::string closest = coupling::closestMatch(std::string(text), names);
    throw CalibrationError(fmt::format("{}: unknown {} '{}'; allowed: {}{}", where, what, text, allowed,
                                       closest.empty() ? "" : fmt::format("; did you mean '{}'?", closest)));
}

}  // namespace

std::string_view toString(WallAlphaRegion region) { return nameOf(wallAlphaRegionNames, region); }

WallAlphaRegion parseWallAlphaRegion(std::string_view text, std::string_view where) {
    return parseWord(wallAlphaRegionNames, text, where, "wall alpha region");
}

std::string_view toString(SlipEstimator estimator) { return nameOf(slipEstimatorNames, estimator); }

SlipEstimator parseSlipEstimator(std::string_view text, std::string_view where) {
    return parseWord(slipEstimatorNames, text, where, "slip estimator");
}

void validateOptions(const CalibrationOptions& o) {
    require(o.nominalCellSize > 0.0, "cell-size", o.nominalCellSize, "> 0 m");
    require(o.slabCount >= 4 && o.slabCount % 2 == 0, "slabs", o.slabCount,
            "an even number >= 4 (two wall slabs on each side)");
    require(o.distributorExclusion >= 0.0, "distributor-exclusion", o.distributorExclusion, ">= 0 m");
    require(o.surfaceExclusion >= 0.0, "surface-exclusion", o.surfaceExclusion, ">= 0 m");
    require(o.surfaceSolidsFraction > 0.0 && o.surfaceSolidsFraction < 1.0, "surface-alpha", o.surfaceSolidsFraction,
            "0 < alpha < 1");
    require(o.minParticlesPerSlab >= 1, "min-particles", o.minParticlesPerSlab, ">= 1 (a mean needs a particle)");
    require(o.binLow > 0.0, "bin-low", o.binLow, "> 0 (the fit takes ln alpha_s)");
    require(o.binWidth > 0.0, "bin-width", o.binWidth, "> 0");
    require(o.binHigh > o.binLow && o.binHigh <= 1.0, "bin-high", o.binHigh, "bin-low < bin-high <= 1");
    require(std::abs(std::round((o.binHigh - o.binLow) / o.binWidth) - (o.binHigh - o.binLow) / o.binWidth) < 1e-9,
            "bin-width", o.binWidth, "a width that divides bin-high - bin-low");
    require(o.minPointsPerBin >= 3, "min-bin-points", static_cast<double>(o.minPointsPerBin),
            ">= 3 (a line with a standard error needs n - 2 >= 1)");
    require(o.bootstrapBlockFrames >= 1, "block-frames", o.bootstrapBlockFrames, ">= 1");
    require(o.bootstrapResamples >= 0, "bootstrap", o.bootstrapResamples, ">= 0 (0 switches it off)");
    require(o.batchFrames >= 0, "batch-frames", o.batchFrames, ">= 0 (0 switches batch means off)");
    require(o.confidenceLevel > 0.0 && o.confidenceLevel < 1.0, "confidence", o.confidenceLevel, "0 < level < 1");
    require(o.specularity > 0.0 && o.specularity <= 1.0, "specularity", o.specularity, "0 < phi' <= 1");
    require(o.restitution > 0.0 && o.restitution <= 1.0, "restitution", o.restitution, "0 < e <= 1");
    require(o.alphaMax > 0.0 && o.alphaMax < 1.0, "alpha-max", o.alphaMax, "0 < alphaMax < 1");
    require(o.alphaMinFriction > 0.0 && o.alphaMinFriction < o.alphaMax, "alpha-min-friction", o.alphaMinFriction,
            "0 < alphaMinFriction < alphaMax");
    require(o.particleDiameter > 0.0, "particle-diameter", o.particleDiameter, "> 0 m");
    require(o.scatterPoints >= 0, "scatter-points", static_cast<double>(o.scatterPoints), ">= 0");
}

}  // namespace ligfoam::analysis
