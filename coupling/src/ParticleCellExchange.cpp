#include "coupling/ParticleCellExchange.hpp"
#include "coupling/ParticleCellExchangeReference.hpp"

#include "NarrowSphereBlock.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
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

namespace {

// The entries of computeExchangeWeights are written from 0 over whatever cell/weight hold (the
// previous step's storage: no zero fill), grown when the next sphere's slots would not fit, and
// cut to size at the end. Growth: 3 per particle is the bed's typical 2.2 with room, plus a
// sphere's 8 slots.
class WeightsWriter {
public:
    WeightsWriter(const MeshQuery& mesh, const ParticleBatch& particles, ExchangeWeights& w)
        : mesh_(mesh), particles_(particles), w_(w) {
        w_.first.resize(particles.size() + 1);
        w_.first[0] = 0;
    }
    static constexpr std::size_t slots = GridMeshQuery::narrowMaxOverlaps;
    // at least `needed` entries from end() on
    void room(std::size_t needed) {
        if (e_ + needed > w_.cell.size()) {
            const std::size_t n = particles_.size();
            // Within the capacity of an earlier step, only what is needed: resize value-initialises
            // every new entry.
            const std::size_t size = e_ + needed <= std::min(w_.cell.capacity(), w_.weight.capacity())
                                         ? e_ + needed
                                         : std::max(e_ + needed, std::max(3 * n + slots, 2 * w_.cell.size()));
            w_.cell.resize(size);
            w_.weight.resize(size);
        }
    }
    std::size_t end() const { return e_; }
    std::int64_t* cell() { return &w_.cell[e_]; }
    double* weight() { return &w_.weight[e_]; }
    // `count` entries at end() were written for particle i (the next one)
    void advance(std::size_t i, std::size_t count) {
        e_ += count;
        w_.first[i + 1] = e_;
    }
    std::invalid_argument outside(std::size_t i) const {
        return std::invalid_argument("particle " + std::to_string(particles_.id[i]) + " lies outside the fluid domain");
    }
    Point3 centre(std::size_t i) const {
        return {particles_.position[3 * i], particles_.position[3 * i + 1], particles_.position[3 * i + 2]};
    }
    // particle i by the mesh's general query
    void general(std::size_t i) {
        overlaps_.clear();
        const double inside = mesh_.sphereOverlapsInDomain(centre(i), 0.5 * particles_.diameter[i], overlaps_);
        if (!(inside > 0.0)) throw outside(i);
        room(overlaps_.size());
        for (std::size_t k = 0; k < overlaps_.size(); ++k) {
            w_.cell[e_ + k] = overlaps_[k].cell;
            w_.weight[e_ + k] = overlaps_[k].volume / inside;
        }
        advance(i, overlaps_.size());
    }
    // particles [i, i + count) were written with their first[] (writeNarrowRun)
    void wrote(std::size_t i, std::size_t count) {
        if (count > 0) e_ = w_.first[i + count];
    }
    void finish() {
        w_.cell.resize(e_);
        w_.weight.resize(e_);
    }

private:
    const MeshQuery& mesh_;
    const ParticleBatch& particles_;
    ExchangeWeights& w_;
    std::size_t e_ = 0;
    std::vector<CellOverlap> overlaps_;
};

// The solver's mesh, a block of spheres at a time (NarrowSphereBlock.hpp): runs of narrow
// spheres written by writeNarrowRun (narrowSphereWeights' entries bit for bit), the others by
// the general query.
void gridWeightsByBlocks(const GridMeshQuery& grid, const ParticleBatch& particles, ExchangeWeights& w) {
    WeightsWriter out(grid, particles, w);
    narrow_block::GridAxes axes{};
    narrow_block::GridCells cells{};
    const CartesianGrid& g = grid.grid();
    for (int a = 0; a < 3; ++a) {
        axes.lower[a] = g.lower()[a];
        axes.upper[a] = g.upper()[a];
        axes.spacing[a] = g.spacing()[a];
        axes.inverseSpacing[a] = 1.0 / g.spacing()[a];   // as GridMeshQuery's
        axes.cells[a] = static_cast<double>(g.cells()[a]);
    }
    cells.stride[0] = 1;
    cells.stride[1] = g.cells()[0];
    cells.stride[2] = g.cells()[0] * g.cells()[1];
    cells.localCell = grid.localCellMap().empty() ? nullptr : grid.localCellMap().data();
    const unit_ball_batch::BatchIsa isa = unit_ball_batch::selectedBatchIsa();
    // about 50 kB: on the heap, once per call
    const auto block = std::make_unique<narrow_block::NarrowBlock>();
    const std::size_t n = particles.size();
    for (std::size_t begin = 0; begin < n; begin += narrow_block::blockSpheres) {
        const std::size_t count = std::min(narrow_block::blockSpheres, n - begin);
        narrow_block::narrowBlockWeights(isa, axes, &particles.position[3 * begin], &particles.diameter[begin], count,
                                         *block);
        const narrow_block::NarrowBlock& b = *block;
        std::size_t q = 0;
        while (q < count) {
            out.room(WeightsWriter::slots * (count - q));
            const std::size_t written = narrow_block::writeNarrowRun(isa, cells, b, q, w.cell.data(), w.weight.data(),
                                                                     out.end(), &w.first[begin + q + 1]);
            out.wrote(begin + q, written);
            q += written;
            if (q == count) break;
            // not narrow (the general query), or narrow with nothing inside the domain
            if (b.narrow[q] != 0.0) throw out.outside(begin + q);
            out.general(begin + q);
            ++q;
        }
    }
    out.finish();
}

}  // namespace

void computeExchangeWeights(const MeshQuery& mesh, const ParticleBatch& particles, ExchangeWeights& w) {
    if (const auto* grid = dynamic_cast<const GridMeshQuery*>(&mesh)) {
        gridWeightsByBlocks(*grid, particles, w);
    } else {
        computeExchangeWeightsSphereBySphere(mesh, particles, w);
    }
}

void computeExchangeWeightsSphereBySphere(const MeshQuery& mesh, const ParticleBatch& particles, ExchangeWeights& w) {
    WeightsWriter out(mesh, particles, w);
    // the solver's mesh: a narrow sphere (the usual case) straight into the weights, the count of
    // its 8 slots kept (no loop over a count that varies at random)
    const auto* grid = dynamic_cast<const GridMeshQuery*>(&mesh);
    const std::size_t n = particles.size();
    for (std::size_t i = 0; i < n; ++i) {
        out.room(WeightsWriter::slots);
        double inside = 0.0;
        const int count = grid != nullptr ? grid->narrowSphereWeights(out.centre(i), 0.5 * particles.diameter[i],
                                                                      out.cell(), out.weight(), inside)
                                          : -1;
        if (count < 0) {
            out.general(i);
            continue;
        }
        if (!(inside > 0.0)) throw out.outside(i);
        out.advance(i, static_cast<std::size_t>(count));
    }
    out.finish();
}

namespace {

// The one accumulation of the exchange: particle i's scalar s_i into scalar[c] and, with
// `vector`, (w_ic s_i) v_i into vector[3c..3c+2], over its weights in their order. Every sum of
// cells (solids volume and velocity with s = V_p, K_c and S_c with s = beta) is this loop, so
// the fused and the separate passes add the same terms in the same order: bit for bit.
inline void deposit(const ExchangeWeights& w, std::size_t i, double s, const double* v, double* scalar,
                    double* vector) {
    for (std::size_t e = w.first[i]; e < w.first[i + 1]; ++e) {
        const auto c = static_cast<std::size_t>(w.cell[e]);
        const double share = w.weight[e] * s;
        scalar[c] += share;
        if (vector != nullptr) {
            for (int k = 0; k < 3; ++k) vector[3 * c + k] += share * v[k];
        }
    }
}

// Σ_i w_ic V_p,i into solidsVolume and, with `velocity`, Σ_i w_ic V_p,i v_i into it (both resized).
void depositSolids(const ExchangeWeights& w, const ParticleBatch& particles, std::size_t cells,
                   std::vector<double>& solidsVolume, std::vector<double>* velocity) {
    solidsVolume.assign(cells, 0.0);
    if (velocity != nullptr) velocity->assign(3 * cells, 0.0);
    for (std::size_t i = 0; i < w.particleCount(); ++i) {
        deposit(w, i, sphereVolume(0.5 * particles.diameter[i]), &particles.velocity[3 * i], solidsVolume.data(),
                velocity != nullptr ? velocity->data() : nullptr);
    }
}

// Per cell: a volume sum -> per volume (`components` values per cell).
void divideByCellVolumes(const MeshQuery& mesh, std::vector<double>& field, int components) {
    const std::size_t cells = field.size() / static_cast<std::size_t>(components);
    for (std::size_t c = 0; c < cells; ++c) {
        const double v = mesh.cellVolume(static_cast<std::int64_t>(c));
        for (int k = 0; k < components; ++k) field[components * c + k] /= v;
    }
}

// The solids-weighted sums -> mean velocities (cells without solids keep 0).
void divideBySolidsVolume(const std::vector<double>& solidsVolume, std::vector<double>& velocity) {
    for (std::size_t c = 0; c < solidsVolume.size(); ++c) {
        if (solidsVolume[c] > 0.0) {
            for (int k = 0; k < 3; ++k) velocity[3 * c + k] /= solidsVolume[c];
        }
    }
}

}  // namespace

void accumulateSolidsFraction(const ExchangeWeights& w, const ParticleBatch& particles, const MeshQuery& mesh,
                              std::vector<double>& solidsFraction) {
    depositSolids(w, particles, static_cast<std::size_t>(mesh.localCellCount()), solidsFraction, nullptr);
    divideByCellVolumes(mesh, solidsFraction, 1);
}

void accumulateParticleVelocity(const ExchangeWeights& w, const ParticleBatch& particles, const MeshQuery& mesh,
                                std::vector<double>& particleVelocity) {
    std::vector<double> solidsVolume;
    depositSolids(w, particles, static_cast<std::size_t>(mesh.localCellCount()), solidsVolume, &particleVelocity);
    divideBySolidsVolume(solidsVolume, particleVelocity);
}

void accumulateSolidsPerDiameter(const ExchangeWeights& w, const ParticleBatch& particles, const MeshQuery& mesh,
                                 std::vector<double>& solidsPerDiameter) {
    solidsPerDiameter.assign(static_cast<std::size_t>(mesh.localCellCount()), 0.0);
    for (std::size_t i = 0; i < w.particleCount(); ++i) {
        const double d = particles.diameter[i];
        deposit(w, i, sphereVolume(0.5 * d) / d, nullptr, solidsPerDiameter.data(), nullptr);
    }
    divideByCellVolumes(mesh, solidsPerDiameter, 1);
}

void accumulateSolidsFractionAndVelocity(const ExchangeWeights& w, const ParticleBatch& particles,
                                         const MeshQuery& mesh, std::vector<double>& solidsFraction,
                                         std::vector<double>& particleVelocity) {
    // solidsFraction holds the solids volume until the velocities are divided by it
    depositSolids(w, particles, static_cast<std::size_t>(mesh.localCellCount()), solidsFraction, &particleVelocity);
    divideBySolidsVolume(solidsFraction, particleVelocity);
    divideByCellVolumes(mesh, solidsFraction, 1);
}

namespace {
// The interpolation with `M` components known at compile time (the inner loop unrolled, for the
// solver's 6-component record of u and grad p), or `m` at run time (M = 0); the same operations in
// the same order either way.
template <std::size_t M>
void interpolateComponents(const ExchangeWeights& w, const std::vector<double>& cellField, std::size_t m,
                           std::vector<double>& particleField) {
    if constexpr (M > 0) m = M;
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
}  // namespace

void interpolateToParticles(const ExchangeWeights& w, const std::vector<double>& cellField, int components,
                            std::vector<double>& particleField) {
    const auto m = static_cast<std::size_t>(components);
    switch (m) {
        case 1: interpolateComponents<1>(w, cellField, m, particleField); break;
        case 3: interpolateComponents<3>(w, cellField, m, particleField); break;
        case 6: interpolateComponents<6>(w, cellField, m, particleField); break;
        default: interpolateComponents<0>(w, cellField, m, particleField); break;
    }
}

namespace {
// Particles per block of the force passes: the drag of a block is one call of the drag law
// (Beetstra's vectorised); its inputs stay in L1 (3 x 256 doubles).
constexpr std::size_t forceBlock = 256;

// The inputs of particle i's drag from alpha_s and u at x_i (the one definition both force paths
// use; beta follows for the block), and its -V_p grad p(x_i).
inline void dragInputs(const ParticleBatch& particles, std::size_t i, double phi, const double* u,
                       const DragSettings& settings, double& solids, double& slip) {
    const double* v = &particles.velocity[3 * i];
    slip = std::sqrt((u[0] - v[0]) * (u[0] - v[0]) + (u[1] - v[1]) * (u[1] - v[1]) + (u[2] - v[2]) * (u[2] - v[2]));
    solids = std::clamp(phi, 0.0, settings.maxSolidsFraction);
}

// d_32 at the particle: alpha_s(x_i) over (alpha_s / d_32)(x_i), both with its weights. Its own
// volume is in both sums, so the ratio is defined; its diameter if they are not (no cell field).
inline double localSauterDiameter(double phi, double solidsPerDiameter, double ownDiameter) {
    return solidsPerDiameter > 0.0 ? phi / solidsPerDiameter : ownDiameter;
}

// The law's beta for a block; with d_32 when the law uses it.
inline void blockDragCoefficients(const DragSettings& settings, const double* solids, const double* slip,
                                  const double* diameter, const double* sauter, double* beta, std::size_t n) {
    if (settings.law->usesLocalSauterDiameter()) {
        settings.law->particleDragCoefficients(solids, slip, diameter, sauter, settings.gas, beta, n);
    } else {
        settings.law->particleDragCoefficients(solids, slip, diameter, settings.gas, beta, n);
    }
}

void checkSauterInputs(const DragSettings& settings, const std::vector<double>& solidsPerDiameter,
                       std::size_t expected, const char* what) {
    if (!settings.law->usesLocalSauterDiameter()) return;
    if (solidsPerDiameter.size() != expected) {
        throw std::invalid_argument("drag law " + std::string(settings.law->name()) + " needs " + what + ": " +
                                    std::to_string(solidsPerDiameter.size()) + " values, expected " +
                                    std::to_string(expected));
    }
}

inline void pressureForce(const ParticleBatch& particles, std::size_t i, const double* gradP,
                          ParticleFluidForces& out) {
    const double volume = sphereVolume(0.5 * particles.diameter[i]);
    for (int k = 0; k < 3; ++k) out.pressureForce[3 * i + k] = -volume * gradP[k];
}
}  // namespace

namespace {
// The fused force pass; with `gas`, K_c and S_c are accumulated in the same pass, right after
// beta_i (the sums of accumulateGasMomentumExchange, in its order: bit for bit).
// Without the pressure force (WithPressure false: cellPressureGradient is not read and
// out.pressureForce is left as it was) the gathers per weight entry are 4 doubles instead of 7.
template <bool WithPressure>
void forcePass(const ExchangeWeights& w, const ParticleBatch& particles, const std::vector<double>& cellSolidsFraction,
               const std::vector<double>& cellGasVelocity, const std::vector<double>& cellPressureGradient,
               const std::vector<double>& cellSolidsPerDiameter, const DragSettings& settings,
               ParticleFluidForces& out, const MeshQuery* mesh, GasMomentumExchange* gas) {
    const std::size_t cells = cellSolidsFraction.size();
    checkSize(cellGasVelocity, 3 * cells, "gas velocity");
    checkSauterInputs(settings, cellSolidsPerDiameter, cells, "the cells' alpha_s / d_32");
    const bool sauter = settings.law->usesLocalSauterDiameter();
    if constexpr (WithPressure) checkSize(cellPressureGradient, 3 * cells, "pressure gradient");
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
    if constexpr (WithPressure) out.pressureForce.resize(3 * n);
    double solids[forceBlock], slip[forceBlock], d32[forceBlock];
    for (std::size_t begin = 0; begin < n; begin += forceBlock) {
        const std::size_t end = std::min(n, begin + forceBlock);
        for (std::size_t i = begin; i < end; ++i) {
            double phi = 0.0, perDiameter = 0.0;
            double* u = &out.fluidVelocity[3 * i];
            double gradP[3] = {0.0, 0.0, 0.0};
            u[0] = u[1] = u[2] = 0.0;
            for (std::size_t e = w.first[i]; e < w.first[i + 1]; ++e) {
                const auto c = static_cast<std::size_t>(w.cell[e]);
                const double we = w.weight[e];
                phi += we * cellSolidsFraction[c];
                if (sauter) perDiameter += we * cellSolidsPerDiameter[c];
                for (int k = 0; k < 3; ++k) {
                    u[k] += we * cellGasVelocity[3 * c + k];
                    if constexpr (WithPressure) gradP[k] += we * cellPressureGradient[3 * c + k];
                }
            }
            dragInputs(particles, i, phi, u, settings, solids[i - begin], slip[i - begin]);
            if (sauter) d32[i - begin] = localSauterDiameter(phi, perDiameter, particles.diameter[i]);
            if constexpr (WithPressure) pressureForce(particles, i, gradP, out);
        }
        blockDragCoefficients(settings, solids, slip, &particles.diameter[begin], d32, &out.dragCoefficient[begin],
                              end - begin);
        if (gas == nullptr) continue;
        for (std::size_t i = begin; i < end; ++i) {
            deposit(w, i, out.dragCoefficient[i], &particles.velocity[3 * i], gas->implicitCoefficient.data(),
                    gas->explicitSource.data());
        }
    }
}

void divideByCellVolumes(const MeshQuery& mesh, GasMomentumExchange& out) {
    divideByCellVolumes(mesh, out.implicitCoefficient, 1);
    divideByCellVolumes(mesh, out.explicitSource, 3);
}
}  // namespace

void computeParticleFluidForces(const ExchangeWeights& w, const ParticleBatch& particles,
                                const std::vector<double>& cellSolidsFraction,
                                const std::vector<double>& cellGasVelocity,
                                const std::vector<double>& cellPressureGradient, const DragSettings& settings,
                                ParticleFluidForces& out, const std::vector<double>& cellSolidsPerDiameter) {
    forcePass<true>(w, particles, cellSolidsFraction, cellGasVelocity, cellPressureGradient, cellSolidsPerDiameter,
                    settings, out, nullptr, nullptr);
}

void computeParticleFluidForcesAndGasMomentum(const ExchangeWeights& w, const ParticleBatch& particles,
                                              const std::vector<double>& cellSolidsFraction,
                                              const std::vector<double>& cellGasVelocity,
                                              const std::vector<double>& cellPressureGradient,
                                              const DragSettings& settings, const MeshQuery& mesh,
                                              ParticleFluidForces& forces, GasMomentumExchange& gas,
                                              const std::vector<double>& cellSolidsPerDiameter) {
    forcePass<true>(w, particles, cellSolidsFraction, cellGasVelocity, cellPressureGradient, cellSolidsPerDiameter,
                    settings, forces, &mesh, &gas);
    divideByCellVolumes(mesh, gas);
}

void computeDragAndGasMomentum(const ExchangeWeights& w, const ParticleBatch& particles,
                               const std::vector<double>& cellSolidsFraction,
                               const std::vector<double>& cellGasVelocity, const DragSettings& settings,
                               const MeshQuery& mesh, ParticleFluidForces& forces, GasMomentumExchange& gas,
                               const std::vector<double>& cellSolidsPerDiameter) {
    forcePass<false>(w, particles, cellSolidsFraction, cellGasVelocity, {}, cellSolidsPerDiameter, settings, forces,
                     &mesh, &gas);
    divideByCellVolumes(mesh, gas);
}

void particleFluidForcesFromInterpolated(const ParticleBatch& particles, const std::vector<double>& phi,
                                         std::vector<double> fluidVelocity, const std::vector<double>& gradP,
                                         const DragSettings& settings, ParticleFluidForces& out,
                                         const std::vector<double>& solidsPerDiameter) {
    const std::size_t n = particles.size();
    checkSize(phi, n, "solids fraction at particles");
    checkSauterInputs(settings, solidsPerDiameter, n, "alpha_s / d_32 at the particles");
    const bool sauter = settings.law->usesLocalSauterDiameter();
    checkSize(fluidVelocity, 3 * n, "gas velocity at particles");
    checkSize(gradP, 3 * n, "pressure gradient at particles");
    out.fluidVelocity = std::move(fluidVelocity);
    out.dragCoefficient.resize(n);
    out.pressureForce.resize(3 * n);
    double solids[forceBlock], slip[forceBlock], d32[forceBlock];
    for (std::size_t begin = 0; begin < n; begin += forceBlock) {
        const std::size_t end = std::min(n, begin + forceBlock);
        for (std::size_t i = begin; i < end; ++i) {
            dragInputs(particles, i, phi[i], &out.fluidVelocity[3 * i], settings, solids[i - begin], slip[i - begin]);
            if (sauter) d32[i - begin] = localSauterDiameter(phi[i], solidsPerDiameter[i], particles.diameter[i]);
            pressureForce(particles, i, &gradP[3 * i], out);
        }
        blockDragCoefficients(settings, solids, slip, &particles.diameter[begin], d32, &out.dragCoefficient[begin],
                              end - begin);
    }
}

void accumulateGasMomentumExchange(const ExchangeWeights& w, const ParticleBatch& particles,
                                   const ParticleFluidForces& forces, const MeshQuery& mesh,
                                   GasMomentumExchange& out) {
    const auto cells = static_cast<std::size_t>(mesh.localCellCount());
    out.implicitCoefficient.assign(cells, 0.0);
    out.explicitSource.assign(3 * cells, 0.0);
    for (std::size_t i = 0; i < w.particleCount(); ++i) {
        deposit(w, i, forces.dragCoefficient[i], &particles.velocity[3 * i], out.implicitCoefficient.data(),
                out.explicitSource.data());
    }
    divideByCellVolumes(mesh, out);
}

}  // namespace ligfoam::coupling
