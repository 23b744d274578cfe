#pragma once
// Batched wedges and corners of BallQuarters.hpp (wedge, corner): the coupling core's lane
// kernels (coupling/UnitBallBatch.hpp, the same closed forms), under the names analysis has
// always used. out[i] = scale[i] * wedge(a[i], b[i]), out[i] = scale[i] * corner(a[i], b[i], c[i]);
// baseline (SSE2), AVX2 and AVX-512F variants with the same bits, the widest the CPU has
// dispatched (or the one LIGFOAM_BATCH_ISA names: baseline or avx2).
#include "coupling/UnitBallBatch.hpp"

namespace ligfoam::analysis::ball_quarters {

using coupling::unit_ball_batch::BatchIsa;
using coupling::unit_ball_batch::batchIsaAvailable;
using coupling::unit_ball_batch::cornerBatch;
using coupling::unit_ball_batch::selectBatchIsa;
using coupling::unit_ball_batch::selectedBatchIsa;
using coupling::unit_ball_batch::wedgeBatch;

}  // namespace ligfoam::analysis::ball_quarters
