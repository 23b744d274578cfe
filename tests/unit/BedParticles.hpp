#pragma once
// The unit tests' particles on the bed's 45 x 60 x 3 grid (shared by the exchange tests).
#include "coupling/CartesianGrid.hpp"
#include "coupling/ParticleBatch.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace ligfoam::coupling::test_support {

inline const CartesianGrid& bedTestGrid() {
    static const CartesianGrid grid({0, 0, 0}, {0.15, 0.2, 0.01}, {45, 60, 3});
    return grid;
}
inline constexpr double bedTestDiameter = 1.14e-3;

// Random particles of 0.8 to 1.2 bedTestDiameter; a third placed exactly on a cell face, edge or
// corner, a tenth touching a wall (overlapping it by up to 1 % of d, as soft spheres do).
inline ParticleBatch randomParticles(std::size_t n, unsigned seed) {
    const CartesianGrid& grid = bedTestGrid();
    constexpr double d = bedTestDiameter;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    ParticleBatch b;
    b.resize(n);
    const auto& h = grid.spacing();
    for (std::size_t i = 0; i < n; ++i) {
        b.id[i] = static_cast<std::int64_t>(i + 1);
        b.diameter[i] = d * (0.8 + 0.4 * u(rng));
        const double r = 0.5 * b.diameter[i];
        for (int a = 0; a < 3; ++a) {
            const double lo = grid.lower()[a] + r, hi = grid.upper()[a] - r;
            double x = lo + (hi - lo) * u(rng);
            // i % 9 = 0, 3, 6: centre on a cell face (x), an edge (x, y) or a corner (x, y, z)
            if (i % 3 == 0 && a <= static_cast<int>(i % 9) / 3) {
                x = std::clamp(grid.lower()[a] + h[a] * std::round((x - grid.lower()[a]) / h[a]), lo, hi);
            }
            if (i % 10 == 1 && a == static_cast<int>(i % 3)) x = (u(rng) < 0.5 ? lo : hi) + (u(rng) < 0.5 ? -1 : 1) * 0.01 * d;
            b.position[3 * i + a] = x;
            b.velocity[3 * i + a] = u(rng) - 0.5;
        }
    }
    return b;
}

}  // namespace ligfoam::coupling::test_support
