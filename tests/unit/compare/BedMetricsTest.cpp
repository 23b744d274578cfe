// Bubbles, tracking, convection cells and hold-up on synthetic plane fields with known answers.
#include "analysis/BedMetrics.hpp"
#include "analysis/CompareAnalysis.hpp"
#include "analysis/CompareError.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace ligfoam::analysis;

namespace {

constexpr double pi = 3.14159265358979323846;
const PlaneGrid bedGrid{45, 60, 0.15 / 45, 0.2 / 60};   // the paper's 3.333 mm grid

struct Disc {
    double x0, y0;       // centre at t = 0 [m]
    double diameter;     // [m]
    double riseSpeed;    // [m/s]
};

// alpha_s 0.6 emulsion, 0 inside the discs (cells whose centre is inside) and in a freeboard
// above y = 0.17 m (which touches the top row and must not count as a bubble).
PlaneFrame discFrame(const std::vector<Disc>& discs, double t) {
    PlaneFrame f;
    f.time = t;
    f.resize(bedGrid.cells());
    for (int iy = 0; iy < bedGrid.ny; ++iy) {
        for (int ix = 0; ix < bedGrid.nx; ++ix) {
            const double x = bedGrid.centreX(ix), y = bedGrid.centreY(iy);
            double a = y > 0.17 ? 0.0 : 0.6;
            for (const Disc& d : discs) {
                const double yc = d.y0 + d.riseSpeed * t;
                if (std::hypot(x - d.x0, y - yc) < 0.5 * d.diameter) a = 0.0;
            }
            f.solidsFraction[bedGrid.cell(ix, iy)] = a;
        }
    }
    return f;
}

const std::vector<Disc> discs{{0.045, 0.030, 0.020, 0.35}, {0.110, 0.020, 0.012, 0.45}};

}  // namespace

TEST(Bubbles, DiscsOfKnownSizeWithinOneCellAndFreeboardLeftOut) {
    for (int k = 0; k < 15; ++k) {
        const double t = 0.02 * k;
        const auto bubbles = findBubbles(bedGrid, discFrame(discs, t).solidsFraction, BubbleOptions{});
        ASSERT_EQ(bubbles.size(), 2u) << "t = " << t;   // the freeboard touches the top row: not a bubble
        for (const Bubble& b : bubbles) {
            const Disc& d = b.centroidX < 0.075 ? discs[0] : discs[1];
            // one cell: a pixelated disc's area is off by at most its perimeter's worth of half cells
            EXPECT_NEAR(b.diameter, d.diameter, bedGrid.dx) << "t = " << t;
            EXPECT_NEAR(b.centroidX, d.x0, 0.5 * bedGrid.dx);
            EXPECT_NEAR(b.centroidY, d.y0 + d.riseSpeed * t, 0.5 * bedGrid.dy);
            EXPECT_NEAR(b.area, b.cells * bedGrid.dx * bedGrid.dy, 1e-15);
            EXPECT_NEAR(b.diameter, std::sqrt(4.0 * b.area / pi), 1e-15);
        }
    }
}

TEST(Bubbles, RiseVelocityOfTrackedDiscsWithinTwoPercent) {
    std::vector<double> times;
    for (int k = 0; k < 15; ++k) times.push_back(0.02 * k);
    CompareOptions o;
    o.diameterBinWidth = 0.008;   // the two discs (12 and 20 mm) fall in bins [8, 16) and [16, 24) mm
    const SourceMetrics m = analyseFrames(
        bedGrid, times, [&](std::size_t i, PlaneFrame& f) { f = discFrame(discs, times[i]); }, o);
    EXPECT_EQ(m.bubbleCount, 30);
    EXPECT_EQ(m.trackCount, 2);   // one path of 15 frames per disc, its slope fitted
    const BinStatistics& v = m.riseVelocityByDiameter;
    ASSERT_GE(v.count.size(), 3u);
    EXPECT_EQ(v.count[1], 1);
    EXPECT_EQ(v.count[2], 1);
    // 2 %: the slope fitted over 0.28 s of travel (0.098 m and 0.126 m); a pixelated disc's
    // centroid is within a small fraction of a cell of its centre in every frame, and the fit
    // averages those errors over the 15 frames.
    EXPECT_NEAR(v.mean[1], discs[1].riseSpeed, 0.02 * discs[1].riseSpeed);
    EXPECT_NEAR(v.mean[2], discs[0].riseSpeed, 0.02 * discs[0].riseSpeed);
}

TEST(Bubbles, TrackingRejectsFarAndResizedBubbles) {
    const Bubble a{1e-4, std::sqrt(4e-4 / pi), 0.05, 0.05, 9};
    Bubble far = a;
    far.centroidY += 0.05;   // 2.5 m/s at dt = 0.02 s > 1.5 m/s
    EXPECT_TRUE(trackBubbles({a}, {far}, 0.02, TrackOptions{}).empty());
    Bubble grown = a;
    grown.area *= 2.0;   // coalescence: ratio 2 > 1.5
    grown.centroidY += 0.005;
    EXPECT_TRUE(trackBubbles({a}, {grown}, 0.02, TrackOptions{}).empty());
    Bubble moved = a;
    moved.centroidY += 0.006;
    const auto t = trackBubbles({a}, {moved}, 0.02, TrackOptions{});
    ASSERT_EQ(t.size(), 1u);
    EXPECT_NEAR(t[0].riseVelocity, 0.3, 1e-12);   // 1e-12: exact arithmetic of 0.006 / 0.02
}

TEST(Bubbles, ConnectivityAndMinimumSize) {
    PlaneFrame f;
    f.resize(bedGrid.cells());
    for (double& a : f.solidsFraction) a = 0.6;
    // a diagonal pair of 2x2 blocks: one region with 8-connectivity, two with 4
    for (int dx = 0; dx < 2; ++dx) {
        for (int dy = 0; dy < 2; ++dy) {
            f.solidsFraction[bedGrid.cell(10 + dx, 10 + dy)] = 0.1;
            f.solidsFraction[bedGrid.cell(12 + dx, 12 + dy)] = 0.1;
        }
    }
    f.solidsFraction[bedGrid.cell(30, 30)] = 0.29;   // a single cell: below the 4-cell minimum
    BubbleOptions o;
    EXPECT_EQ(findBubbles(bedGrid, f.solidsFraction, o).size(), 2u);
    o.connectivity = 8;
    EXPECT_EQ(findBubbles(bedGrid, f.solidsFraction, o).size(), 1u);
    o.minCells = 1;
    o.connectivity = 4;
    EXPECT_EQ(findBubbles(bedGrid, f.solidsFraction, o).size(), 3u);
    o.threshold = 0.29;   // strict: alpha_s = 0.29 is not below 0.29
    EXPECT_EQ(findBubbles(bedGrid, f.solidsFraction, o).size(), 2u);
}

TEST(ConvectionCells, CountEqualsSignChangesOfKnownProfiles) {
    for (int k = 1; k <= 3; ++k) {
        std::vector<double> v(45);
        for (int ix = 0; ix < 45; ++ix) {
            const double x = (ix + 0.5) / 45.0;
            v[ix] = -0.1 * std::cos(2.0 * pi * k * x);   // down at both walls, k up-flows: 2k changes
        }
        EXPECT_EQ(convectionCellCount(v, 0.005), 2 * k) << "k = " << k;
        // a 3 mm/s blip of the opposite sign mid-bed: inside the 5 mm/s dead band it is ignored,
        // without the dead band it adds two sign changes
        v[22] = v[22] > 0.0 ? -0.003 : 0.003;
        EXPECT_EQ(convectionCellCount(v, 0.005), 2 * k) << "k = " << k;
        EXPECT_EQ(convectionCellCount(v, 0.0), 2 * k + 2) << "k = " << k;
    }
    EXPECT_EQ(convectionCellCount({-0.1, std::nan(""), 0.2, 0.0, 0.1, -0.3}, 0.005), 2);
}

TEST(HoldUp, KnownFieldProfileSurfaceAndInventory) {
    std::vector<double> alpha(bedGrid.cells());
    for (int iy = 0; iy < bedGrid.ny; ++iy) {
        for (int ix = 0; ix < bedGrid.nx; ++ix) {
            alpha[bedGrid.cell(ix, iy)] = iy < 18 ? 0.6 * (ix + 1) / 45.0 : 0.0;
        }
    }
    const auto h = holdUpProfile(bedGrid, alpha);
    ASSERT_EQ(h.size(), 60u);
    for (int iy = 0; iy < 60; ++iy) {
        // 1e-15: the row mean of 0.6 (ix+1)/45 is 0.6 * 46 / 90 (summation round-off only)
        EXPECT_NEAR(h[iy], iy < 18 ? 0.6 * 46.0 / 90.0 : 0.0, 1e-15) << iy;
    }
    const double level = 0.1;
    const double expected = bedGrid.centreY(17) + (0.6 * 46.0 / 90.0 - level) / (0.6 * 46.0 / 90.0) * bedGrid.dy;
    EXPECT_NEAR(surfaceHeight(bedGrid, h, level), expected, 1e-15);
    EXPECT_TRUE(std::isnan(surfaceHeight(bedGrid, std::vector<double>(60, 0.6), level)));
}

TEST(FieldAverage, SolidsWeightedVelocityAndEmptyCells) {
    const PlaneGrid g{2, 1, 0.01, 0.01};
    FieldAverager avg(g);
    PlaneFrame f;
    f.resize(2);
    f.solidsFraction = {0.6, 0.0};
    f.velocityY = {1.0, 5.0};
    avg.add(f);
    f.solidsFraction = {0.2, 0.0};
    f.velocityY = {-1.0, 5.0};
    avg.add(f);
    EXPECT_NEAR(avg.meanSolidsFraction()[0], 0.4, 1e-15);
    EXPECT_NEAR(avg.meanVelocityY()[0], (0.6 - 0.2) / 0.8, 1e-15);   // <alpha v> / <alpha>
    EXPECT_TRUE(std::isnan(avg.meanVelocityY()[1]));                  // never any solids
}

// The time variance of alpha_s per cell: a cell alternating between a bubble (0.05) and the
// emulsion (0.6) over 4 frames has ((0.6 - 0.05) / 2)^2, a cell at 0.45 throughout has 0 (not the
// -1e-17 the difference of two sums can give); two such frames alone, as in a field window of 2.
TEST(FieldAverage, SolidsFractionVarianceOverTheFrames) {
    const PlaneGrid g{2, 1, 0.01, 0.01};
    FieldAverager avg(g);
    PlaneFrame f;
    f.resize(2);
    for (int k = 0; k < 4; ++k) {
        f.solidsFraction = {k % 2 == 0 ? 0.05 : 0.6, 0.45};
        avg.add(f);
    }
    const auto v = avg.solidsFractionVariance();
    EXPECT_NEAR(v[0], 0.275 * 0.275, 1e-15);
    EXPECT_EQ(v[1], 0.0);
}

TEST(CompareOptions, ErrorsNameTheOption) {
    CompareOptions o;
    o.bubbles.connectivity = 6;
    try {
        o.validate();
        FAIL() << "no error";
    } catch (const CompareError& e) {
        EXPECT_STREQ(e.what(), "option --connectivity = 6: allowed: 4 or 8");
    }
    o = CompareOptions{};
    o.fieldWindow = TimeWindow{5.0, 60.0};
    o.bubbleWindow = TimeWindow{5.0, 60.0};
    try {
        analyseFrames(bedGrid, {0.0, 0.02}, [](std::size_t, PlaneFrame&) {}, o);
        FAIL() << "no error";
    } catch (const CompareError& e) {
        EXPECT_STREQ(e.what(), "field window [5, 60] s holds no frame (frames from 0 to 0.02 s)");
    }
    EXPECT_THROW(rowAtHeight(bedGrid, 0.25), CompareError);
    EXPECT_EQ(rowAtHeight(bedGrid, 0.055), 16);   // [0.05333, 0.05667): the row centred on 5.5 cm
}

// The per-frame bubbling metrics of analyseFrames on the disc frames: two bubbles in every frame,
// their area against the bed's (W x the surface at 0.17 m, where the hold-up falls to 0), the
// lowest centroid (the lower of the two discs' centres, mean over t = 0 .. 0.28 s), the alpha_s
// distribution (every cell is 0 or 0.6), and the asymmetry of a map that is not mirror-symmetric.
TEST(Bubbling, PerFrameMetricsOfKnownDiscs) {
    const int frames = 15;
    std::vector<double> times;
    for (int k = 0; k < frames; ++k) times.push_back(0.02 * k);
    CompareOptions o;
    const SourceMetrics m = analyseFrames(
        bedGrid, times, [&](std::size_t i, PlaneFrame& f) { f = discFrame(discs, times[i]); }, o);
    EXPECT_DOUBLE_EQ(m.bubblesPerFrame, 2.0);
    EXPECT_DOUBLE_EQ(m.framesWithBubbles, 1.0);
    double area = 0.0, lowest = 0.0;
    for (double t : times) {
        for (const Bubble& b : findBubbles(bedGrid, discFrame(discs, t).solidsFraction, o.bubbles)) area += b.area;
        lowest += std::min(0.030 + 0.35 * t, 0.020 + 0.45 * t) / frames;
    }
    EXPECT_NEAR(m.bubbleAreaFraction, area / (frames * 0.15 * m.surfaceHeight), 1e-12);
    // the discs' true areas over the bed's: pixelation within 15 %
    const double discArea = pi / 4 * (0.020 * 0.020 + 0.012 * 0.012);
    EXPECT_NEAR(m.bubbleAreaFraction, discArea / (0.15 * m.surfaceHeight), 0.15 * discArea / (0.15 * m.surfaceHeight));
    EXPECT_NEAR(m.lowestBubbleHeight, lowest, 0.5 * bedGrid.dy);
    long zeros = 0, dense = 0, other = 0;
    for (const auto& band : m.alphaCounts) {
        for (std::size_t b = 0; b < band.size(); ++b) {
            const double lo = m.alphaBinEdges[b], hi = m.alphaBinEdges[b + 1];
            (lo <= 0.0 && 0.0 < hi ? zeros : lo <= 0.6 && 0.6 < hi ? dense : other) += band[b];
        }
    }
    EXPECT_EQ(zeros + dense, static_cast<long>(frames * bedGrid.cells()));
    EXPECT_EQ(other, 0);
    EXPECT_GT(m.asymmetryRms, 0.01);   // the discs sit off the mirror line (0.6 where one is and its mirror is not)
    // a mirror-symmetric bed (one disc on the centre line) has none
    const std::vector<Disc> centred{{0.075, 0.05, 0.02, 0.0}};
    const SourceMetrics s = analyseFrames(
        bedGrid, times, [&](std::size_t i, PlaneFrame& f) { f = discFrame(centred, times[i]); }, o);
    EXPECT_NEAR(s.asymmetryRms, 0.0, 1e-12);
}
