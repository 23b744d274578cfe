#include <stdexcept>

#include "coupling/ParticleExchange.hpp"

namespace ligfoam::coupling {

void LocalExchange::route(const ParticleBatch& owners) {
    owners_ = &owners;
    computeExchangeWeights(mesh_, owners, weights_);
}

const ParticleBatch& LocalExchange::routedParticles() const {
    if (owners_ == nullptr) throw std::logic_error("LocalExchange::routedParticles before route()");
    return *owners_;
}

void LocalExchange::forces(const std::vector<double>& cellSolidsFraction, const std::vector<double>& cellGasVelocity,
                           const std::vector<double>& /*cellPressureGradient*/, const DragSettings& settings,
                           ParticleFluidForces& ownerForces, GasMomentumExchange& gas,
                           const std::vector<double>& cellSolidsPerDiameter) {
    computeDragAndGasMomentum(weights_, routedParticles(), cellSolidsFraction, cellGasVelocity, settings, mesh_,
                              ownerForces, gas, cellSolidsPerDiameter);
}

void LocalExchange::interpolateToOwners(const std::vector<double>& cellField, int components,
                                        std::vector<double>& ownerField) {
    interpolateToParticles(weights_, cellField, components, ownerField);
}

}  // namespace ligfoam::coupling
