// The particle <-> cell exchange against conservation laws: particle volume and drag momentum
// are conserved to round-off, for random particles on the bed's 45 x 60 x 3 grid that straddle
// cell faces, edges, corners and the domain walls.
#include "coupling/CouplingSchedule.hpp"
#include "coupling/ParticleCellExchangeReference.hpp"
#include "coupling/ParticleExchange.hpp"

#include "BedParticles.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <numeric>
#include <map>
#include <random>
#include <stdexcept>

namespace lc = ligfoam::coupling;

namespace {
const lc::CartesianGrid& bedGrid = lc::test_support::bedTestGrid();
constexpr double d = lc::test_support::bedTestDiameter;
using lc::test_support::randomParticles;

double totalParticleVolume(const lc::ParticleBatch& b) {
    double v = 0.0;
    for (double di : b.diameter) v += lc::sphereVolume(0.5 * di);
    return v;
}
// alpha_s of the particles and random cell fields: gas velocity in [-1, 1] m/s, pressure
// gradient in [-1e4, 1e4] Pa/m.
struct CellFields {
    std::vector<double> alpha, gasVelocity, gradP;
};
CellFields cellFields(const lc::ExchangeWeights& w, const lc::ParticleBatch& particles, const lc::MeshQuery& mesh,
                      unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const auto cells = static_cast<std::size_t>(mesh.localCellCount());
    CellFields f{{}, std::vector<double>(3 * cells), std::vector<double>(3 * cells)};
    lc::accumulateSolidsFraction(w, particles, mesh, f.alpha);
    for (auto& x : f.gasVelocity) x = u(rng);
    for (auto& x : f.gradP) x = 1e4 * u(rng);
    return f;
}
}  // namespace

TEST(ParticleCellExchange, SolidsVolumeIsConservedToRoundOff) {
    const lc::GridMeshQuery mesh(bedGrid);
    for (unsigned seed : {1u, 2u, 3u}) {
        const auto particles = randomParticles(5000, seed);
        const auto w = lc::computeExchangeWeights(mesh, particles);
        std::vector<double> alpha;
        lc::accumulateSolidsFraction(w, particles, mesh, alpha);
        const double cellSum = std::accumulate(alpha.begin(), alpha.end(), 0.0) * bedGrid.cellVolume();
        const double particleSum = totalParticleVolume(particles);
        // 1e-12 relative: the bound; a sum of ~4e4 positive terms errs by ~1e-15.
        EXPECT_NEAR(cellSum, particleSum, 1e-12 * particleSum) << "seed " << seed;
        for (std::size_t i = 0; i < w.particleCount(); ++i) {
            double s = 0.0;
            for (std::size_t e = w.first[i]; e < w.first[i + 1]; ++e) s += w.weight[e];
            ASSERT_NEAR(s, 1.0, 1e-13) << "particle " << particles.id[i];
        }
    }
}

TEST(ParticleCellExchange, DragMomentumIsConservedToRoundOff) {
    const lc::GridMeshQuery mesh(bedGrid);
    const auto particles = randomParticles(5000, 7);
    const auto w = lc::computeExchangeWeights(mesh, particles);
    const auto cells = static_cast<std::size_t>(bedGrid.cellCount());
    const auto [alpha, gasVelocity, gradP] = cellFields(w, particles, mesh, 11);
    lc::ParticleFluidForces forces;
    lc::computeParticleFluidForces(w, particles, alpha, gasVelocity, gradP, lc::DragSettings{}, forces);
    lc::GasMomentumExchange gas;
    lc::accumulateGasMomentumExchange(w, particles, forces, mesh, gas);
    for (int k = 0; k < 3; ++k) {
        double onParticles = 0.0, scale = 0.0, onGas = 0.0;
        for (std::size_t i = 0; i < particles.size(); ++i) {
            const double f = forces.dragCoefficient[i] * (forces.fluidVelocity[3 * i + k] - particles.velocity[3 * i + k]);
            onParticles += f;
            scale += std::abs(f);
        }
        for (std::size_t c = 0; c < cells; ++c) {
            onGas -= (gas.implicitCoefficient[c] * gasVelocity[3 * c + k] - gas.explicitSource[3 * c + k]) *
                     bedGrid.cellVolume();
        }
        // round-off: 1e-12 of the sum of magnitudes (the terms cancel; ~4e4 of them)
        EXPECT_NEAR(onParticles + onGas, 0.0, 1e-12 * scale) << "component " << k;
    }
}

TEST(ParticleCellExchange, UniformFieldsInterpolateExactly) {
    const lc::GridMeshQuery mesh(bedGrid);
    const auto particles = randomParticles(1000, 5);
    const auto w = lc::computeExchangeWeights(mesh, particles);
    const auto cells = static_cast<std::size_t>(bedGrid.cellCount());
    std::vector<double> field(3 * cells);
    for (std::size_t c = 0; c < cells; ++c) {
        field[3 * c] = 0.3;
        field[3 * c + 1] = 1.24;
        field[3 * c + 2] = -0.1;
    }
    std::vector<double> atParticles;
    lc::interpolateToParticles(w, field, 3, atParticles);
    for (std::size_t i = 0; i < particles.size(); ++i) {
        ASSERT_NEAR(atParticles[3 * i + 1], 1.24, 1e-14);  // weights sum to 1: round-off
    }
}

TEST(ParticleCellExchange, SplitMeshesAddUpToTheWholeMesh) {
    // Two "ranks" each own half the cells (x < 0.075 and x >= 0.075, in shuffled local order):
    // a particle straddling the split gives each its part, and the parts add up to the full mesh.
    const auto cells = bedGrid.cellCount();
    std::vector<std::int64_t> left(cells, -1), right(cells, -1);
    std::int64_t nl = 0, nr = 0;
    for (std::int64_t c = cells - 1; c >= 0; --c) {
        (bedGrid.cellIndices(c)[0] < 22 ? left[c] = nl++ : right[c] = nr++);
    }
    const lc::GridMeshQuery whole(bedGrid), meshL(bedGrid, left), meshR(bedGrid, right);
    const auto particles = randomParticles(3000, 9);
    std::vector<double> a, aL, aR;
    lc::accumulateSolidsFraction(lc::computeExchangeWeights(whole, particles), particles, whole, a);
    lc::accumulateSolidsFraction(lc::computeExchangeWeights(meshL, particles), particles, meshL, aL);
    lc::accumulateSolidsFraction(lc::computeExchangeWeights(meshR, particles), particles, meshR, aR);
    for (std::int64_t c = 0; c < cells; ++c) {
        const double part = left[c] >= 0 ? aL[left[c]] : aR[right[c]];
        ASSERT_NEAR(part, a[c], 1e-15) << "cell " << c;  // same terms, same order: round-off
    }
}

TEST(ParticleCellExchange, ParticleOutsideTheDomainIsAnError) {
    const lc::GridMeshQuery mesh(bedGrid);
    lc::ParticleBatch b;
    b.resize(1);
    b.id[0] = 42;
    b.position = {0.2, 0.1, 0.005};
    b.diameter[0] = d;
    try {
        lc::computeExchangeWeights(mesh, b);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "particle 42 lies outside the fluid domain");
    }
}

TEST(CouplingSchedule, CfdStepMustBeAWholeNumberOfDemSteps) {
    EXPECT_EQ(lc::makeCouplingSchedule(1e-4, 4e-6).demStepsPerCfdStep, 25);
    EXPECT_EQ(lc::makeCouplingSchedule(4e-6, 4e-6).demStepsPerCfdStep, 1);
    try {
        lc::makeCouplingSchedule(1e-4, 3e-6);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "CFD step 0.0001 s is 33.3333 DEM steps of 3e-06 s; it must be a whole number >= 1 "
                               "of them (e.g. 9.9e-05 s)");
    }
    EXPECT_THROW(lc::makeCouplingSchedule(1e-6, 4e-6), std::invalid_argument);
}

namespace {
// The mesh query as it was before the block kernel: each cell of the sphere's bounding range
// alone, cellBox + sphereBoxVolume (the reference for the shared-corner fast path).
std::vector<lc::CellOverlap> overlapsBoxByBox(const lc::CartesianGrid& g, const std::vector<std::int64_t>& localCell,
                                              const lc::Point3& c, double r) {
    std::vector<lc::CellOverlap> out;
    const lc::IndexRange range = g.cellsOverlapping({c[0] - r, c[1] - r, c[2] - r}, {c[0] + r, c[1] + r, c[2] + r});
    for (std::int64_t k = range.lower[2]; k <= range.upper[2]; ++k)
        for (std::int64_t j = range.lower[1]; j <= range.upper[1]; ++j)
            for (std::int64_t i = range.lower[0]; i <= range.upper[0]; ++i) {
                const std::int64_t linear = g.linearIndex(i, j, k);
                const std::int64_t cell = localCell.empty() ? linear : localCell[linear];
                if (cell < 0) continue;
                const double v = lc::sphereBoxVolume(c, r, g.cellBox(i, j, k));
                if (v > 0.0) out.push_back({cell, v});
            }
    return out;
}

void expectSameOverlaps(const lc::GridMeshQuery& mesh, const std::vector<std::int64_t>& localCell,
                        const lc::ParticleBatch& particles) {
    std::vector<lc::CellOverlap> fast;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const lc::Point3 c{particles.position[3 * i], particles.position[3 * i + 1], particles.position[3 * i + 2]};
        const double r = 0.5 * particles.diameter[i];
        fast.clear();
        mesh.sphereOverlaps(c, r, fast);
        const auto reference = overlapsBoxByBox(mesh.grid(), localCell, c, r);
        // Cell by cell, a cell missing from one list counting as volume 0: the split kernel's
        // sums may round a sliver of a few 1e-17 V_p that the reference keeps to 0 (dropped).
        std::map<std::int64_t, std::pair<double, double>> volumes;   // cell -> (fast, reference)
        for (const auto& o : fast) {
            ASSERT_TRUE(volumes.emplace(o.cell, std::make_pair(o.volume, 0.0)).second)
                << "particle " << particles.id[i] << ": cell " << o.cell << " listed twice";
        }
        for (const auto& o : reference) volumes[o.cell].second = o.volume;
        for (const auto& [cell, v] : volumes) {
            // the same closed forms summed differently (sphereSplitVolumes) or bit for bit
            // (sphereBlockVolumes): a few 1e-16 V_p either way
            ASSERT_NEAR(v.first, v.second, 1e-15 * lc::sphereVolume(r))
                << "particle " << particles.id[i] << " cell " << cell;
        }
    }
}
}  // namespace

TEST(ParticleCellExchange, WeightsIntoReusedStorageHoldingGarbageEqualFreshOnesUnderFpeTraps) {
    // The solver reuses last step's weight storage; whatever it holds must not reach the new
    // weights, nor raise a floating-point exception under OpenFOAM's trap (FOAM_SIGFPE traps
    // overflow, division by zero and invalid operations; a stale 4e300 once overflowed there).
    // On the whole grid and on a rank's half (cells of the other rank -1 in the map).
    const auto particles = randomParticles(5000, 31);
    const auto cells = bedGrid.cellCount();
    std::vector<std::int64_t> left(cells, -1);
    std::int64_t nl = 0;
    for (std::int64_t c = 0; c < cells; ++c) {
        if (bedGrid.cellIndices(c)[0] < 22) left[c] = nl++;
    }
    for (const auto& mesh : {lc::GridMeshQuery(bedGrid), lc::GridMeshQuery(bedGrid, left)}) {
        const lc::ExchangeWeights fresh = lc::computeExchangeWeights(mesh, particles);
        lc::ExchangeWeights reused;
        reused.first.assign(particles.size() + 1, 12345);
        reused.cell.assign(10 * particles.size(), -7);
        reused.weight.assign(10 * particles.size(), 4.0e300);
        feenableexcept(FE_OVERFLOW | FE_DIVBYZERO | FE_INVALID);
        lc::computeExchangeWeights(mesh, particles, reused);
        fedisableexcept(FE_OVERFLOW | FE_DIVBYZERO | FE_INVALID);
        EXPECT_EQ(reused.first, fresh.first);
        EXPECT_EQ(reused.cell, fresh.cell);
        EXPECT_EQ(reused.weight, fresh.weight);
    }
}

TEST(ParticleCellExchange, BlockOverlapsMatchCellByCellVolumesOnFacesEdgesCornersAndWalls) {
    // randomParticles: a third centred exactly on a cell face, edge or corner, a tenth overlapping
    // a wall; the whole mesh and a split one (non-local cells are skipped by both).
    const auto particles = randomParticles(20000, 13);
    expectSameOverlaps(lc::GridMeshQuery(bedGrid), {}, particles);
    const auto cells = bedGrid.cellCount();
    std::vector<std::int64_t> left(cells, -1);
    std::int64_t nl = 0;
    for (std::int64_t c = 0; c < cells; ++c) {
        if (bedGrid.cellIndices(c)[0] < 22) left[c] = nl++;
    }
    expectSameOverlaps(lc::GridMeshQuery(bedGrid, left), left, particles);
    // spheres wider than the cells (several planes per axis, and the box-by-box fallback)
    const lc::CartesianGrid fine({0, 0, 0}, {0.01, 0.01, 0.01}, {40, 30, 12});
    auto big = randomParticles(500, 19);
    std::mt19937_64 rng(41);
    std::uniform_real_distribution<double> u(0.0, 0.01);
    for (std::size_t i = 0; i < big.size(); ++i) {
        big.diameter[i] = (i % 2 ? 2.5 : 0.9) * 1e-3;   // 10 and 3.6 cells wide in x
        for (int a = 0; a < 3; ++a) big.position[3 * i + a] = u(rng);
    }
    expectSameOverlaps(lc::GridMeshQuery(fine), {}, big);
}

TEST(ParticleCellExchange, ReusedWeightsAndFusedForcesMatchTheSeparateSteps) {
    const lc::GridMeshQuery mesh(bedGrid);
    const auto particles = randomParticles(5000, 29);
    const auto w = lc::computeExchangeWeights(mesh, particles);
    lc::ExchangeWeights reused = lc::computeExchangeWeights(mesh, randomParticles(7000, 31));  // other storage
    lc::computeExchangeWeights(mesh, particles, reused);
    ASSERT_EQ(reused.first, w.first);
    ASSERT_EQ(reused.cell, w.cell);
    ASSERT_EQ(reused.weight, w.weight);

    // computeParticleFluidForces (one fused pass) = interpolateToParticles three times and
    // particleFluidForcesFromInterpolated: the same sums in the same order, so identical.
    const auto [alpha, gasVelocity, gradP] = cellFields(w, particles, mesh, 37);
    lc::ParticleFluidForces fused, separate;
    lc::computeParticleFluidForces(w, particles, alpha, gasVelocity, gradP, lc::DragSettings{}, fused);
    std::vector<double> phi, gasAt, gradPAt;
    lc::interpolateToParticles(w, alpha, 1, phi);
    lc::interpolateToParticles(w, gasVelocity, 3, gasAt);
    lc::interpolateToParticles(w, gradP, 3, gradPAt);
    lc::particleFluidForcesFromInterpolated(particles, phi, gasAt, gradPAt, lc::DragSettings{}, separate);
    EXPECT_EQ(fused.dragCoefficient, separate.dragCoefficient);
    EXPECT_EQ(fused.fluidVelocity, separate.fluidVelocity);
    EXPECT_EQ(fused.pressureForce, separate.pressureForce);

    // accumulateSolidsFractionAndVelocity (one pass) = the two separate passes: the same sums in
    // the same order, so identical.
    std::vector<double> alphaFused, usFused, usSeparate;
    lc::accumulateSolidsFractionAndVelocity(w, particles, mesh, alphaFused, usFused);
    lc::accumulateParticleVelocity(w, particles, mesh, usSeparate);
    EXPECT_EQ(alphaFused, alpha);
    EXPECT_EQ(usFused, usSeparate);

    // computeParticleFluidForcesAndGasMomentum (one pass) = the forces, then K and S separately
    lc::ParticleFluidForces forcesFused;
    lc::GasMomentumExchange gasFused, gasSeparate;
    lc::computeParticleFluidForcesAndGasMomentum(w, particles, alpha, gasVelocity, gradP, lc::DragSettings{}, mesh,
                                                 forcesFused, gasFused);
    lc::accumulateGasMomentumExchange(w, particles, fused, mesh, gasSeparate);
    EXPECT_EQ(forcesFused.dragCoefficient, fused.dragCoefficient);
    EXPECT_EQ(forcesFused.fluidVelocity, fused.fluidVelocity);
    EXPECT_EQ(forcesFused.pressureForce, fused.pressureForce);
    EXPECT_EQ(gasFused.implicitCoefficient, gasSeparate.implicitCoefficient);
    EXPECT_EQ(gasFused.explicitSource, gasSeparate.explicitSource);
}

TEST(ParticleCellExchange, DragAndGasMomentumWithoutThePressureForceMatchTheFullPass) {
    // The serial solver's pass before its gas step: beta, u, K and S bit for bit those of
    // computeParticleFluidForcesAndGasMomentum, the pressure force left as it was.
    const lc::GridMeshQuery mesh(bedGrid);
    const auto particles = randomParticles(5000, 53);
    const auto w = lc::computeExchangeWeights(mesh, particles);
    const auto [alpha, gasVelocity, gradP] = cellFields(w, particles, mesh, 59);
    lc::ParticleFluidForces full, drag;
    lc::GasMomentumExchange gasFull, gasDrag;
    lc::computeParticleFluidForcesAndGasMomentum(w, particles, alpha, gasVelocity, gradP, lc::DragSettings{}, mesh,
                                                 full, gasFull);
    drag.pressureForce = {1.0, 2.0, 3.0};   // a caller's earlier values
    lc::computeDragAndGasMomentum(w, particles, alpha, gasVelocity, lc::DragSettings{}, mesh, drag, gasDrag);
    EXPECT_EQ(drag.dragCoefficient, full.dragCoefficient);
    EXPECT_EQ(drag.fluidVelocity, full.fluidVelocity);
    EXPECT_EQ(gasDrag.implicitCoefficient, gasFull.implicitCoefficient);
    EXPECT_EQ(gasDrag.explicitSource, gasFull.explicitSource);
    EXPECT_EQ(drag.pressureForce, (std::vector<double>{1.0, 2.0, 3.0}));
}

TEST(ParticleCellExchange, InterpolationOfAnyComponentCountIsTheWeightedSum) {
    // 1, 3 and 6 components take unrolled kernels, others the general loop: each is
    // sum_e w_e q_c(e) in entry order, bit for bit.
    const lc::GridMeshQuery mesh(bedGrid);
    const auto particles = randomParticles(3000, 61);
    const auto w = lc::computeExchangeWeights(mesh, particles);
    const auto cells = static_cast<std::size_t>(mesh.localCellCount());
    std::mt19937_64 rng(67);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const int m : {1, 2, 3, 4, 6, 7}) {
        std::vector<double> field(static_cast<std::size_t>(m) * cells);
        for (auto& v : field) v = u(rng);
        std::vector<double> at = {42.0};   // reused storage of another size
        lc::interpolateToParticles(w, field, m, at);
        ASSERT_EQ(at.size(), static_cast<std::size_t>(m) * particles.size()) << m << " components";
        for (std::size_t i = 0; i < particles.size(); ++i) {
            for (int k = 0; k < m; ++k) {
                double expected = 0.0;
                for (std::size_t e = w.first[i]; e < w.first[i + 1]; ++e) {
                    expected += w.weight[e] * field[static_cast<std::size_t>(m) * static_cast<std::size_t>(w.cell[e]) +
                                                    static_cast<std::size_t>(k)];
                }
                ASSERT_EQ(at[static_cast<std::size_t>(m) * i + static_cast<std::size_t>(k)], expected)
                    << m << " components, particle " << i << ", component " << k;
            }
        }
    }
}

TEST(LocalExchange, ThroughTheInterfaceIsTheSerialPassBitForBit) {
    // The serial solver's step through ParticleExchange: the weights, the routed particles, beta,
    // u, K and S and the interpolation after the gas step are those of the free functions.
    const lc::GridMeshQuery mesh(bedGrid);
    const auto particles = randomParticles(5000, 61);
    const auto w = lc::computeExchangeWeights(mesh, particles);
    const auto [alpha, gasVelocity, gradP] = cellFields(w, particles, mesh, 67);
    lc::ParticleFluidForces direct, viaExchange;
    lc::GasMomentumExchange gasDirect, gasViaExchange;
    lc::computeDragAndGasMomentum(w, particles, alpha, gasVelocity, lc::DragSettings{}, mesh, direct, gasDirect);

    lc::LocalExchange local(mesh);
    lc::ParticleExchange& exchange = local;
    exchange.route(particles);
    EXPECT_EQ(&exchange.routedParticles(), &particles);
    EXPECT_EQ(exchange.routedWeights().cell, w.cell);
    EXPECT_EQ(exchange.routedWeights().weight, w.weight);
    exchange.forces(alpha, gasVelocity, gradP, lc::DragSettings{}, viaExchange, gasViaExchange);
    EXPECT_EQ(viaExchange.dragCoefficient, direct.dragCoefficient);
    EXPECT_EQ(viaExchange.fluidVelocity, direct.fluidVelocity);
    EXPECT_EQ(gasViaExchange.implicitCoefficient, gasDirect.implicitCoefficient);
    EXPECT_EQ(gasViaExchange.explicitSource, gasDirect.explicitSource);

    std::vector<double> atParticles, expected;
    exchange.interpolateToOwners(gradP, 3, atParticles);
    lc::interpolateToParticles(w, gradP, 3, expected);
    EXPECT_EQ(atParticles, expected);
    EXPECT_EQ(exchange.traffic().doublesSent, 0);
}

TEST(LocalExchange, RoutedParticlesBeforeARouteIsAnError) {
    const lc::GridMeshQuery mesh(bedGrid);
    lc::LocalExchange exchange(mesh);
    EXPECT_THROW(exchange.routedParticles(), std::logic_error);
}
