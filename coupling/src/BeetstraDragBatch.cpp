#include "coupling/BeetstraDrag.hpp"

#include "coupling/BeetstraDragLanes.hpp"

namespace ligfoam::coupling {

// One lane per particle, no branches: GCC vectorises the loop, and target_clones builds it for
// AVX-512, AVX2 and the baseline and picks the widest the CPU has when the library loads. This
// file is compiled with -ffp-contract=off (coupling/CMakeLists.txt): no fused multiply-add in
// any clone, so every clone gives the scalar lane's roundings, bit for bit (unit test).
__attribute__((target_clones("avx512f", "avx2", "default"))) void beetstraParticleDragCoefficients(
    const double* __restrict solidsFraction, const double* __restrict slipSpeed,
    const double* __restrict particleDiameter, const GasProperties& gas, double* __restrict beta,
    std::size_t n) {
    const double rho = gas.density, mu = gas.dynamicViscosity;
    for (std::size_t i = 0; i < n; ++i) {
        beta[i] = beetstra_lanes::particleDragCoefficient(solidsFraction[i], slipSpeed[i], particleDiameter[i], rho,
                                                          mu);
    }
}

}  // namespace ligfoam::coupling
