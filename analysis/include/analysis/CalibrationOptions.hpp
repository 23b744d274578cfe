#pragma once
// Every choice of the wall calibration, with the defaults of docs/physics.md §3.
// The result records the options used (CalibrationOutput writes them all).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

namespace ligfoam::analysis {

// Which slabs give the alpha_s attached to a wall face.
enum class WallAlphaRegion {
    twoWallSlabs,   // slabs 1+2 (front) / 6+5 (rear): the 3.3 mm wall cell a TFM sees (default)
    wallSlabOnly,   // slab 1 (front) / 6 (rear)
};

// The one string table of WallAlphaRegion: parsing, errors, docs and output use it.
inline constexpr std::array<std::pair<WallAlphaRegion, std::string_view>, 2> wallAlphaRegionNames{{
    {WallAlphaRegion::twoWallSlabs, "two-wall-slabs"},
    {WallAlphaRegion::wallSlabOnly, "wall-slab"},
}};

std::string_view toString(WallAlphaRegion region);
// Throws CalibrationError naming `where`, the text given, the allowed words and a close match.
WallAlphaRegion parseWallAlphaRegion(std::string_view text, std::string_view where);

// How a bin's h_w is estimated from its wall faces (docs/calibration.md).
enum class SlipEstimator {
    noiseCorrected,   // the profile at the centres' own distances, the particles' noise taken off (default)
    paper,            // the paper's: OLS of (V_2 - V_1)/Delta on 1.5 V_1 - 0.5 V_2
};

inline constexpr std::array<std::pair<SlipEstimator, std::string_view>, 2> slipEstimatorNames{{
    {SlipEstimator::noiseCorrected, "noise-corrected"},
    {SlipEstimator::paper, "paper"},
}};

std::string_view toString(SlipEstimator estimator);
// Throws CalibrationError naming `where`, the text given, the allowed words and a close match.
SlipEstimator parseSlipEstimator(std::string_view text, std::string_view where);

struct CalibrationOptions {
    // grid (§3: n = round(W / cell), so the cells tile the bed exactly). The paper's "3.3 mm" is
    // Z/3 = 3.333 mm: round(H / 3.3 mm) would give 61 rows for H = 0.2 m, not the meshes' 60.
    double nominalCellSize = 0.01 / 3.0;   // [m]
    int slabCount = 6;                 // virtual slabs across the thickness
    WallAlphaRegion alphaRegion = WallAlphaRegion::twoWallSlabs;
    SlipEstimator estimator = SlipEstimator::noiseCorrected;

    // exclusions
    double distributorExclusion = 0.01;   // [m] cells whose centre is closer than this to y = 0
    double surfaceExclusion = 0.01;       // [m] cells whose centre is within this below the surface
    double surfaceSolidsFraction = 0.05;  // the surface is the top of the highest cell with at least this
    int minParticlesPerSlab = 1;          // both wall slabs need at least this many centres

    // alpha_s bins [low + k width, low + (k+1) width)
    double binLow = 0.05;
    double binHigh = 0.65;
    double binWidth = 0.05;
    long minPointsPerBin = 30;   // bins with fewer points are left out of the fit (and reported)

    // block bootstrap over frames
    int bootstrapBlockFrames = 25;   // 0.5 s at 50 Hz, longer than a bubble passage
    int bootstrapResamples = 1000;
    double confidenceLevel = 0.95;
    std::uint64_t bootstrapSeed = 20130501;

    // batch means over frames, the bootstrap's cross-check (0 switches it off)
    int batchFrames = 50;   // 1 s at 50 Hz: each batch's own fit is stable (docs/calibration.md)

    // Johnson & Jackson comparison curve (closures of the TFM case's kineticTheory)
    double specularity = 0.005;
    double restitution = 0.9;   // particle-particle e of the case
    double alphaMax = 0.63;          // cases/tfm: MFIX's kineticTheory closures
    double alphaMinFriction = 0.5;
    bool gidaspowSinclairJackson = false;  // false: Syamlal + CarnahanStarling (the TFM case's)
    double particleDiameter = 1.14e-3;   // [m], used when the file has no diameters to average

    // output
    long scatterPoints = 20000;   // subsample of the scatter written to CSV
};

// Throws CalibrationError for the first inadmissible option (name, value, what is allowed).
void validateOptions(const CalibrationOptions& options);

}  // namespace ligfoam::analysis
