#include "analysis/WallSampler.hpp"

#include "analysis/BallQuarters.hpp"
#include "analysis/BallQuartersBatch.hpp"
#include "analysis/CalibrationError.hpp"
#include "WallSamplerBlock.hpp"
#include "coupling/SphereBoxVolume.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ligfoam::analysis {

namespace {

// Cell of a coordinate, clamped to [0, n - 1]. Truncation instead of std::floor (a libm call on
// baseline x86-64) gives the same cell after the clamp: it differs only for negative quotients,
// which clamp to 0 either way. Quotients are bounded first so the cast is always defined.
// (The common path's cells are WallSamplerBlock's, the same arithmetic vectorised.)
int cellIndex(double coordinate, double inverseSize, int n) {
    const double q = std::clamp(coordinate * inverseSize, 0.0, static_cast<double>(n - 1));
    return static_cast<int>(q);
}

}  // namespace

namespace detail {
// Wedges and corners waiting for the batched kernel (BallQuartersBatch.hpp): each value, times
// its scale, is added to targets 0 and 3 and subtracted from 1 and 2 (a wedge), or added to 0,
// 3, 5, 6 and subtracted from 1, 2, 4, 7 (a corner). Indices into bandVolume_. Filled without
// branches (the slot is written, the count moves by 0 or 1); evaluated when a block is full and
// at the end of the frame.
constexpr std::size_t wedgeBlock = 512, cornerBlock = 128;
struct WedgeJobs {
    double a[wedgeBlock], b[wedgeBlock], scale[wedgeBlock], value[wedgeBlock];
    std::uint32_t target[wedgeBlock][4];
    std::size_t n = 0;
};
struct CornerJobs {
    double a[cornerBlock], b[cornerBlock], c[cornerBlock], scale[cornerBlock], value[cornerBlock];
    std::uint32_t target[cornerBlock][8];
    std::size_t n = 0;
};
struct VolumeJobs {
    WedgeJobs wedges;
    CornerJobs corners;
};
}  // namespace detail

WallSampler::WallSampler(const SlabGrid& grid, const CalibrationOptions& options)
    : grid_(grid),
      options_(options),
      inverseDx_(1.0 / grid.dx),
      inverseDy_(1.0 / grid.dy),
      inverseDz_(1.0 / grid.dz),
      wallRegionDepth_(options.alphaRegion == WallAlphaRegion::twoWallSlabs ? 2.0 * grid.dz : grid.dz),
      count_(grid.columnCells() * grid.slabs),
      sumVy_(grid.columnCells() * grid.slabs),
      sumVy2_(grid.columnCells() * grid.slabs),
      sumZ_(grid.columnCells() * grid.slabs),
      bandStride_(grid.columnCells() + discardSlots),
      bandVolume_(4 * bandStride_),
      planes_{0.0, wallRegionDepth_, grid.bed.thickness - wallRegionDepth_, grid.bed.thickness},
      jobs_(std::make_unique<detail::VolumeJobs>()),
      surfaceRow_(static_cast<std::size_t>(grid.nx)) {
    if (2.0 * wallRegionDepth_ > grid.bed.thickness * (1.0 + 1e-12)) {
        throw CalibrationError(fmt::format("the wall regions ({} m deep each) overlap in a bed {} m thick: use at "
                                           "least 4 slabs ({} given)",
                                           wallRegionDepth_, grid.bed.thickness, grid.slabs));
    }
}

WallSampler::~WallSampler() = default;
WallSampler::WallSampler(WallSampler&&) noexcept = default;
WallSampler& WallSampler::operator=(WallSampler&&) noexcept = default;

void WallSampler::flushJobsIfNearlyFull() {
    if (jobs_->wedges.n + 2 > detail::wedgeBlock || jobs_->corners.n + 1 > detail::cornerBlock) flushJobs();
}

double WallSampler::slabMeanVelocity(int ix, int iy, int slab) const {
    const std::size_t c = grid_.slabCell(ix, iy, slab);
    return count_[c] > 0 ? sumVy_[c] / count_[c] : 0.0;
}

double WallSampler::wallSolidsFraction(Wall wall, int ix, int iy) const {
    const std::size_t c = grid_.column(ix, iy);
    return bandVolume_[(wall == Wall::front ? 0 : 2) * bandStride_ + c] / (grid_.dx * grid_.dy * wallRegionDepth_);
}

double WallSampler::columnVolume(std::size_t column) const {
    return bandVolume_[column] + bandVolume_[bandStride_ + column] + bandVolume_[2 * bandStride_ + column];
}

double WallSampler::columnSolidsFraction(int ix, int iy) const {
    return columnVolume(grid_.column(ix, iy)) / (grid_.dx * grid_.dy * grid_.bed.thickness);
}

// Exact volumes of one sphere in the x-y cells it overlaps, per z band: front [0, D], middle
// [D, Z - D], rear [Z - D, Z] (the column is their sum). When the sphere straddles at most one
// face per axis (d_p < cell size) and stays inside the bed in x-y, its <= 4 cell pieces come
// from the ball's quarters (BallQuarters.hpp): two caps, plus a wedge when both faces are cut.
// The cells, distances, caps, band and straddled planes come from the block's set-up
// (WallSamplerBlock, vectorised across rows); this does the additions and queues the jobs.
// The whole ball's quarters go to the band of the centre; for each plane 0, D, Z - D, Z that
// the sphere straddles, the quarters beyond the plane (a cap, a wedge per cut face, a corner
// when both are cut) move from the centre's side to the other (the band past 0 or Z is the
// discard band): three caps and, per straddled plane, eight additions. The caps are added at
// once; wedges and corners are queued without branches and evaluated a block at a time,
// vectorised across spheres (flushJobs). Otherwise (spheres at the side walls, bottom or top;
// sampleFrame's branch): addVolumeByBoxes, one box per cell and band.
void WallSampler::addVolume(const detail::SphereSetup& setup, std::size_t j, double zc, double radius) {
    if (jobs_->wedges.n + 1 > detail::wedgeBlock) flushJobs();   // addBeyond checks for its own jobs
    const std::int32_t flags = setup.flags[j];
    const std::uint32_t columns[4] = {setup.column[0][j], setup.column[1][j], setup.column[2][j], setup.column[3][j]};
    const std::uint32_t centreBand = setup.centreBand[j];
    const double r3 = setup.r3[j];
    double* volume = bandVolume_.data();
    volume[centreBand + columns[0]] += setup.nearNear[j];
    volume[centreBand + columns[1]] += setup.farNear[j];
    volume[centreBand + columns[2]] += setup.nearFar[j];
    detail::WedgeJobs& w = jobs_->wedges;
    w.a[w.n] = setup.xDistance[j];
    w.b[w.n] = setup.yDistance[j];
    w.scale[w.n] = r3;
    for (int k = 0; k < 4; ++k) w.target[w.n][k] = centreBand + columns[k];
    w.n += static_cast<std::size_t>((flags & detail::flagBothCut) != 0);
    // A sphere that straddles one plane is queued by sampleFrame for queueBeyond (no branch);
    // more than one (planes closer than a diameter, or a sphere through a wall) is rare.
    const int straddled = (flags >> detail::straddledShift) & 7;
    if (straddled > 1) {
        const bool cutX = (flags & detail::flagCutX) != 0, cutY = (flags & detail::flagCutY) != 0;
        for (int k = 0; k < 4; ++k) {
            if (zc - radius < planes_[k] && zc + radius > planes_[k]) {
                addBeyond(k, zc, setup.inverseRadius[j], r3, setup.xDistance[j], setup.yDistance[j], cutX, cutY,
                          columns);
            }
        }
    }
}

// The set-up's one straddled plane of row j.
void WallSampler::addBeyondOfSetup(const detail::SphereSetup& setup, std::size_t j) {
    flushJobsIfNearlyFull();
    const std::int32_t flags = setup.flags[j];
    const std::uint32_t columns[4] = {setup.column[0][j], setup.column[1][j], setup.column[2][j], setup.column[3][j]};
    queueBeyond(setup.beyondTarget[j], setup.beyondSource[j], setup.beyondDistance[j], setup.beyondCap[j],
                setup.xDistance[j], setup.yDistance[j], setup.r3[j], (flags & detail::flagCutX) != 0,
                (flags & detail::flagCutY) != 0, columns);
}

// The quarters beyond plane k (0, D, Z - D, Z) of a sphere that straddles it, moved from the
// band on the centre's side to the other (WallSamplerBlock computes the same for one plane).
void WallSampler::addBeyond(int plane, double zCentre, double inverseRadius, double r3, double xDistance,
                            double yDistance, bool cutX, bool cutY, const std::uint32_t* columns) {
    flushJobsIfNearlyFull();
    const double p = planes_[plane];
    const bool centreBelow = p >= zCentre;   // as the band of the centre: a plane through it counts above
    const int to = ((centreBelow ? plane : plane - 1) + 4) & 3;
    const int from = ((centreBelow ? plane - 1 : plane) + 4) & 3;
    const double distance = std::min(1.0, std::abs(p - zCentre) * inverseRadius);
    queueBeyond(static_cast<std::uint32_t>(to * bandStride_), static_cast<std::uint32_t>(from * bandStride_), distance,
                ball_quarters::cap(distance) * r3, xDistance, yDistance, r3, cutX, cutY, columns);
}

// Adds the cap beyond a plane to band offset `target` and subtracts it from `source`, and queues
// the wedges and the corner that go with it (branch-free: slots written, counts moved by 0 or 1).
void WallSampler::queueBeyond(std::uint32_t target, std::uint32_t source, double distance, double cap, double xDistance,
                              double yDistance, double r3, bool cutX, bool cutY, const std::uint32_t* columns) {
    double* volume = bandVolume_.data();
    volume[target + columns[0]] += cap;
    volume[source + columns[0]] -= cap;
    detail::WedgeJobs& w = jobs_->wedges;
    // the x face's wedge: + on the target's far-near and the source's near-near, - on the others
    w.a[w.n] = xDistance;
    w.b[w.n] = distance;
    w.scale[w.n] = r3;
    w.target[w.n][0] = target + columns[1];
    w.target[w.n][1] = target + columns[0];
    w.target[w.n][2] = source + columns[1];
    w.target[w.n][3] = source + columns[0];
    w.n += static_cast<std::size_t>(cutX);
    w.a[w.n] = yDistance;
    w.b[w.n] = distance;
    w.scale[w.n] = r3;
    w.target[w.n][0] = target + columns[2];
    w.target[w.n][1] = target + columns[0];
    w.target[w.n][2] = source + columns[2];
    w.target[w.n][3] = source + columns[0];
    w.n += static_cast<std::size_t>(cutY);
    detail::CornerJobs& q = jobs_->corners;
    q.a[q.n] = xDistance;
    q.b[q.n] = yDistance;
    q.c[q.n] = distance;
    q.scale[q.n] = r3;
    for (int k = 0; k < 4; ++k) {
        q.target[q.n][k] = target + columns[k];
        q.target[q.n][4 + k] = source + columns[k];
    }
    q.n += static_cast<std::size_t>(cutX & cutY);
}

void WallSampler::flushJobs() {
    double* volume = bandVolume_.data();
    detail::WedgeJobs& w = jobs_->wedges;
    ball_quarters::wedgeBatch(w.a, w.b, w.scale, w.value, w.n);
    for (std::size_t i = 0; i < w.n; ++i) {
        const double v = w.value[i];
        const std::uint32_t* t = w.target[i];
        volume[t[0]] += v;
        volume[t[1]] -= v;
        volume[t[2]] -= v;
        volume[t[3]] += v;
    }
    w.n = 0;
    detail::CornerJobs& q = jobs_->corners;
    ball_quarters::cornerBatch(q.a, q.b, q.c, q.scale, q.value, q.n);
    for (std::size_t i = 0; i < q.n; ++i) {
        const double v = q.value[i];
        const std::uint32_t* t = q.target[i];
        volume[t[0]] += v;
        volume[t[1]] -= v;
        volume[t[2]] -= v;
        volume[t[3]] += v;
        volume[t[4]] -= v;
        volume[t[5]] += v;
        volume[t[6]] += v;
        volume[t[7]] -= v;
    }
    q.n = 0;
}

// The general case: each overlapped cell's band boxes on their own.
void WallSampler::addVolumeByBoxes(const double* c, double radius) {
    using coupling::AxisAlignedBox;
    const int ix0 = cellIndex(c[0] - radius, inverseDx_, grid_.nx);
    const int ix1 = cellIndex(c[0] + radius, inverseDx_, grid_.nx);
    const int iy0 = cellIndex(c[1] - radius, inverseDy_, grid_.ny);
    const int iy1 = cellIndex(c[1] + radius, inverseDy_, grid_.ny);
    const double* planes = planes_;
    const coupling::Point3 centre{c[0], c[1], c[2]};
    for (int iy = iy0; iy <= iy1; ++iy) {
        for (int ix = ix0; ix <= ix1; ++ix) {
            const std::size_t col = grid_.column(ix, iy);
            const double x0 = ix * grid_.dx, x1 = (ix + 1) * grid_.dx;
            const double y0 = iy * grid_.dy, y1 = (iy + 1) * grid_.dy;
            for (int band = 0; band < 3; ++band) {
                if (!(c[2] - radius < planes[band + 1] && c[2] + radius > planes[band])) continue;
                bandVolume_[static_cast<std::size_t>(band) * bandStride_ + col] += coupling::sphereBoxVolume(
                    centre, radius, AxisAlignedBox{{x0, y0, planes[band]}, {x1, y1, planes[band + 1]}});
            }
        }
    }
}

void WallSampler::collectSamples() {
    const double columnCellVolume = grid_.dx * grid_.dy * grid_.bed.thickness;
    const double wallCellVolume = grid_.dx * grid_.dy * wallRegionDepth_;
    const int last = grid_.slabs - 1;
    samples_.clear();
    for (int ix = 0; ix < grid_.nx; ++ix) {
        int surface = -1;
        for (int iy = grid_.ny - 1; iy >= 0; --iy) {
            if (columnVolume(grid_.column(ix, iy)) >= options_.surfaceSolidsFraction * columnCellVolume) {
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
                const double volume = bandVolume_[(wall == Wall::front ? 0 : 2) * bandStride_ + col];
                samples_.push_back(WallSample{volume / wallCellVolume, 1.5 * v1 - 0.5 * v2, (v2 - v1) / grid_.dz, ix, iy,
                                              wall, slabStats(ix, iy, s1, wall), slabStats(ix, iy, s2, wall)});
                ++exclusions_.accepted;
            }
        }
    }
}

WallSlabStats WallSampler::slabStats(int ix, int iy, int slab, Wall wall) const {
    const std::size_t c = grid_.slabCell(ix, iy, slab);
    WallSlabStats s;
    s.count = count_[c];
    const double n = s.count;
    s.meanVelocity = sumVy_[c] / n;
    // sum (v - mean)^2 = sum v^2 - n mean^2: the mean is at most tens of sigma, so little is lost
    if (s.count >= 2) s.velocityVariance = std::max(0.0, (sumVy2_[c] - n * s.meanVelocity * s.meanVelocity) / (n - 1.0));
    const double meanZ = sumZ_[c] / n;
    s.meanDistance = wall == Wall::front ? meanZ : grid_.bed.thickness - meanZ;
    return s;
}

const std::vector<WallSample>& WallSampler::sampleFrame(const ParticleFrameView& frame) {
    std::fill(count_.begin(), count_.end(), 0);
    std::fill(sumVy_.begin(), sumVy_.end(), 0.0);
    std::fill(sumVy2_.begin(), sumVy2_.end(), 0.0);
    std::fill(sumZ_.begin(), sumZ_.end(), 0.0);
    std::fill(bandVolume_.begin(), bandVolume_.end(), 0.0);
    jobs_->wedges.n = 0;   // a frame that threw may have left jobs
    jobs_->corners.n = 0;
    const detail::BlockGrid blockGrid{inverseDx_,
                                      inverseDy_,
                                      inverseDz_,
                                      grid_.dx,
                                      grid_.dy,
                                      grid_.bed.width,
                                      grid_.bed.height,
                                      grid_.bed.thickness,
                                      wallRegionDepth_,
                                      grid_.bed.thickness - wallRegionDepth_,
                                      grid_.nx,
                                      grid_.ny,
                                      grid_.slabs,
                                      static_cast<std::uint32_t>(bandStride_),
                                      static_cast<std::uint32_t>(grid_.columnCells())};
    // scratch of one block of rows (about 30 kB; per thread, so that samplers may run in threads)
    thread_local detail::SphereSetup setup;
    for (std::size_t first = 0; first < frame.count; first += detail::setupBlock) {
        const std::size_t n = std::min(detail::setupBlock, frame.count - first);
        std::uint32_t straddlers[detail::setupBlock];
        std::size_t straddlerCount = 0;
        detail::setupSpheres(blockGrid, frame.position + 3 * first, frame.diameter + first, n, setup);
        for (std::size_t j = 0; j < n; ++j) {
            const std::size_t i = first + j;
            const double* x = frame.position + 3 * i;
            const double dp = frame.diameter[i];
            // one predictable branch per particle; NaN fails every comparison
            if (!(dp > 0.0 && dp < grid_.dx && std::abs(x[0]) < 1e3 && std::abs(x[1]) < 1e3 && std::abs(x[2]) < 1e3)) {
                throw CalibrationError(fmt::format(
                    "particle row {} of the frame: diameter {} m and position ({}, {}, {}) m; allowed: "
                    "0 < diameter < cell size {} m and finite positions",
                    i, dp, x[0], x[1], x[2], grid_.dx));
            }
            const std::int32_t flags = setup.flags[j];
            exclusions_.particlesOutside += (flags & detail::flagOutside) != 0;
            const auto cell = static_cast<std::size_t>(setup.slabCell[j]);
            ++count_[cell];
            const double vy = frame.velocity[3 * i + 1];
            sumVy_[cell] += vy;
            sumVy2_[cell] += vy * vy;
            sumZ_[cell] += x[2];
            if (flags & detail::flagGeneral) {
                addVolumeByBoxes(x, 0.5 * dp);
            } else {
                addVolume(setup, j, x[2], 0.5 * dp);
                // the quarter of the spheres that straddle one plane, listed without a branch
                straddlers[straddlerCount] = static_cast<std::uint32_t>(j);
                straddlerCount += static_cast<std::size_t>(((flags >> detail::straddledShift) & 7) == 1);
            }
        }
        for (std::size_t k = 0; k < straddlerCount; ++k) addBeyondOfSetup(setup, straddlers[k]);
    }
    flushJobs();
    collectSamples();
    return samples_;
}

}  // namespace ligfoam::analysis
