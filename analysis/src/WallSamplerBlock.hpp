#pragma once
// WallSampler's per-sphere set-up, a block of rows at a time, vectorised across rows (internal
// to analysis/; WallSampler.cpp does the additions). For each row: the slab cell of the centre,
// the split of the sphere at the x and y cell faces it straddles (the four target columns,
// discard slots for the far pieces of an uncut axis), the whole ball's cap pieces, the band of
// the centre and which of the planes 0, D, Z - D, Z the sphere straddles. Branch-free, with
// every value kept in range for any input (NaN and huge coordinates give clamped cells; such
// rows are rejected by WallSampler before their values are used). Compiled with the flags of
// BallQuartersBatch.cpp, in the same three instruction-set variants (same bits in each).
#include "analysis/BallQuartersBatch.hpp"

#include <cstddef>
#include <cstdint>

namespace ligfoam::analysis::detail {

struct BlockGrid {
    double inverseDx, inverseDy, inverseDz, dx, dy;
    double width, height, thickness, frontTop, rearBottom;
    int nx, ny, slabs;
    std::uint32_t bandStride, discard;   // discard: the first discard slot (= nx * ny)
};

inline constexpr std::size_t setupBlock = 256;

// Flag bits of SphereSetup::flags.
inline constexpr std::int32_t flagGeneral = 1;    // not the quarters' case: boxes (side walls, two faces)
inline constexpr std::int32_t flagBothCut = 2;    // straddles an x and a y face
inline constexpr std::int32_t flagCutX = 4;
inline constexpr std::int32_t flagCutY = 8;
inline constexpr std::int32_t flagOutside = 16;   // centre outside the bed
inline constexpr int straddledShift = 8;          // bits 8-10: how many planes are straddled
inline constexpr int planeShift = 12;             // bits 12-13: which, when one

struct SphereSetup {
    std::int32_t slabCell[setupBlock];
    std::uint32_t column[4][setupBlock];   // nearNear, farNear, nearFar, farFar
    std::uint32_t centreBand[setupBlock];  // band offset into the band volumes
    std::int32_t flags[setupBlock];
    double xDistance[setupBlock], yDistance[setupBlock];   // in radii, 1 when uncut
    double r3[setupBlock], inverseRadius[setupBlock];
    double nearNear[setupBlock], farNear[setupBlock], nearFar[setupBlock];   // whole ball minus its wedge, [m^3]
    // When the sphere straddles one plane: the plane's distance from the centre in radii (at
    // most 1), the cap beyond it [m^3], and the band offsets the quarters beyond it move to
    // (target) and from (source). Otherwise values of plane 0, unused.
    double beyondDistance[setupBlock], beyondCap[setupBlock];
    std::uint32_t beyondTarget[setupBlock], beyondSource[setupBlock];
};

// Rows [0, n) of position (N x 3) and diameter, n <= setupBlock.
void setupSpheres(const BlockGrid& grid, const double* position, const double* diameter, std::size_t n,
                  SphereSetup& out);
void setupSpheres(ball_quarters::BatchIsa isa, const BlockGrid& grid, const double* position, const double* diameter,
                  std::size_t n, SphereSetup& out);

}  // namespace ligfoam::analysis::detail
