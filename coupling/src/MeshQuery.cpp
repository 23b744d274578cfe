#include "coupling/MeshQuery.hpp"

#include <algorithm>
#include <stdexcept>

namespace ligfoam::coupling {

GridMeshQuery::GridMeshQuery(CartesianGrid grid, std::vector<std::int64_t> localCell)
    : grid_(std::move(grid)), localCell_(std::move(localCell)), localCount_(0) {
    if (localCell_.empty()) {
        localCount_ = grid_.cellCount();
    } else {
        if (static_cast<std::int64_t>(localCell_.size()) != grid_.cellCount()) {
            throw std::invalid_argument("GridMeshQuery: the local-cell map needs one entry per grid cell");
        }
        localCount_ = 1 + *std::max_element(localCell_.begin(), localCell_.end());
    }
}

void GridMeshQuery::sphereOverlaps(const Point3& c, double r, std::vector<CellOverlap>& out) const {
    const IndexRange range = grid_.cellsOverlapping({c[0] - r, c[1] - r, c[2] - r}, {c[0] + r, c[1] + r, c[2] + r});
    for (std::int64_t k = range.lower[2]; k <= range.upper[2]; ++k) {
        for (std::int64_t j = range.lower[1]; j <= range.upper[1]; ++j) {
            for (std::int64_t i = range.lower[0]; i <= range.upper[0]; ++i) {
                const std::int64_t linear = grid_.linearIndex(i, j, k);
                const std::int64_t cell = localCell_.empty() ? linear : localCell_[linear];
                if (cell < 0) continue;
                const double v = sphereBoxVolume(c, r, grid_.cellBox(i, j, k));
                if (v > 0.0) out.push_back({cell, v});
            }
        }
    }
}

}  // namespace ligfoam::coupling
