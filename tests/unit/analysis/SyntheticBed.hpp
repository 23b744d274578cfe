#pragma once
// Synthetic snapshots with a known wall law h_w Z = A ln alpha_s + B (see SyntheticBed.cpp).
#include "SnapshotTestWriter.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ligfoam::analysis::testing {

struct SyntheticBedSpec {
    BedSize bed{0.05, 0.10, 0.01};   // 15 x 30 cells of 3.333 mm, 6 slabs of 1.667 mm
    double particleDiameter = 1.14e-3;
    double A = 0.8, B = 1.1;          // h_w Z < 0 below alpha_s = exp(-B/A) = 0.253, > 0 above
    double wallVelocitySpread = 0.5;  // s: V_wall ~ N(0, s^2) per wall face and frame [m/s]
    double velocityNoise = 0.003;     // sigma: per-particle V_y noise [m/s]
    std::vector<int> particlesPerWallCell{3, 6, 8, 11, 13, 16, 18, 20, 23, 25, 27, 29};   // one alpha per bin
    bool front = true, rear = true;
    int frames = 30;
    std::uint64_t seed = 42;
};

// alpha_s of a wall cell (two slabs) holding n whole spheres.
double wallCellSolidsFraction(const SyntheticBedSpec& spec, int n);

SnapshotFrame makeSyntheticFrame(const SyntheticBedSpec& spec, int frameIndex);
void writeSyntheticBed(const std::string& path, const SyntheticBedSpec& spec);

}  // namespace ligfoam::analysis::testing
