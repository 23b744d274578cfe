// ligfoam-bench-exchange: micro benchmarks of the coupling core's particle <-> cell exchange on
// the full bed of case 1 (69,611 spheres of 1.14 mm on the 45 x 60 x 3 grid of 3.333 mm cells),
// the parts the coupled solver runs once per CFD step. Each benchmark's time is per CFD step
// (all particles) unless its name says otherwise.
//
//   BM_Weights<PerBoxQuery>   the weights with one exact sphere-box volume per overlapped cell
//                             (the mesh query as it was before the shared-corner block kernel)
//   BM_Weights<BlockKernelQuery> the block and split kernels on cellsOverlapping's block, the
//                             in-domain volume by sphereBoxVolume (the query before the narrow path)
//   BM_Weights<GridMeshQuery> the weights as the solver computes them now
//   BM_Drag<reference|scalar|batch>  beta of every particle from given alpha_s and slip: the
//                             three pow() calls of the textbook form, the scalar function per
//                             particle (one log, two exp), the vectorised batch the solver uses
//   BM_ParticleFluidForces    beta_i and -V_p grad p from interpolated fields (the solver's path)
//   BM_WeightsReused<...>     the same into the previous step's ExchangeWeights (the solver's way;
//                             on GridMeshQuery a block of spheres at a time, vectorised across them;
//                             LIGFOAM_BATCH_ISA=baseline or avx2 picks a narrower variant)
//   BM_WeightsReusedSphereBySphere  the same one sphere at a time (narrowSphereWeights: before the blocks)
//   BM_SolidsFraction, BM_ParticleVelocity, BM_SolidsFractionAndVelocity: alpha_s and Us in two
//                             passes and in one
//   BM_ExchangeStep<true>     everything the serial solver does per CFD step with the core
//                             (weights, alpha_s and Us, drag and K/S, u and grad p at the particles)
//   BM_ForcesAndGas<true|false>  the force pass with the pressure force / without it (the
//                             solver's, computeDragAndGasMomentum)
//   BM_Interpolate<m>         interpolateToParticles of m components (6: the solver's u and grad p)
//   BM_ExchangeStep<false>    the same with the block-kernel query and separate passes (before)
//
// Positions: uniform random in the lower 0.06 m of the bed (about the packed bed's height) plus,
// as in a packed bed, a tenth touching the front and rear walls; velocities random.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "coupling/ParticleCellExchangeReference.hpp"

namespace lc = ligfoam::coupling;

namespace {

const lc::CartesianGrid bedGrid({0, 0, 0}, {0.15, 0.2, 0.01}, {45, 60, 3});
constexpr double particleDiameter = 1.14e-3;
constexpr std::size_t bedParticles = 69611;

lc::ParticleBatch bedParticlesBatch() {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    lc::ParticleBatch b;
    b.resize(bedParticles);
    const double r = 0.5 * particleDiameter;
    const double top[3] = {0.15, 0.06, 0.01};
    for (std::size_t i = 0; i < bedParticles; ++i) {
        b.id[i] = static_cast<std::int64_t>(i + 1);
        b.diameter[i] = particleDiameter;
        for (int a = 0; a < 3; ++a) {
            b.position[3 * i + a] = r + (top[a] - 2 * r) * u(rng);
            b.velocity[3 * i + a] = 0.2 * (u(rng) - 0.5);
        }
        if (i % 10 == 0) b.position[3 * i + 2] = u(rng) < 0.5 ? r - 1e-6 : 0.01 - r + 1e-6;
    }
    return b;
}

const lc::ParticleBatch& bed() {
    static const lc::ParticleBatch b = bedParticlesBatch();
    return b;
}

// The mesh query before the block kernel: one sphereBoxVolume per cell of the bounding range.
class PerBoxQuery final : public lc::MeshQuery {
public:
    explicit PerBoxQuery(lc::CartesianGrid g) : grid_(std::move(g)) {}
    std::int64_t localCellCount() const override { return grid_.cellCount(); }
    double cellVolume(std::int64_t) const override { return grid_.cellVolume(); }
    lc::AxisAlignedBox domain() const override { return {grid_.lower(), grid_.upper()}; }
    void sphereOverlaps(const lc::Point3& c, double r, std::vector<lc::CellOverlap>& out) const override {
        const lc::IndexRange range =
            grid_.cellsOverlapping({c[0] - r, c[1] - r, c[2] - r}, {c[0] + r, c[1] + r, c[2] + r});
        for (std::int64_t k = range.lower[2]; k <= range.upper[2]; ++k)
            for (std::int64_t j = range.lower[1]; j <= range.upper[1]; ++j)
                for (std::int64_t i = range.lower[0]; i <= range.upper[0]; ++i) {
                    const double v = lc::sphereBoxVolume(c, r, grid_.cellBox(i, j, k));
                    if (v > 0.0) out.push_back({grid_.linearIndex(i, j, k), v});
                }
    }

private:
    lc::CartesianGrid grid_;
};

// The mesh query before the narrow-sphere path (GridMeshQuery without it): cellsOverlapping,
// the block's planes from cellBox, sphereSplitVolumes (std::atan2) or sphereBlockVolumes, and
// the in-domain volume by sphereBoxVolume (the default sphereOverlapsInDomain); through it,
// computeExchangeWeights takes its generic path (overlaps vector, one division per entry).
class BlockKernelQuery final : public lc::MeshQuery {
public:
    explicit BlockKernelQuery(lc::CartesianGrid g) : grid_(std::move(g)) {}
    std::int64_t localCellCount() const override { return grid_.cellCount(); }
    double cellVolume(std::int64_t) const override { return grid_.cellVolume(); }
    lc::AxisAlignedBox domain() const override { return {grid_.lower(), grid_.upper()}; }
    void sphereOverlaps(const lc::Point3& c, double r, std::vector<lc::CellOverlap>& out) const override {
        // cellsOverlapping with std::floor, as it was
        std::array<std::int64_t, 3> lower{}, upper{};
        int boxes[3];
        for (int a = 0; a < 3; ++a) {
            const auto first = static_cast<std::int64_t>(std::floor((c[a] - r - grid_.lower()[a]) / grid_.spacing()[a]));
            const auto last = static_cast<std::int64_t>(std::floor((c[a] + r - grid_.lower()[a]) / grid_.spacing()[a]));
            lower[a] = std::max<std::int64_t>(0, first);
            upper[a] = std::min<std::int64_t>(grid_.cells()[a] - 1, last);
            boxes[a] = static_cast<int>(upper[a] - lower[a] + 1);
            if (boxes[a] < 1) return;
            if (boxes[a] > lc::sphereBlockMaxBoxes) return;   // not in this benchmark
        }
        double planeStore[3][lc::sphereBlockMaxBoxes + 1];
        const double* planes[3] = {planeStore[0], planeStore[1], planeStore[2]};
        const lc::AxisAlignedBox first = grid_.cellBox(lower[0], lower[1], lower[2]);
        const lc::AxisAlignedBox last = grid_.cellBox(upper[0], upper[1], upper[2]);
        for (int a = 0; a < 3; ++a) {
            planeStore[a][0] = first.lower[a];
            for (int p = 1; p < boxes[a]; ++p) {
                planeStore[a][p] = grid_.lower()[a] + grid_.spacing()[a] * static_cast<double>(lower[a] + p);
            }
            planeStore[a][boxes[a]] = last.upper[a];
        }
        double volumes[lc::sphereBlockMaxBoxes * lc::sphereBlockMaxBoxes * lc::sphereBlockMaxBoxes];
        if (!lc::sphereSplitVolumes(c, r, planes, boxes, volumes)) lc::sphereBlockVolumes(c, r, planes, boxes, volumes);
        for (int k = 0; k < boxes[2]; ++k)
            for (int j = 0; j < boxes[1]; ++j)
                for (int i = 0; i < boxes[0]; ++i) {
                    const double v = volumes[i + boxes[0] * (j + boxes[1] * k)];
                    if (v > 0.0) {
                        lc::CellOverlap& o = out.emplace_back();
                        o.cell = grid_.linearIndex(lower[0] + i, lower[1] + j, lower[2] + k);
                        o.volume = v;
                    }
                }
    }

private:
    lc::CartesianGrid grid_;
};

template <class Query>
void BM_Weights(benchmark::State& state) {
    const Query mesh(bedGrid);
    const auto& particles = bed();
    std::size_t entries = 0;
    for (auto _ : state) {
        lc::ExchangeWeights w = lc::computeExchangeWeights(mesh, particles);
        entries = w.cell.size();
        benchmark::DoNotOptimize(w.weight.data());
    }
    state.counters["cells_per_particle"] = static_cast<double>(entries) / static_cast<double>(particles.size());
    state.counters["ns_per_particle"] = benchmark::Counter(static_cast<double>(particles.size()),
                                                           benchmark::Counter::kIsIterationInvariantRate |
                                                               benchmark::Counter::kInvert);
}
BENCHMARK_TEMPLATE(BM_Weights, PerBoxQuery)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Weights, BlockKernelQuery)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Weights, lc::GridMeshQuery)->Unit(benchmark::kMillisecond);

// The same into weights kept from the previous step (no allocation, no first-touch page faults).
template <class Query>
void BM_WeightsReused(benchmark::State& state) {
    const Query mesh(bedGrid);
    const auto& particles = bed();
    lc::ExchangeWeights w;
    for (auto _ : state) {
        lc::computeExchangeWeights(mesh, particles, w);
        benchmark::DoNotOptimize(w.weight.data());
    }
    state.counters["ns_per_particle"] = benchmark::Counter(static_cast<double>(particles.size()),
                                                           benchmark::Counter::kIsIterationInvariantRate |
                                                               benchmark::Counter::kInvert);
}
BENCHMARK_TEMPLATE(BM_WeightsReused, BlockKernelQuery)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_WeightsReused, lc::GridMeshQuery)->Unit(benchmark::kMillisecond);

// The same one sphere at a time (narrowSphereWeights per sphere: the solver's path before the
// blocks of spheres), for the before/after comparison in one run.
void BM_WeightsReusedSphereBySphere(benchmark::State& state) {
    const lc::GridMeshQuery mesh(bedGrid);
    const auto& particles = bed();
    lc::ExchangeWeights w;
    for (auto _ : state) {
        lc::computeExchangeWeightsSphereBySphere(mesh, particles, w);
        benchmark::DoNotOptimize(w.weight.data());
    }
    state.counters["ns_per_particle"] = benchmark::Counter(static_cast<double>(particles.size()),
                                                           benchmark::Counter::kIsIterationInvariantRate |
                                                               benchmark::Counter::kInvert);
}
BENCHMARK(BM_WeightsReusedSphereBySphere)->Unit(benchmark::kMillisecond);

// Spheres of one kind only: centred on a face (1 plane cut), an edge (2) or a corner (3) of the grid.
template <class Query>
void BM_OverlapsOfKind(benchmark::State& state) {
    const int planes = static_cast<int>(state.range(0));
    const Query mesh(bedGrid);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    std::vector<lc::Point3> centres(4096);
    const auto& h = bedGrid.spacing();
    for (auto& c : centres) {
        for (int a = 0; a < 3; ++a) {
            const double node = h[a];  // the first interior grid plane of the axis
            c[a] = a < planes ? node + u(rng) * 0.5 * particleDiameter : node + 0.5 * h[a];
        }
    }
    std::vector<lc::CellOverlap> out;
    for (auto _ : state) {
        for (const auto& c : centres) {
            out.clear();
            mesh.sphereOverlaps(c, 0.5 * particleDiameter, out);
            benchmark::DoNotOptimize(out.data());
        }
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * centres.size()));
}
BENCHMARK_TEMPLATE(BM_OverlapsOfKind, PerBoxQuery)->DenseRange(1, 3);
BENCHMARK_TEMPLATE(BM_OverlapsOfKind, BlockKernelQuery)->DenseRange(1, 3);
BENCHMARK_TEMPLATE(BM_OverlapsOfKind, lc::GridMeshQuery)->DenseRange(1, 3);

struct Fields {
    std::vector<double> alpha, gasVelocity, gradP;  // per cell
    std::vector<double> phi, u, gp;                  // at the particles
    lc::ExchangeWeights w;
};

const Fields& fields() {
    static const Fields fields = [] {
        Fields f;
        const lc::GridMeshQuery mesh(bedGrid);
        f.w = lc::computeExchangeWeights(mesh, bed());
        lc::accumulateSolidsFraction(f.w, bed(), mesh, f.alpha);
        const std::size_t cells = f.alpha.size();
        std::mt19937_64 rng(3);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        f.gasVelocity.resize(3 * cells);
        f.gradP.resize(3 * cells);
        for (std::size_t c = 0; c < cells; ++c) {
            f.gasVelocity[3 * c] = 0.2 * (u(rng) - 0.5);
            f.gasVelocity[3 * c + 1] = 0.5 + 2.0 * u(rng);
            f.gasVelocity[3 * c + 2] = 0.05 * (u(rng) - 0.5);
            for (int k = 0; k < 3; ++k) f.gradP[3 * c + k] = k == 1 ? -1.5e4 * u(rng) : 100 * (u(rng) - 0.5);
        }
        lc::interpolateToParticles(f.w, f.alpha, 1, f.phi);
        lc::interpolateToParticles(f.w, f.gasVelocity, 3, f.u);
        lc::interpolateToParticles(f.w, f.gradP, 3, f.gp);
        return f;
    }();
    return fields;
}

// The textbook form (three pow() calls), as BeetstraDrag.cpp had it: the reference for the cost.
double beetstraReference(double phi, double re) {
    const double eps = 1.0 - phi;
    const double eps2 = eps * eps;
    const double viscous = 10.0 * phi / eps2 + eps2 * (1.0 + 1.5 * std::sqrt(phi));
    if (re == 0.0) return viscous;
    const double numerator = 1.0 / eps + 3.0 * eps * phi + 8.4 * std::pow(re, -0.343);
    const double denominator = 1.0 + std::pow(10.0, 3.0 * phi) * std::pow(re, -0.5 * (1.0 + 4.0 * phi));
    return viscous + 0.413 * re / (24.0 * eps2) * numerator / denominator;
}


// beta of every particle of the bed from its alpha_s and slip (computed once): the textbook
// form, the scalar beetstraParticleDragCoefficient per particle (the force passes' path before)
// and the vectorised batch they use now, on the same inputs.
struct DragInputs {
    std::vector<double> solids, slip;
};
const DragInputs& dragInputs() {
    static const DragInputs in = [] {
        const auto& f = fields();
        const auto& p = bed();
        const lc::DragSettings s;
        DragInputs d;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const double* u = &f.u[3 * i];
            const double* v = &p.velocity[3 * i];
            d.slip.push_back(std::sqrt((u[0] - v[0]) * (u[0] - v[0]) + (u[1] - v[1]) * (u[1] - v[1]) +
                                       (u[2] - v[2]) * (u[2] - v[2])));
            d.solids.push_back(std::clamp(f.phi[i], 0.0, s.maxSolidsFraction));
        }
        return d;
    }();
    return in;
}

enum class DragPath { reference, scalar, batch };

template <DragPath path>
void BM_Drag(benchmark::State& state) {
    const auto& d = dragInputs();
    const auto& p = bed();
    const lc::DragSettings s;
    std::vector<double> beta(p.size());
    for (auto _ : state) {
        if (path == DragPath::batch) {
            lc::beetstraParticleDragCoefficients(d.solids.data(), d.slip.data(), p.diameter.data(), s.gas,
                                                 beta.data(), p.size());
        }
        for (std::size_t i = 0; path != DragPath::batch && i < p.size(); ++i) {
            if (path == DragPath::scalar) {
                beta[i] = lc::beetstraParticleDragCoefficient(d.solids[i], d.slip[i], p.diameter[i], s.gas);
            } else {
                const double eps = 1.0 - d.solids[i];
                const double re = eps * s.gas.density * d.slip[i] * p.diameter[i] / s.gas.dynamicViscosity;
                beta[i] = 3.0 * M_PI * s.gas.dynamicViscosity * p.diameter[i] * eps *
                          beetstraReference(d.solids[i], re);
            }
        }
        benchmark::DoNotOptimize(beta.data());
    }
}
BENCHMARK_TEMPLATE(BM_Drag, DragPath::reference)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Drag, DragPath::scalar)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Drag, DragPath::batch)->Unit(benchmark::kMillisecond);

void BM_ParticleFluidForces(benchmark::State& state) {
    const auto& f = fields();
    lc::ParticleFluidForces out;
    const lc::DragSettings s;
    for (auto _ : state) {
        lc::particleFluidForcesFromInterpolated(bed(), f.phi, f.u, f.gp, s, out);
        benchmark::DoNotOptimize(out.dragCoefficient.data());
    }
}
BENCHMARK(BM_ParticleFluidForces)->Unit(benchmark::kMillisecond);

void BM_SolidsFraction(benchmark::State& state) {
    const auto& f = fields();
    const lc::GridMeshQuery mesh(bedGrid);
    std::vector<double> alpha;
    for (auto _ : state) {
        lc::accumulateSolidsFraction(f.w, bed(), mesh, alpha);
        benchmark::DoNotOptimize(alpha.data());
    }
}
BENCHMARK(BM_SolidsFraction)->Unit(benchmark::kMillisecond);

void BM_ParticleVelocity(benchmark::State& state) {
    const auto& f = fields();
    const lc::GridMeshQuery mesh(bedGrid);
    std::vector<double> us;
    for (auto _ : state) {
        lc::accumulateParticleVelocity(f.w, bed(), mesh, us);
        benchmark::DoNotOptimize(us.data());
    }
}
BENCHMARK(BM_ParticleVelocity)->Unit(benchmark::kMillisecond);

// Both in one pass (the solver's call).
void BM_SolidsFractionAndVelocity(benchmark::State& state) {
    const auto& f = fields();
    const lc::GridMeshQuery mesh(bedGrid);
    std::vector<double> alpha, us;
    for (auto _ : state) {
        lc::accumulateSolidsFractionAndVelocity(f.w, bed(), mesh, alpha, us);
        benchmark::DoNotOptimize(us.data());
    }
}
BENCHMARK(BM_SolidsFractionAndVelocity)->Unit(benchmark::kMillisecond);

void BM_InterpolateVector(benchmark::State& state) {
    const auto& f = fields();
    std::vector<double> u;
    for (auto _ : state) {
        lc::interpolateToParticles(f.w, f.gasVelocity, 3, u);
        benchmark::DoNotOptimize(u.data());
    }
}
BENCHMARK(BM_InterpolateVector)->Unit(benchmark::kMillisecond);

void BM_GasMomentum(benchmark::State& state) {
    const auto& f = fields();
    const lc::GridMeshQuery mesh(bedGrid);
    lc::ParticleFluidForces forces;
    lc::particleFluidForcesFromInterpolated(bed(), f.phi, f.u, f.gp, lc::DragSettings{}, forces);
    lc::GasMomentumExchange gas;
    for (auto _ : state) {
        lc::accumulateGasMomentumExchange(f.w, bed(), forces, mesh, gas);
        benchmark::DoNotOptimize(gas.implicitCoefficient.data());
    }
}
BENCHMARK(BM_GasMomentum)->Unit(benchmark::kMillisecond);

// The core's share of one CFD step of the serial solver (particleCoupling.C: weights into the
// previous step's storage, alpha_s and Us, forces, K/S; after the gas step u and grad p at the
// particles as one 6-component interpolation). <true>: as the solver does it now; <false>: the
// reference of before (the block-kernel query, alpha_s and Us in two passes, forces and K/S in two).
template <bool current>
void BM_ExchangeStep(benchmark::State& state) {
    const auto& f = fields();
    const auto& p = bed();
    const lc::GridMeshQuery mesh(bedGrid);
    const BlockKernelQuery reference(bedGrid);
    const lc::MeshQuery& query = current ? static_cast<const lc::MeshQuery&>(mesh) : reference;
    const lc::DragSettings s;
    lc::ExchangeWeights w;
    std::vector<double> alpha, us, atParticles;
    std::vector<double> records(6 * f.alpha.size());
    for (std::size_t c = 0; c < f.alpha.size(); ++c)
        for (int k = 0; k < 3; ++k) {
            records[6 * c + k] = f.gasVelocity[3 * c + k];
            records[6 * c + 3 + k] = f.gradP[3 * c + k];
        }
    lc::ParticleFluidForces forces;
    lc::GasMomentumExchange gas;
    for (auto _ : state) {
        lc::computeExchangeWeights(query, p, w);
        if (current) {
            lc::accumulateSolidsFractionAndVelocity(w, p, mesh, alpha, us);
        } else {
            lc::accumulateSolidsFraction(w, p, mesh, alpha);
            lc::accumulateParticleVelocity(w, p, mesh, us);
        }
        if (current) {
            // the solver's pass before the gas step: no pressure force (it follows the gas step)
            lc::computeDragAndGasMomentum(w, p, alpha, f.gasVelocity, s, mesh, forces, gas);
        } else {
            lc::computeParticleFluidForces(w, p, alpha, f.gasVelocity, f.gradP, s, forces);
            lc::accumulateGasMomentumExchange(w, p, forces, mesh, gas);
        }
        lc::interpolateToParticles(w, records, 6, atParticles);
        benchmark::DoNotOptimize(atParticles.data());
    }
}
BENCHMARK_TEMPLATE(BM_ExchangeStep, false)->Unit(benchmark::kMillisecond);

template <bool withPressure>
void BM_ForcesAndGas(benchmark::State& state) {
    const auto& f = fields();
    const auto& p = bed();
    const lc::GridMeshQuery mesh(bedGrid);
    const auto w = lc::computeExchangeWeights(mesh, p);
    std::vector<double> alpha, us;
    lc::accumulateSolidsFractionAndVelocity(w, p, mesh, alpha, us);
    lc::ParticleFluidForces forces;
    lc::GasMomentumExchange gas;
    for (auto _ : state) {
        if (withPressure) {
            lc::computeParticleFluidForcesAndGasMomentum(w, p, alpha, f.gasVelocity, f.gradP, {}, mesh, forces, gas);
        } else {
            lc::computeDragAndGasMomentum(w, p, alpha, f.gasVelocity, {}, mesh, forces, gas);
        }
        benchmark::DoNotOptimize(gas.explicitSource.data());
    }
}
BENCHMARK_TEMPLATE(BM_ForcesAndGas, true)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ForcesAndGas, false)->Unit(benchmark::kMillisecond);

// m = 6 and 3 take the unrolled kernels, 5 the general loop (for the comparison per component)
template <int m>
void BM_Interpolate(benchmark::State& state) {
    const auto& p = bed();
    const lc::GridMeshQuery mesh(bedGrid);
    const auto w = lc::computeExchangeWeights(mesh, p);
    std::vector<double> field(static_cast<std::size_t>(m * mesh.localCellCount()), 0.5), at;
    for (auto _ : state) {
        lc::interpolateToParticles(w, field, m, at);
        benchmark::DoNotOptimize(at.data());
    }
}
BENCHMARK_TEMPLATE(BM_Interpolate, 3)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Interpolate, 5)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Interpolate, 6)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ExchangeStep, true)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
