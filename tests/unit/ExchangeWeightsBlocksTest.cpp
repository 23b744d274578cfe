// computeExchangeWeights on a GridMeshQuery takes the spheres a block at a time (vectorised across
// spheres, wedges and corners by the lane kernels); computeExchangeWeightsSphereBySphere is the
// path it replaced (GridMeshQuery::narrowSphereWeights per sphere). The two must give the same
// entries bit for bit, in every instruction-set variant the CPU has, for any particle count
// (partial blocks), with spheres on faces, edges, corners and walls, on a rank's part of the
// mesh, mixed with spheres wider than the cells, and under OpenFOAM's FPE traps.
#include "coupling/ParticleCellExchangeReference.hpp"
#include "coupling/UnitBallBatch.hpp"

#include "BedParticles.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cstdio>
#include <random>
#include <vector>

namespace lc = ligfoam::coupling;
namespace ubb = ligfoam::coupling::unit_ball_batch;

namespace {

using lc::test_support::randomParticles;
const lc::CartesianGrid& bedGrid = lc::test_support::bedTestGrid();

std::vector<ubb::BatchIsa> availableIsas() {
    std::vector<ubb::BatchIsa> isas;
    for (ubb::BatchIsa isa : {ubb::BatchIsa::baseline, ubb::BatchIsa::avx2, ubb::BatchIsa::avx512}) {
        if (ubb::batchIsaAvailable(isa)) isas.push_back(isa);
    }
    return isas;
}

// Runs f with each available variant selected, then restores the dispatched one.
template <class F>
void onEveryIsa(F f) {
    const ubb::BatchIsa initial = ubb::selectedBatchIsa();
    for (ubb::BatchIsa isa : availableIsas()) {
        ASSERT_TRUE(ubb::selectBatchIsa(isa));
        SCOPED_TRACE("instruction set " + std::to_string(static_cast<int>(isa)));
        f();
    }
    ubb::selectBatchIsa(initial);
}

void expectSameAsSphereBySphere(const lc::MeshQuery& mesh, const lc::ParticleBatch& particles) {
    lc::ExchangeWeights reference, blocks;
    lc::computeExchangeWeightsSphereBySphere(mesh, particles, reference);
    lc::computeExchangeWeights(mesh, particles, blocks);
    ASSERT_EQ(blocks.first, reference.first);
    ASSERT_EQ(blocks.cell, reference.cell);
    ASSERT_EQ(blocks.weight, reference.weight);   // bit for bit
}

// A rank's part of the bed: cells with i < 22, numbered from 0 (the others -1).
std::vector<std::int64_t> leftHalf() {
    std::vector<std::int64_t> left(static_cast<std::size_t>(bedGrid.cellCount()), -1);
    std::int64_t nl = 0;
    for (std::int64_t c = 0; c < bedGrid.cellCount(); ++c) {
        if (bedGrid.cellIndices(c)[0] < 22) left[static_cast<std::size_t>(c)] = nl++;
    }
    return left;
}

}  // namespace

TEST(ExchangeWeightsBlocks, EqualSphereBySphereBitForBitOnEveryVariantAndCount) {
    std::printf("exchange weight blocks: %zu variant(s) on this CPU, dispatched: %d\n", availableIsas().size(),
                static_cast<int>(ubb::selectedBatchIsa()));
    const lc::GridMeshQuery whole(bedGrid), left(bedGrid, leftHalf());
    onEveryIsa([&] {
        // empty, one sphere, around one and two blocks of 128, and many
        for (std::size_t n : {0, 1, 2, 3, 127, 128, 129, 255, 256, 257, 5001}) {
            SCOPED_TRACE(std::to_string(n) + " particles");
            const auto particles = randomParticles(n, 17 + static_cast<unsigned>(n));
            expectSameAsSphereBySphere(whole, particles);
            expectSameAsSphereBySphere(left, particles);
        }
    });
}

TEST(ExchangeWeightsBlocks, EmptyAndSingleParticleBatches) {
    const lc::GridMeshQuery mesh(bedGrid);
    lc::ExchangeWeights w;
    w.cell.assign(5, 3);
    w.weight.assign(5, 0.5);
    lc::computeExchangeWeights(mesh, lc::ParticleBatch{}, w);
    EXPECT_EQ(w.particleCount(), 0u);
    EXPECT_EQ(w.first, std::vector<std::size_t>{0});
    EXPECT_TRUE(w.cell.empty());
    EXPECT_TRUE(w.weight.empty());
    // one sphere on a cell corner inside the bed: 8 cells of 1/8 each (to round-off)
    lc::ParticleBatch one;
    one.resize(1);
    one.id[0] = 5;
    one.diameter[0] = 1e-3;
    const auto& h = bedGrid.spacing();
    one.position = {10 * h[0], 4 * h[1], h[2]};
    lc::computeExchangeWeights(mesh, one, w);
    ASSERT_EQ(w.first, (std::vector<std::size_t>{0, 8}));
    for (double weight : w.weight) EXPECT_NEAR(weight, 0.125, 1e-15);
}

// Spheres wider than the cells (the general path) mixed into blocks with narrow ones.
TEST(ExchangeWeightsBlocks, SpheresWiderThanCellsInsideBlocks) {
    const lc::CartesianGrid fine({0, 0, 0}, {0.01, 0.01, 0.01}, {40, 30, 12});
    const lc::GridMeshQuery mesh(fine);
    lc::ParticleBatch b;
    b.resize(700);
    std::mt19937_64 rng(43);
    std::uniform_real_distribution<double> u(0.0012, 0.0088);
    for (std::size_t i = 0; i < b.size(); ++i) {
        b.id[i] = static_cast<std::int64_t>(i + 1);
        // 10 and 0.9 cells wide in x (0.25 mm cells), in runs of 1 to 3
        b.diameter[i] = (i % 7 == 0 || i % 11 < 2) ? 2.5e-3 : 0.22e-3;
        for (int a = 0; a < 3; ++a) b.position[3 * i + a] = u(rng);
    }
    onEveryIsa([&] { expectSameAsSphereBySphere(mesh, b); });
}

// The weights against sphereBoxVolume, the independent exact formula: w * V(sphere ∩ domain) =
// V(sphere ∩ cell) to 1e-15 of the particle volume, every cell of the sphere's range.
TEST(ExchangeWeightsBlocks, WeightsTimesInDomainVolumeAreTheCellOverlaps) {
    const lc::GridMeshQuery mesh(bedGrid);
    const auto particles = randomParticles(3000, 53);
    const lc::AxisAlignedBox domain{bedGrid.lower(), bedGrid.upper()};
    onEveryIsa([&] {
        const auto w = lc::computeExchangeWeights(mesh, particles);
        for (std::size_t i = 0; i < particles.size(); ++i) {
            const lc::Point3 c{particles.position[3 * i], particles.position[3 * i + 1], particles.position[3 * i + 2]};
            const double r = 0.5 * particles.diameter[i];
            const double inDomain = lc::sphereBoxVolume(c, r, domain);
            const lc::IndexRange range =
                bedGrid.cellsOverlapping({c[0] - r, c[1] - r, c[2] - r}, {c[0] + r, c[1] + r, c[2] + r});
            for (std::int64_t k = range.lower[2]; k <= range.upper[2]; ++k)
                for (std::int64_t j = range.lower[1]; j <= range.upper[1]; ++j)
                    for (std::int64_t ii = range.lower[0]; ii <= range.upper[0]; ++ii) {
                        const std::int64_t cell = bedGrid.linearIndex(ii, j, k);
                        double weight = 0.0;
                        for (std::size_t e = w.first[i]; e < w.first[i + 1]; ++e) {
                            if (w.cell[e] == cell) weight += w.weight[e];
                        }
                        ASSERT_NEAR(weight * inDomain, lc::sphereBoxVolume(c, r, bedGrid.cellBox(ii, j, k)),
                                    1e-15 * lc::sphereVolume(r))
                            << "particle " << particles.id[i] << " cell " << cell;
                    }
        }
    });
}

TEST(ExchangeWeightsBlocks, ParticleOutsideTheDomainInsideABlockIsAnError) {
    const lc::GridMeshQuery mesh(bedGrid);
    for (double x : {0.2, -0.05, 1e15}) {   // just beyond a wall, below it, absurdly far
        auto particles = randomParticles(300, 61);
        particles.position[3 * 200] = x;   // id 201, in the second block
        onEveryIsa([&] {
            try {
                lc::computeExchangeWeights(mesh, particles);
                FAIL() << x;
            } catch (const std::invalid_argument& e) {
                EXPECT_STREQ(e.what(), "particle 201 lies outside the fluid domain");
            }
        });
    }
}

TEST(ExchangeWeightsBlocks, ReusedGarbageStorageUnderFpeTrapsOnEveryVariant) {
    // As WeightsIntoReusedStorageHoldingGarbageEqualFreshOnesUnderFpeTraps, with every variant:
    // no lane of the blocks or of the lane kernels may raise overflow, division by zero or an
    // invalid operation (spheres on faces, edges and corners give distances 0 and 0/0 candidates).
    const auto particles = randomParticles(5000, 31);
    const lc::GridMeshQuery whole(bedGrid), left(bedGrid, leftHalf());
    for (const lc::GridMeshQuery* mesh : {&whole, &left}) {
        lc::ExchangeWeights reference;
        lc::computeExchangeWeightsSphereBySphere(*mesh, particles, reference);
        onEveryIsa([&] {
            lc::ExchangeWeights reused;
            reused.first.assign(particles.size() + 1, 12345);
            reused.cell.assign(10 * particles.size(), -7);
            reused.weight.assign(10 * particles.size(), 4.0e300);
            feenableexcept(FE_OVERFLOW | FE_DIVBYZERO | FE_INVALID);
            lc::computeExchangeWeights(*mesh, particles, reused);
            fedisableexcept(FE_OVERFLOW | FE_DIVBYZERO | FE_INVALID);
            EXPECT_EQ(reused.first, reference.first);
            EXPECT_EQ(reused.cell, reference.cell);
            EXPECT_EQ(reused.weight, reference.weight);
        });
    }
}

TEST(ExchangeWeightsBlocks, StorageShrunkByASmallerStepRegrowsWithinItsCapacity) {
    // The solver's pattern from step to step: the entries are cut to size at the end of a call,
    // the next call grows them again, within the capacity left by an earlier, larger step (only
    // what a block needs, no zero fill of the spare capacity). Every step equals fresh weights.
    const lc::GridMeshQuery mesh(bedGrid);
    const auto large = randomParticles(5000, 41);
    const auto small = randomParticles(3000, 42);
    lc::ExchangeWeights reused;
    for (const lc::ParticleBatch* step : {&large, &small, &large, &small, &large}) {
        lc::computeExchangeWeights(mesh, *step, reused);
        const lc::ExchangeWeights fresh = lc::computeExchangeWeights(mesh, *step);
        ASSERT_EQ(reused.first, fresh.first);
        ASSERT_EQ(reused.cell, fresh.cell);
        ASSERT_EQ(reused.weight, fresh.weight);
        ASSERT_EQ(reused.cell.size(), reused.first.back());
    }
}

TEST(ExchangeWeightsBlocks, IdentityLocalCellMapIsNoMap) {
    // A serial blockMesh grid numbers its cells as the grid does: GridMeshQuery keeps no map then
    // (the weights skip its gather), with the same weights bit for bit; any other map is kept.
    std::vector<std::int64_t> identity(static_cast<std::size_t>(bedGrid.cellCount()));
    for (std::size_t c = 0; c < identity.size(); ++c) identity[c] = static_cast<std::int64_t>(c);
    const lc::GridMeshQuery unmapped(bedGrid), mapped(bedGrid, identity);
    EXPECT_TRUE(mapped.localCellMap().empty());
    EXPECT_EQ(mapped.localCellCount(), bedGrid.cellCount());
    const auto particles = randomParticles(5000, 43);
    const lc::ExchangeWeights a = lc::computeExchangeWeights(unmapped, particles);
    const lc::ExchangeWeights b = lc::computeExchangeWeights(mapped, particles);
    EXPECT_EQ(a.cell, b.cell);
    EXPECT_EQ(a.weight, b.weight);

    std::vector<std::int64_t> swapped = identity;
    swapped.at(0) = 1;
    swapped.at(1) = 0;
    EXPECT_EQ(lc::GridMeshQuery(bedGrid, swapped).localCellMap(), swapped);
    EXPECT_EQ(lc::GridMeshQuery(bedGrid, leftHalf()).localCellMap(), leftHalf());
}
