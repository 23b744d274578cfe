#include "analysis/PlaneFields.hpp"

#include "coupling/SphereBoxVolume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ligfoam::analysis {

namespace {

// Cell of a coordinate, clamped to [0, n - 1].
int clampedCell(double coordinate, double size, int n) {
    const double q = std::clamp(std::floor(coordinate / size), 0.0, static_cast<double>(n - 1));
    return static_cast<int>(q);
}

}  // namespace

ColumnBinner::ColumnBinner(const SlabGrid& grid)
    : plane_{grid.nx, grid.ny, grid.dx, grid.dy}, thickness_(grid.bed.thickness) {}

void ColumnBinner::bin(const ParticleFrameView& particles, double time, PlaneFrame& out) const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const std::size_t n = plane_.cells();
    out.time = time;
    out.resize(n);
    std::vector<double>& volume = out.solidsFraction;   // particle volume first, alpha_s at the end
    for (std::size_t p = 0; p < particles.count; ++p) {
        const double* x = particles.position + 3 * p;
        const double* v = particles.velocity + 3 * p;
        const double radius = 0.5 * particles.diameter[p];
        const coupling::Point3 centre{x[0], x[1], x[2]};
        const int ix0 = clampedCell(x[0] - radius, plane_.dx, plane_.nx);
        const int ix1 = clampedCell(x[0] + radius, plane_.dx, plane_.nx);
        const int iy0 = clampedCell(x[1] - radius, plane_.dy, plane_.ny);
        const int iy1 = clampedCell(x[1] + radius, plane_.dy, plane_.ny);
        for (int iy = iy0; iy <= iy1; ++iy) {
            const double y0 = iy == 0 ? -inf : iy * plane_.dy;
            const double y1 = iy == plane_.ny - 1 ? inf : (iy + 1) * plane_.dy;
            for (int ix = ix0; ix <= ix1; ++ix) {
                const double x0 = ix == 0 ? -inf : ix * plane_.dx;
                const double x1 = ix == plane_.nx - 1 ? inf : (ix + 1) * plane_.dx;
                const double w = coupling::sphereBoxVolume(
                    centre, radius, coupling::AxisAlignedBox{{x0, y0, -inf}, {x1, y1, inf}});
                if (w <= 0.0) continue;
                const std::size_t c = plane_.cell(ix, iy);
                volume[c] += w;
                out.velocityX[c] += w * v[0];
                out.velocityY[c] += w * v[1];
            }
        }
    }
    const double cellVolume = plane_.dx * plane_.dy * thickness_;
    for (std::size_t c = 0; c < n; ++c) {
        if (volume[c] > 0.0) {
            out.velocityX[c] /= volume[c];
            out.velocityY[c] /= volume[c];
        }
        volume[c] /= cellVolume;
    }
}

void thicknessAverage(const PlaneGrid& grid, int nz, const std::vector<double>& alpha3d,
                      const std::vector<double>& velocity3d, double time, PlaneFrame& out) {
    const std::size_t n = grid.cells();
    out.time = time;
    out.resize(n);
    for (int iz = 0; iz < nz; ++iz) {
        for (std::size_t c = 0; c < n; ++c) {
            const std::size_t k = static_cast<std::size_t>(iz) * n + c;
            const double a = alpha3d[k];
            out.solidsFraction[c] += a;
            out.velocityX[c] += a * velocity3d[3 * k];
            out.velocityY[c] += a * velocity3d[3 * k + 1];
        }
    }
    for (std::size_t c = 0; c < n; ++c) {
        const double sum = out.solidsFraction[c];
        if (sum > 0.0) {
            out.velocityX[c] /= sum;
            out.velocityY[c] /= sum;
        } else {
            out.velocityX[c] = 0.0;
            out.velocityY[c] = 0.0;
        }
        out.solidsFraction[c] = sum / nz;
    }
}

}  // namespace ligfoam::analysis
