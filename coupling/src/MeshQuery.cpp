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
    int boxes[3];
    for (int a = 0; a < 3; ++a) {
        boxes[a] = static_cast<int>(range.upper[a] - range.lower[a] + 1);
        if (boxes[a] < 1) return;
    }
    if (boxes[0] > sphereBlockMaxBoxes || boxes[1] > sphereBlockMaxBoxes || boxes[2] > sphereBlockMaxBoxes) {
        // cells much smaller than the sphere: box by box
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
        return;
    }
    // The block of cells the sphere's bounding box touches, in one call: the cells share their
    // faces' orthant values (the same volumes as cellBox + sphereBoxVolume: bit for bit from
    // sphereBlockVolumes, to a few 1e-16 of the sphere volume from sphereSplitVolumes).
    constexpr int maxPlanes = sphereBlockMaxBoxes + 1;
    double planeStore[3][maxPlanes];
    const double* planes[3] = {planeStore[0], planeStore[1], planeStore[2]};
    const AxisAlignedBox first = grid_.cellBox(range.lower[0], range.lower[1], range.lower[2]);
    const AxisAlignedBox last = grid_.cellBox(range.upper[0], range.upper[1], range.upper[2]);
    for (int a = 0; a < 3; ++a) {
        // the planes exactly as cellBox computes them: lower + spacing * index, the domain's own
        // upper coordinate for the last face
        planeStore[a][0] = first.lower[a];
        for (int p = 1; p < boxes[a]; ++p) {
            planeStore[a][p] = grid_.lower()[a] + grid_.spacing()[a] * static_cast<double>(range.lower[a] + p);
        }
        planeStore[a][boxes[a]] = last.upper[a];
    }
    double volumes[sphereBlockMaxBoxes * sphereBlockMaxBoxes * sphereBlockMaxBoxes];
    // a sphere narrower than the cells: caps, wedges and a corner at its (at most 3) cut planes
    if (!sphereSplitVolumes(c, r, planes, boxes, volumes)) {
        sphereBlockVolumes(c, r, planes, boxes, volumes);
    }
    for (int k = 0; k < boxes[2]; ++k) {
        for (int j = 0; j < boxes[1]; ++j) {
            for (int i = 0; i < boxes[0]; ++i) {
                const std::int64_t linear = grid_.linearIndex(range.lower[0] + i, range.lower[1] + j, range.lower[2] + k);
                const std::int64_t cell = localCell_.empty() ? linear : localCell_[linear];
                if (cell < 0) continue;
                const double v = volumes[i + boxes[0] * (j + boxes[1] * k)];
                if (v > 0.0) {
                    // member by member: a braced temporary is copied with one 16-byte load of
                    // two 8-byte stores (a store-forwarding stall on x86)
                    CellOverlap& o = out.emplace_back();
                    o.cell = cell;
                    o.volume = v;
                }
            }
        }
    }
}

}  // namespace ligfoam::coupling
