#include "coupling/UnitBallBatch.hpp"

#include "coupling/UnitBallPrimitives.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <string>
#include <cmath>

// Compiled with -fno-math-errno (sqrt becomes an instruction, vectorisable) and
// -ffp-contract=off (no fused multiply-add in the AVX-512 variant: the same roundings in every
// variant); see coupling/CMakeLists.txt. Each lane function is UnitBallPrimitives.hpp's closed
// form (wedgePositive, cornerPositive with atan2FirstQuadrant) with its branches turned into
// selects of values that are computed for every lane and kept finite (no NaN from a sqrt of a
// negative or a 0/0 in a lane whose result is dropped). Moved here from analysis/ (as
// BallQuartersBatch.cpp) unchanged, so that the coupling core's exchange weights can use it.

namespace ligfoam::coupling::unit_ball_batch {

using unit_ball_primitives::pi;

namespace {

#define LIGFOAM_LANE inline __attribute__((always_inline))

// atan2FirstQuadrant with a division no lane can make 0 / 0. The 1 is added, not selected: GCC
// turns num / (den > 0 ? den : 1) into a select of num / den and num, and 0 / 0 in a lane raises
// FE_INVALID (a trap under OpenFOAM's FOAM_SIGFPE, which the exchange weights run under).
// den + 0 = den: the same quotient.
LIGFOAM_LANE double atanLane(double y, double x) {
    return unit_ball_primitives::atan2FirstQuadrantWith(
        y, x, [](double num, double den) { return num / (den + (den > 0.0 ? 0.0 : 1.0)); });
}

LIGFOAM_LANE double cubicLane(double z) { return z - z * z * z / 3.0; }

LIGFOAM_LANE double positive(double v) { return v > 0.0 ? v : 0.0; }

// sqrt(positive(v)), bit for bit, with the clamp as arithmetic: (v + |v|) / 2 is v for v > 0 and
// +0 otherwise, exactly. GCC turns sqrt(v > 0 ? v : 0) into a select of sqrt(v) and 0, and
// sqrt of a negative in a lane raises FE_INVALID (a trap under OpenFOAM's FOAM_SIGFPE).
LIGFOAM_LANE double sqrtPositive(double v) { return std::sqrt((v + std::abs(v)) * 0.5); }

struct Terms {
    double G, H;
};

LIGFOAM_LANE Terms discCutLane(double a, double z) {
    const double k2 = 1.0 - a * a;
    const double s = sqrtPositive(k2 - z * z);
    const double asinZOverK = atanLane(z, s);
    const double g = atanLane(a, s);
    return Terms{cubicLane(z) * g - (a / 3.0) * ((0.5 * k2 - 2.0) * asinZOverK - 0.5 * z * s)
                     - (2.0 / 3.0) * atanLane(a * z, s),
                 0.5 * (z * s + k2 * asinZOverK)};
}

LIGFOAM_LANE double cornerPrimitiveLane(double a, double b, double z) {
    const Terms ta = discCutLane(a, z);
    const Terms tb = discCutLane(b, z);
    return 0.25 * pi * cubicLane(z) - 0.5 * (ta.G + tb.G) - 0.5 * (a * ta.H + b * tb.H) + a * b * z;
}

LIGFOAM_LANE double wedgeLane(double a, double b) {
    // wedgePrimitiveTop(a) - wedgePrimitive(a, b) of UnitBallPrimitives.hpp
    const double k2 = 1.0 - a * a;
    const double k = sqrtPositive(k2);
    const double halfPi = 0.5 * pi;
    const double gTop = cubicLane(k) * halfPi - (a / 3.0) * (0.5 * k2 - 2.0) * halfPi - (2.0 / 3.0) * halfPi;
    const double G = a > 0.0 ? gTop : 0.0;
    const double H = 0.5 * k2 * halfPi;
    const double top = 0.25 * pi * cubicLane(k) - 0.5 * G - 0.5 * a * H;
    const Terms tb = discCutLane(a, b);
    const double primitive = 0.25 * pi * cubicLane(b) - 0.5 * tb.G - 0.5 * a * tb.H;
    const double v = positive(2.0 * (top - primitive));
    return a * a + b * b >= 1.0 ? 0.0 : v;
}

LIGFOAM_LANE double cornerLane(double a, double b, double c) {
    const double r2 = a * a + b * b;
    const double zm = sqrtPositive(1.0 - r2);
    const double v = positive(cornerPrimitiveLane(a, b, zm) - cornerPrimitiveLane(a, b, c));
    return r2 + c * c >= 1.0 ? 0.0 : v;
}

#define LIGFOAM_WEDGE_LOOP                                                        \
    for (std::size_t i = 0; i < n; ++i) out[i] = scale[i] * wedgeLane(a[i], b[i]);
#define LIGFOAM_CORNER_LOOP                                                       \
    for (std::size_t i = 0; i < n; ++i) out[i] = scale[i] * cornerLane(a[i], b[i], c[i]);

void wedgeBaseline(const double* __restrict a, const double* __restrict b, const double* __restrict scale,
                   double* __restrict out, std::size_t n) {
    LIGFOAM_WEDGE_LOOP
}
void cornerBaseline(const double* __restrict a, const double* __restrict b, const double* __restrict c,
                    const double* __restrict scale, double* __restrict out, std::size_t n) {
    LIGFOAM_CORNER_LOOP
}

#if defined(__x86_64__) && defined(__GNUC__)
#define LIGFOAM_BATCH_X86 1
__attribute__((target("avx2"))) void wedgeAvx2(const double* __restrict a, const double* __restrict b,
                                               const double* __restrict scale, double* __restrict out, std::size_t n) {
    LIGFOAM_WEDGE_LOOP
}
__attribute__((target("avx2"))) void cornerAvx2(const double* __restrict a, const double* __restrict b,
                                                const double* __restrict c, const double* __restrict scale,
                                                double* __restrict out, std::size_t n) {
    LIGFOAM_CORNER_LOOP
}
__attribute__((target("avx512f"))) void wedgeAvx512(const double* __restrict a, const double* __restrict b,
                                                    const double* __restrict scale, double* __restrict out,
                                                    std::size_t n) {
    LIGFOAM_WEDGE_LOOP
}
__attribute__((target("avx512f"))) void cornerAvx512(const double* __restrict a, const double* __restrict b,
                                                     const double* __restrict c, const double* __restrict scale,
                                                     double* __restrict out, std::size_t n) {
    LIGFOAM_CORNER_LOOP
}
#endif

BatchIsa detect() {
#ifdef LIGFOAM_BATCH_X86
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) return BatchIsa::avx512;
    if (__builtin_cpu_supports("avx2")) return BatchIsa::avx2;
#endif
    return BatchIsa::baseline;
}

BatchIsa detectedIsa() {
    static const BatchIsa isa = detect();
    return isa;
}

// The CPU's widest, or a narrower one named by LIGFOAM_BATCH_ISA (baseline, avx2; for timing
// the variants, e.g. bench/calibration_throughput.cpp, bench/exchange/ExchangeBench.cpp).
BatchIsa initialIsa() {
    const BatchIsa widest = detectedIsa();
    const char* name = std::getenv("LIGFOAM_BATCH_ISA");
    if (name == nullptr) return widest;
    const std::string n(name);
    if (n == "baseline") return BatchIsa::baseline;
    if (n == "avx2" && widest != BatchIsa::baseline) return BatchIsa::avx2;
    return widest;
}

std::atomic<int>& chosenIsa() {
    static std::atomic<int> isa{static_cast<int>(initialIsa())};
    return isa;
}

}  // namespace

BatchIsa selectedBatchIsa() { return static_cast<BatchIsa>(chosenIsa().load(std::memory_order_relaxed)); }

bool batchIsaAvailable(BatchIsa isa) {
    switch (isa) {
        case BatchIsa::baseline: return true;
        case BatchIsa::avx2: return detectedIsa() != BatchIsa::baseline;
        case BatchIsa::avx512: return detectedIsa() == BatchIsa::avx512;
    }
    return false;
}

bool selectBatchIsa(BatchIsa isa) {
    if (!batchIsaAvailable(isa)) return false;
    chosenIsa().store(static_cast<int>(isa), std::memory_order_relaxed);
    return true;
}

void wedgeBatch(BatchIsa isa, const double* a, const double* b, const double* scale, double* out, std::size_t n) {
#ifdef LIGFOAM_BATCH_X86
    if (isa == BatchIsa::avx512) return wedgeAvx512(a, b, scale, out, n);
    if (isa == BatchIsa::avx2) return wedgeAvx2(a, b, scale, out, n);
#endif
    (void)isa;
    wedgeBaseline(a, b, scale, out, n);
}

void cornerBatch(BatchIsa isa, const double* a, const double* b, const double* c, const double* scale, double* out,
                 std::size_t n) {
#ifdef LIGFOAM_BATCH_X86
    if (isa == BatchIsa::avx512) return cornerAvx512(a, b, c, scale, out, n);
    if (isa == BatchIsa::avx2) return cornerAvx2(a, b, c, scale, out, n);
#endif
    (void)isa;
    cornerBaseline(a, b, c, scale, out, n);
}

void wedgeBatch(const double* a, const double* b, const double* scale, double* out, std::size_t n) {
    wedgeBatch(selectedBatchIsa(), a, b, scale, out, n);
}

void cornerBatch(const double* a, const double* b, const double* c, const double* scale, double* out, std::size_t n) {
    cornerBatch(selectedBatchIsa(), a, b, c, scale, out, n);
}

}  // namespace ligfoam::coupling::unit_ball_batch
