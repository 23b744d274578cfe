#include "numerics/CartesianMultigrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ligfoam::numerics {

namespace {
// The coarsest level is solved exactly by a dense LDL^T: at most this many cells (48 on the bed's
// grid: 45 x 60 x 3 -> 23 x 30 x 2 -> 12 x 15 x 1 -> 6 x 8 x 1).
constexpr std::size_t coarsestCells = 64;
// The coarse correction, scaled: the piecewise-constant prolongation of an aggregate leaves the
// correction too small (a smooth error is interpolated as steps); over-correcting by 1.7 takes
// the bed-like test operators from 22-26 to 12-16 iterations for 1e-8 (40 -> 33 at a random
// coefficient contrast of e^8). Below 2 the V-cycle stays a symmetric positive definite
// preconditioner (the scaled two-level correction contracts in the energy norm).
constexpr double coarseCorrectionScale = 1.7;

// f(i, j, k) for every cell of an n[0] x n[1] x n[2] grid, i fastest (the linear order)
template <class F>
void forEachCell(const std::array<int, 3>& n, F f) {
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) f(i, j, k);
}

}  // namespace

CartesianMultigrid::Level CartesianMultigrid::shape(std::array<int, 3> n) {
    Level l;
    l.n = n;
    l.stride = {1, n[0] + 2, static_cast<std::ptrdiff_t>(n[0] + 2) * (n[1] + 2)};
    l.padded = static_cast<std::size_t>(l.stride[2]) * (n[2] + 2);
    for (auto* v : {&l.diag, &l.invDiag, &l.upper[0], &l.upper[1], &l.upper[2], &l.x, &l.b, &l.r}) {
        v->assign(l.padded, 0.0);
    }
    return l;
}

CartesianMultigrid::CartesianMultigrid(std::array<int, 3> cells) {
    for (int a = 0; a < 3; ++a) {
        if (cells[a] < 1) {
            throw std::invalid_argument("CartesianMultigrid: " + std::to_string(cells[a]) +
                                        " cells along axis " + std::to_string(a) + ", at least 1 needed");
        }
    }
    fine_.cells = cells;
    fine_.diag.assign(fine_.size(), 0.0);
    for (auto& u : fine_.upper) u.assign(fine_.size(), 0.0);
    levels_.push_back(shape(cells));
    for (;;) {
        const std::array<int, 3> n = levels_.back().n;
        const std::size_t count = static_cast<std::size_t>(n[0]) * n[1] * n[2];
        if (count <= coarsestCells || (n[0] == 1 && n[1] == 1 && n[2] == 1)) break;
        levels_.push_back(shape({(n[0] + 1) / 2, (n[1] + 1) / 2, (n[2] + 1) / 2}));
    }
}

void CartesianMultigrid::loadFine() {
    Level& l = levels_.front();
    const auto& n = l.n;
    std::size_t c = 0;
    forEachCell(n, [&](int i, int j, int k) {
        const std::ptrdiff_t p = l.index(i, j, k);
        l.diag[p] = fine_.diag[c];
        // towards the upper face of an axis: no neighbour (the ghost's coefficient is 0)
        l.upper[0][p] = i + 1 < n[0] ? fine_.upper[0][c] : 0.0;
        l.upper[1][p] = j + 1 < n[1] ? fine_.upper[1][c] : 0.0;
        l.upper[2][p] = k + 1 < n[2] ? fine_.upper[2][c] : 0.0;
        ++c;
    });
}

// Galerkin with piecewise-constant prolongation: A_c = P^T A P sums the aggregate's diagonals,
// twice each coupling inside it, and the couplings across to the next aggregate.
void CartesianMultigrid::coarsen(const Level& f, Level& c) const {
    std::fill(c.diag.begin(), c.diag.end(), 0.0);
    for (auto& u : c.upper) std::fill(u.begin(), u.end(), 0.0);
    const auto& n = f.n;
    forEachCell(n, [&](int i, int j, int k) {
        const std::ptrdiff_t p = f.index(i, j, k);
        const std::ptrdiff_t q = c.index(i / 2, j / 2, k / 2);
        c.diag[q] += f.diag[p];
        const int at[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
            if (at[a] + 1 >= n[a]) continue;
            const double w = f.upper[a][p];
            if (at[a] / 2 == (at[a] + 1) / 2) {
                c.diag[q] += 2.0 * w;
            } else {
                c.upper[a][q] += w;
            }
        }
    });
}

void CartesianMultigrid::factorCoarsest() {
    const Level& l = levels_.back();
    const auto& n = l.n;
    const std::size_t m = static_cast<std::size_t>(n[0]) * n[1] * n[2];
    std::vector<double>& a = coarsestFactor_;
    a.assign(m * m, 0.0);
    auto linear = [&](int i, int j, int k) { return static_cast<std::size_t>(i + n[0] * (j + n[1] * k)); };
    forEachCell(n, [&](int i, int j, int k) {
        const std::size_t r = linear(i, j, k);
        const std::ptrdiff_t p = l.index(i, j, k);
        a[r * m + r] = l.diag[p];
        const int at[3] = {i, j, k};
        for (int ax = 0; ax < 3; ++ax) {
            if (at[ax] + 1 >= n[ax]) continue;
            const std::size_t s = r + (ax == 0 ? 1 : ax == 1 ? static_cast<std::size_t>(n[0])
                                                             : static_cast<std::size_t>(n[0]) * n[1]);
            a[r * m + s] = a[s * m + r] = l.upper[ax][p];
        }
    });
    // LDL^T in place (no pivoting: the operator is definite). A pivot below 1e-12 of the largest
    // diagonal is a singular operator's zero in round-off (a closed box without a fixed value).
    double scale = 0.0;
    for (std::size_t j = 0; j < m; ++j) scale = std::max(scale, std::abs(a[j * m + j]));
    double sign = 0.0;
    for (std::size_t j = 0; j < m; ++j) {
        double d = a[j * m + j];
        for (std::size_t k = 0; k < j; ++k) d -= a[j * m + k] * a[j * m + k] * a[k * m + k];
        if (!(std::abs(d) > 1e-12 * scale) || (sign != 0.0 && d * sign < 0.0)) {
            throw std::domain_error("CartesianMultigrid: the coarsest level (" + std::to_string(m) +
                                    " cells) is singular or indefinite: the operator must be definite");
        }
        sign = d > 0.0 ? 1.0 : -1.0;
        a[j * m + j] = d;
        for (std::size_t i = j + 1; i < m; ++i) {
            double v = a[i * m + j];
            for (std::size_t k = 0; k < j; ++k) v -= a[i * m + k] * a[j * m + k] * a[k * m + k];
            a[i * m + j] = v / d;
        }
    }
}

void CartesianMultigrid::setup() {
    loadFine();
    for (std::size_t l = 1; l < levels_.size(); ++l) coarsen(levels_[l - 1], levels_[l]);
    for (Level& l : levels_) {
        for (std::size_t p = 0; p < l.padded; ++p) l.invDiag[p] = l.diag[p] != 0.0 ? 1.0 / l.diag[p] : 0.0;
    }
    factorCoarsest();
}

void CartesianMultigrid::solveCoarsest(Level& l) {
    const auto& n = l.n;
    const std::size_t m = static_cast<std::size_t>(n[0]) * n[1] * n[2];
    const std::vector<double>& a = coarsestFactor_;
    std::vector<double>& y = coarsestWork_;   // no allocation per V-cycle
    y.resize(m);
    std::size_t r = 0;
    forEachCell(n, [&](int i, int j, int k) { y[r++] = l.b[l.index(i, j, k)]; });
    for (std::size_t i = 0; i < m; ++i) {
        for (std::size_t k = 0; k < i; ++k) y[i] -= a[i * m + k] * y[k];
    }
    for (std::size_t i = 0; i < m; ++i) y[i] /= a[i * m + i];
    for (std::size_t i = m; i-- > 0;) {
        for (std::size_t k = i + 1; k < m; ++k) y[i] -= a[k * m + i] * y[k];
    }
    r = 0;
    forEachCell(n, [&](int i, int j, int k) { l.x[l.index(i, j, k)] = y[r++]; });
}

namespace {
// sum over the 6 neighbours of A_pq x_q (a ghost neighbour has coefficient 0 and x 0)
inline double offDiagonal(const double* wx, const double* wy, const double* wz, const double* x, std::ptrdiff_t p,
                          std::ptrdiff_t sy, std::ptrdiff_t sz) {
    return wx[p - 1] * x[p - 1] + wx[p] * x[p + 1] + wy[p - sy] * x[p - sy] + wy[p] * x[p + sy] +
           wz[p - sz] * x[p - sz] + wz[p] * x[p + sz];
}
}  // namespace

void CartesianMultigrid::forwardGaussSeidel(Level& l) const {
    const double *wx = l.upper[0].data(), *wy = l.upper[1].data(), *wz = l.upper[2].data();
    const double *b = l.b.data(), *inv = l.invDiag.data();
    double* x = l.x.data();
    const std::ptrdiff_t sy = l.stride[1], sz = l.stride[2];
    for (int k = 0; k < l.n[2]; ++k)
        for (int j = 0; j < l.n[1]; ++j) {
            const std::ptrdiff_t row = l.index(0, j, k);
            for (std::ptrdiff_t p = row; p < row + l.n[0]; ++p) {
                // x[p - 1], just updated, enters last: the sweep's chain of dependent
                // operations is one multiply-subtract per cell, not the whole sum
                const double others = wx[p] * x[p + 1] + wy[p - sy] * x[p - sy] + wy[p] * x[p + sy] +
                                      wz[p - sz] * x[p - sz] + wz[p] * x[p + sz];
                x[p] = (b[p] - others - wx[p - 1] * x[p - 1]) * inv[p];
            }
        }
}

void CartesianMultigrid::backwardGaussSeidel(Level& l) const {
    const double *wx = l.upper[0].data(), *wy = l.upper[1].data(), *wz = l.upper[2].data();
    const double *b = l.b.data(), *inv = l.invDiag.data();
    double* x = l.x.data();
    const std::ptrdiff_t sy = l.stride[1], sz = l.stride[2];
    for (int k = l.n[2]; k-- > 0;)
        for (int j = l.n[1]; j-- > 0;) {
            const std::ptrdiff_t row = l.index(0, j, k);
            for (std::ptrdiff_t p = row + l.n[0]; p-- > row;) {
                const double others = wx[p - 1] * x[p - 1] + wy[p - sy] * x[p - sy] + wy[p] * x[p + sy] +
                                      wz[p - sz] * x[p - sz] + wz[p] * x[p + sz];
                x[p] = (b[p] - others - wx[p] * x[p + 1]) * inv[p];
            }
        }
}

void CartesianMultigrid::residual(Level& l) const {
    const double *wx = l.upper[0].data(), *wy = l.upper[1].data(), *wz = l.upper[2].data();
    const double *b = l.b.data(), *d = l.diag.data(), *x = l.x.data();
    double* r = l.r.data();
    const std::ptrdiff_t sy = l.stride[1], sz = l.stride[2];
    for (int k = 0; k < l.n[2]; ++k)
        for (int j = 0; j < l.n[1]; ++j) {
            const std::ptrdiff_t row = l.index(0, j, k);
            for (std::ptrdiff_t p = row; p < row + l.n[0]; ++p) {
                r[p] = b[p] - d[p] * x[p] - offDiagonal(wx, wy, wz, x, p, sy, sz);
            }
        }
}

void CartesianMultigrid::vcycle(std::size_t level) {
    Level& l = levels_[level];
    if (level + 1 == levels_.size()) {
        solveCoarsest(l);
        return;
    }
    std::fill(l.x.begin(), l.x.end(), 0.0);
    forwardGaussSeidel(l);
    residual(l);
    Level& c = levels_[level + 1];
    std::fill(c.b.begin(), c.b.end(), 0.0);
    forEachCell(l.n, [&](int i, int j, int k) { c.b[c.index(i / 2, j / 2, k / 2)] += l.r[l.index(i, j, k)]; });
    vcycle(level + 1);
    forEachCell(l.n, [&](int i, int j, int k) {
        l.x[l.index(i, j, k)] += coarseCorrectionScale * c.x[c.index(i / 2, j / 2, k / 2)];
    });
    backwardGaussSeidel(l);
}

void CartesianMultigrid::multiply(const double* x, double* y) const {
    const auto& n = fine_.cells;
    const std::ptrdiff_t sx = 1, sy = n[0], sz = static_cast<std::ptrdiff_t>(n[0]) * n[1];
    std::size_t c = 0;
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i, ++c) {
                double v = fine_.diag[c] * x[c];
                if (i > 0) v += fine_.upper[0][c - sx] * x[c - sx];
                if (i + 1 < n[0]) v += fine_.upper[0][c] * x[c + sx];
                if (j > 0) v += fine_.upper[1][c - sy] * x[c - sy];
                if (j + 1 < n[1]) v += fine_.upper[1][c] * x[c + sy];
                if (k > 0) v += fine_.upper[2][c - sz] * x[c - sz];
                if (k + 1 < n[2]) v += fine_.upper[2][c] * x[c + sz];
                y[c] = v;
            }
}

void CartesianMultigrid::precondition(const double* r, double* z) {
    Level& l = levels_.front();
    std::size_t c = 0;
    forEachCell(l.n, [&](int i, int j, int k) { l.b[l.index(i, j, k)] = r[c++]; });
    vcycle(0);
    c = 0;
    forEachCell(l.n, [&](int i, int j, int k) { z[c++] = l.x[l.index(i, j, k)]; });
}

}  // namespace ligfoam::numerics
