#include "WallSamplerBlock.hpp"

#include "analysis/BallQuarters.hpp"
#include "coupling/UnitBallBatch.hpp"

#include <cmath>

// Same flags as BallQuartersBatch.cpp (analysis/CMakeLists.txt): no errno, no FP-exception
// semantics (selects instead of branches, vectorised), no contraction.

namespace ligfoam::analysis::detail {

namespace {

#define LIGFOAM_LANE inline __attribute__((always_inline))

// The loop is written once for an index type I: std::int32_t in the AVX variants, double in
// the baseline one (SSE2 cannot vectorise the conversions between double comparisons and 32-bit
// integers, nor 32-bit multiplies; every index here is an exact double). The same values either way.

// WallSampler's cellIndex: the quotient clamped to [0, n - 1] (NaN to 0), truncated.
template <typename I>
LIGFOAM_LANE I cellLane(double coordinate, double inverseSize, double last) {
    double q = coordinate * inverseSize;
    q = q > 0.0 ? q : 0.0;
    q = q < last ? q : last;
    return static_cast<I>(static_cast<std::int32_t>(q));
}

template <typename I>
LIGFOAM_LANE I one(bool condition) {
    return condition ? I(1) : I(0);
}

template <typename I>
LIGFOAM_LANE std::uint32_t index(I v) {
    return static_cast<std::uint32_t>(static_cast<std::int32_t>(v));
}

// Coordinates k of row i at px[Stride * i] etc.: the rows themselves (Stride 3) or three arrays
// (Stride 1; the baseline variant, which does not vectorise strided loads of three: no SSE2
// load-lanes).
template <typename I, std::size_t Stride>
LIGFOAM_LANE void setupLoop(const BlockGrid& g, const double* __restrict px, const double* __restrict py,
                            const double* __restrict pz, const double* __restrict diameter, std::size_t n,
                            SphereSetup& __restrict out) {
    const double lastX = g.nx - 1, lastY = g.ny - 1, lastZ = g.slabs - 1;
    const I nx = static_cast<I>(g.nx), slabs = static_cast<I>(g.slabs), stride = static_cast<I>(g.bandStride);
    const I discard = static_cast<I>(g.discard);
    for (std::size_t i = 0; i < n; ++i) {
        const double cx = px[Stride * i], cy = py[Stride * i], cz = pz[Stride * i];
        const double radius = 0.5 * diameter[i];
        const double inverseRadius = 1.0 / radius;
        const I ix = cellLane<I>(cx, g.inverseDx, lastX), iy = cellLane<I>(cy, g.inverseDy, lastY);
        const I slab = cellLane<I>(cz, g.inverseDz, lastZ);
        out.slabCell[i] = static_cast<std::int32_t>((iy * nx + ix) * slabs + slab);
        // the axes as WallSampler's splitAxis did
        const I xLo = cellLane<I>(cx - radius, g.inverseDx, lastX), xHi = cellLane<I>(cx + radius, g.inverseDx, lastX);
        const I yLo = cellLane<I>(cy - radius, g.inverseDy, lastY), yHi = cellLane<I>(cy + radius, g.inverseDy, lastY);
        const bool cutX = xHi != xLo, cutY = yHi != yLo;
        const double dX = (static_cast<double>(xHi) * g.dx - cx) * inverseRadius;
        const double dY = (static_cast<double>(yHi) * g.dy - cy) * inverseRadius;
        const I nearX = dX >= 0.0 ? xLo : xHi, farX = dX >= 0.0 ? xHi : xLo;
        const I nearY = dY >= 0.0 ? yLo : yHi, farY = dY >= 0.0 ? yHi : yLo;
        const double a = cutX ? std::abs(dX) : 1.0, b = cutY ? std::abs(dY) : 1.0;
        const bool inside = (cx - radius >= 0.0) & (cx + radius <= g.width) & (cy - radius >= 0.0)
                            & (cy + radius <= g.height);
        const bool general = !inside | (xHi - xLo > I(1)) | (yHi - yLo > I(1));
        const bool outside = (cx < 0.0) | (cx > g.width) | (cy < 0.0) | (cy > g.height) | (cz < 0.0) | (cz > g.thickness);
        const bool bothCut = cutX & cutY;
        const I nearRow = nearY * nx, farRow = farY * nx;
        out.column[0][i] = index<I>(nearRow + nearX);
        out.column[1][i] = index<I>(cutX ? nearRow + farX : discard);
        out.column[2][i] = index<I>(cutY ? farRow + nearX : discard + I(1));
        out.column[3][i] = index<I>(bothCut ? farRow + farX : discard + I(2));
        const double zLow = cz - radius, zHigh = cz + radius;
        const I below = one<I>(0.0 < cz) + one<I>(g.frontTop < cz) + one<I>(g.rearBottom < cz) + one<I>(g.thickness < cz);
        // (below + 3) mod 4: -1 (below 0) and 3 (above Z) are the discard band
        const I band = below == I(0) ? I(3) : below - I(1);
        out.centreBand[i] = index<I>(band * stride);
        const I s0 = one<I>((zLow < 0.0) & (zHigh > 0.0)), s1 = one<I>((zLow < g.frontTop) & (zHigh > g.frontTop));
        const I s2 = one<I>((zLow < g.rearBottom) & (zHigh > g.rearBottom));
        const I s3 = one<I>((zLow < g.thickness) & (zHigh > g.thickness));
        const I plane = s1 + I(2) * s2 + I(3) * s3;
        out.flags[i] = static_cast<std::int32_t>(
            one<I>(general) * I(flagGeneral) + one<I>(bothCut) * I(flagBothCut) + one<I>(cutX) * I(flagCutX)
            + one<I>(cutY) * I(flagCutY) + one<I>(outside) * I(flagOutside) + (s0 + s1 + s2 + s3) * I(1 << straddledShift)
            + plane * I(1 << planeShift));
        const double r3 = radius * radius * radius;
        const double ka = ball_quarters::cap(a), kb = ball_quarters::cap(b);
        out.xDistance[i] = a;
        out.yDistance[i] = b;
        out.r3[i] = r3;
        out.inverseRadius[i] = inverseRadius;
        out.nearNear[i] = (ball_quarters::ballVolume - ka - kb) * r3;
        out.farNear[i] = ka * r3;
        out.nearFar[i] = kb * r3;
        // as WallSampler::addBeyond for the one straddled plane
        const double p = plane == I(0) ? 0.0 : (plane == I(1) ? g.frontTop : (plane == I(2) ? g.rearBottom : g.thickness));
        const bool centreBelow = p >= cz;
        // bands plane and plane - 1, with -1 as 3 (discard)
        const I upper = plane, lower = plane == I(0) ? I(3) : plane - I(1);
        const double t = std::abs(p - cz) * inverseRadius;
        const double distance = t < 1.0 ? t : 1.0;
        out.beyondDistance[i] = distance;
        out.beyondCap[i] = ball_quarters::cap(distance) * r3;
        out.beyondTarget[i] = index<I>((centreBelow ? upper : lower) * stride);
        out.beyondSource[i] = index<I>((centreBelow ? lower : upper) * stride);
    }
}

void setupBaseline(const BlockGrid& g, const double* position, const double* diameter, std::size_t n,
                   SphereSetup& out) {
    double xs[setupBlock], ys[setupBlock], zs[setupBlock];
    coupling::unit_ball_batch::deinterleaveXyz(position, n, xs, ys, zs);
    setupLoop<double, 1>(g, xs, ys, zs, diameter, n, out);
}

#if defined(__x86_64__) && defined(__GNUC__)
#define LIGFOAM_SETUP_X86 1
__attribute__((target("avx2"))) void setupAvx2(const BlockGrid& g, const double* position, const double* diameter,
                                               std::size_t n, SphereSetup& out) {
    setupLoop<std::int32_t, 3>(g, position, position + 1, position + 2, diameter, n, out);
}
__attribute__((target("avx512f"))) void setupAvx512(const BlockGrid& g, const double* position,
                                                    const double* diameter, std::size_t n, SphereSetup& out) {
    setupLoop<std::int32_t, 3>(g, position, position + 1, position + 2, diameter, n, out);
}
#endif

}  // namespace

void setupSpheres(ball_quarters::BatchIsa isa, const BlockGrid& grid, const double* position, const double* diameter,
                  std::size_t n, SphereSetup& out) {
#ifdef LIGFOAM_SETUP_X86
    if (isa == ball_quarters::BatchIsa::avx512) return setupAvx512(grid, position, diameter, n, out);
    if (isa == ball_quarters::BatchIsa::avx2) return setupAvx2(grid, position, diameter, n, out);
#endif
    (void)isa;
    setupBaseline(grid, position, diameter, n, out);
}

void setupSpheres(const BlockGrid& grid, const double* position, const double* diameter, std::size_t n,
                  SphereSetup& out) {
    setupSpheres(ball_quarters::selectedBatchIsa(), grid, position, diameter, n, out);
}

}  // namespace ligfoam::analysis::detail
