#pragma once
// The exchange's reference passes: each quantity of ParticleCellExchange.hpp computed on its own,
// one sphere or one sum at a time. The solver's fused passes must equal them bit for bit
// (tests/unit/ParticleCellExchangeTest.cpp, ExchangeWeightsBlocksTest.cpp); bench/exchange times
// both. Included by tests and benchmarks only.
#include "coupling/ParticleCellExchange.hpp"

namespace ligfoam::coupling {

// computeExchangeWeights one sphere at a time (GridMeshQuery::narrowSphereWeights, or the mesh's
// sphereOverlapsInDomain): the blocks' reference (tests, bench/exchange).
void computeExchangeWeightsSphereBySphere(const MeshQuery& mesh, const ParticleBatch& particles, ExchangeWeights& out);

// alpha_s per local cell (resized to the local cell count).
void accumulateSolidsFraction(const ExchangeWeights& w, const ParticleBatch& particles, const MeshQuery& mesh,
                              std::vector<double>& solidsFraction);

// Solids-volume-weighted mean particle velocity per local cell (0 where a cell holds no solids).
void accumulateParticleVelocity(const ExchangeWeights& w, const ParticleBatch& particles, const MeshQuery& mesh,
                                std::vector<double>& particleVelocity);

// Drag coefficients, fluid velocities and pressure-gradient forces of this rank's particles from
// the cell fields (alpha_s, gas velocity, pressure gradient [Pa/m]).
void computeParticleFluidForces(const ExchangeWeights& w, const ParticleBatch& particles,
                                const std::vector<double>& cellSolidsFraction,
                                const std::vector<double>& cellGasVelocity,
                                const std::vector<double>& cellPressureGradient, const DragSettings& settings,
                                ParticleFluidForces& out, const std::vector<double>& cellSolidsPerDiameter = {});

// computeParticleFluidForces and accumulateGasMomentumExchange in one pass over the weights, each
// result bit for bit as the separate functions give it.
void computeParticleFluidForcesAndGasMomentum(const ExchangeWeights& w, const ParticleBatch& particles,
                                              const std::vector<double>& cellSolidsFraction,
                                              const std::vector<double>& cellGasVelocity,
                                              const std::vector<double>& cellPressureGradient,
                                              const DragSettings& settings, const MeshQuery& mesh,
                                              ParticleFluidForces& forces, GasMomentumExchange& gas,
                                              const std::vector<double>& cellSolidsPerDiameter = {});

}  // namespace ligfoam::coupling
