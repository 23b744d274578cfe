// Synthetic bed. Every x-y cell of every frame gets, at each wall, n whole spheres (n drawn from
// the list, so every alpha_s bin holds a single alpha_s value and the log law is sampled without
// a within-bin spread), n/2 centred on the wall slab's mid-plane and n - n/2 on the next slab's,
// at random x, y at least a radius from the cell faces: the wall-cell alpha_s is exactly
// n V_p / (dx dy 2 Delta). Particle velocities follow the linear profile across the thickness
//   V_y(n) = V_w (1 + h_w n) + noise,  h_w = (A ln alpha_s + B) / Z,  n = distance from the wall,
// so V_1 = V_w (1 + h_w Delta/2), V_2 = V_w (1 + 3 h_w Delta/2), and the tool's V_wall and
// (V_2 - V_1)/Delta recover V_w and h_w V_w exactly when the noise is zero.
#include "SyntheticBed.hpp"

#include "analysis/CalibrationOptions.hpp"

#include <cmath>
#include <random>

namespace ligfoam::analysis::testing {

namespace {
constexpr double pi = 3.14159265358979323846;
}

double wallCellSolidsFraction(const SyntheticBedSpec& spec, int n) {
    const SlabGrid g = SlabGrid::fromBed(spec.bed, CalibrationOptions{}.nominalCellSize, 6);
    const double vp = pi * std::pow(spec.particleDiameter, 3) / 6.0;
    return n * vp / (g.dx * g.dy * 2.0 * g.dz);
}

SnapshotFrame makeSyntheticFrame(const SyntheticBedSpec& spec, int frameIndex) {
    const SlabGrid g = SlabGrid::fromBed(spec.bed, CalibrationOptions{}.nominalCellSize, 6);
    const double r = 0.5 * spec.particleDiameter;
    std::mt19937_64 rng(spec.seed * 1000003ULL + static_cast<std::uint64_t>(frameIndex));
    std::uniform_real_distribution<double> ux(r, g.dx - r), uy(r, g.dy - r);
    std::uniform_int_distribution<std::size_t> pickN(0, spec.particlesPerWallCell.size() - 1);
    std::normal_distribution<double> wallVelocity(0.0, spec.wallVelocitySpread), noise(0.0, spec.velocityNoise);
    SnapshotFrame frame;
    frame.time = 0.02 * frameIndex;
    frame.step = 1000 * frameIndex;
    for (int iy = 0; iy < g.ny; ++iy) {
        for (int ix = 0; ix < g.nx; ++ix) {
            for (int wall = 0; wall < 2; ++wall) {
                if ((wall == 0 && !spec.front) || (wall == 1 && !spec.rear)) continue;
                const int n = spec.particlesPerWallCell[pickN(rng)];
                const double alpha = wallCellSolidsFraction(spec, n);
                const double h = (spec.A * std::log(alpha) + spec.B) / spec.bed.thickness;
                const double vw = wallVelocity(rng);
                for (int p = 0; p < n; ++p) {
                    const int slabFromWall = p < n / 2 ? 0 : 1;
                    const double distance = (slabFromWall + 0.5) * g.dz;
                    const double z = wall == 0 ? distance : spec.bed.thickness - distance;
                    frame.position.insert(frame.position.end(), {ix * g.dx + ux(rng), iy * g.dy + uy(rng), z});
                    frame.velocity.insert(frame.velocity.end(), {0.0, vw * (1.0 + h * distance) + noise(rng), 0.0});
                    frame.diameter.push_back(spec.particleDiameter);
                }
            }
        }
    }
    return frame;
}

void writeSyntheticBed(const std::string& path, const SyntheticBedSpec& spec) {
    SnapshotTestWriter writer(path, spec.bed);
    for (int f = 0; f < spec.frames; ++f) writer.append(makeSyntheticFrame(spec, f));
}

}  // namespace ligfoam::analysis::testing
