#include "coupling/CartesianGrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ligfoam::coupling {

CartesianGrid::CartesianGrid(const Point3& lower, const Point3& upper, const std::array<std::int64_t, 3>& cells)
    : lower_(lower), upper_(upper), spacing_{}, cells_(cells) {
    for (int a = 0; a < 3; ++a) {
        if (!(upper[a] > lower[a]) || cells[a] < 1) {
            throw std::invalid_argument("CartesianGrid: axis " + std::to_string(a) + " needs upper > lower and >= 1 cell");
        }
        spacing_[a] = (upper[a] - lower[a]) / static_cast<double>(cells[a]);
    }
}

std::array<std::int64_t, 3> CartesianGrid::cellIndices(std::int64_t linear) const {
    const std::int64_t i = linear % cells_[0];
    const std::int64_t j = (linear / cells_[0]) % cells_[1];
    const std::int64_t k = linear / (cells_[0] * cells_[1]);
    return {i, j, k};
}

AxisAlignedBox CartesianGrid::cellBox(std::int64_t i, std::int64_t j, std::int64_t k) const {
    const std::array<std::int64_t, 3> ijk{i, j, k};
    AxisAlignedBox box{};
    for (int a = 0; a < 3; ++a) {
        box.lower[a] = lower_[a] + spacing_[a] * static_cast<double>(ijk[a]);
        // the last face is the domain's own coordinate, so boxes tile the domain exactly
        box.upper[a] = ijk[a] + 1 == cells_[a] ? upper_[a] : lower_[a] + spacing_[a] * static_cast<double>(ijk[a] + 1);
    }
    return box;
}

Point3 CartesianGrid::cellCentre(std::int64_t linear) const {
    const auto ijk = cellIndices(linear);
    const AxisAlignedBox b = cellBox(ijk[0], ijk[1], ijk[2]);
    return {0.5 * (b.lower[0] + b.upper[0]), 0.5 * (b.lower[1] + b.upper[1]), 0.5 * (b.lower[2] + b.upper[2])};
}

IndexRange CartesianGrid::cellsOverlapping(const Point3& lo, const Point3& hi) const {
    IndexRange r{};
    for (int a = 0; a < 3; ++a) {
        const std::int64_t first = floorIndex((lo[a] - lower_[a]) / spacing_[a]);
        const std::int64_t last = floorIndex((hi[a] - lower_[a]) / spacing_[a]);
        r.lower[a] = std::max<std::int64_t>(0, first);
        r.upper[a] = std::min<std::int64_t>(cells_[a] - 1, last);
    }
    return r;
}

std::array<std::int64_t, 3> CartesianGrid::cellContaining(const Point3& point) const {
    std::array<std::int64_t, 3> ijk{};
    for (int a = 0; a < 3; ++a) {
        const auto i = static_cast<std::int64_t>(std::floor((point[a] - lower_[a]) / spacing_[a]));
        ijk[a] = std::clamp<std::int64_t>(i, 0, cells_[a] - 1);
    }
    return ijk;
}

}  // namespace ligfoam::coupling
