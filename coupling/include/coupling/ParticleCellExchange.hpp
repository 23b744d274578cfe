#pragma once
// The particle <-> cell exchange of unresolved CFD-DEM (docs/physics.md §2), with one set of weights
// for everything, so the exchange conserves volume and momentum to round-off:
//
//   w_ic = V(sphere_i ∩ cell_c) / V(sphere_i ∩ domain)           Σ_c w_ic = 1 (over all ranks)
//   alpha_s,c = Σ_i w_ic V_p,i / V_c                             Σ_c alpha_s,c V_c = Σ_i V_p,i
//   q(x_i)    = Σ_c w_ic q_c        (gas velocity, solids fraction, pressure gradient at a particle)
//   F_d,i     = beta_i (u(x_i) - v_i),  beta_i from the drag law at alpha_s(x_i) and |u(x_i) - v_i|
//   K_c = Σ_i w_ic beta_i / V_c,  S_c = Σ_i w_ic beta_i v_i / V_c
//   gas momentum source per volume  -(K_c u_c - S_c),  and Σ_c (K_c u_c - S_c) V_c = Σ_i F_d,i.
//
// All arrays are structure-of-arrays in SI units; vectors are x y z per entry. The solver's calls
// are here; the separate passes they are checked against, bit for bit, are in
// ParticleCellExchangeReference.hpp (tests and benchmarks only).
#include <cstdint>
#include <memory>
#include <vector>

#include "coupling/BeetstraDrag.hpp"
#include "coupling/DragLaw.hpp"
#include "coupling/MeshQuery.hpp"
#include "coupling/ParticleBatch.hpp"

namespace ligfoam::coupling {

// Particle i's cells and weights are entries [first[i], first[i+1]) of cell/weight.
struct ExchangeWeights {
    std::vector<std::size_t> first;
    std::vector<std::int64_t> cell;
    std::vector<double> weight;
    std::size_t particleCount() const { return first.empty() ? 0 : first.size() - 1; }
};

ExchangeWeights computeExchangeWeights(const MeshQuery& mesh, const ParticleBatch& particles);
// The same into `out`, reusing its storage: a caller that keeps its weights from one CFD step to
// the next saves the allocation and the first-touch page faults of ~4 MB per 70,000 particles.
// On a GridMeshQuery, the spheres a block at a time (their narrow-sphere work vectorised across
// them, the wedges and corners by the lane kernels of UnitBallBatch.hpp): the weights of the
// sphere-by-sphere reference bit for bit, in every instruction-set variant.
void computeExchangeWeights(const MeshQuery& mesh, const ParticleBatch& particles, ExchangeWeights& out);

// alpha_s per local cell (Σ_i w_ic V_p,i / V_c), and the solids-volume-weighted mean particle
// velocity per local cell (0 where a cell holds no solids), both resized to the local cell count:
// one pass over the weights, each bit for bit as its separate reference pass gives it.
void accumulateSolidsFractionAndVelocity(const ExchangeWeights& w, const ParticleBatch& particles,
                                         const MeshQuery& mesh, std::vector<double>& solidsFraction,
                                         std::vector<double>& particleVelocity);

// alpha_s / d_32 per local cell, Σ_i w_ic V_p,i / d_i / V_c [1/m] (resized to the local cell
// count): with alpha_s it gives the Sauter mean diameter of a cell's solids, and interpolated
// like alpha_s, that around a particle, which a size-corrected drag law reads (DragLaw.hpp).
void accumulateSolidsPerDiameter(const ExchangeWeights& w, const ParticleBatch& particles, const MeshQuery& mesh,
                                 std::vector<double>& solidsPerDiameter);

// q(x_i) = Σ_c w_ic q_c for a cell field with `components` values per cell.
void interpolateToParticles(const ExchangeWeights& w, const std::vector<double>& cellField, int components,
                            std::vector<double>& particleField);

struct DragSettings {
    GasProperties gas{1.2, 1.8e-5};
    std::shared_ptr<const DragLaw> law = std::make_shared<BeetstraDragLaw>();   // the paper's
    // The drag law sees alpha_s clipped to this (a cell can momentarily be over-packed by the
    // spread of overlapping spheres; Beetstra diverges as alpha_s -> 1).
    double maxSolidsFraction = 0.7;
};

struct ParticleFluidForces {
    std::vector<double> dragCoefficient;  // beta_i [kg/s]
    std::vector<double> fluidVelocity;    // u(x_i) [m/s], 3 per particle
    std::vector<double> pressureForce;    // -V_p grad p(x_i) [N], 3 per particle
};

// Drag coefficients, fluid velocities and pressure-gradient forces from fields already
// interpolated to the particles (alpha_s, gas velocity, pressure gradient at x_i). The
// distributed exchange calls it on the particle's owner once the partial interpolations of all
// ranks are summed. A law that uses d_32 (usesLocalSauterDiameter) needs alpha_s / d_32 at every
// particle too, interpolated as alpha_s is; d_32 is their ratio, as in the serial pass.
void particleFluidForcesFromInterpolated(const ParticleBatch& particles, const std::vector<double>& solidsFraction,
                                         std::vector<double> fluidVelocity, const std::vector<double>& pressureGradient,
                                         const DragSettings& settings, ParticleFluidForces& out,
                                         const std::vector<double>& solidsPerDiameter = {});

struct GasMomentumExchange {
    std::vector<double> implicitCoefficient;  // K_c [kg/(m^3 s)]
    std::vector<double> explicitSource;       // S_c [N/m^3], 3 per cell
};

// K_c and S_c of the particles' drag coefficients (the distributed exchange, on the CFD ranks).
void accumulateGasMomentumExchange(const ExchangeWeights& w, const ParticleBatch& particles,
                                   const ParticleFluidForces& forces, const MeshQuery& mesh,
                                   GasMomentumExchange& out);

// beta_i and u(x_i) of this rank's particles and the gas's K_c and S_c, in one pass over the
// weights (forces.pressureForce is left as it was; each bit for bit as the reference passes give
// it): the serial solver before its gas step, which sets the particles' pressure force from the
// new gas fields after it. A law that uses d_32 needs the cells' alpha_s / d_32
// (accumulateSolidsPerDiameter) in cellSolidsPerDiameter; the others do not read it.
void computeDragAndGasMomentum(const ExchangeWeights& w, const ParticleBatch& particles,
                               const std::vector<double>& cellSolidsFraction,
                               const std::vector<double>& cellGasVelocity, const DragSettings& settings,
                               const MeshQuery& mesh, ParticleFluidForces& forces, GasMomentumExchange& gas,
                               const std::vector<double>& cellSolidsPerDiameter = {});

}  // namespace ligfoam::coupling
