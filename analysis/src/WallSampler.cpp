#include "analysis/WallSampler.hpp"

#include "analysis/BallQuarters.hpp"
#include "analysis/BallQuartersBatch.hpp"
#include "analysis/CalibrationError.hpp"
#include "coupling/SphereBoxVolume.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ligfoam::analysis {

namespace {

// Cell of a coordinate, clamped to [0, n - 1]. Truncation instead of std::floor (a libm call on
// baseline x86-64) gives the same cell after the clamp: it differs only for negative quotients,
// which clamp to 0 either way. Quotients are bounded first so the cast is always defined.
int cellIndex(double coordinate, double inverseSize, int n) {
    const double q = std::clamp(coordinate * inverseSize, 0.0, static_cast<double>(n - 1));
    return static_cast<int>(q);
}

// One axis of a sphere, from the cells lo and hi of its two extremes: when hi = lo + 1 it
// straddles the face between them, and "near" is the cell on the centre's side of that face,
// "far" the other, `distance` the face's distance from the centre in radii. When hi = lo:
// near = far = lo and distance 1 (the far pieces are 0). `twoFaces`: hi > lo + 1.
// Selects instead of branches: whether a sphere straddles a face is random, and a mispredicted
// branch (about 20 cycles) costs more than this whole function.
struct AxisSplit {
    int nearCell;
    int farCell;
    double distance;
    bool cut;
    bool twoFaces;
};

inline AxisSplit splitAxis(double centre, double radius, double inverseRadius, double cellSize, double inverseCellSize,
                           int n) {
    const int lo = cellIndex(centre - radius, inverseCellSize, n);
    const int hi = cellIndex(centre + radius, inverseCellSize, n);
    const bool cut = hi != lo;
    const double d = (hi * cellSize - centre) * inverseRadius;   // the face at the bottom of hi
    const bool faceAbove = d >= 0.0;                             // then lo holds the centre
    const double fCut = static_cast<double>(cut);                // 0 or 1: the sum is exact
    return AxisSplit{faceAbove ? lo : hi, faceAbove ? hi : lo, fCut * std::abs(d) + (1.0 - fCut), cut, hi - lo > 1};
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
      bandStride_(grid.columnCells() + discardSlots),
      bandVolume_(4 * bandStride_),
      wedgeJobs_(1),
      cornerJobs_(1),
      surfaceRow_(static_cast<std::size_t>(grid.nx)) {
    if (2.0 * wallRegionDepth_ > grid.bed.thickness * (1.0 + 1e-12)) {
        throw CalibrationError(fmt::format("the wall regions ({} m deep each) overlap in a bed {} m thick: use at "
                                           "least 4 slabs ({} given)",
                                           wallRegionDepth_, grid.bed.thickness, grid.slabs));
    }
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
// The whole ball's quarters go to the band of the centre; for each plane 0, D, Z - D, Z that
// the sphere straddles, the quarters beyond the plane (a cap, a wedge per cut face, a corner
// when both are cut) move from the centre's side to the other (the band past 0 or Z is the
// discard band): three caps and, per straddled plane, eight additions. The caps are added at
// once; wedges and corners are queued without branches and evaluated a block at a time,
// vectorised across spheres (flushJobs). Otherwise (spheres at the side walls, bottom or top):
// one box per cell and band.
void WallSampler::addVolume(const double* c, double radius) {
    namespace bq = ball_quarters;
    const BedSize& bed = grid_.bed;
    const double inverseRadius = 1.0 / radius;
    const AxisSplit x = splitAxis(c[0], radius, inverseRadius, grid_.dx, inverseDx_, grid_.nx);
    const AxisSplit y = splitAxis(c[1], radius, inverseRadius, grid_.dy, inverseDy_, grid_.ny);
    const bool inside = (c[0] - radius >= 0.0) & (c[0] + radius <= bed.width) & (c[1] - radius >= 0.0)
                        & (c[1] + radius <= bed.height);
    if (!inside || x.twoFaces || y.twoFaces) {
        addVolumeByBoxes(c, radius);
        return;
    }
    // room for this sphere's jobs: a whole wedge, and per plane two wedges and a corner
    if (wedgeJobs_[0].n + 9 > wedgeBlock || cornerJobs_[0].n + 4 > cornerBlock) flushJobs();
    const double r3 = radius * radius * radius;
    const double ka = bq::cap(x.distance), kb = bq::cap(y.distance);
    // The far pieces of an uncut axis are 0 and go to discard slots past the grid: added to the
    // near cell they would chain read-modify-writes of one address (store-to-load forwarding),
    // and branching on the cut pattern mispredicts as often.
    const auto discard = static_cast<std::uint32_t>(grid_.columnCells());
    const bool bothCut = x.cut & y.cut;
    const std::uint32_t columns[4] = {
        static_cast<std::uint32_t>(grid_.column(x.nearCell, y.nearCell)),
        x.cut ? static_cast<std::uint32_t>(grid_.column(x.farCell, y.nearCell)) : discard,
        y.cut ? static_cast<std::uint32_t>(grid_.column(x.nearCell, y.farCell)) : discard + 1,
        bothCut ? static_cast<std::uint32_t>(grid_.column(x.farCell, y.farCell)) : discard + 2};
    const double zc = c[2], zLow = zc - radius, zHigh = zc + radius;
    const double thickness = bed.thickness;
    const double frontTop = wallRegionDepth_, rearBottom = thickness - wallRegionDepth_;
    // the centre's band: planes strictly below it, minus one; -1 (below 0) and 3 (above Z) discard
    const int below = static_cast<int>(0.0 < zc) + static_cast<int>(frontTop < zc) + static_cast<int>(rearBottom < zc)
                      + static_cast<int>(thickness < zc);
    const auto centreBand = static_cast<std::uint32_t>(((below + 3) & 3) * bandStride_);
    double* volume = bandVolume_.data();
    volume[centreBand + columns[0]] += (bq::ballVolume - ka - kb) * r3;
    volume[centreBand + columns[1]] += ka * r3;
    volume[centreBand + columns[2]] += kb * r3;
    WedgeJobs& w = wedgeJobs_[0];
    w.a[w.n] = x.distance;
    w.b[w.n] = y.distance;
    w.scale[w.n] = r3;
    for (int k = 0; k < 4; ++k) w.target[w.n][k] = centreBand + columns[k];
    w.n += static_cast<std::size_t>(bothCut);
    // Bitwise | and &: no short-circuit branches.
    const bool s0 = (zLow < 0.0) & (zHigh > 0.0), s1 = (zLow < frontTop) & (zHigh > frontTop);
    const bool s2 = (zLow < rearBottom) & (zHigh > rearBottom), s3 = (zLow < thickness) & (zHigh > thickness);
    const int straddled = static_cast<int>(s0) + static_cast<int>(s1) + static_cast<int>(s2) + static_cast<int>(s3);
    if (straddled > 1) {   // planes closer than a diameter (thin wall regions) or a sphere through a wall
        const bool s[4] = {s0, s1, s2, s3};
        for (int k = 0; k < 4; ++k) {
            if (s[k]) addBeyond(k, true, zc, inverseRadius, r3, x.distance, y.distance, x.cut, y.cut, columns);
        }
        return;
    }
    // A branch, taken by the quarter of the spheres that straddle a plane: it mispredicts about
    // as often, and saves the others addBeyond's two dozen stores.
    if (straddled == 0) return;
    const int plane = static_cast<int>(s1) + 2 * static_cast<int>(s2) + 3 * static_cast<int>(s3);
    addBeyond(plane, true, zc, inverseRadius, r3, x.distance, y.distance, x.cut, y.cut, columns);
}

// The quarters beyond plane k (0, D, Z - D, Z) of a sphere that straddles it, moved from the
// band on the centre's side to the other; `active` false: every piece goes to the discard band
// and no job is counted. Branch-free.
void WallSampler::addBeyond(int plane, bool active, double zCentre, double inverseRadius, double r3, double xDistance,
                            double yDistance, bool cutX, bool cutY, const std::uint32_t* columns) {
    const double thickness = grid_.bed.thickness;
    const double planes[4] = {0.0, wallRegionDepth_, thickness - wallRegionDepth_, thickness};
    const double p = planes[plane];
    const bool centreBelow = p >= zCentre;   // as the band of the centre: a plane through it counts above
    const int to = ((centreBelow ? plane : plane - 1) + 4) & 3;
    const int from = ((centreBelow ? plane - 1 : plane) + 4) & 3;
    const auto target = static_cast<std::uint32_t>((active ? to : discardBand) * bandStride_);
    const auto source = static_cast<std::uint32_t>((active ? from : discardBand) * bandStride_);
    const double distance = std::min(1.0, std::abs(p - zCentre) * inverseRadius);
    double* volume = bandVolume_.data();
    const double kc = ball_quarters::cap(distance) * r3;
    volume[target + columns[0]] += kc;
    volume[source + columns[0]] -= kc;
    WedgeJobs& w = wedgeJobs_[0];
    // the x face's wedge: + on the target's far-near and the source's near-near, - on the others
    w.a[w.n] = xDistance;
    w.b[w.n] = distance;
    w.scale[w.n] = r3;
    w.target[w.n][0] = target + columns[1];
    w.target[w.n][1] = target + columns[0];
    w.target[w.n][2] = source + columns[1];
    w.target[w.n][3] = source + columns[0];
    w.n += static_cast<std::size_t>(active & cutX);
    w.a[w.n] = yDistance;
    w.b[w.n] = distance;
    w.scale[w.n] = r3;
    w.target[w.n][0] = target + columns[2];
    w.target[w.n][1] = target + columns[0];
    w.target[w.n][2] = source + columns[2];
    w.target[w.n][3] = source + columns[0];
    w.n += static_cast<std::size_t>(active & cutY);
    CornerJobs& q = cornerJobs_[0];
    q.a[q.n] = xDistance;
    q.b[q.n] = yDistance;
    q.c[q.n] = distance;
    q.scale[q.n] = r3;
    for (int k = 0; k < 4; ++k) {
        q.target[q.n][k] = target + columns[k];
        q.target[q.n][4 + k] = source + columns[k];
    }
    q.n += static_cast<std::size_t>(active & cutX & cutY);
}

void WallSampler::flushJobs() {
    double* volume = bandVolume_.data();
    WedgeJobs& w = wedgeJobs_[0];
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
    CornerJobs& q = cornerJobs_[0];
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
    const double thickness = grid_.bed.thickness;
    const double planes[4] = {0.0, wallRegionDepth_, thickness - wallRegionDepth_, thickness};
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
                                              wall});
                ++exclusions_.accepted;
            }
        }
    }
}

const std::vector<WallSample>& WallSampler::sampleFrame(const ParticleFrameView& frame) {
    std::fill(count_.begin(), count_.end(), 0);
    std::fill(sumVy_.begin(), sumVy_.end(), 0.0);
    std::fill(bandVolume_.begin(), bandVolume_.end(), 0.0);
    wedgeJobs_[0].n = 0;   // a frame that threw may have left jobs
    cornerJobs_[0].n = 0;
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
    flushJobs();
    collectSamples();
    return samples_;
}

}  // namespace ligfoam::analysis
