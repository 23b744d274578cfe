#pragma once
// Synthetic wall frames with particle velocity noise, for the estimators' bias and coverage
// tests. Written apart from the estimators: it places spheres and draws velocities from a known
// law, and nothing in it computes an estimate.
//
// Every x-y cell of a frame holds, at each wall, k whole spheres in the two wall slabs (k from
// `spheresPerWallCell`, one per alpha_s bin, so a bin holds one alpha_s value and one true h_w)
// and 4 in the middle of the thickness (so every cell is below the bed surface). Each wall sphere
// goes to the wall slab or the next with probability 1/2 (both get at least one), its centre
// uniform over the part of the slab it can reach: the wall slab [r, Delta] (no centre is closer
// to the wall than a radius), the next [Delta, 2 Delta - r] (the sphere stays in the wall
// region, so alpha_s is exactly k V_p / (dx dy 2 Delta)). Velocities:
//   V_y = V_w (1 + h_w d) + sigma(alpha_s) xi,  h_w Z = A ln alpha_s + B,  d the centre's distance
// from the wall, V_w ~ N(mean, spread^2) per wall face, xi ~ N(0, 1) per particle, and a noise
// that grows as the bed gets dilute: sigma = sigmaDense + (sigmaDilute - sigmaDense)(1 - alpha/0.65).
#include "analysis/SlabGrid.hpp"

#include <cstdint>
#include <vector>

namespace ligfoam::analysis::testing {

struct NoisyWallBedSpec {
    BedSize bed{0.05, 0.10, 0.01};   // 15 x 30 cells of 3.333 mm, 6 slabs of 1.667 mm
    double particleDiameter = 1.14e-3;
    double A = 0.4, B = 1.2;   // positive for every alpha_s above exp(-3) = 0.05: no sign change
    double wallVelocityMean = -0.03, wallVelocitySpread = 0.1;   // V_w [m/s]
    double sigmaDilute = 0.12, sigmaDense = 0.02;                  // [m/s]
    std::vector<int> spheresPerWallCell{3, 6, 8, 11, 13, 16, 18, 20, 23, 25, 27, 29};
    int frames = 30;
    std::uint64_t seed = 1;
};

struct NoisyFrame {
    std::vector<double> position, velocity, diameter;
};

double noisyBedSolidsFraction(const NoisyWallBedSpec& spec, int spheres);   // alpha_s of a wall cell
double noisyBedNoise(const NoisyWallBedSpec& spec, double solidsFraction);    // sigma [m/s]
double noisyBedTrueSlip(const NoisyWallBedSpec& spec, double solidsFraction); // h_w Z
NoisyFrame makeNoisyFrame(const NoisyWallBedSpec& spec, int frameIndex);

// What the paper's per-bin estimate converges to on these frames, h_w Z, from the generator's
// own distributions (Monte Carlo over `draws` wall faces, independent of the frames): the ratio
// of the expected covariance to the expected variance of its pair, with (noise = true) or
// without the particles' noise.
double paperExpectedSlip(const NoisyWallBedSpec& spec, int spheres, bool noise, int draws = 400000);

}  // namespace ligfoam::analysis::testing
