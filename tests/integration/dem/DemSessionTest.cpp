// DemSession: input checks before LIGGGHTS, particle conservation and loss, restart round trip.
#include "dem/BedScript.hpp"
#include "dem/DemSession.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <fstream>
#include <string>

namespace ld = ligfoam::dem;

namespace {
std::string outputPath(const std::string& name) { return std::string(LIGFOAM_TEST_OUTPUT_DIR) + "/" + name; }

ld::DemParameters smallBed() {
    ld::DemParameters p;
    p.particleCount = 400;
    return p;
}
}  // namespace

TEST(DemSession, FilledBedKeepsEveryParticleWhileSettling) {
    const auto p = smallBed();
    auto dem = ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "test", outputPath("fill.log"));
    for (const auto& c : ld::fillCommands(p, 0.03)) dem->command(c);
    dem->run(1, true);  // insert/pack inserts at the next step
    ASSERT_EQ(dem->globalParticleCount(), p.particleCount);
    dem->setExpectedParticleCount(p.particleCount);
    EXPECT_NO_THROW(dem->run(10000, true));  // 0.04 s of falling and colliding
    EXPECT_EQ(dem->globalParticleCount(), p.particleCount);
}

// The coupling's exchange neighbourhood is built from these: on one rank the subdomain is the
// whole box, and the skin is BedScript's quarter diameter.
TEST(DemSession, SubdomainIsTheBoxOnOneRankAndTheSkinAQuarterDiameter) {
    const auto p = smallBed();
    auto dem = ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "test", outputPath("subdomain.log"));
    const auto box = dem->subdomain();
    const double upper[3] = {p.box.width, p.box.height, p.box.thickness};
    for (int k = 0; k < 3; ++k) {
        EXPECT_DOUBLE_EQ(box.lower[k], 0.0) << "axis " << k;
        EXPECT_DOUBLE_EQ(box.upper[k], upper[k]) << "axis " << k;
    }
    EXPECT_DOUBLE_EQ(dem->neighbourSkin(), 0.25 * p.particleDiameter);
}

TEST(DemSession, ParticleLeavingTheBoxStopsTheRunWithAClearMessage) {
    auto p = smallBed();
    p.gravity = 0;
    auto dem = ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "test", outputPath("loss.log"));
    // 2000 m/s: 8 mm a step, through the top wall in one step (no contact is ever seen).
    dem->command("create_atoms 1 single 0.075 0.199 0.005 units box");
    dem->command("set atom 1 diameter 0.00114 density 2500 vy 2000");
    dem->setExpectedParticleCount(1);
    try {
        dem->run(20, true);
        FAIL() << "no ParticleLossError";
    } catch (const ld::ParticleLossError& e) {
        EXPECT_STREQ(e.what(),
                     "DEM: 1 of 1 particles left the box between step 0 and step 20 (t = 8e-05 s); "
                     "LIGGGHTS deleted them. Check the time step, the walls and the fluid forces.");
    }
}

TEST(DemSession, BadParametersNeverReachLiggghts) {
    auto p = smallBed();
    p.restitution = 0;
    p.timeStep = 1e-3;
    try {
        ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "cases/bad", outputPath("bad.log"));
        FAIL() << "no DemInputError";
    } catch (const ld::DemInputError& e) {
        EXPECT_STREQ(e.what(), "DEM input rejected before it reached LIGGGHTS:\n"
                               "  cases/bad: restitution = 0: must be in (0, 1] (a linear dashpot cannot give e = 0)");
    }
    EXPECT_FALSE(std::filesystem::exists(outputPath("bad.log")));  // LIGGGHTS never started
}

TEST(DemSession, MissingRestartIsReportedBeforeLiggghtsStarts) {
    const auto p = smallBed();
    try {
        ld::DemSession::restartedBed(MPI_COMM_WORLD, p, "case1", outputPath("nope.restart"), outputPath("nope.log"));
        FAIL() << "no DemInputError";
    } catch (const ld::DemInputError& e) {
        EXPECT_NE(std::string(e.what()).find("case1: restart file '" + outputPath("nope.restart") +
                                             "' does not exist (make it with the packed-bed command first)"),
                  std::string::npos) << e.what();
    }
}

TEST(DemSession, RestartRoundTripKeepsParticlesAndStep) {
    const auto p = smallBed();
    const std::string restart = outputPath("roundtrip.restart");
    std::filesystem::remove(restart);
    ligfoam::coupling::ParticleBatch before, after;
    std::int64_t stepBefore = 0;
    {
        auto dem = ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "test", outputPath("rt1.log"));
        for (const auto& c : ld::fillCommands(p, 0.03)) dem->command(c);
        dem->run(500, true);
        dem->writeRestart(restart);
        dem->readLocalParticles(before);
        stepBefore = dem->step();
    }
    EXPECT_FALSE(std::filesystem::exists(restart + ".tmp"));
    auto dem = ld::DemSession::restartedBed(MPI_COMM_WORLD, p, "test", restart, outputPath("rt2.log"));
    dem->readLocalParticles(after);
    EXPECT_EQ(dem->step(), stepBefore);
    ASSERT_EQ(after.size(), before.size());
    // Restart files store doubles in binary: bitwise equal (order may differ: match by id).
    std::map<std::int64_t, std::size_t> index;
    for (std::size_t i = 0; i < before.size(); ++i) index[before.id[i]] = i;
    for (std::size_t i = 0; i < after.size(); ++i) {
        const std::size_t j = index.at(after.id[i]);
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(after.position[3 * i + k], before.position[3 * j + k]);
            EXPECT_EQ(after.velocity[3 * i + k], before.velocity[3 * j + k]);
        }
    }
    EXPECT_NO_THROW(dem->run(100, true));
}

TEST(DemSession, FluidForceAcceleratesAParticleAsPrescribed) {
    // One particle at rest, no gravity, a constant explicit force F and a drag beta (u_f - v):
    // v(t) = (F/beta + u_f)(1 - exp(-beta t / m)). Checked after 0.01 s against the closed form;
    // 1e-6 relative: velocity Verlet's O(dt^2) error with beta dt / m = 0.02.
    auto p = smallBed();
    p.gravity = 0;
    auto dem = ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "test", outputPath("force.log"));
    dem->command("create_atoms 1 single 0.075 0.1 0.005 units box");
    dem->command("set atom 1 diameter 0.00114 density 2500");
    dem->setExpectedParticleCount(1);
    dem->enableFluidForces();
    dem->run(0, true);
    ligfoam::coupling::ParticleBatch b;
    dem->readLocalParticles(b);
    const double m = ld::sphereMass(p.particleDiameter, p.particleDensity);
    const double beta = 0.02 * m / p.timeStep;  // [kg/s]
    const double force = 1e-5, uf = 0.3;        // [N], [m/s] along x
    dem->setFluidForces({force, 0, 0}, {beta}, {uf, 0, 0});
    dem->run(2500, false);
    dem->readLocalParticles(b);
    const double t = 2500 * p.timeStep;
    const double expected = (force / beta + uf) * (1.0 - std::exp(-beta * t / m));
    EXPECT_NEAR(b.velocity[0], expected, 1e-6 * expected);
}

// The coupled solver's list of particles: created where given with the diameter and density
// given, ids 1..n; a centre outside the box refused before LIGGGHTS sees any.
TEST(DemSession, AddedParticlesAreWhereGivenAndOutsideOnesRefused) {
    auto p = smallBed();
    p.gravity = 0;
    auto dem = ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "test", outputPath("add.log"));
    try {
        dem->addParticles({{0.075, 0.1, 0.005}, {0.075, 0.1, 0.02}}, 1.14e-3, 2500.0);
        FAIL() << "no DemInputError for a centre at z = 0.02 m in a 0.01 m thick box";
    } catch (const ld::DemInputError& e) {
        EXPECT_NE(std::string(e.what()).find("particle 2 of 2 at (0.075 0.1 0.02) m lies outside the box"),
                  std::string::npos) << e.what();
    }
    EXPECT_EQ(dem->globalParticleCount(), 0);
    dem->addParticles({{0.03, 0.05, 0.005}, {0.09, 0.12, 0.004}}, 1.5e-3, 2600.0);
    dem->run(0, true);
    ligfoam::coupling::ParticleBatch b;
    dem->readLocalParticles(b);
    ASSERT_EQ(b.size(), 2u);
    std::map<std::int64_t, std::size_t> at;
    for (std::size_t i = 0; i < b.size(); ++i) at[b.id[i]] = i;
    ASSERT_EQ(at.count(1), 1u);
    ASSERT_EQ(at.count(2), 1u);
    EXPECT_DOUBLE_EQ(b.position[3 * at[1] + 0], 0.03);
    EXPECT_DOUBLE_EQ(b.position[3 * at[2] + 1], 0.12);
    EXPECT_DOUBLE_EQ(b.diameter[at[2]], 1.5e-3);
}
