// Batch means of A and B over frames: Student's t quantile against tabulated values, the batch
// fits of frames drawn from known per-batch laws, the coverage of the interval, and the cases
// where it cannot be formed.
#include "analysis/BatchMeans.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace ligfoam::analysis;

constexpr double thickness = 0.01;   // Z [m]
const double alphas[] = {0.1, 0.2, 0.35, 0.5};

// `frames` frames of 4 bins, each bin's points on the slope (A ln alpha + B) / Z with a small
// scatter, so a fit of any set of these frames returns A and B to about 1e-4.
void appendFrames(std::vector<std::vector<RegressionSums>>& perFrame, int frames, double a, double b,
                  std::mt19937_64& rng) {
    std::normal_distribution<double> x(0.0, 0.3), noise(0.0, 1e-4);
    for (int f = 0; f < frames; ++f) {
        std::vector<RegressionSums> bins(4);
        for (int k = 0; k < 4; ++k) {
            const double h = (a * std::log(alphas[k]) + b) / thickness;
            for (int p = 0; p < 40; ++p) {
                const double v = x(rng);
                bins[k].add(v, h * v + noise(rng), alphas[k]);
            }
        }
        perFrame.push_back(std::move(bins));
    }
}

TEST(BatchMeans, StudentTQuantileMatchesTheTable) {
    // Two-sided 95 % (p = 0.975) and one-sided 95 % points of Student's t, to 9 digits
    // (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.2); large nu tends to the normal 1.959964.
    const struct { double p; int nu; double t; } table[] = {
        {0.975, 1, 12.7062047}, {0.975, 2, 4.30265273}, {0.975, 3, 3.18244631}, {0.975, 4, 2.77644511},
        {0.975, 7, 2.36462425}, {0.975, 10, 2.22813885}, {0.975, 30, 2.04227246}, {0.95, 5, 2.01504837},
        {0.95, 6, 1.94318028}, {0.5, 3, 0.0},
    };
    for (const auto& row : table) {
        EXPECT_NEAR(studentTQuantile(row.p, row.nu), row.t, 2e-8 * std::max(1.0, row.t)) << row.p << ", nu " << row.nu;
    }
    EXPECT_NEAR(studentTQuantile(0.975, 2000), 1.959964, 2e-3);
    EXPECT_THROW(studentTQuantile(0.975, 0), std::invalid_argument);
    EXPECT_THROW(studentTQuantile(1.0, 3), std::invalid_argument);
}

TEST(BatchMeans, EachBatchIsFittedOnItsOwnFramesAndTheLastTakesTheRest) {
    // Four batches drawn from A = 0.9, 1.0, 1.1, 1.2 (B = 1.4 A): mean 1.05, sample SD 0.129099,
    // SE 0.0645497, half-width t(0.975, 3) SE = 0.205426. 230 frames in batches of 50: the fourth
    // batch holds frames 150-229.
    std::mt19937_64 rng(3);
    std::vector<std::vector<RegressionSums>> frames;
    const double as[] = {0.9, 1.0, 1.1, 1.2};
    for (int b = 0; b < 4; ++b) appendFrames(frames, b == 3 ? 80 : 50, as[b], 1.4 * as[b], rng);
    const BatchMeansResult r = batchMeans(frames, 50, 0.95, 30, thickness);
    ASSERT_TRUE(r.done) << r.note;
    ASSERT_EQ(r.batches.size(), 4u);
    for (int b = 0; b < 4; ++b) {
        EXPECT_EQ(r.batches[b].firstFrame, 50 * b);
        EXPECT_EQ(r.batches[b].frames, b == 3 ? 80 : 50);
        EXPECT_NEAR(r.batches[b].A, as[b], 1e-3);
        EXPECT_NEAR(r.batches[b].B, 1.4 * as[b], 1e-3);
    }
    EXPECT_EQ(r.degreesOfFreedom, 3);
    EXPECT_NEAR(r.meanA, 1.05, 1e-3);
    EXPECT_NEAR(r.standardErrorA, 0.0645497, 1e-3);
    EXPECT_NEAR(r.standardErrorB, 1.4 * 0.0645497, 1e-3);
    EXPECT_NEAR(r.upperA - r.meanA, 0.205426, 3e-3);
    EXPECT_NEAR(r.meanA - r.lowerA, 0.205426, 3e-3);
}

TEST(BatchMeans, IntervalOfFourBatchesCoversTheTruthAtItsLevel) {
    // 400 beds of 4 independent batches, each batch's A and B drawn about the truth with an SD of
    // 0.05. The t(3) interval covers the truth in 95 % of beds (binomial SD 1.1 %): accepted in
    // [0.92, 0.98]. A normal quantile (1.96) in its place would cover 86 %.
    std::mt19937_64 rng(17);
    std::normal_distribution<double> batchShift(0.0, 0.05);
    const double trueA = 0.9, trueB = 1.4;
    int coveredA = 0, coveredB = 0;
    const int beds = 400;
    for (int bed = 0; bed < beds; ++bed) {
        std::vector<std::vector<RegressionSums>> frames;
        for (int b = 0; b < 4; ++b) appendFrames(frames, 3, trueA + batchShift(rng), trueB + batchShift(rng), rng);
        const BatchMeansResult r = batchMeans(frames, 3, 0.95, 30, thickness);
        ASSERT_TRUE(r.done) << r.note;
        coveredA += r.lowerA <= trueA && trueA <= r.upperA;
        coveredB += r.lowerB <= trueB && trueB <= r.upperB;
    }
    const double fractionA = static_cast<double>(coveredA) / beds, fractionB = static_cast<double>(coveredB) / beds;
    std::cout << "coverage of the 95 % batch-means interval: A " << fractionA << ", B " << fractionB << '\n';
    EXPECT_GT(fractionA, 0.92);
    EXPECT_LT(fractionA, 0.98);
    EXPECT_GT(fractionB, 0.92);
    EXPECT_LT(fractionB, 0.98);
}

TEST(BatchMeans, SaysWhyWhenItCannotBeFormed) {
    std::mt19937_64 rng(5);
    std::vector<std::vector<RegressionSums>> frames;
    appendFrames(frames, 90, 0.9, 1.4, rng);
    const BatchMeansResult off = batchMeans(frames, 0, 0.95, 30, thickness);
    EXPECT_FALSE(off.done);
    EXPECT_NE(off.note.find("switched off"), std::string::npos) << off.note;
    const BatchMeansResult one = batchMeans(frames, 50, 0.95, 30, thickness);   // 90 frames: one batch of 50
    EXPECT_FALSE(one.done);
    EXPECT_NE(one.note.find("fewer than two batches of 50"), std::string::npos) << one.note;
    // frames 60-89 have empty bins: the third batch of 30 cannot be fitted, and no batch is left out
    for (int f = 60; f < 90; ++f) frames[f] = std::vector<RegressionSums>(4);
    const BatchMeansResult gap = batchMeans(frames, 30, 0.95, 30, thickness);
    EXPECT_FALSE(gap.done);
    EXPECT_TRUE(gap.batches.empty());
    EXPECT_NE(gap.note.find("batch 3 (frames 60-89)"), std::string::npos) << gap.note;
}

}  // namespace
