#pragma once
// One rank's particle <-> cell exchange behind one interface: LocalExchange when the rank holds
// every particle and every cell (serial runs), DistributedExchange across MPI ranks. A coupling
// step is route(), then forces(), then, after the gas step, interpolateToOwners().
#include <vector>

#include "coupling/MeshQuery.hpp"
#include "coupling/ParticleCellExchange.hpp"

namespace ligfoam::coupling {

// What one rank sent in one coupling step (route() to route()): particle copies routed to CFD
// ranks, and doubles in all messages; "off-rank" leaves out the copies a rank sends itself.
struct ExchangeTraffic {
    long long copiesSent = 0, offRankCopiesSent = 0;
    long long doublesSent = 0, offRankDoublesSent = 0;

    ExchangeTraffic& operator+=(const ExchangeTraffic& o) {
        copiesSent += o.copiesSent;
        offRankCopiesSent += o.offRankCopiesSent;
        doublesSent += o.doublesSent;
        offRankDoublesSent += o.offRankDoublesSent;
        return *this;
    }
};

class ParticleExchange {
public:
    virtual ~ParticleExchange() = default;

    // Collective. Takes this step's particles of this rank's DEM subdomain (the owners) to the
    // cells they overlap. `owners` must stay alive and unchanged until forces() returns.
    virtual void route(const ParticleBatch& owners) = 0;

    // CFD side, after route(): the particles overlapping this rank's cells and their weights.
    virtual const ParticleBatch& routedParticles() const = 0;
    virtual const ExchangeWeights& routedWeights() const = 0;

    // Collective, after route(). `ownerForces`: beta_i and u(x_i) of the owners (and, where the
    // exchange interpolates it anyway, -V_p grad p); `gas`: K_c and S_c of this rank's cells.
    // Cell fields are per cell of this rank, vectors 3 values a cell.
    virtual void forces(const std::vector<double>& cellSolidsFraction, const std::vector<double>& cellGasVelocity,
                        const std::vector<double>& cellPressureGradient, const DragSettings& settings,
                        ParticleFluidForces& ownerForces, GasMomentumExchange& gas,
                        const std::vector<double>& cellSolidsPerDiameter = {}) = 0;

    // Collective, after route(): a cell field (`components` values a cell) interpolated to the
    // owners with their weights.
    virtual void interpolateToOwners(const std::vector<double>& cellField, int components,
                                     std::vector<double>& ownerField) = 0;

    // This step's traffic between ranks (none for LocalExchange).
    virtual const ExchangeTraffic& traffic() const = 0;
};

// Every particle and every cell on this rank: the weights are computed where the particles are,
// and nothing is sent.
class LocalExchange final : public ParticleExchange {
public:
    explicit LocalExchange(const MeshQuery& mesh) : mesh_(mesh) {}

    void route(const ParticleBatch& owners) override;
    const ParticleBatch& routedParticles() const override;
    const ExchangeWeights& routedWeights() const override { return weights_; }
    // beta, u(x_i), K_c and S_c by computeDragAndGasMomentum; the pressure force is left to the
    // caller (cellPressureGradient is not read).
    void forces(const std::vector<double>& cellSolidsFraction, const std::vector<double>& cellGasVelocity,
                const std::vector<double>& cellPressureGradient, const DragSettings& settings,
                ParticleFluidForces& ownerForces, GasMomentumExchange& gas,
                const std::vector<double>& cellSolidsPerDiameter = {}) override;
    void interpolateToOwners(const std::vector<double>& cellField, int components,
                             std::vector<double>& ownerField) override;
    const ExchangeTraffic& traffic() const override { return none_; }

private:
    const MeshQuery& mesh_;
    const ParticleBatch* owners_ = nullptr;
    ExchangeWeights weights_;
    const ExchangeTraffic none_{};
};

}  // namespace ligfoam::coupling
