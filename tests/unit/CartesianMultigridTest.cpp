// CartesianMultigrid: the V-cycle that preconditions the coupled solver's pressure equation
// (foam-side cartesianMGPreconditioner). Conjugate gradients need it symmetric and definite;
// on a grid small enough for the coarsest level alone it is the exact inverse; with it CG
// reaches the pressure equation's tolerances in a few iterations on bed-like operators.
#include "numerics/CartesianMultigrid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace ln = ligfoam::numerics;

namespace {

// OpenFOAM's laplacian(Dp, p) on a grid of unit spacing: A_pq = Dp_f (harmonic mean of the two
// cells), A_pp = -sum of its faces, a fixed value on the top face (y = ny) with the cell's Dp;
// negative definite. `lowerBed` scales Dp below y = ny / 2 (a packed bed's eps^2 rAU is ~4 times
// lower than the freeboard's), `noise` multiplies each cell's by exp(noise (u - 1/2)).
void fillPressureLike(ln::CartesianMultigrid& mg, double lowerBed, double noise, unsigned seed) {
    ln::CartesianStencil& s = mg.stencil();
    const auto n = s.cells;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> dp(s.size());
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                dp[static_cast<std::size_t>(i + n[0] * (j + n[1] * k))] =
                    (2 * j < n[1] ? lowerBed : 1.0) * std::exp(noise * (u(rng) - 0.5));
            }
    std::fill(s.diag.begin(), s.diag.end(), 0.0);
    for (auto& up : s.upper) std::fill(up.begin(), up.end(), 0.0);
    const std::size_t stride[3] = {1, static_cast<std::size_t>(n[0]), static_cast<std::size_t>(n[0]) * n[1]};
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                const std::size_t c = static_cast<std::size_t>(i + n[0] * (j + n[1] * k));
                const int at[3] = {i, j, k};
                for (int a = 0; a < 3; ++a) {
                    if (at[a] + 1 >= n[a]) continue;
                    const double w = 2.0 / (1.0 / dp[c] + 1.0 / dp[c + stride[a]]);
                    s.upper[a][c] = w;
                    s.diag[c] -= w;
                    s.diag[c + stride[a]] -= w;
                }
                if (j + 1 == n[1]) s.diag[c] -= 2.0 * dp[c];
            }
    mg.setup();
}

std::vector<double> randomVector(std::size_t n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> v(n);
    for (auto& x : v) x = u(rng);
    return v;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
    return std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
}

double sumMag(const std::vector<double>& a) {
    double s = 0.0;
    for (const double v : a) s += std::abs(v);
    return s;
}

// Preconditioned CG as OpenFOAM's PCG does it (the solver the V-cycle serves): iterations to
// reduce sum |b - A x| by `reduction` from x = 0, or -1 after 200.
int pcgIterations(ln::CartesianMultigrid& mg, const std::vector<double>& b, std::vector<double>& x,
                  double reduction) {
    const std::size_t n = b.size();
    x.assign(n, 0.0);
    std::vector<double> r = b, z(n), p(n), q(n);
    const double r0 = sumMag(r);
    double rz = 0.0;
    for (int it = 1; it <= 200; ++it) {
        mg.precondition(r.data(), z.data());
        const double rzNew = dot(r, z);
        for (std::size_t i = 0; i < n; ++i) p[i] = z[i] + (it == 1 ? 0.0 : rzNew / rz) * p[i];
        rz = rzNew;
        mg.multiply(p.data(), q.data());
        const double alpha = rz / dot(p, q);
        for (std::size_t i = 0; i < n; ++i) {
            x[i] += alpha * p[i];
            r[i] -= alpha * q[i];
        }
        if (sumMag(r) <= reduction * r0) return it;
    }
    return -1;
}

}  // namespace

TEST(CartesianMultigrid, CoarsestLevelAloneIsTheExactInverse) {
    // 5 x 4 x 3 = 60 cells: the one level is solved by the dense LDL^T, so M^-1 = A^-1.
    ln::CartesianMultigrid mg({5, 4, 3});
    ASSERT_EQ(mg.levels(), 1);
    fillPressureLike(mg, 0.25, 1.0, 1);
    const auto r = randomVector(60, 2);
    std::vector<double> z(60), az(60);
    mg.precondition(r.data(), z.data());
    mg.multiply(z.data(), az.data());
    // 1e-12 of sum |r|: a dense factorisation of 60 unknowns with condition ~1e3 errs by ~1e-13
    double err = 0.0;
    for (std::size_t i = 0; i < r.size(); ++i) err += std::abs(az[i] - r[i]);
    EXPECT_LT(err, 1e-12 * sumMag(r));
}

TEST(CartesianMultigrid, VcycleIsSymmetricAndDefiniteOnTheBedGrid) {
    // CG needs a symmetric preconditioner of A's sign: <M^-1 a, b> = <a, M^-1 b> to round-off
    // (forward smoothing before the coarse correction mirrors backward smoothing after it,
    // restriction is the prolongation's transpose), and <M^-1 a, a> < 0 for this negative
    // definite A.
    ln::CartesianMultigrid mg({45, 60, 3});
    EXPECT_EQ(mg.levels(), 4);   // 45 x 60 x 3, 23 x 30 x 2, 12 x 15 x 1, 6 x 8 x 1 (48 cells)
    fillPressureLike(mg, 0.25, 1.0, 3);
    const std::size_t n = 45 * 60 * 3;
    for (unsigned seed = 10; seed < 14; ++seed) {
        const auto a = randomVector(n, seed), b = randomVector(n, seed + 100);
        std::vector<double> ma(n), mb(n);
        mg.precondition(a.data(), ma.data());
        mg.precondition(b.data(), mb.data());
        const double ab = dot(ma, b), ba = dot(a, mb);
        // 1e-12 relative: sums of 8100 products of O(1) terms, each V-cycle in double
        EXPECT_NEAR(ab, ba, 1e-12 * std::abs(ab)) << "seed " << seed;
        EXPECT_LT(dot(ma, a), 0.0) << "seed " << seed;
    }
}

TEST(CartesianMultigrid, CgSolvesAManufacturedSolutionInFewIterations) {
    // x* given, b = A x*: CG with the V-cycle back to x* (the stencil, multiply and the levels
    // agree); iterations bounded where unpreconditioned CG on this grid takes hundreds.
    ln::CartesianMultigrid mg({45, 60, 3});
    struct Operator { double lowerBed, noise; int maxIterations; };
    // bed-like (12 measured), a 100-fold bed contrast (12), random contrast up to e^8 (33):
    // bounds with some room, a regression in the preconditioner's quality fails them
    for (const Operator o : {Operator{0.25, 1.0, 16}, Operator{0.01, 0.0, 16}, Operator{1.0, 8.0, 40}}) {
        fillPressureLike(mg, o.lowerBed, o.noise, 5);
        const std::size_t n = 45 * 60 * 3;
        const auto exact = randomVector(n, 6);
        std::vector<double> b(n), x;
        mg.multiply(exact.data(), b.data());
        const int iterations = pcgIterations(mg, b, x, 1e-10);
        EXPECT_GT(iterations, 0) << "contrast " << o.lowerBed << " noise " << o.noise;
        EXPECT_LE(iterations, o.maxIterations) << "contrast " << o.lowerBed << " noise " << o.noise;
        double err = 0.0;
        for (std::size_t i = 0; i < n; ++i) err = std::max(err, std::abs(x[i] - exact[i]));
        // residual reduced 1e-10; the error bound adds the condition number (<~1e4 here)
        EXPECT_LT(err, 1e-5) << "contrast " << o.lowerBed << " noise " << o.noise;
    }
}

TEST(CartesianMultigrid, OddCountsAndSingleCellAxesCoarsen) {
    // 7 x 1 x 129: the single-cell axis stays one, odd counts keep their last aggregate of one
    ln::CartesianMultigrid mg({7, 1, 129});
    EXPECT_GT(mg.levels(), 1);
    fillPressureLike(mg, 0.5, 0.5, 7);
    const auto exact = randomVector(7 * 129, 8);
    std::vector<double> b(exact.size()), x;
    mg.multiply(exact.data(), b.data());
    EXPECT_GT(pcgIterations(mg, b, x, 1e-10), 0);
    for (std::size_t i = 0; i < exact.size(); ++i) EXPECT_NEAR(x[i], exact[i], 1e-6);
}

TEST(CartesianMultigrid, BadGridsAndSingularOperatorsAreErrors) {
    try {
        ln::CartesianMultigrid({45, 0, 3});
        FAIL() << "no error for 0 cells";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("0 cells along axis 1"), std::string::npos) << e.what();
    }
    // a closed box (no fixed value anywhere): the laplacian is singular (constants in its null
    // space), and so is its coarsest level
    ln::CartesianMultigrid mg({4, 4, 2});
    ln::CartesianStencil& s = mg.stencil();
    std::fill(s.diag.begin(), s.diag.end(), 0.0);
    const std::size_t stride[3] = {1, 4, 16};
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                const std::size_t c = static_cast<std::size_t>(i + 4 * (j + 4 * k));
                const int at[3] = {i, j, k}, n[3] = {4, 4, 2};
                for (int a = 0; a < 3; ++a) {
                    if (at[a] + 1 >= n[a]) continue;
                    s.upper[a][c] = 1.0;
                    s.diag[c] -= 1.0;
                    s.diag[c + stride[a]] -= 1.0;
                }
            }
    try {
        mg.setup();
        FAIL() << "no error for a singular operator";
    } catch (const std::domain_error& e) {
        EXPECT_NE(std::string(e.what()).find("singular or indefinite"), std::string::npos) << e.what();
    }
}
