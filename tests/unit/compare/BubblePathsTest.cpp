// Bubble paths over several frames: the fitted rise velocity against known straight-line rises,
// with and without centroid jitter, and the rules that end a path.
#include "analysis/BubblePaths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ligfoam::analysis;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double dt = 0.02;   // 50 Hz, the DEM's frames

Bubble bubbleAt(double x, double y, double diameter) {
    const double area = pi * diameter * diameter / 4.0;
    return Bubble{area, diameter, x, y, 20};
}

}  // namespace

TEST(BubblePaths, StraightRiseGivesItsSpeedExactly) {
    BubblePaths paths(TrackOptions{});
    for (int k = 0; k < 8; ++k) {   // 0.35 m/s from 1 cm, and a second bubble at 0.2 m/s beside it
        paths.add(k * dt, {bubbleAt(0.03, 0.01 + 0.35 * k * dt, 0.02), bubbleAt(0.11, 0.02 + 0.2 * k * dt, 0.015)});
    }
    const auto& tracks = paths.finish();
    ASSERT_EQ(tracks.size(), 2u);   // one track per path, not seven pairs each
    // 1e-12: a least-squares slope through collinear points is exact but for round-off
    EXPECT_NEAR(tracks[0].riseVelocity, 0.35, 1e-12);
    EXPECT_NEAR(tracks[1].riseVelocity, 0.2, 1e-12);
    EXPECT_NEAR(tracks[0].height, 0.01 + 0.35 * 3.5 * dt, 1e-12);   // the mean over the 8 frames
    EXPECT_NEAR(tracks[0].diameter, 0.02, 1e-15);
}

TEST(BubblePaths, FitOverThePathBeatsPairsUnderCentroidJitter) {
    // A centroid jitters by a fraction of a cell (here SD 1 mm, 0.3 cells) from frame to frame:
    // a pair's velocity then scatters by sqrt(2) 1 mm / 0.02 s = 0.07 m/s, a 10-frame fit's by
    // 1 mm / (0.02 s sqrt(82.5)) = 0.0055 m/s.
    std::mt19937 rng(7);
    std::normal_distribution<double> jitter(0.0, 1e-3);
    double pairSquares = 0.0, fitSquares = 0.0;
    int pairs = 0, fits = 0;
    for (int trial = 0; trial < 200; ++trial) {
        BubblePaths paths(TrackOptions{});
        std::vector<Bubble> previous;
        for (int k = 0; k < 10; ++k) {
            const std::vector<Bubble> now{bubbleAt(0.07, 0.02 + 0.3 * k * dt + jitter(rng), 0.02)};
            if (!previous.empty()) {
                for (const auto& t : trackBubbles(previous, now, dt, TrackOptions{})) {
                    pairSquares += std::pow(t.riseVelocity - 0.3, 2);
                    ++pairs;
                }
            }
            paths.add(k * dt, now);
            previous = now;
        }
        for (const auto& t : paths.finish()) {
            fitSquares += std::pow(t.riseVelocity - 0.3, 2);
            ++fits;
        }
    }
    ASSERT_EQ(fits, 200);
    ASSERT_EQ(pairs, 1800);
    const double pairSd = std::sqrt(pairSquares / pairs), fitSd = std::sqrt(fitSquares / fits);
    // 20 %: the spread of an SD estimated from 200 and 1800 samples is about 5 % and 2 %
    EXPECT_NEAR(pairSd, std::sqrt(2.0) * 1e-3 / dt, 0.2 * std::sqrt(2.0) * 1e-3 / dt);
    EXPECT_NEAR(fitSd, 1e-3 / (dt * std::sqrt(82.5)), 0.2 * 1e-3 / (dt * std::sqrt(82.5)));
}

TEST(BubblePaths, ShortPathsGapsAndCoalescenceEndPaths) {
    TrackOptions o;   // minFrames 3
    BubblePaths paths(o);
    // a bubble seen in two frames only: no track
    paths.add(0.0, {bubbleAt(0.03, 0.02, 0.02)});
    paths.add(dt, {bubbleAt(0.03, 0.026, 0.02)});
    paths.add(2 * dt, {});
    // three frames, then a gap: the path ends there, and the next three frames are a path of their own
    for (int k = 0; k < 3; ++k) paths.add((10 + k) * dt, {bubbleAt(0.03, 0.02 + 0.3 * k * dt, 0.02)});
    paths.breakPaths();
    for (int k = 0; k < 3; ++k) paths.add((20 + k) * dt, {bubbleAt(0.03, 0.05 + 0.5 * k * dt, 0.02)});
    // doubling of the area (a coalescence) ends a path: the bubble before and the one after are two
    paths.add(23 * dt, {bubbleAt(0.03, 0.05 + 0.5 * 3 * dt, 0.03)});
    const auto& tracks = paths.finish();
    ASSERT_EQ(tracks.size(), 2u);
    EXPECT_NEAR(tracks[0].riseVelocity, 0.3, 1e-12);
    EXPECT_NEAR(tracks[1].riseVelocity, 0.5, 1e-12);
    EXPECT_EQ(paths.pathCount(), 4u);   // the 2-frame path, the two 3-frame ones, the coalesced bubble
}
