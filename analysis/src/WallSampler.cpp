#include "analysis/WallSampler.hpp"

#include "analysis/CalibrationError.hpp"
#include "coupling/SphereBoxVolume.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ligfoam::analysis {

namespace {

// Cell of a coordinate, clamped to [0, n - 1]. Truncation instead of std::floor (a libm call on
// baseline x86-64) gives the same cell after the clamp: it differs only for negative quotients,
// which clamp to 0 either way. Quotients are bounded first so the cast is always defined.
int cellIndex(double coordinate, double inverseSize, int n) {
    const double q = std::clamp(coordinate * inverseSize, 0.0, static_cast<double>(n - 1));
    return static_cast<int>(q);
}

// Unit-ball volume of { x <= u, y <= v, z <= w }; an argument >= 1 drops its constraint.
double unitOrthant(double u, double v, double w) {
    namespace ub = coupling::unit_ball;
    constexpr double ball = 4.0 * 3.14159265358979323846 / 3.0;
    if (w <= -1.0 || u <= -1.0 || v <= -1.0) return 0.0;
    const bool ou = u >= 1.0, ov = v >= 1.0, ow = w >= 1.0;
    if (ow) {
        if (ou) return ov ? ball : ub::capVolume(-v);
        return ov ? ub::capVolume(-u) : ub::wedgeVolume(-u, -v);
    }
    if (ou && ov) return ub::capVolume(-w);
    if (ou) return ub::wedgeVolume(-v, -w);
    if (ov) return ub::wedgeVolume(-u, -w);
    return ub::cornerVolume(-u, -v, -w);
}

}  // namespace

WallSampler::WallSampler(const SlabGrid& grid, const CalibrationOptions& options)
    : grid_(grid),
      options_(options),
      inverseDx_(1.0 / grid.dx),
      inverseDy_(1.0 / grid.dy),
      inverseDz_(1.0 / grid.dz),
      wallRegionDepth_(options.alphaRegion == WallAlphaRegion::twoWallSlabs ? 2.0 * grid.dz : grid.dz),
      count_(grid.columnCells() * grid.slabs),
      sumVy_(grid.columnCells() * grid.slabs),
      frontVolume_(grid.columnCells()),
      rearVolume_(grid.columnCells()),
      columnVolume_(grid.columnCells()),
      surfaceRow_(static_cast<std::size_t>(grid.nx)) {}

double WallSampler::slabMeanVelocity(int ix, int iy, int slab) const {
    const std::size_t c = grid_.slabCell(ix, iy, slab);
    return count_[c] > 0 ? sumVy_[c] / count_[c] : 0.0;
}

double WallSampler::wallSolidsFraction(Wall wall, int ix, int iy) const {
    const std::size_t c = grid_.column(ix, iy);
    const double v = wall == Wall::front ? frontVolume_[c] : rearVolume_[c];
    return v / (grid_.dx * grid_.dy * wallRegionDepth_);
}

double WallSampler::columnSolidsFraction(int ix, int iy) const {
    return columnVolume_[grid_.column(ix, iy)] / (grid_.dx * grid_.dy * grid_.bed.thickness);
}

// Exact volumes of one sphere in the x-y cells it overlaps, for the column and the two wall
// regions. When the sphere is cut by at most one plane per axis (d_p < cell size) and stays
// inside the bed in x-y, the cumulative volumes F(x <= X, y <= Y, z0 <= z <= z1) at the cut
// corners are evaluated once and the (up to four) cell pieces follow by differencing: one
// corner and three wedges at most, instead of one box per cell. Otherwise: one box per cell.
void WallSampler::addVolume(const double* c, double radius) {
    using coupling::AxisAlignedBox;
    constexpr double inf = std::numeric_limits<double>::infinity();
    const BedSize& bed = grid_.bed;
    const double thickness = bed.thickness;
    const int ix0 = cellIndex(c[0] - radius, inverseDx_, grid_.nx);
    const int ix1 = cellIndex(c[0] + radius, inverseDx_, grid_.nx);
    const int iy0 = cellIndex(c[1] - radius, inverseDy_, grid_.ny);
    const int iy1 = cellIndex(c[1] + radius, inverseDy_, grid_.ny);
    const bool front = c[2] - radius < wallRegionDepth_;
    const bool rear = c[2] + radius > thickness - wallRegionDepth_;
    const coupling::Point3 centre{c[0], c[1], c[2]};
    const bool shared = ix1 - ix0 <= 1 && iy1 - iy0 <= 1 && c[0] - radius >= 0.0 && c[0] + radius <= bed.width
                        && c[1] - radius >= 0.0 && c[1] + radius <= bed.height;
    if (shared) {
        const double cutX[2] = {ix1 > ix0 ? ix1 * grid_.dx : inf, inf};
        const double cutY[2] = {iy1 > iy0 ? iy1 * grid_.dy : inf, inf};
        const int nxCut = ix1 > ix0 ? 2 : 1;   // corner values needed per axis
        const int nyCut = iy1 > iy0 ? 2 : 1;
        const int xFirst = 2 - nxCut, yFirst = 2 - nyCut;   // skip the cut entry when there is none
        // unit-ball coordinates of the cut planes (>= 1: no constraint)
        const double inverseRadius = 1.0 / radius;
        const double u[2] = {nxCut == 2 ? (cutX[0] - c[0]) * inverseRadius : 1.0, 1.0};
        const double v[2] = {nyCut == 2 ? (cutY[0] - c[1]) * inverseRadius : 1.0, 1.0};
        const double r3 = radius * radius * radius;
        // the z-free values, shared by every region that holds the sphere's whole z extent
        double free[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
        for (int i = xFirst; i < 2; ++i) {
            for (int j = yFirst; j < 2; ++j) free[i][j] = r3 * unitOrthant(u[i], v[j], 1.0);
        }
        auto addRegion = [&](std::vector<double>& target, double z0, double z1) {
            const double w1 = (z1 - c[2]) * inverseRadius;
            const double w0 = (z0 - c[2]) * inverseRadius;
            double cum[2][2] = {{0.0, 0.0}, {0.0, 0.0}};   // cum[i][j]: x <= cutX[i], y <= cutY[j]
            const bool wholeZ = w1 >= 1.0 && w0 <= -1.0;
            for (int i = xFirst; i < 2; ++i) {
                for (int j = yFirst; j < 2; ++j) {
                    cum[i][j] = wholeZ ? free[i][j]
                                       : r3 * (unitOrthant(u[i], v[j], w1) - unitOrthant(u[i], v[j], w0));
                }
            }
            if (nxCut == 2 && nyCut == 2) {
                target[grid_.column(ix0, iy0)] += cum[0][0];
                target[grid_.column(ix1, iy0)] += cum[1][0] - cum[0][0];
                target[grid_.column(ix0, iy1)] += cum[0][1] - cum[0][0];
                target[grid_.column(ix1, iy1)] += cum[1][1] - cum[1][0] - cum[0][1] + cum[0][0];
            } else if (nxCut == 2) {
                target[grid_.column(ix0, iy0)] += cum[0][1];
                target[grid_.column(ix1, iy0)] += cum[1][1] - cum[0][1];
            } else if (nyCut == 2) {
                target[grid_.column(ix0, iy0)] += cum[1][0];
                target[grid_.column(ix0, iy1)] += cum[1][1] - cum[1][0];
            } else {
                target[grid_.column(ix0, iy0)] += cum[1][1];
            }
        };
        addRegion(columnVolume_, 0.0, thickness);
        if (front) addRegion(frontVolume_, 0.0, wallRegionDepth_);
        if (rear) addRegion(rearVolume_, thickness - wallRegionDepth_, thickness);
        return;
    }
    for (int iy = iy0; iy <= iy1; ++iy) {
        for (int ix = ix0; ix <= ix1; ++ix) {
            const std::size_t col = grid_.column(ix, iy);
            const double x0 = ix * grid_.dx, x1 = (ix + 1) * grid_.dx;
            const double y0 = iy * grid_.dy, y1 = (iy + 1) * grid_.dy;
            columnVolume_[col] += coupling::sphereBoxVolume(centre, radius, AxisAlignedBox{{x0, y0, 0.0}, {x1, y1, thickness}});
            if (front) {
                frontVolume_[col] +=
                    coupling::sphereBoxVolume(centre, radius, AxisAlignedBox{{x0, y0, 0.0}, {x1, y1, wallRegionDepth_}});
            }
            if (rear) {
                rearVolume_[col] += coupling::sphereBoxVolume(
                    centre, radius, AxisAlignedBox{{x0, y0, thickness - wallRegionDepth_}, {x1, y1, thickness}});
            }
        }
    }
}

void WallSampler::binParticle(const double* x, const double* v, double diameter) {
    const BedSize& bed = grid_.bed;
    if (x[0] < 0.0 || x[0] > bed.width || x[1] < 0.0 || x[1] > bed.height || x[2] < 0.0 || x[2] > bed.thickness) {
        ++exclusions_.particlesOutside;
    }
    const int ix = cellIndex(x[0], inverseDx_, grid_.nx);
    const int iy = cellIndex(x[1], inverseDy_, grid_.ny);
    const int slab = cellIndex(x[2], inverseDz_, grid_.slabs);
    const std::size_t cell = grid_.slabCell(ix, iy, slab);
    ++count_[cell];
    sumVy_[cell] += v[1];
    addVolume(x, 0.5 * diameter);
}

void WallSampler::collectSamples() {
    const double columnCellVolume = grid_.dx * grid_.dy * grid_.bed.thickness;
    const double wallCellVolume = grid_.dx * grid_.dy * wallRegionDepth_;
    const int last = grid_.slabs - 1;
    samples_.clear();
    for (int ix = 0; ix < grid_.nx; ++ix) {
        int surface = -1;
        for (int iy = grid_.ny - 1; iy >= 0; --iy) {
            if (columnVolume_[grid_.column(ix, iy)] >= options_.surfaceSolidsFraction * columnCellVolume) {
                surface = iy;
                break;
            }
        }
        surfaceRow_[static_cast<std::size_t>(ix)] = surface;
        const double surfaceHeight = (surface + 1) * grid_.dy;
        for (int iy = 0; iy < grid_.ny; ++iy) {
            const double yc = grid_.cellCentreY(iy);
            for (Wall wall : {Wall::front, Wall::rear}) {
                if (yc < options_.distributorExclusion) {
                    ++exclusions_.distributor;
                    continue;
                }
                if (surface < 0) {
                    ++exclusions_.emptyColumn;
                    continue;
                }
                if (yc > surfaceHeight - options_.surfaceExclusion) {
                    ++exclusions_.surface;
                    continue;
                }
                const int s1 = wall == Wall::front ? 0 : last;       // slab at the wall
                const int s2 = wall == Wall::front ? 1 : last - 1;   // next slab into the bed
                const int n1 = count_[grid_.slabCell(ix, iy, s1)];
                const int n2 = count_[grid_.slabCell(ix, iy, s2)];
                if (n1 < options_.minParticlesPerSlab || n2 < options_.minParticlesPerSlab) {
                    ++exclusions_.fewParticles;
                    continue;
                }
                const double v1 = sumVy_[grid_.slabCell(ix, iy, s1)] / n1;
                const double v2 = sumVy_[grid_.slabCell(ix, iy, s2)] / n2;
                const std::size_t col = grid_.column(ix, iy);
                const double volume = wall == Wall::front ? frontVolume_[col] : rearVolume_[col];
                samples_.push_back(WallSample{volume / wallCellVolume, 1.5 * v1 - 0.5 * v2, (v2 - v1) / grid_.dz, ix, iy,
                                              wall});
                ++exclusions_.accepted;
            }
        }
    }
}

const std::vector<WallSample>& WallSampler::sampleFrame(const ParticleFrameView& frame) {
    std::fill(count_.begin(), count_.end(), 0);
    std::fill(sumVy_.begin(), sumVy_.end(), 0.0);
    std::fill(frontVolume_.begin(), frontVolume_.end(), 0.0);
    std::fill(rearVolume_.begin(), rearVolume_.end(), 0.0);
    std::fill(columnVolume_.begin(), columnVolume_.end(), 0.0);
    for (std::size_t i = 0; i < frame.count; ++i) {
        const double* x = frame.position + 3 * i;
        const double dp = frame.diameter[i];
        // one predictable branch per particle; NaN fails every comparison
        if (!(dp > 0.0 && dp < grid_.dx && std::abs(x[0]) < 1e3 && std::abs(x[1]) < 1e3 && std::abs(x[2]) < 1e3)) {
            throw CalibrationError(fmt::format(
                "particle row {} of the frame: diameter {} m and position ({}, {}, {}) m; allowed: "
                "0 < diameter < cell size {} m and finite positions",
                i, dp, x[0], x[1], x[2], grid_.dx));
        }
        binParticle(x, frame.velocity + 3 * i, dp);
    }
    collectSamples();
    return samples_;
}

}  // namespace ligfoam::analysis
