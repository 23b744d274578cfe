#pragma once
// A uniform, axis-aligned Cartesian grid: the bed's CFD mesh (blockMesh of one hex block), the
// analysis grid and the TFM mesh are all of this kind. Cells are numbered i + nx (j + ny k), the
// order of blockMesh's cells for a single block.
#include <array>
#include <cstdint>

#include "coupling/SphereBoxVolume.hpp"

namespace ligfoam::coupling {

// floor(x) as a cell index, for finite x within the index range: std::floor is a libm call on
// the x86-64 baseline (no SSE4.1 roundsd), and the exchange floors six coordinates per particle.
inline std::int64_t floorIndex(double x) {
    const auto truncated = static_cast<std::int64_t>(x);   // towards zero
    return truncated - static_cast<std::int64_t>(x < static_cast<double>(truncated));
}

struct IndexRange {
    std::array<std::int64_t, 3> lower;  // first cell index per axis (inclusive)
    std::array<std::int64_t, 3> upper;  // last cell index per axis (inclusive); empty if upper < lower
};

class CartesianGrid {
public:
    // `lower`, `upper`: the domain [m]; `cells`: cells per axis (>= 1). Throws std::invalid_argument.
    CartesianGrid(const Point3& lower, const Point3& upper, const std::array<std::int64_t, 3>& cells);

    const Point3& lower() const { return lower_; }
    const Point3& upper() const { return upper_; }
    const std::array<std::int64_t, 3>& cells() const { return cells_; }
    const Point3& spacing() const { return spacing_; }
    std::int64_t cellCount() const { return cells_[0] * cells_[1] * cells_[2]; }
    double cellVolume() const { return spacing_[0] * spacing_[1] * spacing_[2]; }

    std::int64_t linearIndex(std::int64_t i, std::int64_t j, std::int64_t k) const {
        return i + cells_[0] * (j + cells_[1] * k);
    }
    std::array<std::int64_t, 3> cellIndices(std::int64_t linear) const;
    AxisAlignedBox cellBox(std::int64_t i, std::int64_t j, std::int64_t k) const;
    Point3 cellCentre(std::int64_t linear) const;

    // Cells whose boxes may intersect the axis-aligned box [lo, hi], clamped to the grid.
    IndexRange cellsOverlapping(const Point3& lo, const Point3& hi) const;
    // The cell holding `point`, clamped to the grid (points on the boundary belong to the cell inside).
    std::array<std::int64_t, 3> cellContaining(const Point3& point) const;

private:
    Point3 lower_, upper_, spacing_;
    std::array<std::int64_t, 3> cells_;
};

}  // namespace ligfoam::coupling
