#include "coupling/ParticleCellExchange.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ligfoam::coupling {

namespace {
void checkSize(const std::vector<double>& v, std::size_t expected, const char* what) {
    if (v.size() != expected) {
        throw std::invalid_argument(std::string(what) + ": " + std::to_string(v.size()) + " values, expected " +
                                    std::to_string(expected));
    }
}
}  // namespace

ExchangeWeights computeExchangeWeights(const MeshQuery& mesh, const ParticleBatch& particles) {
    ExchangeWeights w;
    computeExchangeWeights(mesh, particles, w);
    return w;
}

void computeExchangeWeights(const MeshQuery& mesh, const ParticleBatch& particles, ExchangeWeights& w) {
    const std::size_t n = particles.size();
    w.first.resize(n + 1);
    // The entries are written from 0 over whatever cell/weight hold (the previous step's storage:
    // no zero fill), grown when the next sphere's slots would not fit, and cut to size at the end.
    // Growth: 3 per particle is the bed's typical 2.2 with room, plus a sphere's 8 slots.
    constexpr std::size_t slots = GridMeshQuery::narrowMaxOverlaps;
    std::size_t e = 0;
    auto room = [&](std::size_t needed) {
        if (e + needed > w.cell.size()) {
            const std::size_t size = std::max(e + needed, std::max(3 * n + slots, 2 * w.cell.size()));
            w.cell.resize(size);
            w.weight.resize(size);
        }
    };
    auto outside = [&](std::size_t i) {
        return std::invalid_argument("particle " + std::to_string(particles.id[i]) + " lies outside the fluid domain");
    };
    // the solver's mesh: a narrow sphere (the usual case) straight into the weights, the count of
    // its 8 slots kept (no loop over a count that varies at random)
    const auto* grid = dynamic_cast<const GridMeshQuery*>(&mesh);
    std::vector<CellOverlap> overlaps;
    w.first[0] = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Point3 c{particles.position[3 * i], particles.position[3 * i + 1], particles.position[3 * i + 2]};
        const double r = 0.5 * particles.diameter[i];
        room(slots);
        double inside = 0.0;
        const int count = grid != nullptr ? grid->narrowSphereWeights(c, r, &w.cell[e], &w.weight[e], inside) : -1;
        if (count >= 0) {
            if (!(inside > 0.0)) throw outside(i);
            e += static_cast<std::size_t>(count);
        } else {
            overlaps.clear();
            inside = mesh.sphereOverlapsInDomain(c, r, overlaps);
            if (!(inside > 0.0)) throw outside(i);
            room(overlaps.size());
            for (const CellOverlap& o : overlaps) {
                w.cell[e] = o.cell;
                w.weight[e] = o.volume / inside;
                ++e;
            }
        }
        w.first[i + 1] = e;
    }
    w.cell.resize(e);
    w.weight.resize(e);
}

void accumulateSolidsFraction(const ExchangeWeights& w, const ParticleBatch& particles, const MeshQuery& mesh,
                              std::vector<double>& solidsFraction) {
    const auto cells = static_cast<std::size_t>(mesh.localCellCount());
    solidsFraction.assign(cells, 0.0);
    for (std::size_t i = 0; i < w.particleCount(); ++i) {
        const double volume = sphereVolume(0.5 * particles.diameter[i]);
        for (std::size_t e = w.first[i]; e < w.first[i + 1]; ++e) {
            solidsFraction[static_cast<std::size_t>(w.cell[e])] += w.weight[e] * volume;
        }
    }
    for (std::size_t c = 0; c < cells; ++c) {
        solidsFraction[c] /= mesh.cellVolume(static_cast<std::int64_t>(c));
    }
}

void accumulateParticleVelocity(const ExchangeWeights& w, const ParticleBatch& particles, const MeshQuery& mesh,
                                std::vector<double>& particleVelocity) {
    const auto cells = static_cast<std::size_t>(mesh.localCellCount());
    std::vector<double> solidsVolume(cells, 0.0);
    particleVelocity.assign(3 * cells, 0.0);
    for (std::size_t i = 0; i < w.particleCount(); ++i) {
        const double volume = sphereVolume(0.5 * particles.diameter[i]);
        for (std::size_t e = w.first[i]; e < w.first[i + 1]; ++e) {
            const auto c = static_cast<std::size_t>(w.cell[e]);
            const double share = w.weight[e] * volume;
            solidsVolume[c] += share;
            for (int k = 0; k < 3; ++k) particleVelocity[3 * c + k] += share * particles.velocity[3 * i + k];
        }
    }
    for (std::size_t c = 0; c < cells; ++c) {
        if (solidsVolume[c] > 0.0) {
            for (int k = 0; k < 3; ++k) particleVelocity[3 * c + k] /= solidsVolume[c];
        }
    }
}

void accumulateSolidsFractionAndVelocity(const ExchangeWeights& w, const ParticleBatch& particles,
                                         const MeshQuery& mesh, std::vector<double>& solidsFraction,
                                         std::vector<double>& particleVelocity) {
    // solidsFraction holds the solids volume Σ w V_p until the end: the sum both separate
    // functions form, in their order, so both results are theirs bit for bit.
    const auto cells = static_cast<std::size_t>(mesh.localCellCount());
    solidsFraction.assign(cells, 0.0);
    particleVelocity.assign(3 * cells, 0.0);
    for (std::size_t i = 0; i < w.particleCount(); ++i) {
        const double volume = sphereVolume(0.5 * particles.diameter[i]);
        const double* v = &particles.velocity[3 * i];
        for (std::size_t e = w.first[i]; e < w.first[i + 1]; ++e) {
            const auto c = static_cast<std::size_t>(w.cell[e]);
            const double share = w.weight[e] * volume;
            solidsFraction[c] += share;
            for (int k = 0; k < 3; ++k) particleVelocity[3 * c + k] += share * v[k];
        }
    }
    for (std::size_t c = 0; c < cells; ++c) {
        const double solidsVolume = solidsFraction[c];
        if (solidsVolume > 0.0) {
            for (int k = 0; k < 3; ++k) particleVelocity[3 * c + k] /= solidsVolume;
        }
        solidsFraction[c] = solidsVolume / mesh.cellVolume(static_cast<std::int64_t>(c));
    }
}

void interpolateToParticles(const ExchangeWeights& w, const std::vector<double>& cellField, int components,
                            std::vector<double>& particleField) {
    const auto m = static_cast<std::size_t>(components);
    const std::size_t n = w.particleCount();
    particleField.resize(m * n);   // every entry is written below: no zero fill needed
    for (std::size_t i = 0; i < n; ++i) {
        double* q = &particleField[m * i];
        for (std::size_t k = 0; k < m; ++k) q[k] = 0.0;
        for (std::size_t e = w.first[i]; e < w.first[i + 1]; ++e) {
            const auto c = static_cast<std::size_t>(w.cell[e]);
            for (std::size_t k = 0; k < m; ++k) q[k] += w.weight[e] * cellField[m * c + k];
        }
    }
}

namespace {
// Particles per block of the force passes: the drag of a block is one call of the vectorised
// beetstraParticleDragCoefficients; its inputs stay in L1 (3 x 256 doubles).
constexpr std::size_t forceBlock = 256;

// The inputs of particle i's drag from alpha_s, u and grad p at x_i, and its -V_p grad p(x_i)
// (the one definition both force paths use; beta follows for the block).
inline void particleDragInputs(const ParticleBatch& particles, std::size_t i, double phi, const double* u,
                               const double* gradP, const DragSettings& settings, double& solids, double& slip,
                               ParticleFluidForces& out) {
    const double* v = &particles.velocity[3 * i];
    slip = std::sqrt((u[0] - v[0]) * (u[0] - v[0]) + (u[1] - v[1]) * (u[1] - v[1]) + (u[2] - v[2]) * (u[2] - v[2]));
    solids = std::clamp(phi, 0.0, settings.maxSolidsFraction);
    const double volume = sphereVolume(0.5 * particles.diameter[i]);
    for (int k = 0; k < 3; ++k) out.pressureForce[3 * i + k] = -volume * gradP[k];
}
}  // namespace

namespace {
// The fused force pass; with `gas`, K_c and S_c are accumulated in the same pass, right after
// beta_i (the sums of accumulateGasMomentumExchange, in its order: bit for bit).
void forcePass(const ExchangeWeights& w, const ParticleBatch& particles, const std::vector<double>& cellSolidsFraction,
               const std::vector<double>& cellGasVelocity, const std::vector<double>& cellPressureGradient,
               const DragSettings& settings, ParticleFluidForces& out, const MeshQuery* mesh,
               GasMomentumExchange* gas) {
    const std::size_t cells = cellSolidsFraction.size();
    checkSize(cellGasVelocity, 3 * cells, "gas velocity");
    checkSize(cellPressureGradient, 3 * cells, "pressure gradient");
    const std::size_t n = particles.size();
    if (w.particleCount() != n) {
        throw std::invalid_argument("exchange weights of " + std::to_string(w.particleCount()) +
                                    " particles for " + std::to_string(n) + " particles");
    }
    if (gas != nullptr) {
        const auto localCells = static_cast<std::size_t>(mesh->localCellCount());
        gas->implicitCoefficient.assign(localCells, 0.0);
        gas->explicitSource.assign(3 * localCells, 0.0);
    }
    // One pass over blocks of particles: alpha_s, u and grad p at each particle (the sums of
    // interpolateToParticles, in the same order) and its pressure force, then the block's beta in
    // one vectorised call, then (with `gas`) K_c and S_c; no per-particle field is allocated but
    // the outputs.
    out.fluidVelocity.resize(3 * n);
    out.dragCoefficient.resize(n);
    out.pressureForce.resize(3 * n);
    double solids[forceBlock], slip[forceBlock];
    for (std::size_t begin = 0; begin < n; begin += forceBlock) {
        const std::size_t end = std::min(n, begin + forceBlock);
        for (std::size_t i = begin; i < end; ++i) {
            double phi = 0.0;
            double* u = &out.fluidVelocity[3 * i];
            double gradP[3] = {0.0, 0.0, 0.0};
            u[0] = u[1] = u[2] = 0.0;
            for (std::size_t e = w.first[i]; e < w.first[i + 1]; ++e) {
                const auto c = static_cast<std::size_t>(w.cell[e]);
                const double we = w.weight[e];
                phi += we * cellSolidsFraction[c];
                for (int k = 0; k < 3; ++k) {
                    u[k] += we * cellGasVelocity[3 * c + k];
                    gradP[k] += we * cellPressureGradient[3 * c + k];
                }
            }
            particleDragInputs(particles, i, phi, u, gradP, settings, solids[i - begin], slip[i - begin], out);
        }
        beetstraParticleDragCoefficients(solids, slip, &particles.diameter[begin], settings.gas,
                                         &out.dragCoefficient[begin], end - begin);
        if (gas == nullptr) continue;
        for (std::size_t i = begin; i < end; ++i) {
            const double beta = out.dragCoefficient[i];
            for (std::size_t e = w.first[i]; e < w.first[i + 1]; ++e) {
                const auto c = static_cast<std::size_t>(w.cell[e]);
                gas->implicitCoefficient[c] += w.weight[e] * beta;
                for (int k = 0; k < 3; ++k) {
                    gas->explicitSource[3 * c + k] += w.weight[e] * beta * particles.velocity[3 * i + k];
                }
            }
        }
    }
}

void divideByCellVolumes(const MeshQuery& mesh, GasMomentumExchange& out) {
    for (std::size_t c = 0; c < out.implicitCoefficient.size(); ++c) {
        const double v = mesh.cellVolume(static_cast<std::int64_t>(c));
        out.implicitCoefficient[c] /= v;
        for (int k = 0; k < 3; ++k) out.explicitSource[3 * c + k] /= v;
    }
}
}  // namespace

void computeParticleFluidForces(const ExchangeWeights& w, const ParticleBatch& particles,
                                const std::vector<double>& cellSolidsFraction,
                                const std::vector<double>& cellGasVelocity,
                                const std::vector<double>& cellPressureGradient, const DragSettings& settings,
                                ParticleFluidForces& out) {
    forcePass(w, particles, cellSolidsFraction, cellGasVelocity, cellPressureGradient, settings, out, nullptr, nullptr);
}

void computeParticleFluidForcesAndGasMomentum(const ExchangeWeights& w, const ParticleBatch& particles,
                                              const std::vector<double>& cellSolidsFraction,
                                              const std::vector<double>& cellGasVelocity,
                                              const std::vector<double>& cellPressureGradient,
                                              const DragSettings& settings, const MeshQuery& mesh,
                                              ParticleFluidForces& forces, GasMomentumExchange& gas) {
    forcePass(w, particles, cellSolidsFraction, cellGasVelocity, cellPressureGradient, settings, forces, &mesh, &gas);
    divideByCellVolumes(mesh, gas);
}

void particleFluidForcesFromInterpolated(const ParticleBatch& particles, const std::vector<double>& phi,
                                         std::vector<double> fluidVelocity, const std::vector<double>& gradP,
                                         const DragSettings& settings, ParticleFluidForces& out) {
    const std::size_t n = particles.size();
    checkSize(phi, n, "solids fraction at particles");
    checkSize(fluidVelocity, 3 * n, "gas velocity at particles");
    checkSize(gradP, 3 * n, "pressure gradient at particles");
    out.fluidVelocity = std::move(fluidVelocity);
    out.dragCoefficient.resize(n);
    out.pressureForce.resize(3 * n);
    double solids[forceBlock], slip[forceBlock];
    for (std::size_t begin = 0; begin < n; begin += forceBlock) {
        const std::size_t end = std::min(n, begin + forceBlock);
        for (std::size_t i = begin; i < end; ++i) {
            particleDragInputs(particles, i, phi[i], &out.fluidVelocity[3 * i], &gradP[3 * i], settings,
                               solids[i - begin], slip[i - begin], out);
        }
        beetstraParticleDragCoefficients(solids, slip, &particles.diameter[begin], settings.gas,
                                         &out.dragCoefficient[begin], end - begin);
    }
}

void accumulateGasMomentumExchange(const ExchangeWeights& w, const ParticleBatch& particles,
                                   const ParticleFluidForces& forces, const MeshQuery& mesh,
                                   GasMomentumExchange& out) {
    const auto cells = static_cast<std::size_t>(mesh.localCellCount());
    out.implicitCoefficient.assign(cells, 0.0);
    out.explicitSource.assign(3 * cells, 0.0);
    for (std::size_t i = 0; i < w.particleCount(); ++i) {
        const double beta = forces.dragCoefficient[i];
        for (std::size_t e = w.first[i]; e < w.first[i + 1]; ++e) {
            const auto c = static_cast<std::size_t>(w.cell[e]);
            out.implicitCoefficient[c] += w.weight[e] * beta;
            for (int k = 0; k < 3; ++k) out.explicitSource[3 * c + k] += w.weight[e] * beta * particles.velocity[3 * i + k];
        }
    }
    for (std::size_t c = 0; c < cells; ++c) {
        const double v = mesh.cellVolume(static_cast<std::int64_t>(c));
        out.implicitCoefficient[c] /= v;
        for (int k = 0; k < 3; ++k) out.explicitSource[3 * c + k] /= v;
    }
}

}  // namespace ligfoam::coupling
