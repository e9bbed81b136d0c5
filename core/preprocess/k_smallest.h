#ifndef FLOORWATCH_CORE_PREPROCESS_K_SMALLEST_H_
#define FLOORWATCH_CORE_PREPROCESS_K_SMALLEST_H_

#include <cstddef>
#include <cstdint>

namespace floorwatch {

// The sum of the k smallest of n non-negative floats, for the window outlier
// filter (the mean distance to the k nearest of ~170 window candidates, once
// per point of every frame).
//
// Why hand-written: std::nth_element on 168 distances was 57 % of the whole
// detector's CPU time with the full window (perf: branch mispredictions in
// its partition loop). This searches instead for a threshold t with exactly
// k values below it, counting and summing the values below each trial t in
// one branch-free SSE2 pass (4 lanes; a plain loop elsewhere). With the
// previous point's threshold as the first trial (neighbouring pixels have
// nearly the same k-th distance) it takes a few passes. Once at most 16
// values are left between the bracket's ends, it steps through them with
// one branch-free min (or max) pass each, from the nearer end, and checks
// the result with a last count (ties fall back to a sort of those values):
// collecting and sorting them was 40 % of the filter's time.
//
// `values` must hold `padded` floats, padded >= n and a multiple of 4, the
// entries from n on (and any missing ones) set to at least kNoValue. `guess`
// (> 0) is the first trial threshold; 0 = none. On return *threshold holds a
// t that has exactly k values below it (the next call's guess). When ties at
// the k-th value make that impossible, the tied values count at their value,
// so the result is still the sum of the k smallest (to float rounding).
// `valid` is the number of values below kNoValue; requires 0 < k < valid.
constexpr float kNoValue = 1e18f;

float SumOfKSmallest(const float* values, int padded, int valid, int k, float guess,
                     float* threshold);

// As SumOfKSmallest, but it may stop at a trial threshold t with c =
// count(< t) within `slack` of k, when the k-th value and the values between
// it and t all lie within t * (1 +- band) (one pass counts below t,
// t * (1 - band) and t * (1 + band)): it returns sum(< t) + (k - c) * t, the
// |k - c| values between counted at t. So it is never above the exact sum
// and at most slack * band * t below it, where t is within the band of the
// k-th value v_k: about slack * band * v_k in all (2 * 2 % of one distance
// with the filter's values), never below 0 (for band * (slack + 1) < 1).
// Where the values near the k-th
// are spread (a point at an edge, with background beyond a gap before or
// after the k-th) it goes on to the exact sum. For the window outlier
// filter (PreprocessOptions::outlier_window_k_slack), where it makes 2.6
// passes a point (7.6 % of the points going on to the exact search)
// against the exact search's 5.6: the statistic is the mean of ~50
// distances against a frame-wide threshold, and the window already stands
// in for the 3-D k nearest. Needs a guess > 0; without one, for slack <= 0
// or band <= 0, and when 6 trials do not get there (ties, spread values
// near the k-th), it is SumOfKSmallest. *threshold gets the trial it
// stopped at, or the exact search's threshold (the next call's guess).
float SumOfKSmallestWithin(const float* values, int padded, int valid, int k, int slack,
                           float band, float guess, float* threshold);

// One pass: count and sum below t, and the counts below `below` and
// `above` (SumOfKSmallestWithin's band; exposed for tests).
void CountBand(const float* values, int padded, float t, float below, float above, int* count,
               float* sum, int* count_below, int* count_above);

// out[i] = sqrt(squares[i]), or kNoValue where squares[i] is NaN or not
// below kMaxSquare (no point there). `padded` is a multiple of 4.
constexpr float kMaxSquare = 1e12f;
void SqrtOrNoValue(const float* squares, int padded, float* out);

// The distances from (x, y, z) to every pixel of an image window, row by
// row, for planar (x, y, z) images: x_plane[o] etc. for o = the window's
// first pixel of row j plus j * row_stride, `lanes` (a multiple of 4)
// pixels per row. lane_ok[j * lanes + i] (all bits set = use) says which
// pixels count (the window's columns, not the centre); the others and the
// pixels without a point (NaN) read kNoValue. out gets rows * lanes values;
// *count and *sum the number and sum of those below kNoValue.
void WindowDistances(const float* x_plane, const float* y_plane, const float* z_plane,
                     std::ptrdiff_t row_stride, int rows, int lanes, const uint32_t* lane_ok,
                     float x, float y, float z, float* out, int* count, float* sum);

// Number and sum of the values below t (the pass above; exposed for tests).
void CountAndSumBelow(const float* values, int padded, float t, int* count, float* sum);

// CountBand and WindowDistances, the filter's two hottest passes, have an
// AVX2 path besides the SSE2 one, taken when the CPU has AVX2 (decided once
// at load time; FLOORWATCH_SIMD=sse2 in the environment keeps the SSE2 path,
// e.g. to measure both). The build's own flags stay Debian's (SSE2 only):
// only these functions are compiled for AVX2. Both paths add in the same
// order, so they return the same bits on any input (k_smallest_test); the
// detector's output does not depend on the CPU. Measured in
// k_smallest_benchmark and docs/performance.md.
bool KSmallestUsesAvx2();

namespace internal {  // both paths, for tests and benchmarks
void CountBandSse2(const float* values, int padded, float t, float below, float above, int* count,
                   float* sum, int* count_below, int* count_above);
void WindowDistancesSse2(const float* x_plane, const float* y_plane, const float* z_plane,
                         std::ptrdiff_t row_stride, int rows, int lanes, const uint32_t* lane_ok,
                         float x, float y, float z, float* out, int* count, float* sum);
#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
// Only to be called when KSmallestUsesAvx2() (or the CPU has AVX2).
void CountBandAvx2(const float* values, int padded, float t, float below, float above, int* count,
                   float* sum, int* count_below, int* count_above);
void WindowDistancesAvx2(const float* x_plane, const float* y_plane, const float* z_plane,
                         std::ptrdiff_t row_stride, int rows, int lanes, const uint32_t* lane_ok,
                         float x, float y, float z, float* out, int* count, float* sum);
#endif
}  // namespace internal

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_PREPROCESS_K_SMALLEST_H_
