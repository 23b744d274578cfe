#pragma once
// GridMeshQuery::narrowSphereWeights for a block of spheres at a time (internal to coupling/;
// computeExchangeWeights' path on the grid: narrowBlockWeights, then writeNarrowRun for the runs
// of narrow spheres, the general query for the others). The per-sphere work is
// structure of arrays, vectorised across spheres: the three axes (cells, cut plane, side), the
// caps, the eight pieces and the 2 x 2 x 2 candidate volumes. The wedges and corners (about 0.36
// per sphere in the bed, at random) are collected into job arrays for the lane kernels of
// UnitBallBatch.hpp. Every operation is narrowSphereWeights' own, in its order, on the same
// values (the index arithmetic in doubles: exact below 2^53), compiled without contraction:
// the candidates, in-domain volumes and weights are the scalar path's bit for bit, in every
// instruction-set variant. Branch-free, and finite for any finite input (a sphere outside the
// domain or wider than the cells is flagged not narrow; its values are never used).
#include "coupling/UnitBallBatch.hpp"

#include <cstddef>
#include <cstdint>

namespace ligfoam::coupling::narrow_block {

// Spheres per block: the block's arrays (about 50 kB) stay in the first- and second-level caches
// (256 measured the same within noise, 64 about 8 % slower).
inline constexpr std::size_t blockSpheres = 128;

// The grid's axes as GridMeshQuery holds them; cell counts as doubles.
struct GridAxes {
    double lower[3], upper[3], spacing[3], inverseSpacing[3];
    double cells[3];
};

struct NarrowBlock {
    std::size_t n = 0;   // spheres in the block
    // Per sphere: 1 if every axis is narrow (at most two cells and one cut plane: the split
    // path), 0 if the sphere needs sphereOverlapsInDomain.
    double narrow[blockSpheres];
    // Per axis: the plane's distance from the centre in radii (1: no cut), the first cell of the
    // range, 1 if the range has two cells, 1 if its first cell lies beyond the plane.
    double distance[3][blockSpheres];
    double firstCell[3][blockSpheres];
    double twoCells[3][blockSpheres];
    double firstBeyond[3][blockSpheres];
    double wall[blockSpheres];   // 1 if a domain wall cuts the sphere
    double cap[3][blockSpheres];  // capPositive(distance) per axis, unit ball
    double radiusCubed[blockSpheres];
    // wedge[0, 1, 2][i]: of the axis pairs (x, y), (x, z), (y, z); corner[i]: of all three;
    // 0 where not cut (unit ball).
    double wedge[3][blockSpheres];
    double corner[blockSpheres];
    // candidate[m][i], m = i + 2 j + 4 k over the 2 x 2 x 2 cells from firstCell: the overlap
    // volume [m^3] (0 for a cell the range does not have); the sphere's in-domain volume, its
    // inverse (1 if not > 0), and the linear index of its first cell.
    double candidate[8][blockSpheres];
    double inDomain[blockSpheres];
    double perVolume[blockSpheres];
    double firstLinear[blockSpheres];
    // Scratch: the wedge and corner jobs of the block (their distances, the slot of wedge[][] or
    // corner[] each goes to); every slot may be written once past the last kept job.
    static constexpr std::size_t wedgeSlots = 3 * blockSpheres;
    struct Jobs {
        double wedgeA[wedgeSlots + 1], wedgeB[wedgeSlots + 1], wedgeValue[wedgeSlots];
        std::size_t wedgeOwner[wedgeSlots + 1];
        double cornerA[blockSpheres + 1], cornerB[blockSpheres + 1], cornerC[blockSpheres + 1];
        double cornerValue[blockSpheres];
        std::size_t cornerOwner[blockSpheres + 1];
    } jobs;
};

// The grid's linear-index strides and its local-cell map (localCell[linear], -1: another
// rank's; nullptr: local = linear), for writing the weights.
struct GridCells {
    std::int64_t stride[3];
    const std::int64_t* localCell;
};

// Spheres [0, n) of position (N x 3, [m]) and diameter [m], n <= blockSpheres: everything of
// `out`, with the variant `isa` (callers pass unit_ball_batch::selectedBatchIsa()).
void narrowBlockWeights(unit_ball_batch::BatchIsa isa, const GridAxes& grid, const double* position,
                        const double* diameter, std::size_t n, NarrowBlock& out);

// The weights of spheres q, q + 1, ... of the block while they are narrow with an in-domain
// volume > 0: each one's kept candidates (overlap > 0, local cell) in narrowSphereWeights' order
// and values, bit for bit, at cell[e], weight[e] on, e advanced by them and stored to ends[k]
// after sphere q + k. Every sphere may write all 8 slots from its e (the caller makes room for
// 8 per sphere). Returns how many spheres were written; the next one, if any, needs the general
// query or lies outside the domain. The AVX-512 variant compacts the 8 candidates with one
// compress per array; the others one candidate at a time, branch-free.
std::size_t writeNarrowRun(unit_ball_batch::BatchIsa isa, const GridCells& grid, const NarrowBlock& b, std::size_t q,
                           std::int64_t* cell, double* weight, std::size_t e, std::size_t* ends);

}  // namespace ligfoam::coupling::narrow_block
