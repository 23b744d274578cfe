#pragma once
// A multigrid V-cycle for a symmetric 7-point operator on a uniform Cartesian grid, as the
// preconditioner of conjugate gradients: the gas pressure equation of the coupled solver on its
// grid (45 x 60 x 3 cells on the full bed; foam-side cartesianMGPreconditioner), where
// OpenFOAM's GAMG spends most of a V-cycle on its general face addressing. Here the levels
// are structured arrays: aggregates of 2 x 2 x 2 cells (an axis of one cell stays one), Galerkin
// coarse operators (the aggregates' sums: 7-point again), a symmetric V-cycle (forward
// Gauss-Seidel before the coarse correction, backward after), a dense LDL^T on the coarsest
// level. Definite operators of either sign (OpenFOAM's laplacian is negative definite).
#include <array>
#include <cstddef>
#include <vector>

namespace ligfoam::numerics {

// The operator on nx * ny * nz cells, linear index i + nx (j + ny k): diag[c] = A_cc and
// upper[a][c] = A_{c, c + e_a} = A_{c + e_a, c} (unused, and ignored, on the upper face of axis a).
struct CartesianStencil {
    std::array<int, 3> cells{};
    std::vector<double> diag;
    std::array<std::vector<double>, 3> upper;
    std::size_t size() const { return static_cast<std::size_t>(cells[0]) * cells[1] * cells[2]; }
};

class CartesianMultigrid {
public:
    // Throws std::invalid_argument for a cell count < 1 on any axis.
    explicit CartesianMultigrid(std::array<int, 3> cells);

    // The operator: fill stencil(), then setup() builds the coarse levels (a new operator on the
    // same grid: fill and setup again). setup() throws std::domain_error if the coarsest level
    // is singular or indefinite.
    CartesianStencil& stencil() { return fine_; }
    void setup();

    // y = A x (linear indices)
    void multiply(const double* x, double* y) const;
    // z = M^-1 r: one V-cycle from z = 0
    void precondition(const double* r, double* z);

    int levels() const { return static_cast<int>(levels_.size()); }

private:
    struct Level {
        std::array<int, 3> n{};        // cells per axis
        std::array<std::ptrdiff_t, 3> stride{};   // of the padded arrays (one ghost layer)
        std::size_t padded = 0;
        std::vector<double> diag, invDiag;
        std::array<std::vector<double>, 3> upper;   // padded; 0 towards a ghost
        std::vector<double> x, b, r;                // padded work arrays (ghosts stay 0)
        std::ptrdiff_t index(int i, int j, int k) const {
            return (i + 1) * stride[0] + (j + 1) * stride[1] + (k + 1) * stride[2];
        }
    };
    static Level shape(std::array<int, 3> n);
    void loadFine();
    void coarsen(const Level& fine, Level& coarse) const;
    void factorCoarsest();
    void solveCoarsest(Level& l);
    void forwardGaussSeidel(Level& l) const;
    void backwardGaussSeidel(Level& l) const;
    void residual(Level& l) const;   // r = b - A x
    void vcycle(std::size_t level);

    CartesianStencil fine_;
    std::vector<Level> levels_;
    std::vector<double> coarsestFactor_;   // dense LDL^T, row-major (L below, D on the diagonal)
    std::vector<double> coarsestWork_;     // its right-hand side and solution
};

}  // namespace ligfoam::numerics
