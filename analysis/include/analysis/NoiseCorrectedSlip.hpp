#pragma once
// The noise-corrected wall-slip estimator (docs/calibration.md, "The noise-corrected estimator").
//
// The paper's V_wall and dV/dn are made from the same two slab means, so each particle's own
// velocity fluctuation enters both with opposite signs and pulls the per-bin slope down. Here,
// per wall face, with slab means V_a (wall slab) and V_b (next slab), the mean centre distances
// d_a, d_b from the wall, D = d_b - d_a and the profile V(d) = V_w (1 + h d):
//   u = V_b - V_a = h V_w D,   w = V_a d_b - V_b d_a = V_w D   (noise-free),
// and h is the moment-corrected regression of u on w with an intercept term c D (the paper's
// intercept): the known noise (co)variances of w and u, from each slab cell's own within-cell
// variance (or, for a slab cell of one particle, the bin's pooled variance), are taken off the
// sums before solving. All sums are raw and additive: frames merge, and leaving a frame out is a
// subtraction (the jackknife).
#include <array>
#include <cstddef>
#include <vector>

namespace ligfoam::analysis {

// A slab cell at a wall: particle centres in it, their mean V_y, the unbiased sample variance of
// V_y (0 below two particles) and the mean distance of the centres from the wall.
struct WallSlabStats {
    int count = 0;
    double meanVelocity = 0.0;       // [m/s]
    double velocityVariance = 0.0;   // [m^2/s^2]
    double meanDistance = 0.0;       // [m]
};

// Noise moments of a pair (x, y): Var(e_x), Cov(e_x, e_y), Var(e_y), summed over points.
struct NoiseMoments {
    double xx = 0.0, xy = 0.0, yy = 0.0;
};

// Slab cells by particle count: 1, 2, 3, 4, 5 or more.
inline constexpr std::size_t slabCountClasses = 5;

struct NoiseCorrectedSums {
    double n = 0.0;       // wall faces
    double alpha = 0.0;   // sum of alpha_s
    double ww = 0.0, wd = 0.0, dd = 0.0, uw = 0.0, ud = 0.0, uu = 0.0;   // w = V_w D, d = D, u = h V_w D
    // Noise of (w, u) known from the cells' own variances, and the coefficients that multiply
    // the pooled variance of each slab for its single-particle cells.
    NoiseMoments known, perPooledWall, perPooledInner;
    // The same for the paper's pair (1.5 V_a - 0.5 V_b, (V_b - V_a) / Delta): its noise bias.
    NoiseMoments paperKnown, paperPerPooledWall, paperPerPooledInner;
    // Within-cell variance pooled over the cells of two or more: sum (n - 1) s^2 and sum (n - 1).
    double wallSquares = 0.0, wallDof = 0.0, innerSquares = 0.0, innerDof = 0.0;
    std::array<double, slabCountClasses> wallCounts{}, innerCounts{};

    // slabThickness: Delta, for the paper's pair.
    void add(const WallSlabStats& wall, const WallSlabStats& inner, double solidsFraction, double slabThickness);
    NoiseCorrectedSums& operator+=(const NoiseCorrectedSums& o);
    NoiseCorrectedSums& operator-=(const NoiseCorrectedSums& o);

    double meanAlpha() const { return n > 0.0 ? alpha / n : 0.0; }
    // sigma^2 pooled over the bin's cells of two or more particles; -1 if there are none
    double pooledWallVariance() const { return wallDof > 0.0 ? wallSquares / wallDof : -1.0; }
    double pooledInnerVariance() const { return innerDof > 0.0 ? innerSquares / innerDof : -1.0; }
};

// perFrameBins[f][k] summed over frames [first, end).
std::vector<NoiseCorrectedSums> binSumsOfFrames(const std::vector<std::vector<NoiseCorrectedSums>>& perFrameBins,
                                                std::size_t first, std::size_t end);

struct CorrectedLine {
    bool valid = false;
    long points = 0;
    double slope = 0.0;       // h_w [1/m]
    double intercept = 0.0;   // c [1/s]: dV/dn = h_w V_wall + c
    // The share of V_wall's spread (weighted by D^2, intercept removed) that is signal, not
    // noise: 1 without noise; the correction grows as it falls.
    double signalShare = 0.0;
    const char* note = "";    // why not valid
};

// The moment-corrected line of a bin. Not valid with fewer than 3 points, when single-particle
// slab cells need a pooled variance that no cell of two provides, or when the noise takes up
// all of V_wall's spread.
CorrectedLine noiseCorrectedLine(const NoiseCorrectedSums& sums);

// Delete-one-frame jackknife standard error of each bin's corrected slope [1/m] (frames are the
// units, so cells that move together within a frame count as one); -1 where the bin, or one of
// its leave-one-frame-out fits, is not valid.
std::vector<double> jackknifeSlopeErrors(const std::vector<std::vector<NoiseCorrectedSums>>& perFrameBins,
                                         const std::vector<NoiseCorrectedSums>& total);

// The noise bias of the paper's per-bin OLS slope, from its centred sums (sxx, sxy over n
// points) and the paper-pair noise in `sums`: slope - (sxy - f C) / (sxx - f V), f = 1 - 1/n.
// Returns false when the corrected denominator is not positive.
bool paperNoiseBias(const NoiseCorrectedSums& sums, double paperSxx, double paperSxy, double& bias);

}  // namespace ligfoam::analysis
