#pragma once
// The CFD mesh as the coupling core sees it: local cells, their volumes, and the cells a sphere
// overlaps with the exact overlap volumes. foam-side implements it for an OpenFOAM mesh (a
// CartesianGrid plus the map from grid cells to the rank's local cells); tests implement it
// directly. No OpenFOAM type crosses this interface.
#include <cstdint>
#include <vector>

#include "coupling/CartesianGrid.hpp"

namespace ligfoam::coupling {

struct CellOverlap {
    std::int64_t cell;  // local cell index
    double volume;      // overlap of the sphere with the cell [m^3]
};

class MeshQuery {
public:
    virtual ~MeshQuery() = default;
    virtual std::int64_t localCellCount() const = 0;
    virtual double cellVolume(std::int64_t cell) const = 0;
    // The whole (global) fluid domain: the part of a sphere outside it is shared among the cells
    // it overlaps, so every particle's volume is counted once in full.
    virtual AxisAlignedBox domain() const = 0;
    // Appends to `out` every local cell the sphere overlaps, with the exact overlap volume.
    virtual void sphereOverlaps(const Point3& centre, double radius, std::vector<CellOverlap>& out) const = 0;
};

// A CartesianGrid whose cells are local cells localCell[linearIndex] (-1: not on this rank).
// With an empty map, every grid cell is local and local index = linear index.
class GridMeshQuery final : public MeshQuery {
public:
    explicit GridMeshQuery(CartesianGrid grid, std::vector<std::int64_t> localCell = {});
    std::int64_t localCellCount() const override { return localCount_; }
    double cellVolume(std::int64_t) const override { return grid_.cellVolume(); }
    AxisAlignedBox domain() const override { return {grid_.lower(), grid_.upper()}; }
    void sphereOverlaps(const Point3& centre, double radius, std::vector<CellOverlap>& out) const override;
    const CartesianGrid& grid() const { return grid_; }

private:
    CartesianGrid grid_;
    std::vector<std::int64_t> localCell_;
    std::int64_t localCount_;
};

}  // namespace ligfoam::coupling
