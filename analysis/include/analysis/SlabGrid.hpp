#pragma once
// The calibration grid of docs/physics.md §3: n_x = round(W / cell), n_y = round(H / cell) cells in
// x-y (tiling the bed exactly) and `slabs` virtual slabs of Z / slabs across the thickness.
// Slab 0 touches the front wall z = 0, slab slabs-1 the rear wall z = Z.
#include <cstddef>

namespace ligfoam::analysis {

struct BedSize {
    double width;       // W, x [m]
    double height;      // H, y (gravity -y) [m]
    double thickness;   // Z, z [m]
};

struct SlabGrid {
    BedSize bed{};
    int nx = 0;
    int ny = 0;
    int slabs = 0;
    double dx = 0.0;   // cell size in x [m]
    double dy = 0.0;   // cell size in y [m]
    double dz = 0.0;   // slab thickness Delta [m]

    // Throws CalibrationError if the bed size is not positive or a dimension holds no cell.
    static SlabGrid fromBed(const BedSize& bed, double nominalCellSize, int slabCount);

    std::size_t columnCells() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
    std::size_t column(int ix, int iy) const { return static_cast<std::size_t>(iy) * nx + ix; }
    std::size_t slabCell(int ix, int iy, int slab) const { return column(ix, iy) * slabs + slab; }
    double cellCentreY(int iy) const { return (iy + 0.5) * dy; }
};

}  // namespace ligfoam::analysis
