// Binning, alpha_s, the rear-wall sign convention and the exclusion rules of WallSampler.
#include "analysis/WallSampler.hpp"

#include "analysis/CalibrationError.hpp"

#include "coupling/SphereBoxVolume.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace ligfoam::analysis;

constexpr double pi = 3.14159265358979323846;
constexpr double d = 1.14e-3;
const BedSize bed{0.05, 0.10, 0.01};

struct FrameBuilder {
    std::vector<double> x, v, dia;
    void add(double px, double py, double pz, double vy) {
        x.insert(x.end(), {px, py, pz});
        v.insert(v.end(), {0.0, vy, 0.0});
        dia.push_back(d);
    }
    // k particles in slab `slab` of cell (ix, iy), centred in x-y, at the slab's mid-plane.
    void fill(const SlabGrid& g, int ix, int iy, int slab, int k, double vy) {
        for (int i = 0; i < k; ++i) add((ix + 0.5) * g.dx, (iy + 0.5) * g.dy, (slab + 0.5) * g.dz, vy);
    }
    ParticleFrameView view() const { return ParticleFrameView{x.data(), v.data(), dia.data(), dia.size()}; }
};

SlabGrid grid() { return SlabGrid::fromBed(bed, CalibrationOptions{}.nominalCellSize, 6); }

TEST(SlabGrid, tilesTheBedWithRoundedCellCounts) {
    const SlabGrid g = SlabGrid::fromBed(BedSize{0.15, 0.2, 0.01}, CalibrationOptions{}.nominalCellSize, 6);
    EXPECT_EQ(g.nx, 45);
    EXPECT_EQ(g.ny, 60);
    EXPECT_DOUBLE_EQ(g.dx * 45, 0.15);
    EXPECT_DOUBLE_EQ(g.dz, 0.01 / 6);
    // why the default is 10/3 mm and not a literal 3.3 mm: round(0.2 / 3.3e-3) = round(60.6)
    EXPECT_EQ(SlabGrid::fromBed(BedSize{0.15, 0.2, 0.01}, 3.3e-3, 6).ny, 61);
}

TEST(WallSampler, rearWallNormalPointsIntoTheBed) {
    const SlabGrid g = grid();
    FrameBuilder f;
    // the same profile seen from each wall: 0.8 m/s in the wall slab, 1.0 m/s in the next
    f.fill(g, 4, 10, 0, 4, 0.8);
    f.fill(g, 4, 10, 1, 4, 1.0);
    f.fill(g, 4, 10, 5, 4, 0.8);
    f.fill(g, 4, 10, 4, 4, 1.0);
    CalibrationOptions o;
    o.distributorExclusion = 0.0;
    o.surfaceExclusion = 0.0;
    WallSampler sampler(g, o);
    const auto& samples = sampler.sampleFrame(f.view());
    ASSERT_EQ(samples.size(), 2u);
    for (const WallSample& s : samples) {
        // V_wall = 1.5 V1 - 0.5 V2 and dV/dn = (V2 - V1)/Delta, exact up to round-off (1e-12)
        EXPECT_NEAR(s.wallVelocity, 0.7, 1e-12) << (s.wall == Wall::front ? "front" : "rear");
        EXPECT_NEAR(s.wallGradient, 0.2 / g.dz, 1e-9) << (s.wall == Wall::front ? "front" : "rear");
    }
    EXPECT_EQ(samples[0].wall, Wall::front);
    EXPECT_EQ(samples[1].wall, Wall::rear);
}

TEST(WallSampler, solidsFractionUsesTheExactVolumeOfStraddlingSpheres) {
    const SlabGrid g = grid();
    FrameBuilder f;
    // one sphere centred on the corner of four cells and on the plane z = 2 Delta (the top of
    // the front wall region): each cell holds a quarter of it, each front region an eighth
    f.add(5 * g.dx, 12 * g.dy, 2 * g.dz, 0.0);
    WallSampler sampler(g, CalibrationOptions{});
    sampler.sampleFrame(f.view());
    const double vp = pi * d * d * d / 6.0;
    for (int ix : {4, 5}) {
        for (int iy : {11, 12}) {
            // 1e-12 relative: closed-form volumes
            EXPECT_NEAR(sampler.wallSolidsFraction(Wall::front, ix, iy), vp / 8 / (g.dx * g.dy * 2 * g.dz), 1e-12);
            EXPECT_NEAR(sampler.columnSolidsFraction(ix, iy), vp / 4 / (g.dx * g.dy * bed.thickness), 1e-12);
            EXPECT_EQ(sampler.wallSolidsFraction(Wall::rear, ix, iy), 0.0);
        }
    }
    CalibrationOptions slab1;
    slab1.alphaRegion = WallAlphaRegion::wallSlabOnly;
    WallSampler oneSlab(g, slab1);
    oneSlab.sampleFrame(f.view());
    EXPECT_EQ(oneSlab.wallSolidsFraction(Wall::front, 4, 11), 0.0);   // the sphere is above slab 1
}

// Column 0 filled up to row 14, column 1 up to row 5, the rest empty; 8 particles in each wall
// slab of the filled cells.
FrameBuilder steppedBed(const SlabGrid& g, int fewerParticlesRow = -1) {
    FrameBuilder f;
    for (int ix : {0, 1}) {
        const int top = ix == 0 ? 14 : 5;
        for (int iy = 0; iy <= top; ++iy) {
            for (int slab : {0, 1, 4, 5}) {
                const int k = (ix == 0 && iy == fewerParticlesRow && slab == 1) ? 1 : 8;
                f.fill(g, ix, iy, slab, k, 0.1 * iy);
            }
        }
    }
    return f;
}

TEST(WallSampler, excludesDistributorSurfaceAndEmptyColumnsByDefault) {
    const SlabGrid g = grid();
    WallSampler sampler(g, CalibrationOptions{});
    const auto& samples = sampler.sampleFrame(steppedBed(g).view());
    EXPECT_EQ(sampler.surfaceRow(0), 14);
    EXPECT_EQ(sampler.surfaceRow(1), 5);
    EXPECT_EQ(sampler.surfaceRow(2), -1);
    // column 0: surface at 15 dy = 0.05 m; centres in [0.01, 0.04] m are rows 3..11
    ASSERT_EQ(samples.size(), 9u * 2u);
    for (const WallSample& s : samples) {
        EXPECT_EQ(s.ix, 0);
        EXPECT_GE(s.iy, 3);
        EXPECT_LE(s.iy, 11);
    }
    const ExclusionCounts& e = sampler.exclusions();
    EXPECT_EQ(e.distributor, 3 * g.nx * 2);              // rows 0-2 of every column, both walls
    EXPECT_EQ(e.emptyColumn, (g.ny - 3) * (g.nx - 2) * 2);
    EXPECT_EQ(e.surface, (18 + 27) * 2);                 // column 0 rows 12-29, column 1 rows 3-29
    EXPECT_EQ(e.fewParticles, 0);
}

TEST(WallSampler, exclusionDistancesAreOptions) {
    const SlabGrid g = grid();
    CalibrationOptions o;
    o.distributorExclusion = 0.0;
    o.surfaceExclusion = 0.02;   // centres up to 0.03 m: rows 0..8
    WallSampler sampler(g, o);
    const auto& samples = sampler.sampleFrame(steppedBed(g).view());
    EXPECT_EQ(samples.size(), 9u * 2u + 0u);   // column 1 (surface 0.02 m) keeps nothing
    EXPECT_EQ(sampler.exclusions().distributor, 0);

    CalibrationOptions high;
    high.surfaceSolidsFraction = 0.5;   // no cell reaches it: every column counts as empty
    WallSampler strict(g, high);
    EXPECT_TRUE(strict.sampleFrame(steppedBed(g).view()).empty());
    EXPECT_EQ(strict.surfaceRow(0), -1);
}

TEST(WallSampler, minimumParticleCountAppliesToEitherWallSlab) {
    const SlabGrid g = grid();
    CalibrationOptions o;
    o.minParticlesPerSlab = 2;
    WallSampler sampler(g, o);
    const auto& samples = sampler.sampleFrame(steppedBed(g, 7).view());   // front slab 2 of (0, 7): 1 particle
    EXPECT_EQ(samples.size(), 17u);
    EXPECT_EQ(sampler.exclusions().fewParticles, 1);
    for (const WallSample& s : samples) EXPECT_FALSE(s.iy == 7 && s.wall == Wall::front);

    o.minParticlesPerSlab = 1;   // the default keeps it
    WallSampler lenient(g, o);
    EXPECT_EQ(lenient.sampleFrame(steppedBed(g, 7).view()).size(), 18u);
}

}  // namespace

namespace {

TEST(WallSampler, solidsFractionsEqualBruteForceBoxVolumes) {
    // The sampler shares cut-corner values between the cells a sphere overlaps; every cell's
    // volume must equal the direct sphere-box volume of that cell, and the column volumes must
    // add up to the particle volume (1e-12 relative: closed forms and summation round-off).
    const SlabGrid g = grid();
    FrameBuilder f;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> ux(0.0, bed.width), uy(0.0, bed.height), uz(0.57e-3, bed.thickness - 0.57e-3);
    for (int i = 0; i < 3000; ++i) f.add(ux(rng), uy(rng), uz(rng), 0.0);
    WallSampler sampler(g, CalibrationOptions{});
    sampler.sampleFrame(f.view());
    const double r = 0.5 * d;
    double total = 0.0, inside = 0.0;
    for (int iy = 0; iy < g.ny; ++iy) {
        for (int ix = 0; ix < g.nx; ++ix) {
            double column = 0.0, front = 0.0, rear = 0.0;
            for (std::size_t p = 0; p < f.dia.size(); ++p) {
                const ligfoam::coupling::Point3 c{f.x[3 * p], f.x[3 * p + 1], f.x[3 * p + 2]};
                const double x0 = ix * g.dx, x1 = (ix + 1) * g.dx, y0 = iy * g.dy, y1 = (iy + 1) * g.dy;
                using ligfoam::coupling::AxisAlignedBox;
                column += ligfoam::coupling::sphereBoxVolume(c, r, AxisAlignedBox{{x0, y0, 0.0}, {x1, y1, bed.thickness}});
                front += ligfoam::coupling::sphereBoxVolume(c, r, AxisAlignedBox{{x0, y0, 0.0}, {x1, y1, 2 * g.dz}});
                rear += ligfoam::coupling::sphereBoxVolume(c, r, AxisAlignedBox{{x0, y0, 4 * g.dz}, {x1, y1, bed.thickness}});
            }
            const double vp = pi * d * d * d / 6.0;
            const double vc = g.dx * g.dy;
            EXPECT_NEAR(sampler.columnSolidsFraction(ix, iy) * vc * bed.thickness, column, 1e-12 * vp) << ix << " " << iy;
            EXPECT_NEAR(sampler.wallSolidsFraction(Wall::front, ix, iy) * vc * 2 * g.dz, front, 1e-12 * vp);
            EXPECT_NEAR(sampler.wallSolidsFraction(Wall::rear, ix, iy) * vc * 2 * g.dz, rear, 1e-12 * vp);
            total += sampler.columnSolidsFraction(ix, iy) * vc * bed.thickness;
            inside += column;
        }
    }
    EXPECT_NEAR(total / inside, 1.0, 1e-12);   // volume beyond the side walls is in no cell, for both
}

}  // namespace

namespace {

TEST(WallSampler, rejectsImpossibleParticles) {
    const SlabGrid g = grid();
    WallSampler sampler(g, CalibrationOptions{});
    FrameBuilder f;
    f.add(0.01, 0.01, 0.005, 0.0);
    f.add(0.02, 0.02, 0.005, 0.0);
    f.dia[1] = 0.0;
    try {
        sampler.sampleFrame(f.view());
        FAIL() << "no error";
    } catch (const CalibrationError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("particle row 1 of the frame: diameter 0 m and position (0.02, 0.02, "
                                              "0.005) m; allowed: 0 < diameter < cell size 0.00333",
                                              0),
                  0u)
            << e.what();
        EXPECT_NE(std::string(e.what()).find(" m and finite positions"), std::string::npos) << e.what();
    }
    f.dia[1] = d;
    f.x[3] = std::nan("");
    EXPECT_THROW(sampler.sampleFrame(f.view()), CalibrationError);
}

}  // namespace
