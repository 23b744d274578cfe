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
    // sphereOverlaps, returning V(sphere ∩ domain()) [m^3], the exchange weights' denominator
    // (the same on every rank). This default: sphereBoxVolume with domain(). A mesh that cuts the
    // sphere at the domain walls anyway may return the sum of its pieces inside instead (equal to
    // a few 1e-16 of the sphere volume).
    virtual double sphereOverlapsInDomain(const Point3& centre, double radius, std::vector<CellOverlap>& out) const;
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
    // A sphere narrower than the cells (at most one cut plane per axis: the usual case) by the
    // split kernel directly on the grid, its in-domain volume from the same pieces; any other
    // sphere by the block kernel and sphereBoxVolume.
    double sphereOverlapsInDomain(const Point3& centre, double radius, std::vector<CellOverlap>& out) const override;
    // The hot path of computeExchangeWeights for a narrow sphere: the caller provides
    // narrowMaxOverlaps slots of cell[] and weight[], the first `count` receive the overlaps
    // (weight = volume / inDomain to an ulp), later ones may be overwritten (weight[] with 0);
    // returns count; -1 (nothing written) for a sphere that needs
    // sphereOverlapsInDomain. If inDomain is not > 0 the sphere lies outside the domain and the
    // weights are meaningless.
    static constexpr int narrowMaxOverlaps = 8;
    int narrowSphereWeights(const Point3& centre, double radius, std::int64_t* cell, double* weight,
                            double& inDomain) const;
    const CartesianGrid& grid() const { return grid_; }
    // localCell[linearIndex] of the constructor; empty: every grid cell is local (local = linear),
    // also when the constructor was given that identity map
    const std::vector<std::int64_t>& localCellMap() const { return localCell_; }

private:
    // cellsOverlapping, then sphereSplitVolumes or sphereBlockVolumes (or box by box) on the block
    void blockOverlaps(const Point3& centre, double radius, std::vector<CellOverlap>& out) const;

    CartesianGrid grid_;
    Point3 inverseSpacing_;   // 1 / spacing per axis [1/m]
    std::vector<std::int64_t> localCell_;
    std::int64_t localCount_;
};

}  // namespace ligfoam::coupling
