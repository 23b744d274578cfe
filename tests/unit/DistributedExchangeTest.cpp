// The distributed exchange (run under mpirun with 1, 2 and 3 ranks, with CFD and DEM
// decompositions that coincide or not) against the serial exchange on the whole mesh computed on
// every rank: solids fraction, gas momentum exchange and per-particle forces agree to 1e-10
// relative (the bound; the sums differ only in the order of their terms).
#include "coupling/DistributedExchange.hpp"
#include "coupling/ParticleCellExchangeReference.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

namespace lc = ligfoam::coupling;

namespace {
const lc::CartesianGrid bedGrid({0, 0, 0}, {0.15, 0.2, 0.01}, {45, 60, 3});
constexpr double d = 1.14e-3;

struct Ranks { int rank = 0, size = 1; };
Ranks ranks() {
    Ranks r;
    MPI_Comm_rank(MPI_COMM_WORLD, &r.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &r.size);
    return r;
}

// Slab decomposition along `axis` into `parts` equal pieces of the domain.
lc::AxisAlignedBox slab(int axis, int part, int parts) {
    lc::AxisAlignedBox b{bedGrid.lower(), bedGrid.upper()};
    const double w = (bedGrid.upper()[axis] - bedGrid.lower()[axis]) / parts;
    b.lower[axis] = bedGrid.lower()[axis] + w * part;
    b.upper[axis] = part + 1 == parts ? bedGrid.upper()[axis] : bedGrid.lower()[axis] + w * (part + 1);
    return b;
}

// The same particles on every rank: random, some centred exactly on the x = 0.075 and y = 0.1 planes
// (processor boundaries for 2 ranks), near walls and corners.
lc::ParticleBatch allParticles(std::size_t n) {
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    lc::ParticleBatch b;
    b.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        b.id[i] = static_cast<std::int64_t>(i + 1);
        b.diameter[i] = d;
        for (int a = 0; a < 3; ++a) {
            const double lo = bedGrid.lower()[a] + 0.5 * d, hi = bedGrid.upper()[a] - 0.5 * d;
            b.position[3 * i + a] = lo + (hi - lo) * u(rng);
            b.velocity[3 * i + a] = u(rng) - 0.5;
        }
        if (i % 7 == 0) b.position[3 * i] = 0.075;
        if (i % 11 == 0) b.position[3 * i + 1] = 0.1;
    }
    return b;
}

// Cell of the serial mesh -> local cell of the CFD slab `box` (its cells, in grid order).
std::vector<std::int64_t> localCells(const lc::AxisAlignedBox& box) {
    std::vector<std::int64_t> map(static_cast<std::size_t>(bedGrid.cellCount()), -1);
    std::int64_t next = 0;
    for (std::int64_t c = 0; c < bedGrid.cellCount(); ++c) {
        const auto centre = bedGrid.cellCentre(c);
        bool inside = true;
        for (int a = 0; a < 3; ++a) inside = inside && centre[a] >= box.lower[a] && centre[a] < box.upper[a];
        if (inside) map[static_cast<std::size_t>(c)] = next++;
    }
    return map;
}

// The bounding box of the cells `map` gives this rank (what the exchange needs as cfdBox).
lc::AxisAlignedBox cellsBox(const std::vector<std::int64_t>& map) {
    lc::AxisAlignedBox b{bedGrid.upper(), bedGrid.lower()};
    for (std::int64_t c = 0; c < bedGrid.cellCount(); ++c) {
        if (map[static_cast<std::size_t>(c)] < 0) continue;
        const auto ijk = bedGrid.cellIndices(c);
        const auto cell = bedGrid.cellBox(ijk[0], ijk[1], ijk[2]);
        for (int a = 0; a < 3; ++a) {
            b.lower[a] = std::min(b.lower[a], cell.lower[a]);
            b.upper[a] = std::max(b.upper[a], cell.upper[a]);
        }
    }
    return b;
}

void expectRelative(double actual, double expected, double scale, const std::string& what) {
    ASSERT_NEAR(actual, expected, 1e-10 * std::max(std::abs(expected), scale)) << what;
}

// The distributed exchange of `all` (each rank keeping the particles its DEM slab owns) against
// the serial one on the whole mesh, with `settings`' drag law; a law that uses d_32 gets the
// cells' alpha_s / d_32 on both paths.
void expectDistributedMatchesSerial(const lc::ParticleBatch& all, const lc::DragSettings& settings, double reach) {
    const Ranks r = ranks();
    const char* split = std::getenv("LIGFOAM_DEM_SPLIT");  // "y": DEM slabs across the CFD slabs
    const int demAxis = split != nullptr && std::string(split) == "y" ? 1 : 0;
    const lc::AxisAlignedBox demBox = slab(demAxis, r.rank, r.size);
    const auto map = localCells(slab(0, r.rank, r.size));
    const lc::AxisAlignedBox cfdBox = cellsBox(map);
    const lc::GridMeshQuery localMesh(bedGrid, map);
    const lc::GridMeshQuery wholeMesh(bedGrid);

    lc::ParticleBatch mine;  // DEM owner: the rank whose DEM slab holds the centre
    std::vector<std::size_t> mineToAll;
    for (std::size_t i = 0; i < all.size(); ++i) {
        const double x = all.position[3 * i + demAxis];
        if (x >= demBox.lower[demAxis] && (x < demBox.upper[demAxis] || r.rank + 1 == r.size)) mineToAll.push_back(i);
    }
    mine.resize(mineToAll.size());
    for (std::size_t j = 0; j < mineToAll.size(); ++j) {
        const std::size_t i = mineToAll[j];
        mine.id[j] = all.id[i];
        mine.diameter[j] = all.diameter[i];
        for (int k = 0; k < 3; ++k) {
            mine.position[3 * j + k] = all.position[3 * i + k];
            mine.velocity[3 * j + k] = all.velocity[3 * i + k];
        }
    }

    // Serial reference on the whole mesh, with smooth fields known on every rank.
    const auto cells = static_cast<std::size_t>(bedGrid.cellCount());
    std::vector<double> u(3 * cells), gradP(3 * cells);
    for (std::size_t c = 0; c < cells; ++c) {
        const auto x = bedGrid.cellCentre(static_cast<std::int64_t>(c));
        u[3 * c] = std::sin(40 * x[1]);
        u[3 * c + 1] = 1.0 + 5 * x[0];
        u[3 * c + 2] = 0.1 * std::cos(300 * x[2]);
        gradP[3 * c] = 100 * x[1];
        gradP[3 * c + 1] = -9000 + 2e4 * x[0];
        gradP[3 * c + 2] = 0;
    }
    const auto wAll = lc::computeExchangeWeights(wholeMesh, all);
    std::vector<double> alphaAll;
    lc::accumulateSolidsFraction(wAll, all, wholeMesh, alphaAll);
    const bool sauter = settings.law->usesLocalSauterDiameter();
    std::vector<double> perDiameterAll;
    if (sauter) lc::accumulateSolidsPerDiameter(wAll, all, wholeMesh, perDiameterAll);
    lc::ParticleFluidForces forcesAll;
    lc::computeParticleFluidForces(wAll, all, alphaAll, u, gradP, settings, forcesAll, perDiameterAll);
    lc::GasMomentumExchange gasAll;
    lc::accumulateGasMomentumExchange(wAll, all, forcesAll, wholeMesh, gasAll);

    // Distributed: local cell fields are the serial ones restricted to this rank's cells.
    lc::DistributedExchange exchange(MPI_COMM_WORLD, localMesh, cfdBox, demBox, reach);
    exchange.route(mine);
    std::vector<double> alpha, perDiameter;
    lc::accumulateSolidsFraction(exchange.routedWeights(), exchange.routedParticles(), localMesh, alpha);
    if (sauter) {
        lc::accumulateSolidsPerDiameter(exchange.routedWeights(), exchange.routedParticles(), localMesh, perDiameter);
    }
    const auto nLocal = static_cast<std::size_t>(localMesh.localCellCount());
    std::vector<double> uLocal(3 * nLocal), gradPLocal(3 * nLocal);
    for (std::size_t c = 0; c < cells; ++c) {
        if (map[c] < 0) continue;
        const auto l = static_cast<std::size_t>(map[c]);
        expectRelative(alpha[l], alphaAll[c], 1e-3, "alpha_s of cell " + std::to_string(c));
        if (sauter) expectRelative(perDiameter[l], perDiameterAll[c], 1.0, "alpha_s / d_32 of cell " + std::to_string(c));
        for (int k = 0; k < 3; ++k) {
            uLocal[3 * l + k] = u[3 * c + k];
            gradPLocal[3 * l + k] = gradP[3 * c + k];
        }
    }
    lc::ParticleFluidForces forces;
    lc::GasMomentumExchange gas;
    exchange.forces(alpha, uLocal, gradPLocal, settings, forces, gas, perDiameter);
    for (std::size_t c = 0; c < cells; ++c) {
        if (map[c] < 0) continue;
        const auto l = static_cast<std::size_t>(map[c]);
        expectRelative(gas.implicitCoefficient[l], gasAll.implicitCoefficient[c], 1.0, "K of cell " + std::to_string(c));
        for (int k = 0; k < 3; ++k) {
            expectRelative(gas.explicitSource[3 * l + k], gasAll.explicitSource[3 * c + k], 1.0, "S of cell " + std::to_string(c));
        }
    }
    ASSERT_EQ(forces.dragCoefficient.size(), mine.size());
    for (std::size_t j = 0; j < mine.size(); ++j) {
        const std::size_t i = mineToAll[j];
        expectRelative(forces.dragCoefficient[j], forcesAll.dragCoefficient[i], 0.0, "beta of particle " + std::to_string(mine.id[j]));
        for (int k = 0; k < 3; ++k) {
            expectRelative(forces.fluidVelocity[3 * j + k], forcesAll.fluidVelocity[3 * i + k], 1.0, "u at particle");
            expectRelative(forces.pressureForce[3 * j + k], forcesAll.pressureForce[3 * i + k], 1e-6, "pressure force");
        }
    }

    // After the gas step the solver interpolates the new fields to the owners on their own.
    std::vector<double> gradPAll, gradPOwner;
    lc::interpolateToParticles(wAll, gradP, 3, gradPAll);
    exchange.interpolateToOwners(gradPLocal, 3, gradPOwner);
    ASSERT_EQ(gradPOwner.size(), 3 * mine.size());
    for (std::size_t j = 0; j < mine.size(); ++j) {
        for (int k = 0; k < 3; ++k) {
            expectRelative(gradPOwner[3 * j + k], gradPAll[3 * mineToAll[j] + k], 1e4, "grad p at particle");
        }
    }
}
}  // namespace

TEST(DistributedExchange, MatchesTheSerialExchangeForAnyDecomposition) {
    expectDistributedMatchesSerial(allParticles(4000), lc::DragSettings{}, 2 * d);
}

// A bidisperse bed (every third sphere 2d) with the polydisperse Beetstra law: d_32 around each
// particle comes from sums over the ranks' cells and must be the serial one.
TEST(DistributedExchange, PolydisperseDragOfABidisperseBedMatchesTheSerialExchange) {
    lc::ParticleBatch all = allParticles(3000);
    for (std::size_t i = 0; i < all.size(); i += 3) {
        all.diameter[i] = 2 * d;
        for (int a = 0; a < 3; ++a) {   // the large ones inside the walls too
            double& x = all.position[3 * i + a];
            x = std::clamp(x, bedGrid.lower()[a] + d, bedGrid.upper()[a] - d);
        }
    }
    lc::DragSettings settings;
    settings.law = std::make_shared<lc::BeetstraPolydisperseDragLaw>();
    expectDistributedMatchesSerial(all, settings, 4 * d);
}

TEST(DistributedExchange, ParticleOnAProcessorBoundaryCountsOnceInFull) {
    const Ranks r = ranks();
    const auto map = localCells(slab(0, r.rank, r.size));
    const lc::AxisAlignedBox box = cellsBox(map);
    const lc::GridMeshQuery localMesh(bedGrid, map);
    lc::ParticleBatch mine;
    if (r.rank == 0) {  // one particle straddling the boundary between ranks 0 and 1, owned by rank 0
        mine.resize(1);
        mine.id[0] = 1;
        mine.position = {22 * 0.15 / 45, 0.05, 0.005};  // centred on the processor boundary
        mine.velocity = {0, 0, 0};
        mine.diameter[0] = d;
    }
    lc::DistributedExchange exchange(MPI_COMM_WORLD, localMesh, box, slab(0, 0, 1), 2 * d);  // DEM: all on rank 0's box
    exchange.route(mine);
    std::vector<double> alpha;
    lc::accumulateSolidsFraction(exchange.routedWeights(), exchange.routedParticles(), localMesh, alpha);
    double local = 0.0, total = 0.0;
    for (double a : alpha) local += a * bedGrid.cellVolume();
    MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    const double vp = lc::sphereVolume(0.5 * d);
    EXPECT_NEAR(total, vp, 1e-12 * vp);  // exact caps: round-off
    if (r.size == 2) {
        // ranks 0 and 1 own cells i < 22 and i >= 22: the boundary plane is x = 22 W / 45
        EXPECT_NEAR(local, 0.5 * vp, 1e-12 * vp);  // centred on the boundary plane: half each
    }
}
