// The gas's void fraction from the solids fraction: 1 - alpha_s, floored, and the floored cells
// counted (what the floor takes out of the gas's solids volume).
#include "coupling/VoidFraction.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace lc = ligfoam::coupling;

TEST(VoidFraction, OneMinusSolidsFlooredAndCounted) {
    // 1 - 0.7 is 0.30000000000000004 in doubles: above the floor, kept; 0.75 and 1.2 floored
    const std::vector<double> solids = {0.0, 0.5, 0.7, 0.75, 1.2};
    std::vector<double> eps = {9.0};   // resized
    EXPECT_EQ(lc::voidFractionFromSolids(solids, 0.3, eps), 2u);
    ASSERT_EQ(eps.size(), solids.size());
    EXPECT_EQ(eps[0], 1.0);
    EXPECT_EQ(eps[1], 0.5);
    EXPECT_EQ(eps[2], 1.0 - 0.7);
    EXPECT_EQ(eps[3], 0.3);
    EXPECT_EQ(eps[4], 0.3);
    // the gas's solids volume on unit cells: the particles' less the floored cells' excess
    double gasSolids = 0.0, particles = 0.0, excess = 0.0;
    for (std::size_t c = 0; c < solids.size(); ++c) {
        gasSolids += 1.0 - eps[c];
        particles += solids[c];
        if (solids[c] > 1.0 - 0.3) excess += solids[c] - (1.0 - 0.3);
    }
    EXPECT_NEAR(gasSolids, particles - excess, 1e-15);
}
