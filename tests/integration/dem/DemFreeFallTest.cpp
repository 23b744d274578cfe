// LIGGGHTS in-process: one glass sphere of the bed (d = 1.14 mm, rho = 2500) in free fall.
#include "dem/DemSession.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <string>

namespace {
std::string testLog(const std::string& name) {
    return std::string(LIGFOAM_TEST_OUTPUT_DIR) + "/" + name + ".log";
}

// The bed's box and contact model (docs/physics.md §1), one particle type, no walls touched.
void setUpBoxWithOneParticle(ligfoam::dem::DemSession& dem, double dt) {
    for (const char* line : {
             "units si", "atom_style granular", "atom_modify map array", "boundary f f f",
             "newton off", "communicate single vel yes",
             "region box block 0 0.15 0 0.2 0 0.01 units box", "create_box 1 box",
             "neighbor 0.0005 bin", "neigh_modify delay 0",
             "fix kn all property/global kn peratomtypepair 1 1000",
             "fix kt all property/global kt peratomtypepair 1 500",
             "fix gn all property/global gamman peratomtypepair 1 2152.8",
             "fix gt all property/global gammat peratomtypepair 1 1076.4",
             "fix mu all property/global coefficientFriction peratomtypepair 1 0.577",
             "pair_style gran model hooke/stiffness tangential history", "pair_coeff * *",
             "fix gravity all gravity 9.81 vector 0 -1 0",
             "create_atoms 1 single 0.075 0.15 0.005 units box",
             "set atom 1 diameter 0.00114 density 2500 vx 0.05 vy 0.2 vz -0.01",
             "fix integrate all nve/sphere", "thermo_modify lost error"}) {
        dem.command(line);
    }
    dem.command("timestep " + std::to_string(dt));
}
}  // namespace

TEST(DemFreeFall, PositionFollowsConstantAcceleration) {
    const double dt = 4e-6;   // [s], the bed's DEM step
    const long steps = 25000; // t = 0.1 s: the sphere rises 0.02 m, then falls; stays in the box
    ligfoam::dem::DemSession dem(MPI_COMM_WORLD, testLog("DemFreeFall"));
    setUpBoxWithOneParticle(dem, dt);
    dem.run(steps, true);

    ligfoam::coupling::ParticleBatch p;
    dem.readLocalParticles(p);
    ASSERT_EQ(dem.globalParticleCount(), 1);
    ASSERT_EQ(p.size(), 1u);
    const double t = steps * dt;
    EXPECT_NEAR(dem.simulatedTime(), t, 1e-12);

    // Velocity Verlet (fix nve/sphere) integrates a constant acceleration exactly: the
    // analytic trajectory x0 + v0 t + g t^2/2 is reproduced up to round-off, which accumulates
    // as about N eps |x| = 25000 * 2.2e-16 * 0.15 m ~ 1e-12 m. Tolerance 1e-10 m: 100x that,
    // and 1e-6 of the distance fallen in one step would already break it (a first-order Euler
    // integrator would be off by g t dt / 2 = 2e-6 m).
    const double x0[3] = {0.075, 0.15, 0.005}, v0[3] = {0.05, 0.2, -0.01}, g[3] = {0, -9.81, 0};
    for (int k = 0; k < 3; ++k) {
        const double expected = x0[k] + v0[k] * t + 0.5 * g[k] * t * t;
        EXPECT_NEAR(p.position[k], expected, 1e-10) << "component " << k;
        EXPECT_NEAR(p.velocity[k], v0[k] + g[k] * t, 1e-10) << "component " << k;
    }
    EXPECT_DOUBLE_EQ(p.diameter[0], 0.00114);
    EXPECT_EQ(p.id[0], 1);
}
