#pragma once
// The particle <-> cell exchange across MPI ranks whose DEM and CFD subdomains need not coincide.
// Neighbourhood point-to-point exchange only: a rank talks to the ranks whose CFD
// subdomain its DEM subdomain (plus a particle diameter and the neighbour skin) can touch, and
// sends a particle only to the ranks whose CFD box its sphere's bounding box intersects. Memory
// and traffic per rank grow with local particles plus halo, never with the total count.
//
// One coupling step, three messages (all MPI_Neighbor_alltoallv):
//   route():  DEM owner -> CFD ranks: id, x, v, d of each particle (to every rank it overlaps)
//   CFD ranks: weights over their own cells -> alpha_s, particle velocity (partial sums add up)
//   forces(): CFD -> owner: partial interpolations of alpha_s, u, grad p (7 doubles a copy);
//             owner: sums them, computes beta, u(x_i), -V_p grad p for its particles;
//             owner -> CFD ranks: beta (1 double a copy); CFD ranks accumulate K_c and S_c.
// Weights are normalised by V(sphere ∩ global domain), computable locally, so a particle split
// over ranks is counted exactly once in full.
#include <mpi.h>

#include <utility>
#include <vector>

#include "coupling/MeshQuery.hpp"
#include "coupling/ParticleCellExchange.hpp"
#include "coupling/ParticleExchange.hpp"

namespace ligfoam::coupling {

class DistributedExchange final : public ParticleExchange {
public:
    // Collective. `cfdBox`: the bounding box of this rank's CFD cells; `demBox`: this rank's DEM
    // subdomain; `reach`: how far a local particle's surface may lie outside demBox (largest
    // diameter + neighbour skin) [m].
    DistributedExchange(MPI_Comm comm, const MeshQuery& localMesh, const AxisAlignedBox& cfdBox,
                        const AxisAlignedBox& demBox, double reach);
    ~DistributedExchange() override;
    DistributedExchange(const DistributedExchange&) = delete;
    DistributedExchange& operator=(const DistributedExchange&) = delete;

    // Collective. Routes this rank's DEM particles to the CFD ranks they overlap. Throws
    // std::runtime_error if a particle reaches a CFD rank outside the neighbourhood. `demParticles`
    // must stay alive and unchanged until forces() returns.
    void route(const ParticleBatch& demParticles) override;

    // CFD side, after route(): particles overlapping this rank's cells and their weights.
    const ParticleBatch& routedParticles() const override { return routed_; }
    const ExchangeWeights& routedWeights() const override { return weights_; }

    // Collective, after route(). `ownerForces` receives the forces on this rank's DEM particles
    // (order of route()'s batch); `gas` the K_c, S_c of this rank's CFD cells. A law that uses
    // d_32 needs the cells' alpha_s / d_32 (accumulateSolidsPerDiameter of routed particles).
    void forces(const std::vector<double>& cellSolidsFraction, const std::vector<double>& cellGasVelocity,
                const std::vector<double>& cellPressureGradient, const DragSettings& settings,
                ParticleFluidForces& ownerForces, GasMomentumExchange& gas,
                const std::vector<double>& cellSolidsPerDiameter = {}) override;

    // Collective, after route(): q(x_i) = Σ_c w_ic q_c of this rank's DEM particles (order of
    // route()'s batch) for a field with `components` values per local CFD cell. Each CFD rank
    // interpolates over its own cells; the owner sums the shares (one backward message). The
    // solver calls it after the gas step, for the new gas velocity and pressure gradient.
    void interpolateToOwners(const std::vector<double>& cellField, int components,
                             std::vector<double>& ownerField) override;

    // Traffic of the last step on this rank, and neighbour counts, for the docs.
    const ExchangeTraffic& traffic() const override { return traffic_; }
    int cfdNeighbours() const { return static_cast<int>(cfdRanks_.size()); }

private:
    void neighbourExchange(const std::vector<double>& send, int perItem, std::vector<double>& recv,
                           const std::vector<int>& sendItems, const std::vector<int>& recvItems,
                           const std::vector<int>& destinations, MPI_Comm graph);
    void forward(const std::vector<double>& send, int perItem, std::vector<double>& recv);   // owner -> CFD
    void backward(const std::vector<double>& send, int perItem, std::vector<double>& recv);  // CFD -> owner

    MPI_Comm comm_;
    MPI_Comm toCfd_ = MPI_COMM_NULL;    // edges DEM owner -> CFD rank
    MPI_Comm toOwner_ = MPI_COMM_NULL;  // edges CFD rank -> DEM owner
    const MeshQuery& mesh_;
    std::vector<int> cfdRanks_;               // my destinations (toCfd_ order)
    std::vector<AxisAlignedBox> cfdBoxes_;    // their CFD boxes
    std::vector<int> ownerRanks_;             // my sources (toOwner_ destinations, same order)
    // routing of the last step
    std::vector<int> sendCounts_, recvCounts_;          // copies per neighbour (toCfd_ order)
    std::vector<std::size_t> sendIndex_;                // local particle of each copy sent, grouped by neighbour
    // buffers kept from step to step (no allocation and first-touch faults per step)
    std::vector<std::pair<int, std::size_t>> copyScratch_;
    std::vector<double> recordScratch_, receivedScratch_;
    AxisAlignedBox demReach_{};
    double reach_ = 0.0;
    const ParticleBatch* owner_ = nullptr;
    ParticleBatch routed_;
    ExchangeWeights weights_;
    std::size_t ownerParticles_ = 0;
    ExchangeTraffic traffic_;
    int rank_ = 0;
};

}  // namespace ligfoam::coupling
