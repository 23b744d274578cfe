#pragma once
// Thickness-averaged bed fields on the x-y grid of docs/physics.md §3 (W/nx x H/ny cells), the common
// ground of the DEM/TFM comparison (no I/O).
//
// - DEM: ColumnBinner bins one frame of particles: alpha_s of a column cell = particle volume
//   inside the cell box [x0,x1] x [y0,y1] x (whole thickness) / cell volume, from the exact
//   sphere-box intersection (coupling/SphereBoxVolume); the solids velocity is volume-weighted,
//   sum_i V_ic v_i / sum_i V_ic (V_ic: volume of particle i inside cell c). The outer cells
//   extend to infinity beyond the walls, so every particle's volume is counted.
// - TFM: thicknessAverage() of the nz layers of a field snapshot: alpha_s the mean over the
//   layers (equal volumes), the solids velocity alpha-weighted, sum_k alpha_k U_k / sum_k alpha_k,
//   the continuum analogue of the DEM's volume weighting.
// Cells with no solids get velocity 0 and carry no weight in time averages.
#include "analysis/SlabGrid.hpp"
#include "analysis/WallSampler.hpp"   // ParticleFrameView

#include <cstddef>
#include <vector>

namespace ligfoam::analysis {

struct PlaneGrid {
    int nx = 0;
    int ny = 0;
    double dx = 0.0;   // [m]
    double dy = 0.0;   // [m]
    std::size_t cells() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
    std::size_t cell(int ix, int iy) const { return static_cast<std::size_t>(iy) * nx + ix; }
    double centreX(int ix) const { return (ix + 0.5) * dx; }
    double centreY(int iy) const { return (iy + 0.5) * dy; }
    double width() const { return nx * dx; }
    double height() const { return ny * dy; }
};

// One frame; arrays of grid.cells(), row-major (index iy * nx + ix).
struct PlaneFrame {
    double time = 0.0;                    // [s]
    std::vector<double> solidsFraction;   // alpha_s [1]
    std::vector<double> velocityX;        // solids velocity [m/s]
    std::vector<double> velocityY;        // [m/s]
    void resize(std::size_t n) {
        solidsFraction.assign(n, 0.0);
        velocityX.assign(n, 0.0);
        velocityY.assign(n, 0.0);
    }
};

class ColumnBinner {
public:
    // grid.nx, grid.ny, grid.dx, grid.dy and the bed thickness come from `grid` (slabs unused).
    explicit ColumnBinner(const SlabGrid& grid);
    const PlaneGrid& plane() const { return plane_; }
    void bin(const ParticleFrameView& particles, double time, PlaneFrame& out) const;

private:
    PlaneGrid plane_;
    double thickness_;
};

// Layers of a 3-D snapshot, (nz x ny x nx) for alpha and (nz x ny x nx x 3) for U, to a plane frame.
void thicknessAverage(const PlaneGrid& grid, int nz, const std::vector<double>& alpha3d,
                      const std::vector<double>& velocity3d, double time, PlaneFrame& out);

}  // namespace ligfoam::analysis
