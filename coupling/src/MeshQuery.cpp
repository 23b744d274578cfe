#include "coupling/MeshQuery.hpp"

#include "coupling/UnitBallPrimitives.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ligfoam::coupling {

GridMeshQuery::GridMeshQuery(CartesianGrid grid, std::vector<std::int64_t> localCell)
    : grid_(std::move(grid)), localCell_(std::move(localCell)), localCount_(0) {
    for (int a = 0; a < 3; ++a) inverseSpacing_[a] = 1.0 / grid_.spacing()[a];
    if (localCell_.empty()) {
        localCount_ = grid_.cellCount();
    } else {
        if (static_cast<std::int64_t>(localCell_.size()) != grid_.cellCount()) {
            throw std::invalid_argument("GridMeshQuery: the local-cell map needs one entry per grid cell");
        }
        localCount_ = 1 + *std::max_element(localCell_.begin(), localCell_.end());
        // The identity (a serial blockMesh grid) as no map: the weights then skip a gather per
        // entry.
        bool identity = true;
        for (std::size_t c = 0; c < localCell_.size() && identity; ++c) {
            identity = localCell_[c] == static_cast<std::int64_t>(c);
        }
        if (identity) localCell_.clear();
    }
}

double MeshQuery::sphereOverlapsInDomain(const Point3& centre, double radius, std::vector<CellOverlap>& out) const {
    sphereOverlaps(centre, radius, out);
    return sphereBoxVolume(centre, radius, domain());
}

namespace {

// One axis of a sphere narrower than the cells: the one or two cells of its range and the one
// plane that may cut it there (the face between the two cells, or the domain wall the range was
// clamped at), as a distance from the centre in radii.
struct NarrowAxis {
    std::int64_t firstCell;   // first cell index of the range
    int cells;                // 1 or 2
    double distance;          // |plane - centre| / radius, at most 1 (1: no cut)
    int side[2];              // per cell of the range: 0 on the centre's side of the plane, 1 beyond
    bool wall;                // the plane is a domain wall: what lies beyond it is outside the domain
};

// false: this axis needs the general path (more than two cells in reach, a wall and a face or
// both walls, an empty range). The range is cellsOverlapping's and the planes are cellBox's
// (lower + h index, the domain's own coordinate for a wall), but with products by 1/h and 1/r
// for the divisions (one division per sphere instead of nine): a floor may then differ at an
// exact cell boundary, and a plane offset by an ulp. Neither matters beyond round-off: a cell the
// sphere does not reach gets a zero volume (dropped), and what a one-plane split drops is the
// sliver a face may cut off a sphere that the floor placed on the other side of it (below 1e-26
// of the sphere volume, from rounding of coordinates ~0.1 m).
// Branch-free (the plane picked from an array, bools combined with & and |, max for the
// distance): each case occurs at random from sphere to sphere, and the ternaries GCC turned into
// jumps mispredicted about once per axis.
inline bool narrowAxis(double c, double r, double invR, double lower, double upper, double h, double invH,
                       std::int64_t n, NarrowAxis& ax) {
    const std::int64_t f = floorIndex((c - r - lower) * invH);
    const std::int64_t l = floorIndex((c + r - lower) * invH);
    const std::int64_t first = std::max<std::int64_t>(0, f), last = std::min(n - 1, l);
    const bool belowWall = f < 0, aboveWall = l > n - 1;
    const bool two = last == first + 1;
    const bool wall = (!two) & (belowWall | aboveWall);
    const bool cut = two | belowWall | aboveWall;
    // the face between the two cells, the lower wall, or the upper wall (also when nothing cuts:
    // the distance is then set to 1)
    const double planes[3] = {lower + h * static_cast<double>(first + 1), lower, upper};
    const double offset = (planes[static_cast<int>(!two) * (2 - static_cast<int>(belowWall))] - c) * invR;
    // the plane is the upper face of the range's first cell, except a lower wall (its lower face)
    const bool lowerWall = wall & belowWall;
    const bool firstOnCentreSide = (!cut) | (lowerWall & (offset <= 0.0)) | ((!lowerWall) & (offset >= 0.0));
    ax.firstCell = first;
    ax.cells = 1 + static_cast<int>(two);
    ax.distance = std::max(std::min(std::abs(offset), 1.0), static_cast<double>(!cut));   // in [0, 1]; 1 if no cut
    ax.side[0] = static_cast<int>(!firstOnCentreSide);
    ax.side[1] = static_cast<int>(firstOnCentreSide);
    ax.wall = wall;
    return (last >= first) & (last <= first + 1) & !(two & (belowWall | aboveWall)) & !(belowWall & aboveWall);
}

}  // namespace

int GridMeshQuery::narrowSphereWeights(const Point3& c, double r, std::int64_t* cell, double* weight,
                                       double& inDomain) const {
    const double invR = 1.0 / r;
    NarrowAxis ax[3];
    bool narrow = true;
    for (int a = 0; a < 3; ++a) {
        narrow &= narrowAxis(c[a], r, invR, grid_.lower()[a], grid_.upper()[a], grid_.spacing()[a], inverseSpacing_[a],
                             grid_.cells()[a], ax[a]);
    }
    if (!narrow) return -1;
    // sphereSplitVolumes' pieces, with the first-quadrant arctangent (a few 1e-16 from std::atan2's)
    const double d[3] = {ax[0].distance, ax[1].distance, ax[2].distance};
    double piece[8];
    unit_ball_primitives::splitPieces(d, piece, unit_ball_primitives::firstQuadrantAtan2);
    const double r3 = r * r * r;
    // volume[fx | 2 fy | 4 fz] of the piece on sides f; any index with bit 3 set: no cell (0)
    double volume[16] = {};
    for (int p = 0; p < 8; ++p) volume[p] = std::max(0.0, piece[p]) * r3;
    // Per axis and cell of the range (0, 1): the piece-index bit and the linear-index offset; a
    // second cell the range does not have gets bit 3 (volume 0) and offset 0 (a valid index).
    int bit[3][2];
    std::int64_t offset[3][2];
    const std::int64_t stride[3] = {1, grid_.cells()[0], grid_.cells()[0] * grid_.cells()[1]};
    for (int a = 0; a < 3; ++a) {
        const bool two = ax[a].cells == 2;
        bit[a][0] = ax[a].side[0] << a;
        bit[a][1] = two ? ax[a].side[1] << a : 8;
        offset[a][0] = 0;
        offset[a][1] = two ? stride[a] : 0;
    }
    // The 2 x 2 x 2 candidates with fixed trip counts and a branch-free compaction (every slot is
    // written, the count advances by the kept ones): a loop over 1 or 2 cells per axis (at
    // random) would mispredict its exits. The order is blockOverlaps' (i fastest), so the
    // exchange sums in that order. A cell of another rank is -1 in the map: not kept.
    const std::int64_t* map = localCell_.empty() ? nullptr : localCell_.data();
    const std::int64_t base = grid_.linearIndex(ax[0].firstCell, ax[1].firstCell, ax[2].firstCell);
    double inside = 0.0;
    int count = 0;
    // The compaction writes slots 0 .. count only; the rest still hold the caller's last values
    // (garbage in reused storage) and are scaled below with the kept ones: zero them first (an
    // overflow there stopped a 2-rank run under OpenFOAM's FPE trap).
    std::fill(weight, weight + narrowMaxOverlaps, 0.0);
    for (int k = 0; k < 2; ++k) {
        for (int j = 0; j < 2; ++j) {
            for (int i = 0; i < 2; ++i) {
                const std::int64_t linear = base + offset[0][i] + offset[1][j] + offset[2][k];
                const std::int64_t local = map != nullptr ? map[linear] : linear;
                const double v = volume[bit[0][i] | bit[1][j] | bit[2][k]];
                inside += v;
                cell[count] = local;
                weight[count] = v;
                count += static_cast<int>((v > 0.0) & (local >= 0));
            }
        }
    }
    // no wall cut: the whole sphere, exactly sphereBoxVolume's value for a contained sphere
    const double candidates[2] = {unit_ball_primitives::unitBallVolume * r3, inside};
    inDomain = candidates[static_cast<int>(ax[0].wall | ax[1].wall | ax[2].wall)];
    // one division; the products differ from volume / inDomain by an ulp at most. A sphere with
    // nothing inside the domain (inDomain 0: the caller reports it) must not divide by zero.
    const double perVolume = 1.0 / (inDomain > 0.0 ? inDomain : 1.0);
    for (int n = 0; n < narrowMaxOverlaps; ++n) weight[n] *= perVolume;
    return count;
}

void GridMeshQuery::sphereOverlaps(const Point3& c, double r, std::vector<CellOverlap>& out) const {
    sphereOverlapsInDomain(c, r, out);
}

double GridMeshQuery::sphereOverlapsInDomain(const Point3& c, double r, std::vector<CellOverlap>& out) const {
    std::int64_t cell[narrowMaxOverlaps];
    double weight[narrowMaxOverlaps];
    double inDomain;
    const int count = narrowSphereWeights(c, r, cell, weight, inDomain);
    if (count < 0) {
        blockOverlaps(c, r, out);
        return sphereBoxVolume(c, r, domain());
    }
    for (int n = 0; n < count; ++n) out.push_back({cell[n], weight[n] * inDomain});
    return inDomain;
}

void GridMeshQuery::blockOverlaps(const Point3& c, double r, std::vector<CellOverlap>& out) const {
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
