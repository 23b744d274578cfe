// The calibration's alpha_s kernel (BallQuarters) against coupling's exact sphere-box volumes,
// and WallSampler's per-cell volumes against brute-force boxes for spheres placed on the cases
// the kernel distinguishes: cell faces, edges and corners in x-y, the z planes of the wall
// regions, the front and rear walls, the side walls.
#include "analysis/BallQuarters.hpp"
#include "analysis/BallQuartersBatch.hpp"
#include "analysis/CalibrationError.hpp"
#include "analysis/WallSampler.hpp"
#include "WallSamplerBlock.hpp"

#include "coupling/SphereBoxVolume.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using namespace ligfoam::analysis;
namespace bq = ligfoam::analysis::ball_quarters;
namespace ub = ligfoam::coupling::unit_ball;
using ligfoam::coupling::AxisAlignedBox;
using ligfoam::coupling::Point3;
using ligfoam::coupling::sphereBoxVolume;

// Unit-ball volumes are O(1); the closed forms carry a few 1e-16 of round-off, and the inline
// arctangent adds at most a few ulps per term.
constexpr double unitTol = 2e-15;

TEST(BallQuarters, arctangentMatchesLongDoubleInTheFirstQuadrant) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        double y = u(rng), x = u(rng);
        if (i % 5 == 1) y *= 1e-9;   // near the axes
        if (i % 5 == 2) x *= 1e-9;
        if (i % 5 == 3) x = y * (1.0 + 1e-12 * u(rng));   // near the diagonal, both sides
        if (i % 7 == 0) y = x * 0.41421356237309504880;   // at the reduction boundary
        const long double exact = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
        const double got = bq::atan2FirstQuadrant(y, x);
        worst = std::max(worst, static_cast<double>(std::fabs((got - exact) / exact)));
    }
    EXPECT_LT(worst, 4e-16);
    EXPECT_EQ(bq::atan2FirstQuadrant(0.0, 0.0), 0.0);
    EXPECT_EQ(bq::atan2FirstQuadrant(0.0, 1.0), 0.0);
    EXPECT_NEAR(bq::atan2FirstQuadrant(1.0, 0.0), 0.5 * bq::pi, 1e-16);
    EXPECT_NEAR(bq::atan2FirstQuadrant(2.0, 2.0), 0.25 * bq::pi, 1e-16);
}

TEST(BallQuarters, capWedgeCornerEqualCouplingClosedForms) {
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 20000; ++i) {
        double a = u(rng), b = u(rng), c = u(rng);
        if (i % 4 == 1) a = 0.0;                        // plane through the centre
        if (i % 4 == 2) b = 1.0 - 1e-9 * u(rng);        // plane grazing the ball
        if (i % 8 == 3) c = std::sqrt(std::max(0.0, 1.0 - a * a - b * b)) * (1.0 - 1e-7);   // corner on the sphere
        ASSERT_NEAR(bq::cap(a), ub::capVolume(a), unitTol) << a;
        ASSERT_NEAR(bq::wedge(a, b), ub::wedgeVolume(a, b), unitTol) << a << " " << b;
        ASSERT_NEAR(bq::corner(a, b, c), ub::cornerVolume(a, b, c), unitTol) << a << " " << b << " " << c;
    }
    EXPECT_EQ(bq::cap(1.0), 0.0);
    EXPECT_EQ(bq::wedge(1.0, 0.0), 0.0);
    EXPECT_EQ(bq::wedge(0.8, 0.6), 0.0);   // the planes meet on the sphere
    EXPECT_EQ(bq::corner(0.0, 1.0, 0.0), 0.0);
}

// The batched kernel (every instruction-set variant this CPU has, and the dispatched one) gives
// the scalar kernel's wedges and corners bit for bit, for any count (vector tails), distances
// of 0 and 1 and planes meeting on the sphere.
TEST(BallQuartersBatch, everyVariantEqualsTheScalarKernelBitForBit) {
    std::mt19937_64 rng(29);
    std::uniform_real_distribution<double> u(0.0, 1.0), s(0.1, 2.0);
    const std::size_t n = 1237;
    std::vector<double> a(n), b(n), c(n), scale(n);
    for (std::size_t i = 0; i < n; ++i) {
        a[i] = i % 7 == 0 ? 1.0 : (i % 11 == 0 ? 0.0 : u(rng));
        b[i] = i % 13 == 0 ? 1.0 : (i % 17 == 0 ? 0.0 : u(rng));
        c[i] = i % 19 == 0 ? 0.0 : u(rng);
        if (i % 23 == 0) b[i] = std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));   // on the sphere
        scale[i] = s(rng);
    }
    std::vector<bq::BatchIsa> isas;
    for (bq::BatchIsa isa : {bq::BatchIsa::baseline, bq::BatchIsa::avx2, bq::BatchIsa::avx512}) {
        if (bq::batchIsaAvailable(isa)) isas.push_back(isa);
    }
    std::printf("batched kernel: %zu variant(s) on this CPU, dispatched: %d\n", isas.size(),
                static_cast<int>(bq::selectedBatchIsa()));
    for (bq::BatchIsa isa : isas) {
        for (std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{3}, std::size_t{9}, std::size_t{17}, n}) {
            std::vector<double> w(n + 1, -7.0), q(n + 1, -7.0);
            bq::wedgeBatch(isa, a.data(), b.data(), scale.data(), w.data(), count);
            bq::cornerBatch(isa, a.data(), b.data(), c.data(), scale.data(), q.data(), count);
            for (std::size_t i = 0; i < count; ++i) {
                ASSERT_EQ(w[i], scale[i] * bq::wedge(a[i], b[i])) << static_cast<int>(isa) << " " << a[i] << " " << b[i];
                ASSERT_EQ(q[i], scale[i] * bq::corner(a[i], b[i], c[i]))
                    << static_cast<int>(isa) << " " << a[i] << " " << b[i] << " " << c[i];
            }
            EXPECT_EQ(w[count], -7.0);   // nothing written past the count
            EXPECT_EQ(q[count], -7.0);
        }
    }
    std::vector<double> w(n), q(n);
    bq::wedgeBatch(a.data(), b.data(), scale.data(), w.data(), n);
    bq::cornerBatch(a.data(), b.data(), c.data(), scale.data(), q.data(), n);
    for (std::size_t i = 0; i < n; ++i) {
        ASSERT_NEAR(w[i] / scale[i], ub::wedgeVolume(a[i], b[i]), unitTol);
        ASSERT_NEAR(q[i] / scale[i], ub::cornerVolume(a[i], b[i], c[i]), unitTol);
    }
}

// The quarters against orthant values of coupling (x <= u side etc. by symmetry).
TEST(BallQuarters, quartersAreTheBallsPiecesBetweenThePlanes) {
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 5000; ++i) {
        const double a = i % 3 == 0 ? 1.0 : u(rng), b = i % 5 == 0 ? 1.0 : u(rng), c = u(rng);
        const bool cutX = a < 1.0, cutY = b < 1.0;
        const bq::Quarters w = bq::wholeQuarters(a, b, cutX && cutY);
        EXPECT_NEAR(w.nearNear + w.farNear + w.nearFar + w.farFar, bq::ballVolume, unitTol);
        // far = {x >= a}, near = {x <= a} = {-x >= -a}
        EXPECT_NEAR(w.farFar, ub::wedgeVolume(a, b), unitTol);
        EXPECT_NEAR(w.nearFar, ub::wedgeVolume(-a, b), unitTol);
        EXPECT_NEAR(w.farNear, ub::wedgeVolume(a, -b), unitTol);
        EXPECT_NEAR(w.nearNear, ub::wedgeVolume(-a, -b), unitTol);
        const bq::Quarters z = bq::beyondQuarters(a, b, c, cutX, cutY);
        EXPECT_NEAR(z.farFar, ub::cornerVolume(a, b, c), unitTol);
        EXPECT_NEAR(z.nearFar, ub::cornerVolume(-a, b, c), unitTol);
        EXPECT_NEAR(z.farNear, ub::cornerVolume(a, -b, c), unitTol);
        EXPECT_NEAR(z.nearNear, ub::cornerVolume(-a, -b, c), unitTol);
    }
}

// WallSampler's vectorised per-sphere set-up: every variant this CPU has gives the baseline's
// bits, for rows on cell faces, the wall-region planes, the walls, outside the bed, a partial
// block (vector tails), and rows WallSampler rejects (NaN, huge, zero diameter: values stay in
// range).
TEST(WallSamplerBlock, everyVariantEqualsTheBaseline) {
    namespace d = ligfoam::analysis::detail;
    const SlabGrid g = SlabGrid::fromBed(BedSize{0.05, 0.10, 0.01}, CalibrationOptions{}.nominalCellSize, 6);
    const d::BlockGrid bg{1.0 / g.dx, 1.0 / g.dy, 1.0 / g.dz, g.dx, g.dy, g.bed.width, g.bed.height, g.bed.thickness,
                          2 * g.dz, g.bed.thickness - 2 * g.dz, g.nx, g.ny, g.slabs,
                          static_cast<std::uint32_t>(g.columnCells() + 3), static_cast<std::uint32_t>(g.columnCells())};
    std::mt19937_64 rng(37);
    std::uniform_real_distribution<double> u(-0.1, 1.1);
    const std::size_t n = d::setupBlock - 5;
    std::vector<double> x(3 * n), dia(n, 1.14e-3);
    for (std::size_t i = 0; i < n; ++i) {
        x[3 * i] = u(rng) * g.bed.width;
        x[3 * i + 1] = u(rng) * g.bed.height;
        x[3 * i + 2] = u(rng) * g.bed.thickness;
        if (i % 5 == 0) x[3 * i] = (i % 15) * g.dx;            // on an x face
        if (i % 7 == 0) x[3 * i + 2] = 2 * g.dz;               // on a wall-region plane
        if (i % 11 == 0) x[3 * i + 2] = 0.0;                   // on the front wall
    }
    x[0] = std::nan("");
    x[4] = 1e300;
    dia[2] = 0.0;
    d::SphereSetup reference, other;
    d::setupSpheres(bq::BatchIsa::baseline, bg, x.data(), dia.data(), n, reference);
    for (bq::BatchIsa isa : {bq::BatchIsa::avx2, bq::BatchIsa::avx512}) {
        if (!bq::batchIsaAvailable(isa)) continue;
        d::setupSpheres(isa, bg, x.data(), dia.data(), n, other);
        for (std::size_t i = 0; i < n; ++i) {
            ASSERT_EQ(other.slabCell[i], reference.slabCell[i]) << i;
            ASSERT_EQ(other.flags[i], reference.flags[i]) << i;
            ASSERT_EQ(other.centreBand[i], reference.centreBand[i]) << i;
            for (int k = 0; k < 4; ++k) ASSERT_EQ(other.column[k][i], reference.column[k][i]) << i;
            if (i < 3) continue;   // rejected rows: only the indices matter
            ASSERT_EQ(other.xDistance[i], reference.xDistance[i]) << i;
            ASSERT_EQ(other.yDistance[i], reference.yDistance[i]) << i;
            ASSERT_EQ(other.r3[i], reference.r3[i]) << i;
            ASSERT_EQ(other.inverseRadius[i], reference.inverseRadius[i]) << i;
            ASSERT_EQ(other.nearNear[i], reference.nearNear[i]) << i;
            ASSERT_EQ(other.farNear[i], reference.farNear[i]) << i;
            ASSERT_EQ(other.nearFar[i], reference.nearFar[i]) << i;
            ASSERT_EQ(other.beyondDistance[i], reference.beyondDistance[i]) << i;
            ASSERT_EQ(other.beyondCap[i], reference.beyondCap[i]) << i;
            ASSERT_EQ(other.beyondTarget[i], reference.beyondTarget[i]) << i;
            ASSERT_EQ(other.beyondSource[i], reference.beyondSource[i]) << i;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {   // every index inside the slab cells and the band volumes
        ASSERT_LT(static_cast<std::size_t>(reference.slabCell[i]), g.columnCells() * g.slabs) << i;
        ASSERT_GE(reference.slabCell[i], 0) << i;
        for (int k = 0; k < 4; ++k) {
            ASSERT_LT(reference.centreBand[i] + reference.column[k][i], 4 * (g.columnCells() + 3)) << i;
            ASSERT_LT(reference.beyondTarget[i] + reference.column[k][i], 4 * (g.columnCells() + 3)) << i;
            ASSERT_LT(reference.beyondSource[i] + reference.column[k][i], 4 * (g.columnCells() + 3)) << i;
        }
    }
}

// WallSampler's volumes for one sphere against sphereBoxVolume of every cell and band box.
constexpr double dp = 1.14e-3, r = 0.5 * dp;
const BedSize bed{0.05, 0.10, 0.01};

void expectCellVolumesOfOneSphere(double cx, double cy, double cz, const CalibrationOptions& options = {}) {
    const SlabGrid g = SlabGrid::fromBed(bed, options.nominalCellSize, options.slabCount);
    WallSampler sampler(g, options);
    const double x[3] = {cx, cy, cz}, v[3] = {0.0, 0.0, 0.0}, dia[1] = {dp};
    sampler.sampleFrame(ParticleFrameView{x, v, dia, 1});
    const double depth = options.alphaRegion == WallAlphaRegion::twoWallSlabs ? 2 * g.dz : g.dz;
    const Point3 c{cx, cy, cz};
    const double vp = bq::ballVolume * r * r * r;
    for (int iy = 0; iy < g.ny; ++iy) {
        for (int ix = 0; ix < g.nx; ++ix) {
            const double x0 = ix * g.dx, x1 = (ix + 1) * g.dx, y0 = iy * g.dy, y1 = (iy + 1) * g.dy;
            const double column = sphereBoxVolume(c, r, AxisAlignedBox{{x0, y0, 0.0}, {x1, y1, bed.thickness}});
            const double front = sphereBoxVolume(c, r, AxisAlignedBox{{x0, y0, 0.0}, {x1, y1, depth}});
            const double rear = sphereBoxVolume(c, r, AxisAlignedBox{{x0, y0, bed.thickness - depth}, {x1, y1, bed.thickness}});
            const double area = g.dx * g.dy;
            // 1e-12 of the particle volume: closed forms and the differences between pieces
            EXPECT_NEAR(sampler.columnSolidsFraction(ix, iy) * area * bed.thickness, column, 1e-12 * vp)
                << "column " << ix << " " << iy << " sphere at " << cx << " " << cy << " " << cz;
            EXPECT_NEAR(sampler.wallSolidsFraction(Wall::front, ix, iy) * area * depth, front, 1e-12 * vp)
                << "front " << ix << " " << iy << " sphere at " << cx << " " << cy << " " << cz;
            EXPECT_NEAR(sampler.wallSolidsFraction(Wall::rear, ix, iy) * area * depth, rear, 1e-12 * vp)
                << "rear " << ix << " " << iy << " sphere at " << cx << " " << cy << " " << cz;
        }
    }
}

TEST(WallSamplerKernel, spheresOnCellFacesEdgesAndCorners) {
    const SlabGrid g = SlabGrid::fromBed(bed, CalibrationOptions{}.nominalCellSize, 6);
    const double fx = 5 * g.dx, fy = 7 * g.dy;   // an interior cell corner
    const double zs[] = {0.005, 2 * g.dz + 0.1 * r, 2 * g.dz - 0.2 * r, 2 * g.dz - 0.7 * r, 4 * g.dz, 4 * g.dz + 0.99 * r, g.dz};
    const double offsets[] = {0.0, 0.3 * r, -0.3 * r, 0.999 * r, -0.999 * r, 1.0 * r, 0.5 * g.dx};
    for (double z : zs) {
        for (double ox : offsets) {
            for (double oy : offsets) expectCellVolumesOfOneSphere(fx + ox, fy + oy, z);
        }
    }
}

TEST(WallSamplerKernel, spheresThroughTheFrontAndRearWalls) {
    const SlabGrid g = SlabGrid::fromBed(bed, CalibrationOptions{}.nominalCellSize, 6);
    const double fx = 5 * g.dx + 0.2 * r, fy = 7 * g.dy - 0.4 * r;   // straddling an x and a y face
    for (double z : {r * (1.0 - 1e-6), 0.3 * r, 0.0, -0.5 * r, bed.thickness - 0.9 * r, bed.thickness + 0.2 * r}) {
        expectCellVolumesOfOneSphere(fx, fy, z);
        expectCellVolumesOfOneSphere(fx + 0.5 * g.dx, fy + 0.5 * g.dy, z);
    }
}

TEST(WallSamplerKernel, spheresAtTheSideWallsTopAndBottom) {
    for (double z : {0.005, 2 * (bed.thickness / 6) + 0.2 * r}) {
        expectCellVolumesOfOneSphere(0.3 * r, 0.02, z);
        expectCellVolumesOfOneSphere(bed.width - 0.2 * r, 0.02, z);
        expectCellVolumesOfOneSphere(0.02, 0.1 * r, z);
        expectCellVolumesOfOneSphere(0.02, bed.height - 0.6 * r, z);
        expectCellVolumesOfOneSphere(-0.1 * r, -0.1 * r, z);   // centre outside the bed
    }
}

TEST(WallSamplerKernel, wallSlabOnlyRegionAndFourSlabs) {
    CalibrationOptions one;
    one.alphaRegion = WallAlphaRegion::wallSlabOnly;
    CalibrationOptions four;
    four.slabCount = 4;   // front and rear regions meet at mid-thickness
    for (const CalibrationOptions& o : {one, four}) {
        const SlabGrid g = SlabGrid::fromBed(bed, o.nominalCellSize, o.slabCount);
        for (double z : {g.dz, g.dz + 0.4 * r, 0.005, 0.005 - 0.3 * r, bed.thickness - g.dz}) {
            expectCellVolumesOfOneSphere(5 * g.dx + 0.1 * r, 7 * g.dy + 0.2 * r, z, o);
        }
    }
}

// A dense frame (the queued wedges and corners are evaluated in several blocks) with wall
// regions thinner than a diameter, so spheres straddle two planes, and spheres through the
// walls: every cell and band against brute-force boxes summed over the spheres.
TEST(WallSamplerKernel, denseFrameWithPlanesCloserThanADiameter) {
    CalibrationOptions o;
    o.alphaRegion = WallAlphaRegion::wallSlabOnly;
    o.slabCount = 12;   // Delta = 0.83 mm < d_p
    const SlabGrid g = SlabGrid::fromBed(bed, o.nominalCellSize, o.slabCount);
    ASSERT_LT(g.dz, dp);
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> ux(r, bed.width - r), uy(r, bed.height - r), uz(-0.5 * r, bed.thickness + 0.5 * r);
    const int n = 2500;
    std::vector<double> x(3 * n), v(3 * n, 0.0), dia(n, dp);
    for (int i = 0; i < n; ++i) {
        x[3 * i] = ux(rng);
        x[3 * i + 1] = uy(rng);
        x[3 * i + 2] = uz(rng);
    }
    WallSampler sampler(g, o);
    sampler.sampleFrame(ParticleFrameView{x.data(), v.data(), dia.data(), static_cast<std::size_t>(n)});
    const double vp = bq::ballVolume * r * r * r;
    for (int iy = 0; iy < g.ny; ++iy) {
        for (int ix = 0; ix < g.nx; ++ix) {
            const double x0 = ix * g.dx, x1 = (ix + 1) * g.dx, y0 = iy * g.dy, y1 = (iy + 1) * g.dy;
            double column = 0.0, front = 0.0, rear = 0.0;
            for (int i = 0; i < n; ++i) {
                const Point3 c{x[3 * i], x[3 * i + 1], x[3 * i + 2]};
                if (std::abs(c[0] - 0.5 * (x0 + x1)) > 0.5 * g.dx + r || std::abs(c[1] - 0.5 * (y0 + y1)) > 0.5 * g.dy + r) continue;
                column += sphereBoxVolume(c, r, AxisAlignedBox{{x0, y0, 0.0}, {x1, y1, bed.thickness}});
                front += sphereBoxVolume(c, r, AxisAlignedBox{{x0, y0, 0.0}, {x1, y1, g.dz}});
                rear += sphereBoxVolume(c, r, AxisAlignedBox{{x0, y0, bed.thickness - g.dz}, {x1, y1, bed.thickness}});
            }
            const double area = g.dx * g.dy;
            EXPECT_NEAR(sampler.columnSolidsFraction(ix, iy) * area * bed.thickness, column, 1e-12 * vp) << ix << " " << iy;
            EXPECT_NEAR(sampler.wallSolidsFraction(Wall::front, ix, iy) * area * g.dz, front, 1e-12 * vp) << ix << " " << iy;
            EXPECT_NEAR(sampler.wallSolidsFraction(Wall::rear, ix, iy) * area * g.dz, rear, 1e-12 * vp) << ix << " " << iy;
        }
    }
}

// Whole frames on each instruction-set variant give the same bits in every cell and band.
TEST(WallSamplerKernel, everyVariantBinsAFrameToTheSameBits) {
    const SlabGrid g = SlabGrid::fromBed(bed, CalibrationOptions{}.nominalCellSize, 6);
    std::mt19937_64 rng(41);
    std::uniform_real_distribution<double> ux(0.0, bed.width), uy(0.0, bed.height), uz(-0.5 * r, bed.thickness + 0.5 * r);
    const int n = 3000;
    std::vector<double> x(3 * n), v(3 * n, 0.0), dia(n, dp);
    for (int i = 0; i < n; ++i) {
        x[3 * i] = ux(rng);
        x[3 * i + 1] = uy(rng);
        x[3 * i + 2] = uz(rng);
    }
    const ParticleFrameView view{x.data(), v.data(), dia.data(), static_cast<std::size_t>(n)};
    const bq::BatchIsa initial = bq::selectedBatchIsa();
    ASSERT_TRUE(bq::selectBatchIsa(bq::BatchIsa::baseline));
    WallSampler reference(g, CalibrationOptions{});
    reference.sampleFrame(view);
    for (bq::BatchIsa isa : {bq::BatchIsa::avx2, bq::BatchIsa::avx512}) {
        if (!bq::selectBatchIsa(isa)) continue;
        WallSampler other(g, CalibrationOptions{});
        other.sampleFrame(view);
        for (int iy = 0; iy < g.ny; ++iy) {
            for (int ix = 0; ix < g.nx; ++ix) {
                ASSERT_EQ(other.columnSolidsFraction(ix, iy), reference.columnSolidsFraction(ix, iy)) << ix << " " << iy;
                ASSERT_EQ(other.wallSolidsFraction(Wall::front, ix, iy), reference.wallSolidsFraction(Wall::front, ix, iy));
                ASSERT_EQ(other.wallSolidsFraction(Wall::rear, ix, iy), reference.wallSolidsFraction(Wall::rear, ix, iy));
                for (int s = 0; s < g.slabs; ++s) ASSERT_EQ(other.slabParticleCount(ix, iy, s), reference.slabParticleCount(ix, iy, s));
            }
        }
    }
    bq::selectBatchIsa(initial);
}

TEST(WallSamplerKernel, overlappingWallRegionsAreRejected) {
    CalibrationOptions o;
    const SlabGrid g = SlabGrid::fromBed(bed, o.nominalCellSize, 2);   // two slabs: each wall region is the bed
    EXPECT_THROW(WallSampler(g, o), CalibrationError);
}

}  // namespace
