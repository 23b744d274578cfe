// The comparison's sums and intervals: ExactSum's order-free total, the batch-means intervals
// against closed forms and their coverage on synthetic frames with a known truth, and the merge
// of a run analysed in parts, which must give the whole window's metrics bit for bit.
#include "analysis/BatchIntervals.hpp"
#include "analysis/CompareAnalysis.hpp"
#include "analysis/CompareError.hpp"
#include "analysis/CompareOutput.hpp"
#include "analysis/CompareSums.hpp"
#include "analysis/ExactSum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

using namespace ligfoam::analysis;

namespace {

// Frames at 50 Hz of a 24 x 36 bed (5 mm cells): emulsion alpha_s 0.55 with a frame's noise,
// vertical velocities with noise, and discs of 2.5 cm rising at 0.3 m/s that wrap around below
// the freeboard (so paths cross batch edges).
const PlaneGrid grid{24, 36, 0.005, 0.005};

PlaneFrame risingDiscs(int frame) {
    const double t = 0.02 * frame;
    std::mt19937 rng(static_cast<unsigned>(1000 + frame));
    std::normal_distribution<double> noise(0.0, 0.02);
    PlaneFrame f;
    f.time = t;
    f.resize(grid.cells());
    const double x0[2] = {0.035, 0.085}, phase[2] = {0.0, 0.07};
    for (int iy = 0; iy < grid.ny; ++iy) {
        for (int ix = 0; ix < grid.nx; ++ix) {
            const std::size_t c = grid.cell(ix, iy);
            const double x = grid.centreX(ix), y = grid.centreY(iy);
            double a = y > 0.16 ? 0.0 : 0.55 + noise(rng);
            for (int d = 0; d < 2; ++d) {
                const double yc = 0.02 + std::fmod(phase[d] + 0.3 * t, 0.12);
                if (std::hypot(x - x0[d], y - yc) < 0.0125) a = 0.0;
            }
            f.solidsFraction[c] = a;
            f.velocityX[c] = noise(rng);
            f.velocityY[c] = (x < 0.06 ? 0.05 : -0.05) + noise(rng);
        }
    }
    return f;
}

SourceSums sumWindow(double fieldStart, double fieldEnd, double bubbleStart, double bubbleEnd, int frames) {
    CompareOptions o;
    o.profileHeight = 0.05;
    o.fieldWindow = TimeWindow{fieldStart, fieldEnd};
    o.bubbleWindow = TimeWindow{bubbleStart, bubbleEnd};
    std::vector<double> times;
    for (int k = 0; k < frames; ++k) times.push_back(0.02 * k);
    SourceSums s = sumFrames(grid, times, [](std::size_t i, PlaneFrame& f) { f = risingDiscs(static_cast<int>(i)); }, o);
    s.path = "particles.h5";
    return s;
}

}  // namespace

TEST(ExactSum, TheTotalDoesNotDependOnTheOrderOfItsTerms) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> term(-3.0, 3.0);
    std::vector<double> terms(10000);
    for (double& x : terms) x = term(rng) * std::pow(10.0, static_cast<int>(rng() % 9) - 6);
    ExactSum forward, backward, halves, firstHalf, secondHalf;
    long double reference = 0.0L;
    for (double x : terms) forward.add(x), reference += x;
    for (auto it = terms.rbegin(); it != terms.rend(); ++it) backward.add(*it);
    for (std::size_t i = 0; i < terms.size(); ++i) (i % 2 ? firstHalf : secondHalf).add(terms[i]);
    halves += firstHalf;
    halves += secondHalf;
    EXPECT_TRUE(forward == backward);
    EXPECT_TRUE(forward == halves);
    // 1e-15: the terms are rounded to 2^-64 (5.4e-20 each, 1e4 of them) and the total to a double
    EXPECT_NEAR(forward.value(), static_cast<double>(reference), 1e-15 * std::abs(static_cast<double>(reference)));
    for (const ExactSum& s : {forward, firstHalf}) EXPECT_TRUE(ExactSum::fromText(s.text()) == s) << s.text();
    ExactSum negative;
    negative.add(-2.5);
    EXPECT_EQ(negative.text(), "-0x28000000000000000");
    EXPECT_DOUBLE_EQ(ExactSum::fromText("-0x28000000000000000").value(), -2.5);
    EXPECT_THROW(negative.add(std::nan("")), std::range_error);
    EXPECT_THROW(negative.add(1e19), std::range_error);
    EXPECT_THROW(ExactSum::fromText("12"), std::invalid_argument);
    EXPECT_THROW(ExactSum::fromText("0x1g"), std::invalid_argument);
}

// Closed forms: with equal frames per batch the ratio interval is the batch ratios' SD over
// sqrt(K), with t(K - 1); an empty batch only adds a degree of freedom.
TEST(BatchIntervals, RatioIntervalIsTheBatchMeansOneForEqualBatches) {
    const std::vector<double> ratios{0.40, 0.46, 0.43, 0.51, 0.45};
    std::vector<double> y, n;
    for (double r : ratios) y.push_back(50.0 * r), n.push_back(50.0);
    double mean = 0.0, squares = 0.0;
    for (double r : ratios) mean += r / 5.0;
    for (double r : ratios) squares += (r - mean) * (r - mean);
    const double se = std::sqrt(squares / 4.0 / 5.0);
    const Interval i = ratioInterval(y, n, mean, 0.95);
    EXPECT_NEAR(i.standardError, se, 1e-14);
    EXPECT_EQ(i.degreesOfFreedom, 4);
    EXPECT_NEAR(i.upper - i.value, 2.776445105 * se, 1e-8);   // t(0.975, 4) from the tables
    y.push_back(0.0), n.push_back(0.0);
    const Interval withEmpty = ratioInterval(y, n, mean, 0.95);
    EXPECT_NEAR(withEmpty.standardError, se * std::sqrt(6.0 / 5.0 * 4.0 / 5.0), 1e-14);   // K/(K-1): 6/5 for 5/4
    EXPECT_EQ(withEmpty.degreesOfFreedom, 5);
    EXPECT_EQ(ratioInterval({1.0}, {2.0}, 0.5, 0.95).degreesOfFreedom, 0);   // one batch: no interval
}

TEST(BatchIntervals, WelchDifferenceHasSatterthwaitesDegreesOfFreedom) {
    Interval a, b;
    a.value = 1.0, a.standardError = 0.1, a.degreesOfFreedom = 9;
    b.value = 0.7, b.standardError = 0.2, b.degreesOfFreedom = 4;
    const Difference d = welchDifference(a, b, 0.95);
    const double va = 0.01, vb = 0.04, nu = (va + vb) * (va + vb) / (va * va / 9 + vb * vb / 4);   // 6.08
    EXPECT_NEAR(d.difference, 0.3, 1e-15);
    EXPECT_NEAR(d.standardError, std::sqrt(va + vb), 1e-15);
    EXPECT_EQ(d.degreesOfFreedom, static_cast<int>(nu));   // 6, rounded down
    EXPECT_NEAR(d.upper - d.difference, 2.446911851 * d.standardError, 1e-8);   // t(0.975, 6)
    EXPECT_FALSE(d.resolved);   // 0.3 - 2.447 * 0.224 < 0
    b.value = 0.2;
    EXPECT_TRUE(welchDifference(a, b, 0.95).resolved);
}

// Coverage with a known truth: frames whose bubble count is binomial (16 slots, each holding a
// disc with probability 1/4: 4 bubbles per frame), and whose alpha_s in a row follows an AR(1)
// process in time (lag-1 correlation 0.8 at 50 Hz: a correlation time of 0.09 s; mean 0.5). Over 200 seeds the 95 % intervals
// of bubbles per frame and of that row's hold-up must hold the truth 90-99 % of the time: the
// binomial spread of 200 trials at 95 % is 1.5 %, and an interval made from the frames' spread
// instead of the batches' would cover the correlated hold-up about half as often (its SE
// too small by sqrt((1 + 0.8) / (1 - 0.8)) = 3).
TEST(BatchIntervals, CoverTheTruthOnFramesWithAKnownMean) {
    const PlaneGrid g{16, 16, 0.01, 0.01};
    CompareOptions o;
    o.profileHeight = 0.05;
    o.bubbles.minCells = 1;
    const int seeds = 200, frames = 400;   // 8 batches of 1 s
    int bubblesCovered = 0, holdUpCovered = 0;
    for (int seed = 0; seed < seeds; ++seed) {
        std::mt19937 rng(static_cast<unsigned>(seed));
        std::bernoulli_distribution slot(0.25);
        std::normal_distribution<double> shock(0.0, 0.02);
        double deviation = 0.0;
        std::vector<double> times;
        std::vector<PlaneFrame> frameList;
        for (int k = 0; k < frames; ++k) {
            deviation = 0.8 * deviation + shock(rng);
            PlaneFrame f;
            f.time = 0.02 * k;
            f.resize(g.cells());
            for (std::size_t c = 0; c < g.cells(); ++c) f.solidsFraction[c] = 0.5 + deviation;
            for (int s = 0; s < 16; ++s) {   // one cell per slot, on a lattice every 3 cells: never touching
                if (slot(rng)) f.solidsFraction[g.cell(1 + 3 * (s % 4), 1 + 3 * (s / 4))] = 0.0;
            }
            times.push_back(f.time);
            frameList.push_back(std::move(f));
        }
        const SourceMetrics m = analyseFrames(g, times, [&](std::size_t i, PlaneFrame& f) { f = frameList[i]; }, o);
        ASSERT_EQ(m.intervals.bubbleBatches, 8);
        bubblesCovered += m.intervals.bubblesPerFrame.contains(4.0) ? 1 : 0;
        holdUpCovered += m.intervals.holdUp[15].contains(0.5) ? 1 : 0;   // the top row: no bubble slot
    }
    EXPECT_GE(bubblesCovered, 180) << bubblesCovered << " of " << seeds;
    EXPECT_LE(bubblesCovered, 198) << bubblesCovered << " of " << seeds;
    EXPECT_GE(holdUpCovered, 180) << holdUpCovered << " of " << seeds;
    EXPECT_LE(holdUpCovered, 198) << holdUpCovered << " of " << seeds;
}

// A bubble path ends at a batch's edge: each disc's path through t = 1 s gives two tracks.
TEST(CompareSums, PathsEndAtBatchEdges) {
    const SourceSums s = sumWindow(0.5, 1.48, 0.5, 1.48, 80);
    ASSERT_EQ(s.batches.size(), 2u);
    EXPECT_EQ(s.batches[0].index, 0);
    EXPECT_EQ(s.batches[1].index, 1);
    EXPECT_EQ(s.batches[0].fieldFrames, 25);   // t = 0.50 .. 0.98
    EXPECT_EQ(s.batches[1].fieldFrames, 25);   // t = 1.00 .. 1.48
    EXPECT_GE(s.batches[0].tracks, 2);
    EXPECT_GE(s.batches[1].tracks, 2);
    EXPECT_EQ(batchIndex(7.999999999995, 1.0), 8);   // written times carry round-off
    EXPECT_EQ(batchIndex(7.99, 1.0), 7);
}

// Parts that meet at a batch edge, each written to sums.json and read back, merge into the whole
// window's metrics bit for bit; parts that share a batch are refused, naming it.
TEST(CompareSums, PartsMergeIntoTheWholeWindowBitForBit) {
    CompareOptions o;
    o.profileHeight = 0.05;
    const SourceSums whole = sumWindow(0.5, 3.7, 1.0, 3.7, 200);
    const SourceSums first = sumsFromJson(sumsJson(sumWindow(0.5, 1.99, 1.0, 1.99, 200)));
    const SourceSums second = sumsFromJson(sumsJson(sumWindow(2.0, 3.7, 2.0, 3.7, 200)));
    const SourceSums merged = mergeSums(first, second);
    SourceMetrics a = metricsFromSums(whole, o), b = metricsFromSums(merged, o);
    ASSERT_GT(a.trackCount, 4);
    ASSERT_EQ(a.intervals.fieldBatches, 4);
    EXPECT_EQ(sourceJson(a).dump(), sourceJson(b).dump());
    EXPECT_EQ(sumsJson(whole).dump(), sumsJson(merged).dump());
    const SourceSums overlapping = sumWindow(1.5, 2.5, 1.5, 2.5, 200);
    try {
        mergeSums(first, overlapping);
        FAIL() << "no error";
    } catch (const CompareError& e) {
        EXPECT_NE(std::string(e.what()).find("both hold frames of the batch t = 1 .. 2 s"), std::string::npos) << e.what();
    }
    SourceSums otherCase = second;
    otherCase.caseJson = R"({"case":"case2"})";
    EXPECT_THROW(mergeSums(first, otherCase), CompareError);
}

// A part summed before its run's bubble window (a 60 s run's 5-10 s, its bubbles from 35 s) has
// field metrics but no bubble frame: the refusal says which frames its sums hold and why.
TEST(CompareSums, APartBeforeTheBubbleWindowSaysWhy) {
    CompareOptions o;
    o.profileHeight = 0.05;
    o.fieldWindow = TimeWindow{0.5, 1.99};
    o.bubbleWindow = TimeWindow{3.0, 3.9};
    std::vector<double> times;
    for (int k = 0; k < 100; ++k) times.push_back(0.02 * k);   // to t = 1.98 s
    SourceSums early = sumFrames(grid, times, [](std::size_t i, PlaneFrame& f) { f = risingDiscs(static_cast<int>(i)); },
                                 o, /*requireBothWindows=*/false);   // as a reproduction sums its parts
    early.path = "part.h5";
    ASSERT_GT(early.mapFrames, 0);
    try {
        metricsFromSums(early, o);
        FAIL() << "no error";
    } catch (const CompareError& e) {
        EXPECT_NE(std::string(e.what()).find("its bubble window holds no frame: its sums hold field frames of "
                                             "t = 0.5 .. 1.98 s"), std::string::npos) << e.what();
    }
}
