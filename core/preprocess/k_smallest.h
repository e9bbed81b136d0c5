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

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_PREPROCESS_K_SMALLEST_H_
