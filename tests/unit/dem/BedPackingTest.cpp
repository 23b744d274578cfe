// Packing measures against a lattice whose solids fraction is known in closed form.
#include "dem/BedPacking.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

namespace ld = ligfoam::dem;

TEST(BedPacking, SimpleCubicLatticeHasPiOverSixSolidsFraction) {
    // Spheres of diameter a on a simple cubic lattice of spacing a fill pi/6 of space. Lattice
    // of 30 x 20 x 5 spheres, d = a = 1e-3 m, in a box of exactly 0.03 x 0.2 x 0.005 m: every
    // 1 mm slab (aligned with the layers) holds 600 whole sphere-volumes' worth of sections.
    ld::DemParameters p;
    p.box = {0.03, 0.2, 0.005};
    const double a = 1e-3;
    ligfoam::coupling::ParticleBatch b;
    std::int64_t id = 1;
    for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 30; ++i)
            for (int k = 0; k < 5; ++k) {
                b.id.push_back(id++);
                b.position.insert(b.position.end(), {(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a});
                b.velocity.insert(b.velocity.end(), {0.0, j == 3 ? 0.5 : 0.0, 0.0});
                b.diameter.push_back(a);
            }
    const ld::PackingReport r = ld::measurePacking(MPI_COMM_SELF, b, p, a, 0.005, 0.015);
    const double piOverSix = std::acos(-1.0) / 6.0;
    // 1e-12: exact cap volumes summed over 3000 spheres, round-off only.
    EXPECT_NEAR(r.solidsFraction[0], piOverSix, 1e-12);
    EXPECT_NEAR(r.solidsFraction[19], piOverSix, 1e-12);
    EXPECT_NEAR(r.solidsFraction[20], 0.0, 1e-15);
    EXPECT_NEAR(r.bulkSolidsFraction, piOverSix, 1e-12);
    EXPECT_NEAR(r.bedHeight, 0.02, 1e-14);          // 20 layers of 1 mm
    EXPECT_NEAR(r.highestParticleTop, 0.02, 1e-15);
    EXPECT_NEAR(r.maxSpeed, 0.5, 1e-15);
    EXPECT_NEAR(r.meanSpeed, 0.5 * 150 / 3000, 1e-15);
}

TEST(BedPacking, SlabsNotAlignedWithLayersStillConserveVolume) {
    // Slabs of 0.7 mm cut spheres anywhere: the profile must still integrate to the solids volume.
    ld::DemParameters p;
    p.box = {0.01, 0.05, 0.01};
    ligfoam::coupling::ParticleBatch b;
    for (int n = 0; n < 200; ++n) {
        const double y = 0.0006 + 0.0002 * n;  // overlapping is irrelevant to the measure
        b.id.push_back(n + 1);
        b.position.insert(b.position.end(), {0.005, y, 0.005});
        b.velocity.insert(b.velocity.end(), {0.0, 0.0, 0.0});
        b.diameter.push_back(1.14e-3);
    }
    const ld::PackingReport r = ld::measurePacking(MPI_COMM_SELF, b, p, 7e-4, 0.0, 0.01);
    double integral = 0.0;
    for (double alpha : r.solidsFraction) integral += alpha * 0.01 * 0.01 * 7e-4;
    const double expected = 200 * std::acos(-1.0) / 6.0 * std::pow(1.14e-3, 3);
    EXPECT_NEAR(integral, expected, 1e-12 * expected);  // exact caps: round-off only
}
