// Binary collisions in LIGGGHTS with the bed's contact model, against the closed forms of the
// linear spring-dashpot: the measured restitution must be the e the dashpot was derived from,
// and a sliding oblique impact must follow Coulomb's law.
#include "dem/DemSession.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>

namespace ld = ligfoam::dem;
using ligfoam::coupling::ParticleBatch;

namespace {

std::string testLog(const std::string& name) {
    return std::string(LIGFOAM_TEST_OUTPUT_DIR) + "/" + name + ".log";
}

ld::DemParameters collisionParameters(double restitution) {
    ld::DemParameters p;
    p.restitution = restitution;
    p.gravity = 0.0;  // isolate the contact
    // The step the parameter check admits: 4e-6 s for e = 0.9, 1e-6 s for e = 0.5.
    p.timeStep = restitution < 0.9 ? 1e-6 : 4e-6;
    return p;
}

// A sphere of the bed's diameter, or of size class `sizeClass` (atom type sizeClass + 1).
void addParticle(ld::DemSession& dem, int id, const double x[3], const double v[3], const ld::DemParameters& p,
                 std::size_t sizeClass = 0) {
    const double d = ld::sizeClassesInForce(p).at(sizeClass).diameter;
    dem.command(fmt::format("create_atoms {} single {} {} {} units box", sizeClass + 1, x[0], x[1], x[2]));
    dem.command(fmt::format("set atom {} diameter {:.17g} density {:.17g} vx {} vy {} vz {}", id,
                            d, p.particleDensity, v[0], v[1], v[2]));
}

// Particles sorted by id.
ParticleBatch particles(const ld::DemSession& dem) {
    ParticleBatch raw, sorted;
    dem.readLocalParticles(raw);
    std::vector<std::size_t> order(raw.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return raw.id[a] < raw.id[b]; });
    sorted.resize(raw.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        sorted.id[i] = raw.id[order[i]];
        sorted.diameter[i] = raw.diameter[order[i]];
        for (int k = 0; k < 3; ++k) {
            sorted.position[3 * i + k] = raw.position[3 * order[i] + k];
            sorted.velocity[3 * i + k] = raw.velocity[3 * order[i] + k];
        }
    }
    return sorted;
}

// `phase` in [0, 1) moves the second sphere by that fraction of one step's closing distance, so
// the contact starts at another point between two steps.
double particleParticleRestitution(const ld::DemParameters& p, const std::string& log, double phase = 0.0) {
    auto dem = ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "test", testLog(log));
    const double x1[3] = {0.07, 0.1, 0.005}, x2[3] = {0.08 + phase * 1.0 * p.timeStep, 0.1, 0.005};
    const double v1[3] = {0.5, 0, 0}, v2[3] = {-0.5, 0, 0};
    addParticle(*dem, 1, x1, v1, p);
    addParticle(*dem, 2, x2, v2, p);
    dem->setExpectedParticleCount(2);
    // contact after 8.86 ms, lasting 0.1 ms: separated well before 16 ms
    dem->run(static_cast<std::int64_t>(0.016 / p.timeStep), true);
    const ParticleBatch b = particles(*dem);
    const double measured = (b.velocity[3] - b.velocity[0]) / (v1[0] - v2[0]);
    std::printf("particle-particle: e = %g, dt = %g s, measured %.5f\n", p.restitution, p.timeStep, measured);
    return measured;
}

double particleWallRestitution(const ld::DemParameters& p, const std::string& log, double phase = 0.0) {
    auto dem = ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "test", testLog(log));
    const double x[3] = {0.002 + phase * 0.5 * p.timeStep, 0.1, 0.005}, v[3] = {-0.5, 0, 0};
    addParticle(*dem, 1, x, v, p);
    dem->setExpectedParticleCount(1);
    dem->run(static_cast<std::int64_t>(0.008 / p.timeStep), true);  // contact after 2.9 ms, 0.14 ms long
    const ParticleBatch b = particles(*dem);
    const double measured = -b.velocity[0] / v[0];
    std::printf("particle-wall: e_w = %g, dt = %g s, measured %.5f\n", ld::wallRestitution(p), p.timeStep,
                measured);
    return measured;
}

}  // namespace

// +-0.005: the acceptance band. The dashpot gives e exactly in continuous time; the
// error is the time discretisation (see DemParameters::stepsPerDampingRatio).
TEST(DemCollision, ParticleParticleRestitution09) {
    EXPECT_NEAR(particleParticleRestitution(collisionParameters(0.9), "pp_e0.9"), 0.9, 0.005);
}
TEST(DemCollision, ParticleParticleRestitution05) {
    EXPECT_NEAR(particleParticleRestitution(collisionParameters(0.5), "pp_e0.5"), 0.5, 0.005);
}
TEST(DemCollision, ParticleWallRestitution09) {
    EXPECT_NEAR(particleWallRestitution(collisionParameters(0.9), "pw_e0.9"), 0.9, 0.005);
}
TEST(DemCollision, ParticleWallRestitution05) {
    EXPECT_NEAR(particleWallRestitution(collisionParameters(0.5), "pw_e0.5"), 0.5, 0.005);
}

// Hertz-Mindlin (LIGGGHTS hertz), at the largest step the rule admits, to one digit: 6e-6 s for
// e = 0.9 (24 steps of the 1 m/s particle-particle contact), 1e-6 s for e = 0.5 (450 zeta steps).
ld::DemParameters hertzParameters(double restitution) {
    auto p = collisionParameters(restitution);
    p.contactModel = ld::ContactModel::hertz;
    p.timeStep = ld::roundMaximumTimeStep(p);
    return p;
}

TEST(DemCollision, HertzParticleParticleRestitution09) {
    EXPECT_NEAR(particleParticleRestitution(hertzParameters(0.9), "hertz_pp_e0.9"), 0.9, 0.005);
}
TEST(DemCollision, HertzParticleParticleRestitution05) {
    EXPECT_NEAR(particleParticleRestitution(hertzParameters(0.5), "hertz_pp_e0.5"), 0.5, 0.005);
}
TEST(DemCollision, HertzParticleWallRestitution09) {
    EXPECT_NEAR(particleWallRestitution(hertzParameters(0.9), "hertz_pw_e0.9"), 0.9, 0.005);
}
TEST(DemCollision, HertzParticleWallRestitution05) {
    EXPECT_NEAR(particleWallRestitution(hertzParameters(0.5), "hertz_pw_e0.5"), 0.5, 0.005);
}

// The Hertz contact lasts 2.868 (m_eff^2 / (R_eff Y_eff^2 v))^(1/5) (elastic; e = 0.99 here):
// head-on at 1 m/s from `gap` apart, counted in steps while the spheres overlap. 1 %: the
// constant is 2.868 to three digits and the small damping lengthens it by ~0.1 %.
void expectHertzContactOfTheClosedFormTime(ld::DemParameters p, double gap, const std::string& name) {
    auto dem = ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "test", testLog(name));
    const double x1[3] = {0.07, 0.1, 0.005}, x2[3] = {0.07 + p.particleDiameter + gap, 0.1, 0.005};
    const double v1[3] = {0.5, 0, 0}, v2[3] = {-0.5, 0, 0};
    addParticle(*dem, 1, x1, v1, p);
    addParticle(*dem, 2, x2, v2, p);
    dem->setExpectedParticleCount(2);
    const ld::ContactCoefficients c = ld::contactCoefficients(p);   // at maxImpactVelocity = 1 m/s
    const int maxSteps = static_cast<int>(2.0 * (gap / 1.0 + c.collisionTimeParticle) / p.timeStep);
    int steps = 0;
    for (int i = 0; i < maxSteps; ++i) {
        dem->run(1, i == 0);
        const ParticleBatch b = particles(*dem);
        const double overlap = p.particleDiameter - (b.position[3] - b.position[0]);
        if (overlap > 0) ++steps;
        else if (steps > 0) break;
    }
    std::printf("%s: Y = %g Pa, contact %d steps = %.6e s, closed form %.6e s\n", name.c_str(), p.youngsModulus,
                steps, steps * p.timeStep, c.collisionTimeParticle);
    EXPECT_NEAR(steps * p.timeStep / c.collisionTimeParticle, 1.0, 0.01);
}

ld::DemParameters elasticHertz(double youngsModulus, double timeStep) {
    auto p = collisionParameters(0.99);
    p.contactModel = ld::ContactModel::hertz;
    p.youngsModulus = youngsModulus;
    p.timeStep = timeStep;
    return p;
}

// 1450 steps per contact at Y = 5e6 Pa, 0.06 mm apart
TEST(DemCollision, HertzContactLastsTheClosedFormTime) {
    expectHertzContactOfTheClosedFormTime(elasticHertz(5e6, 1e-7), 6e-5, "hertz_duration");
}

// Below LIGGGHTS' 5e6 Pa sanity limit (a reduced modulus, for a larger step) the bed asks for
// soft_particles: LIGGGHTS runs it, and the contact keeps Hertz's time (2090 steps).
TEST(DemCollision, SoftHertzMaterialRunsWithItsClosedFormTime) {
    expectHertzContactOfTheClosedFormTime(elasticHertz(2e6, 1e-7), 6e-5, "hertz_soft");
}

// Above its 1e9 Pa limit (glass, 6.3e10 Pa) hard_particles: a 3.2e-6 s contact, 1e-9 s steps.
TEST(DemCollision, HardHertzMaterialRunsWithItsClosedFormTime) {
    expectHertzContactOfTheClosedFormTime(elasticHertz(6.3e10, 1e-9), 1e-6, "hertz_hard");
}

// A wall restitution of its own: each contact kind gets its own e, the other kind keeps its own.
TEST(DemCollision, WallRestitutionDiffersFromTheParticleOne) {
    auto p = collisionParameters(0.9);
    p.wallRestitution = 0.5;
    p.timeStep = 1e-6;  // what e_w = 0.5 needs
    EXPECT_NEAR(particleWallRestitution(p, "pw_e0.9_ew0.5"), 0.5, 0.005);
    EXPECT_NEAR(particleParticleRestitution(p, "pp_e0.9_ew0.5"), 0.9, 0.005);
}

void expectCoulombSlidingOnTheFrontWall(const ld::DemParameters& p, const std::string& log) {
    // Impact on the front wall (z = 0) with v_n = 0.2 m/s, v_t = 1.5 m/s. The contact point
    // slides throughout if v_t > 3.5 mu (1 + e) v_n (0.77 m/s at mu = 0.577; a solid sphere's contact-point
    // velocity changes 3.5x its centre's), and the spring k_t |v_t| t exceeds mu k_n v_n t from
    // the first step, so the tangential force is mu |F_n| for the whole contact and
    // Delta v_t = -mu Delta v_n. 1 %: the band; the end of contact, where the linear
    // dashpot's normal force turns slightly attractive, costs O(zeta^2) ~ 0.1 %.
    const double mu = ld::wallFrictionCoefficient(p);
    auto dem = ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "test", testLog(log));
    const double x[3] = {0.075, 0.1, 0.5 * p.particleDiameter + 0.001}, v[3] = {1.5, 0, -0.2};
    addParticle(*dem, 1, x, v, p);
    dem->setExpectedParticleCount(1);
    dem->run(2000, true);  // contact after 1250 steps, ~35 steps long
    const ParticleBatch b = particles(*dem);
    const double dvn = b.velocity[2] - v[2];  // normal impulse / m  (> 0)
    const double dvt = b.velocity[0] - v[0];  // tangential impulse / m (< 0)
    std::printf("oblique: mu_w = %g, dv_t = %.6f m/s, -mu_w dv_n = %.6f m/s\n", mu, dvt, -mu * dvn);
    ASSERT_GT(dvn, 0.3);                      // the impact happened and rebounded
    EXPECT_NEAR(dvt, -mu * dvn, 0.01 * mu * dvn);
    EXPECT_GT(b.velocity[0], 0.0);            // still moving forward: slid, never stuck
}

TEST(DemCollision, SlidingWallImpactFollowsCoulomb) { expectCoulombSlidingOnTheFrontWall(collisionParameters(0.9), "oblique"); }

// The wall's own friction (0.2 against the particles' 0.577) is the one a wall contact slides with.
TEST(DemCollision, SlidingWallImpactFollowsTheWallFriction) {
    auto p = collisionParameters(0.9);
    p.wallFrictionCoefficient = 0.2;
    expectCoulombSlidingOnTheFrontWall(p, "oblique_muw0.2");
}

// Case 3 (e = 0.5) at 2e-6 s, twice the step the rule gives, beside 1e-6 s: the restitution
// over eight contact phases (where the contact starts between two steps). A bed's collisions
// start at every phase, so its effective e is the mean over phases; single contacts scatter
// about it. Bands: the mean within the 0.005, each contact within 0.01 (2.5 % of the
// 0.4 between case 3's e and case 1's). docs/physics.md quotes the table this prints.
TEST(DemCollision, Case3StepOf2e6KeepsTheRestitutionOverContactPhases) {
    for (const double dt : {1e-6, 2e-6}) {
        auto p = collisionParameters(0.5);
        p.timeStep = dt;
        p.stepsPerDampingRatio = 200;  // admits 2e-6 s (50 steps per particle-particle contact)
        double sumPp = 0, sumPw = 0, worstPp = 0, worstPw = 0;
        constexpr int phases = 8;
        for (int k = 0; k < phases; ++k) {
            const double phase = static_cast<double>(k) / phases;
            const double pp = particleParticleRestitution(p, fmt::format("case3_pp_{:g}_{}", dt, k), phase);
            const double pw = particleWallRestitution(p, fmt::format("case3_pw_{:g}_{}", dt, k), phase);
            sumPp += pp;
            sumPw += pw;
            worstPp = std::max(worstPp, std::fabs(pp - 0.5));
            worstPw = std::max(worstPw, std::fabs(pw - 0.5));
        }
        std::printf("case 3, dt %g s: mean e over %d phases particle-particle %.5f, particle-wall %.5f; "
                    "worst |e - 0.5| %.5f, %.5f\n", dt, phases, sumPp / phases, sumPw / phases, worstPp, worstPw);
        EXPECT_NEAR(sumPp / phases, 0.5, 0.005);
        EXPECT_NEAR(sumPw / phases, 0.5, 0.005);
        EXPECT_LE(worstPp, 0.01);
        EXPECT_LE(worstPw, 0.01);
    }
}

// A bidisperse bed (1.14 and 2.28 mm, eight times the mass): each pair's dashpot comes from its
// own effective mass, so small-small, small-large, large-large and each against a wall rebound
// with e = 0.9 (e_w = 0.7 here), head-on, within the issue's +-0.005. The step is the one the
// small spheres' wall contact needs (e_w = 0.7: 2e-6 s); the large ones' contacts are longer.
TEST(DemCollision, EveryPairOfABidisperseBedHasItsRestitution) {
    auto p = collisionParameters(0.9);
    p.sizeClasses = {{1.14e-3, 0.5}, {2.28e-3, 0.5}};
    p.wallRestitution = 0.7;
    p.timeStep = 2e-6;
    const double dLarge = 2.28e-3;
    for (const auto& [a, b] : {std::pair{0, 0}, std::pair{0, 1}, std::pair{1, 1}}) {
        auto dem = ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "test", testLog(fmt::format("bi_pp_{}{}", a, b)));
        const double gap = 0.01 + 0.5 * (a + b) * (dLarge - 1.14e-3);  // the same 8.86 mm to contact
        const double x1[3] = {0.07, 0.1, 0.005}, x2[3] = {0.07 + gap, 0.1, 0.005};
        const double v1[3] = {0.5, 0, 0}, v2[3] = {-0.5, 0, 0};
        addParticle(*dem, 1, x1, v1, p, a);
        addParticle(*dem, 2, x2, v2, p, b);
        // LIGGGHTS wants atom type 1 present ("Atom types must start from 1"): a small sphere at rest, far off
        const double far[3] = {0.03, 0.15, 0.005}, rest[3] = {0, 0, 0};
        addParticle(*dem, 3, far, rest, p, 0);
        dem->setExpectedParticleCount(3);
        dem->run(static_cast<std::int64_t>(0.016 / p.timeStep), true);
        const ParticleBatch q = particles(*dem);
        const double e = (q.velocity[3] - q.velocity[0]) / (v1[0] - v2[0]);
        std::printf("bidisperse: classes %d-%d, measured e %.5f\n", a + 1, b + 1, e);
        EXPECT_NEAR(e, 0.9, 0.005) << a << b;
    }
    for (const int k : {0, 1}) {
        auto dem = ld::DemSession::emptyBed(MPI_COMM_WORLD, p, "test", testLog(fmt::format("bi_pw_{}", k)));
        const double x[3] = {0.002 + k * 0.5 * (dLarge - 1.14e-3), 0.1, 0.005}, v[3] = {-0.5, 0, 0};
        addParticle(*dem, 1, x, v, p, k);
        const double far[3] = {0.1, 0.15, 0.005}, rest[3] = {0, 0, 0};
        addParticle(*dem, 2, far, rest, p, 0);
        dem->setExpectedParticleCount(2);
        dem->run(static_cast<std::int64_t>(0.008 / p.timeStep), true);
        const double e = -particles(*dem).velocity[0] / v[0];
        std::printf("bidisperse: class %d against a wall, measured e_w %.5f\n", k + 1, e);
        EXPECT_NEAR(e, 0.7, 0.005) << k;
    }
}
