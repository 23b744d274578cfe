#include "NarrowSphereBlock.hpp"

#include "coupling/UnitBallPrimitives.hpp"

#include <cmath>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

// Same flags as UnitBallBatch.cpp (coupling/CMakeLists.txt): no errno, no FP-exception
// semantics (selects instead of branches, vectorised), no contraction. The loops below are
// GridMeshQuery::narrowSphereWeights (MeshQuery.cpp) and narrowAxis, one sphere per lane: keep
// them in step with it (the unit tests compare the two bit for bit).

namespace ligfoam::coupling::narrow_block {

namespace {

#define LIGFOAM_LANE inline __attribute__((always_inline))

namespace ubp = unit_ball_primitives;

LIGFOAM_LANE double one(bool condition) { return condition ? 1.0 : 0.0; }

// floorIndex (CartesianGrid.hpp) in doubles, exact for |x| < 2^51: x + 1.5 * 2^52 lies in
// [2^52, 2^53), where the spacing of doubles is 1, so the sum rounds x to an integer (round to
// nearest, the default mode); one less if that rounded up.
LIGFOAM_LANE double floorLane(double x) {
    constexpr double shift = 6755399441055744.0;   // 1.5 * 2^52
    const double rounded = (x + shift) - shift;
    return rounded - one(rounded > x);
}

struct AxisLane {
    // flags as 0 or 1 (bool members would be bytes: GCC vectorises no selects on those here)
    double distance, firstCell, twoCells, firstBeyond, wall, narrow;
};

// narrowAxis (MeshQuery.cpp) for one lane. A quotient beyond 2^51 (a sphere absurdly far
// outside) gets a floor off by a few units, as huge as the quotient: the same classification
// (below the lower wall, above the upper one) and values never used.
LIGFOAM_LANE AxisLane axisLane(double c, double r, double invR, double lower, double upper, double h, double invH,
                               double n) {
    const double qLow = (c - r - lower) * invH, qHigh = (c + r - lower) * invH;
    const double f = floorLane(qLow), l = floorLane(qHigh);
    const double first = f > 0.0 ? f : 0.0;
    const double last = l < n - 1.0 ? l : n - 1.0;
    const bool belowWall = f < 0.0, aboveWall = l > n - 1.0;
    const bool two = last == first + 1.0;
    const bool wall = (!two) & (belowWall | aboveWall);
    const bool cut = two | belowWall | aboveWall;
    const double face = lower + h * (first + 1.0);
    const double plane = two ? face : (belowWall ? lower : upper);
    const double offset = (plane - c) * invR;
    const bool lowerWall = wall & belowWall;
    // narrowAxis' (!cut) | (lowerWall & (offset <= 0)) | (!lowerWall & (offset >= 0)), with the
    // sign flipped by a select of doubles (GCC 12 vectorises no select of two comparisons)
    const double towardsFirst = lowerWall ? -offset : offset;
    const bool firstOnCentreSide = (!cut) | (towardsFirst >= 0.0);
    const double absOffset = std::abs(offset);
    const double clipped = absOffset > 1.0 ? 1.0 : absOffset;
    AxisLane ax;
    ax.distance = cut ? clipped : 1.0;   // max(min(|offset|, 1), !cut): clipped <= 1
    ax.firstCell = first;
    ax.twoCells = one(two);
    ax.firstBeyond = one(!firstOnCentreSide);
    ax.wall = one(wall);
    ax.narrow = one((last >= first) & (last <= first + 1.0) & !(two & (belowWall | aboveWall)) &
                    !(belowWall & aboveWall));
    return ax;
}

LIGFOAM_LANE void store(const AxisLane& ax, int a, std::size_t i, NarrowBlock& __restrict out) {
    out.distance[a][i] = ax.distance;
    out.firstCell[a][i] = ax.firstCell;
    out.twoCells[a][i] = ax.twoCells;
    out.firstBeyond[a][i] = ax.firstBeyond;
    out.cap[a][i] = ubp::capPositive(ax.distance);
}

// Coordinates of sphere i at px[Stride * i] etc.: the rows themselves (Stride 3) or three arrays
// (Stride 1; the baseline variant, which does not vectorise strided loads of three).
template <std::size_t Stride>
LIGFOAM_LANE void setupLoop(const GridAxes& grid, const double* __restrict px, const double* __restrict py,
                            const double* __restrict pz, const double* __restrict diameter, std::size_t n,
                            NarrowBlock& __restrict out) {
    const GridAxes g = grid;   // a copy the stores cannot alias: its values stay in registers
    for (std::size_t i = 0; i < n; ++i) {
        const double r = 0.5 * diameter[i];
        const double invR = 1.0 / r;
        // the axes written out: GCC vectorises no loop nest with inner loops
        const AxisLane x = axisLane(px[Stride * i], r, invR, g.lower[0], g.upper[0], g.spacing[0], g.inverseSpacing[0],
                                    g.cells[0]);
        const AxisLane y = axisLane(py[Stride * i], r, invR, g.lower[1], g.upper[1], g.spacing[1], g.inverseSpacing[1],
                                    g.cells[1]);
        const AxisLane z = axisLane(pz[Stride * i], r, invR, g.lower[2], g.upper[2], g.spacing[2], g.inverseSpacing[2],
                                    g.cells[2]);
        store(x, 0, i, out);
        store(y, 1, i, out);
        store(z, 2, i, out);
        out.narrow[i] = x.narrow * y.narrow * z.narrow;
        out.wall[i] = one(x.wall + y.wall + z.wall > 0.0);
        out.radiusCubed[i] = r * r * r;
        // grid.linearIndex(i, j, k) = i + cells[0] (j + cells[1] k), exact in doubles
        out.firstLinear[i] = x.firstCell + g.cells[0] * (y.firstCell + g.cells[1] * z.firstCell);
    }
}

// max(0, piece) r^3, as narrowSphereWeights
LIGFOAM_LANE double volume(double piece, double r3) { return (0.0 < piece ? piece : 0.0) * r3; }

// Swaps each pair (lo, hi) if `swap`.
LIGFOAM_LANE void swapPairs(bool swap, double& a0, double& a1, double& b0, double& b1, double& c0, double& c1,
                            double& d0, double& d1) {
    const double pairs[8] = {a0, a1, b0, b1, c0, c1, d0, d1};
    a0 = swap ? pairs[1] : pairs[0];
    a1 = swap ? pairs[0] : pairs[1];
    b0 = swap ? pairs[3] : pairs[2];
    b1 = swap ? pairs[2] : pairs[3];
    c0 = swap ? pairs[5] : pairs[4];
    c1 = swap ? pairs[4] : pairs[5];
    d0 = swap ? pairs[7] : pairs[6];
    d1 = swap ? pairs[6] : pairs[7];
}

// splitPieces' inclusion-exclusion and the candidates of narrowSphereWeights: piece index
// fx | 2 fy | 4 fz (f = 1 beyond the axis' plane); candidate m = i + 2 j + 4 k is the piece
// m ^ s with s the first cells' sides (firstBeyond), 0 for a second cell the range lacks.
LIGFOAM_LANE void volumesLoop(std::size_t n, NarrowBlock& __restrict b) {
    for (std::size_t i = 0; i < n; ++i) {
        const double cap0 = b.cap[0][i], cap1 = b.cap[1][i], cap2 = b.cap[2][i];
        const double w01 = b.wedge[0][i], w02 = b.wedge[1][i], w12 = b.wedge[2][i];
        const double k012 = b.corner[i];
        double piece[8];
        ubp::piecesFromCuts(cap0, cap1, cap2, w01, w02, w12, k012, piece);
        const double r3 = b.radiusCubed[i];
        double v[8] = {volume(piece[0], r3), volume(piece[1], r3), volume(piece[2], r3), volume(piece[3], r3),
                       volume(piece[4], r3), volume(piece[5], r3), volume(piece[6], r3), volume(piece[7], r3)};
        // v[m] <- v[m ^ s], one axis bit at a time (written out: no inner loops, see setupLoop)
        swapPairs(b.firstBeyond[0][i] != 0.0, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
        swapPairs(b.firstBeyond[1][i] != 0.0, v[0], v[2], v[1], v[3], v[4], v[6], v[5], v[7]);
        swapPairs(b.firstBeyond[2][i] != 0.0, v[0], v[4], v[1], v[5], v[2], v[6], v[3], v[7]);
        // a second cell the range lacks: 0 (bit a of m set on an axis with one cell)
        const bool twoX = b.twoCells[0][i] != 0.0, twoY = b.twoCells[1][i] != 0.0, twoZ = b.twoCells[2][i] != 0.0;
        const double c0 = v[0];
        const double c1 = twoX ? v[1] : 0.0;
        const double c2 = twoY ? v[2] : 0.0;
        const double c3 = twoX & twoY ? v[3] : 0.0;
        const double c4 = twoZ ? v[4] : 0.0;
        const double c5 = twoX & twoZ ? v[5] : 0.0;
        const double c6 = twoY & twoZ ? v[6] : 0.0;
        const double c7 = twoX & twoY & twoZ ? v[7] : 0.0;
        // summed in the candidates' order (i fastest), from 0, as narrowSphereWeights
        const double inside = ((((((((0.0 + c0) + c1) + c2) + c3) + c4) + c5) + c6) + c7);
        b.candidate[0][i] = c0;
        b.candidate[1][i] = c1;
        b.candidate[2][i] = c2;
        b.candidate[3][i] = c3;
        b.candidate[4][i] = c4;
        b.candidate[5][i] = c5;
        b.candidate[6][i] = c6;
        b.candidate[7][i] = c7;
        // no wall cut: the whole sphere, as narrowSphereWeights (sphereBoxVolume's value)
        const double inDomain = b.wall[i] != 0.0 ? inside : ubp::unitBallVolume * r3;
        b.inDomain[i] = inDomain;
        // 1 added, not selected (see atanLane in UnitBallBatch.cpp: no 1 / 0 in any lane)
        b.perVolume[i] = 1.0 / (inDomain + (inDomain > 0.0 ? 0.0 : 1.0));
    }
}

void setupBaseline(const GridAxes& g, const double* position, const double* diameter, std::size_t n,
                   NarrowBlock& out) {
    double xs[blockSpheres], ys[blockSpheres], zs[blockSpheres];
    unit_ball_batch::deinterleaveXyz(position, n, xs, ys, zs);
    setupLoop<1>(g, xs, ys, zs, diameter, n, out);
}
void volumesBaseline(NarrowBlock& b) { volumesLoop(b.n, b); }

#if defined(__x86_64__) && defined(__GNUC__)
#define LIGFOAM_NARROW_X86 1
__attribute__((target("avx2"))) void setupAvx2(const GridAxes& g, const double* position, const double* diameter,
                                               std::size_t n, NarrowBlock& out) {
    setupLoop<3>(g, position, position + 1, position + 2, diameter, n, out);
}
__attribute__((target("avx2"))) void volumesAvx2(NarrowBlock& b) { volumesLoop(b.n, b); }
__attribute__((target("avx512f"))) void setupAvx512(const GridAxes& g, const double* position,
                                                    const double* diameter, std::size_t n, NarrowBlock& out) {
    setupLoop<3>(g, position, position + 1, position + 2, diameter, n, out);
}
__attribute__((target("avx512f"))) void volumesAvx512(NarrowBlock& b) { volumesLoop(b.n, b); }
#endif

// The wedges and corners of the cut spheres as jobs for the lane kernels, then back to their
// spheres (0 elsewhere). Appended branch-free: whether a sphere is cut is random.
void wedgesAndCorners(unit_ball_batch::BatchIsa isa, NarrowBlock& b) {
    static const auto ones = [] {
        struct Ones {
            double v[NarrowBlock::wedgeSlots];
        } o{};
        for (double& x : o.v) x = 1.0;
        return o;
    }();
    constexpr int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    NarrowBlock::Jobs& jobs = b.jobs;
    std::size_t wedges = 0, corners = 0;
    for (std::size_t i = 0; i < b.n; ++i) {
        const bool narrow = b.narrow[i] != 0.0;
        // splitPieces' cuts: a distance below 1
        bool cut[3];
        for (int a = 0; a < 3; ++a) cut[a] = narrow & (b.distance[a][i] < 1.0);
        for (int p = 0; p < 3; ++p) {
            jobs.wedgeA[wedges] = b.distance[pairs[p][0]][i];
            jobs.wedgeB[wedges] = b.distance[pairs[p][1]][i];
            jobs.wedgeOwner[wedges] = static_cast<std::size_t>(p) * blockSpheres + i;
            wedges += static_cast<std::size_t>(cut[pairs[p][0]] & cut[pairs[p][1]]);
        }
        jobs.cornerA[corners] = b.distance[0][i];
        jobs.cornerB[corners] = b.distance[1][i];
        jobs.cornerC[corners] = b.distance[2][i];
        jobs.cornerOwner[corners] = i;
        corners += static_cast<std::size_t>(cut[0] & cut[1] & cut[2]);
        b.wedge[0][i] = b.wedge[1][i] = b.wedge[2][i] = 0.0;
        b.corner[i] = 0.0;
    }
    unit_ball_batch::wedgeBatch(isa, jobs.wedgeA, jobs.wedgeB, ones.v, jobs.wedgeValue, wedges);
    unit_ball_batch::cornerBatch(isa, jobs.cornerA, jobs.cornerB, jobs.cornerC, ones.v, jobs.cornerValue, corners);
    double* wedge = &b.wedge[0][0];
    for (std::size_t j = 0; j < wedges; ++j) wedge[jobs.wedgeOwner[j]] = jobs.wedgeValue[j];
    for (std::size_t j = 0; j < corners; ++j) b.corner[jobs.cornerOwner[j]] = jobs.cornerValue[j];
}

// writeNarrowRun one candidate at a time: the compaction of narrowSphereWeights (fixed trip
// count, every slot written, the count advanced by the kept ones).
std::size_t writeRunScalar(const GridCells& g, const NarrowBlock& b, std::size_t q, std::int64_t* cell,
                           double* weight, std::size_t e, std::size_t* ends) {
    std::size_t k = q;
    for (; k < b.n; ++k) {
        if (b.narrow[k] == 0.0 || !(b.inDomain[k] > 0.0)) break;
        const auto firstLinear = static_cast<std::int64_t>(b.firstLinear[k]);
        std::int64_t offset[3][2];
        for (int a = 0; a < 3; ++a) {
            offset[a][0] = 0;
            offset[a][1] = g.stride[a] * static_cast<std::int64_t>(b.twoCells[a][k]);   // 0 or the stride
        }
        const double perVolume = b.perVolume[k];
        std::size_t kept = 0;
        for (int z = 0; z < 2; ++z) {
            for (int y = 0; y < 2; ++y) {
                for (int x = 0; x < 2; ++x) {
                    const std::int64_t linear = firstLinear + offset[0][x] + offset[1][y] + offset[2][z];
                    const std::int64_t local = g.localCell != nullptr ? g.localCell[linear] : linear;
                    const double v = b.candidate[x + 2 * y + 4 * z][k];
                    cell[e + kept] = local;
                    weight[e + kept] = v * perVolume;
                    kept += static_cast<std::size_t>((v > 0.0) & (local >= 0));
                }
            }
        }
        e += kept;
        ends[k - q] = e;
    }
    return k - q;
}

#ifdef LIGFOAM_NARROW_X86
// The same with the 8 candidates in one register each (volumes, linear indices, local cells):
// kept mask, compress, one full store per array (slots past the kept ones get zeros).
__attribute__((target("avx512f"))) std::size_t writeRunAvx512(const GridCells& g, const NarrowBlock& b,
                                                              std::size_t q, std::int64_t* cell, double* weight,
                                                              std::size_t e, std::size_t* ends) {
    constexpr auto B = static_cast<long long>(blockSpheres);
    const __m512i candidateRow = _mm512_set_epi64(7 * B, 6 * B, 5 * B, 4 * B, 3 * B, 2 * B, B, 0);
    const __m512i stride[3] = {_mm512_set1_epi64(g.stride[0]), _mm512_set1_epi64(g.stride[1]),
                               _mm512_set1_epi64(g.stride[2])};
    // candidates m with bit a set: the second cell of axis a
    constexpr __mmask8 secondCell[3] = {0xAA, 0xCC, 0xF0};
    std::size_t k = q;
    for (; k < b.n; ++k) {
        if (b.narrow[k] == 0.0 || !(b.inDomain[k] > 0.0)) break;
        const __m512i index = _mm512_add_epi64(candidateRow, _mm512_set1_epi64(static_cast<long long>(k)));
        // the masked gathers with a zero source: the plain ones start from an undefined register,
        // which GCC 12 reports as maybe uninitialized
        const __m512d v = _mm512_mask_i64gather_pd(_mm512_setzero_pd(), 0xFF, index, &b.candidate[0][0], 8);
        __m512i linear = _mm512_set1_epi64(static_cast<long long>(b.firstLinear[k]));
        for (int a = 0; a < 3; ++a) {
            // a product, not a ternary: GCC made a branch of that (mispredicted at random)
            const auto two = static_cast<__mmask8>(static_cast<unsigned>(b.twoCells[a][k]) * secondCell[a]);
            linear = _mm512_mask_add_epi64(linear, two, linear, stride[a]);
        }
        const __m512i local =
            g.localCell != nullptr
                ? _mm512_mask_i64gather_epi64(_mm512_setzero_si512(), 0xFF, linear, g.localCell, 8)
                : linear;
        const __mmask8 kept = static_cast<__mmask8>(_mm512_cmp_pd_mask(v, _mm512_setzero_pd(), _CMP_GT_OQ) &
                                                    _mm512_cmpge_epi64_mask(local, _mm512_setzero_si512()));
        const __m512d w = _mm512_mul_pd(v, _mm512_set1_pd(b.perVolume[k]));
        _mm512_storeu_pd(weight + e, _mm512_maskz_compress_pd(kept, w));
        _mm512_storeu_si512(cell + e, _mm512_maskz_compress_epi64(kept, local));
        e += static_cast<std::size_t>(__builtin_popcount(kept));
        ends[k - q] = e;
    }
    return k - q;
}
#endif

}  // namespace

std::size_t writeNarrowRun(unit_ball_batch::BatchIsa isa, const GridCells& grid, const NarrowBlock& b, std::size_t q,
                           std::int64_t* cell, double* weight, std::size_t e, std::size_t* ends) {
#ifdef LIGFOAM_NARROW_X86
    if (isa == unit_ball_batch::BatchIsa::avx512) return writeRunAvx512(grid, b, q, cell, weight, e, ends);
#endif
    (void)isa;
    return writeRunScalar(grid, b, q, cell, weight, e, ends);
}

void narrowBlockWeights(unit_ball_batch::BatchIsa isa, const GridAxes& grid, const double* position,
                        const double* diameter, std::size_t n, NarrowBlock& out) {
    out.n = n;
    using unit_ball_batch::BatchIsa;
#ifdef LIGFOAM_NARROW_X86
    if (isa == BatchIsa::avx512) {
        setupAvx512(grid, position, diameter, n, out);
    } else if (isa == BatchIsa::avx2) {
        setupAvx2(grid, position, diameter, n, out);
    } else {
        setupBaseline(grid, position, diameter, n, out);
    }
    wedgesAndCorners(isa, out);
    if (isa == BatchIsa::avx512) return volumesAvx512(out);
    if (isa == BatchIsa::avx2) return volumesAvx2(out);
#else
    setupBaseline(grid, position, diameter, n, out);
    wedgesAndCorners(isa, out);
#endif
    volumesBaseline(out);
}

}  // namespace ligfoam::coupling::narrow_block
