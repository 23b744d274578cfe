#pragma once
// Batched wedges and corners of UnitBallPrimitives.hpp: out[i] = scale[i] * wedge(a[i], b[i]) and
// out[i] = scale[i] * corner(a[i], b[i], c[i]) over arrays, branch-free so that the compiler
// vectorises them across spheres (wedge = wedgePositive, corner = cornerPositive, both with
// atan2FirstQuadrant). Arguments in [0, 1] (a distance >= 1 gives 0, as the scalar functions).
// The same closed forms in the same order, compiled without floating-point contraction, so every
// instruction-set variant gives the same bits as the others (and as the scalar functions to the
// last rounding of the final product; with scale 1 exactly theirs).
//
// The variants: baseline x86-64 (SSE2, two lanes), AVX2 (four), AVX-512F (eight); the plain
// entry points pick the widest one the running CPU has (checked once), or a narrower one named
// by the environment variable LIGFOAM_BATCH_ISA (baseline or avx2), for timing. Users: the
// calibration's WallSampler (analysis/) and the exchange weights' narrow-sphere blocks.
#include <cstddef>

namespace ligfoam::coupling::unit_ball_batch {

enum class BatchIsa { baseline, avx2, avx512 };

void wedgeBatch(const double* a, const double* b, const double* scale, double* out, std::size_t n);
void cornerBatch(const double* a, const double* b, const double* c, const double* scale, double* out, std::size_t n);

// Positions (n x 3, interleaved) split into x, y and z arrays: the structure-of-arrays input of
// the vectorised set-up loops (the calibration's wall-sampler blocks, the exchange weights'
// narrow-sphere blocks), which vectorise better over separate arrays than over strided loads.
inline void deinterleaveXyz(const double* position, std::size_t n, double* x, double* y, double* z) {
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = position[3 * i];
        y[i] = position[3 * i + 1];
        z[i] = position[3 * i + 2];
    }
}

// One variant explicitly (tests); false if the CPU (or the build) lacks it.
bool batchIsaAvailable(BatchIsa isa);
void wedgeBatch(BatchIsa isa, const double* a, const double* b, const double* scale, double* out, std::size_t n);
void cornerBatch(BatchIsa isa, const double* a, const double* b, const double* c, const double* scale, double* out,
                 std::size_t n);
BatchIsa selectedBatchIsa();
// Makes the plain entry points (and everything that dispatches on selectedBatchIsa: WallSampler,
// computeExchangeWeights) use `isa` from now on, if available (tests of whole frames on each
// variant); returns whether it was.
bool selectBatchIsa(BatchIsa isa);

}  // namespace ligfoam::coupling::unit_ball_batch
