// Which optional instruction sets the hot passes may use on this CPU.
//
//   if (floorwatch::Avx2Enabled()) { ...AVX2 path... } else { ...SSE2 path... }
//
// The build keeps Debian's compiler flags (SSE2 on x86-64); a few hot
// functions (core/preprocess/k_smallest.h, core/classify/rbf_kernel.h) are
// also compiled for AVX2 with a function attribute and take that path when
// this says so. Both paths give the same results bit for bit.
#ifndef FLOORWATCH_CORE_COMMON_CPU_FEATURES_H_
#define FLOORWATCH_CORE_COMMON_CPU_FEATURES_H_

namespace floorwatch {

// True when the CPU has AVX2 and the environment does not say
// FLOORWATCH_SIMD=sse2 (for measuring the SSE2 path on such a CPU). Decided
// at the first call (thread-safe) and the same for the whole process.
// Always false where the AVX2 paths are not built (not x86-64 with GCC or
// Clang).
bool Avx2Enabled();

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_COMMON_CPU_FEATURES_H_
