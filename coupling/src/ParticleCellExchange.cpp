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
    w.first.clear();
    w.cell.clear();
    w.weight.clear();
    w.first.reserve(n + 1);
    // a sphere narrower than a cell overlaps at most 8; 3 per particle is the bed's typical 2.2
    // with room (the vectors grow if needed)
    w.cell.reserve(3 * n);
    w.weight.reserve(3 * n);
    const AxisAlignedBox domain = mesh.domain();
    std::vector<CellOverlap> overlaps;
    overlaps.reserve(8);
    w.first.push_back(0);
    for (std::size_t i = 0; i < n; ++i) {
        const Point3 c{particles.position[3 * i], particles.position[3 * i + 1], particles.position[3 * i + 2]};
        const double r = 0.5 * particles.diameter[i];
        const double inside = sphereBoxVolume(c, r, domain);
        if (!(inside > 0.0)) {
            throw std::invalid_argument("particle " + std::to_string(particles.id[i]) +
                                        " lies outside the fluid domain");
        }
        overlaps.clear();
        mesh.sphereOverlaps(c, r, overlaps);
        for (const CellOverlap& o : overlaps) {
            w.cell.push_back(o.cell);
            w.weight.push_back(o.volume / inside);
        }
        w.first.push_back(w.cell.size());
    }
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
// beta_i and -V_p grad p(x_i) of particle i from alpha_s, u and grad p at x_i (the one definition
// both force paths use).
inline void particleForces(const ParticleBatch& particles, std::size_t i, double phi, const double* u,
                           const double* gradP, const DragSettings& settings, ParticleFluidForces& out) {
    const double* v = &particles.velocity[3 * i];
    const double slip = std::sqrt((u[0] - v[0]) * (u[0] - v[0]) + (u[1] - v[1]) * (u[1] - v[1]) +
                                  (u[2] - v[2]) * (u[2] - v[2]));
    const double solids = std::clamp(phi, 0.0, settings.maxSolidsFraction);
    out.dragCoefficient[i] = beetstraParticleDragCoefficient(solids, slip, particles.diameter[i], settings.gas);
    const double volume = sphereVolume(0.5 * particles.diameter[i]);
    for (int k = 0; k < 3; ++k) out.pressureForce[3 * i + k] = -volume * gradP[k];
}
}  // namespace

void computeParticleFluidForces(const ExchangeWeights& w, const ParticleBatch& particles,
                                const std::vector<double>& cellSolidsFraction,
                                const std::vector<double>& cellGasVelocity,
                                const std::vector<double>& cellPressureGradient, const DragSettings& settings,
                                ParticleFluidForces& out) {
    const std::size_t cells = cellSolidsFraction.size();
    checkSize(cellGasVelocity, 3 * cells, "gas velocity");
    checkSize(cellPressureGradient, 3 * cells, "pressure gradient");
    const std::size_t n = particles.size();
    if (w.particleCount() != n) {
        throw std::invalid_argument("exchange weights of " + std::to_string(w.particleCount()) +
                                    " particles for " + std::to_string(n) + " particles");
    }
    // One pass: alpha_s, u and grad p at each particle (the sums of interpolateToParticles, in
    // the same order), then its forces; no per-particle field is allocated but the outputs.
    out.fluidVelocity.resize(3 * n);
    out.dragCoefficient.resize(n);
    out.pressureForce.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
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
        particleForces(particles, i, phi, u, gradP, settings, out);
    }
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
    for (std::size_t i = 0; i < n; ++i) {
        particleForces(particles, i, phi[i], &out.fluidVelocity[3 * i], &gradP[3 * i], settings, out);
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
