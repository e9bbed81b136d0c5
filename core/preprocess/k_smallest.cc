#include "core/preprocess/k_smallest.h"

#include <algorithm>
#include <cmath>

#include "core/common/cpu_features.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
// An AVX2 path for the two hottest passes, chosen at run time (the build
// keeps Debian's flags, SSE2 on x86-64): GCC or Clang on x86-64.
#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
#define FLOORWATCH_HAVE_AVX2_PATH 1
#include <immintrin.h>
#else
#define FLOORWATCH_HAVE_AVX2_PATH 0
#endif

namespace floorwatch {

namespace {
// Decided once, when the library is loaded (core/common/cpu_features.h).
const bool kUseAvx2 = Avx2Enabled();
}  // namespace

void CountAndSumBelow(const float* values, int padded, float t, int* count, float* sum) {
#if defined(__SSE2__)
  const __m128 tt = _mm_set1_ps(t);
  __m128i c = _mm_setzero_si128();
  __m128 s = _mm_setzero_ps();
  for (int i = 0; i < padded; i += 4) {
    const __m128 v = _mm_loadu_ps(values + i);
    const __m128 below = _mm_cmplt_ps(v, tt);  // all ones where v < t
    c = _mm_sub_epi32(c, _mm_castps_si128(below));
    s = _mm_add_ps(s, _mm_and_ps(below, v));
  }
  alignas(16) int ci[4];
  alignas(16) float si[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(ci), c);
  _mm_store_ps(si, s);
  *count = ci[0] + ci[1] + ci[2] + ci[3];
  *sum = (si[0] + si[1]) + (si[2] + si[3]);
#else
  int c = 0;
  float s = 0;
  for (int i = 0; i < padded; ++i) {
    const bool below = values[i] < t;
    c += below;
    s += below ? values[i] : 0.0f;
  }
  *count = c;
  *sum = s;
#endif
}

namespace {

// The smallest of the values in [lo, hi), or hi when there is none; the
// largest, or lo when there is none. One branch-free pass each.
float MinInRange(const float* values, int padded, float lo, float hi) {
#if defined(__SSE2__)
  const __m128 vlo = _mm_set1_ps(lo), vhi = _mm_set1_ps(hi);
  __m128 mn = vhi;
  for (int i = 0; i < padded; i += 4) {
    const __m128 v = _mm_loadu_ps(values + i);
    const __m128 in = _mm_and_ps(_mm_cmpge_ps(v, vlo), _mm_cmplt_ps(v, vhi));
    mn = _mm_min_ps(mn, _mm_or_ps(_mm_and_ps(in, v), _mm_andnot_ps(in, vhi)));
  }
  alignas(16) float m[4];
  _mm_store_ps(m, mn);
  return std::min(std::min(m[0], m[1]), std::min(m[2], m[3]));
#else
  float mn = hi;
  for (int i = 0; i < padded; ++i) {
    if (values[i] >= lo && values[i] < hi) mn = std::min(mn, values[i]);
  }
  return mn;
#endif
}

float MaxInRange(const float* values, int padded, float lo, float hi) {
#if defined(__SSE2__)
  const __m128 vlo = _mm_set1_ps(lo), vhi = _mm_set1_ps(hi);
  __m128 mx = vlo;
  for (int i = 0; i < padded; i += 4) {
    const __m128 v = _mm_loadu_ps(values + i);
    const __m128 in = _mm_and_ps(_mm_cmpge_ps(v, vlo), _mm_cmplt_ps(v, vhi));
    mx = _mm_max_ps(mx, _mm_or_ps(_mm_and_ps(in, v), _mm_andnot_ps(in, vlo)));
  }
  alignas(16) float m[4];
  _mm_store_ps(m, mx);
  return std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
#else
  float mx = lo;
  for (int i = 0; i < padded; ++i) {
    if (values[i] >= lo && values[i] < hi) mx = std::max(mx, values[i]);
  }
  return mx;
#endif
}

}  // namespace

float SumOfKSmallest(const float* values, int padded, int valid, int k, float guess,
                     float* threshold) {
  // Invariant: count(< lo) = c_lo < k < c_hi = count(< hi).
  float lo = 0.0f, s_lo = 0.0f;
  int c_lo = 0;
  float hi = kNoValue;
  int c_hi = valid;
  float t = guess > 0.0f && guess < kNoValue ? guess : 0.0f;
  bool bisect = false;  // a bisection every other step after the fourth
  float grow = 1.0f;    // extra step while no upper end is known
  for (int iter = 0; iter < 100; ++iter) {
    if (t <= lo || t >= hi) {
      // No usable trial: grow from lo while hi is unknown, else bisect.
      if (hi >= kNoValue) {
        t = lo > 0.0f ? 2.0f * lo : 1e-3f;
        if (t >= hi) t = 0.5f * (lo + hi);
      } else {
        t = 0.5f * (lo + hi);
      }
    }
    int c;
    float s;
    CountAndSumBelow(values, padded, t, &c, &s);
    if (c == k) {
      *threshold = t;
      return s;
    }
    if (c < k) {
      grow = c == c_lo && iter > 0 ? grow * 4.0f : 1.0f;  // nothing new below: jump farther
      lo = t, c_lo = c, s_lo = s;
    } else {
      hi = t, c_hi = c;
    }
    // Few values left in [lo, hi): take the missing ones from them directly.
    if (hi < kNoValue && c_hi - c_lo <= 16) {
      // Step the threshold from the nearer end of the bracket through the
      // values in it, one min (or max) pass per value: fewer passes than
      // values left, each branch-free, where collecting and sorting them
      // took most of this function's time (perf: mispredicted branches).
      // A last pass checks for exactly k values below the threshold and
      // sums them; ties among the stepped values fail it and fall through
      // to the sort below.
      const int need = k - c_lo, above = c_hi - k;  // 1 <= need, above
      float tk;
      if (need <= above) {
        float from = lo;
        for (int j = 0; j < need; ++j) {
          from = std::nextafter(MinInRange(values, padded, from, hi), kNoValue);
        }
        tk = from;
      } else {
        float to = hi;
        for (int j = 0; j < above; ++j) to = MaxInRange(values, padded, lo, to);
        tk = to;
      }
      int ck;
      float sk;
      CountAndSumBelow(values, padded, tk, &ck, &sk);
      if (ck == k) {
        *threshold = tk;
        return sk;
      }
      float between[16 + 8];
      int nb = 0;
#if defined(__SSE2__)
      // Whole vectors at a time; most hold none of them (a predictable test).
      const __m128 vlo = _mm_set1_ps(lo), vhi = _mm_set1_ps(hi);
      for (int i = 0; i < padded && nb < 16; i += 4) {
        const __m128 v = _mm_loadu_ps(values + i);
        const int in = _mm_movemask_ps(_mm_and_ps(_mm_cmpge_ps(v, vlo), _mm_cmplt_ps(v, vhi)));
        if (in == 0) continue;
        for (int b = 0; b < 4; ++b) {  // branch-free: write, then keep or not
          between[nb] = values[i + b];
          nb += (in >> b) & 1;
        }
      }
      nb = std::min(nb, 16);
#else
      for (int i = 0; i < padded && nb < 16; ++i) {
        if (values[i] >= lo && values[i] < hi) between[nb++] = values[i];
      }
#endif
      std::sort(between, between + nb);
      // need: 1 <= need < nb
      float sum = s_lo;
      for (int i = 0; i < need; ++i) sum += between[i];
      *threshold = 0.5f * (between[need - 1] + between[need]);
      return sum;
    }
    // Ties: the values in [lo, hi) are all (nearly) equal; count the missing
    // ones at that value.
    if (hi < kNoValue && hi - lo <= 1e-6f * hi) break;
    // Next trial: interpolate the count linearly between the bracket ends
    // (the values' distribution is smooth near the k-th), from the fifth
    // step every other one a bisection so a skewed bracket still halves;
    // while the upper end is unknown, step up from lo as the count would
    // grow on a surface (with the square of t), farther when it stalls.
    if (hi >= kNoValue) {
      t = lo * grow * std::max(1.05f, 1.05f * std::sqrt(static_cast<float>(k) / std::max(1, c_lo)));
    } else if (bisect && iter >= 4) {
      t = 0.5f * (lo + hi);
    } else {
      const float w = (static_cast<float>(k - c_lo) + 0.5f) / static_cast<float>(c_hi - c_lo);
      t = lo + (hi - lo) * w;
    }
    bisect = !bisect;
  }
  // Tied (or not converged): the k - c_lo values at the k-th position count
  // at lo, the largest value below them is < lo, the tied ones are >= lo.
  *threshold = hi < kNoValue ? hi : lo;
  return s_lo + static_cast<float>(k - c_lo) * lo;
}

namespace internal {

// The SSE2 and AVX2 passes add in the same order, so both give the same
// bits: two 4-lane sums, one over the first and one over the second half of
// each block of 8 values (an AVX2 register's low and high halves), a last 4
// values into the first; then the two added lane by lane, and the lanes as
// (0 + 1) + (2 + 3). Two sums, not one, also halve the chain of dependent
// additions that bounded the pass (CountBand 30 -> 22 ns a window in
// k_smallest_benchmark).
void CountBandSse2(const float* values, int padded, float t, float below, float above, int* count,
                   float* sum, int* count_below, int* count_above) {
#if defined(__SSE2__)
  const __m128 tt = _mm_set1_ps(t), tb = _mm_set1_ps(below), ta = _mm_set1_ps(above);
  __m128i c = _mm_setzero_si128(), cb = _mm_setzero_si128(), ca = _mm_setzero_si128();
  __m128 s_lo = _mm_setzero_ps(), s_hi = _mm_setzero_ps();
  const auto step = [&](const __m128 v, __m128* s) {
    const __m128 lt = _mm_cmplt_ps(v, tt);
    c = _mm_sub_epi32(c, _mm_castps_si128(lt));
    cb = _mm_sub_epi32(cb, _mm_castps_si128(_mm_cmplt_ps(v, tb)));
    ca = _mm_sub_epi32(ca, _mm_castps_si128(_mm_cmplt_ps(v, ta)));
    *s = _mm_add_ps(*s, _mm_and_ps(lt, v));
  };
  int i = 0;
  for (; i + 8 <= padded; i += 8) {
    step(_mm_loadu_ps(values + i), &s_lo);
    step(_mm_loadu_ps(values + i + 4), &s_hi);
  }
  if (i < padded) step(_mm_loadu_ps(values + i), &s_lo);
  alignas(16) int ci[4], bi[4], ai[4];
  alignas(16) float si[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(ci), c);
  _mm_store_si128(reinterpret_cast<__m128i*>(bi), cb);
  _mm_store_si128(reinterpret_cast<__m128i*>(ai), ca);
  _mm_store_ps(si, _mm_add_ps(s_lo, s_hi));
  *count = ci[0] + ci[1] + ci[2] + ci[3];
  *count_below = bi[0] + bi[1] + bi[2] + bi[3];
  *count_above = ai[0] + ai[1] + ai[2] + ai[3];
  *sum = (si[0] + si[1]) + (si[2] + si[3]);
#else
  int c = 0, cb = 0, ca = 0;
  float s = 0;
  for (int i = 0; i < padded; ++i) {
    const bool lt = values[i] < t;
    c += lt;
    cb += values[i] < below;
    ca += values[i] < above;
    s += lt ? values[i] : 0.0f;
  }
  *count = c;
  *count_below = cb;
  *count_above = ca;
  *sum = s;
#endif
}

#if FLOORWATCH_HAVE_AVX2_PATH
__attribute__((target("avx2"))) inline void BandStepAvx2(__m256 v, __m256 tt, __m256 tb, __m256 ta,
                                                         __m256i* c, __m256i* cb, __m256i* ca,
                                                         __m256* s) {
  const __m256 lt = _mm256_cmp_ps(v, tt, _CMP_LT_OQ);
  *c = _mm256_sub_epi32(*c, _mm256_castps_si256(lt));
  *cb = _mm256_sub_epi32(*cb, _mm256_castps_si256(_mm256_cmp_ps(v, tb, _CMP_LT_OQ)));
  *ca = _mm256_sub_epi32(*ca, _mm256_castps_si256(_mm256_cmp_ps(v, ta, _CMP_LT_OQ)));
  *s = _mm256_add_ps(*s, _mm256_and_ps(lt, v));
}

__attribute__((target("avx2"))) void CountBandAvx2(const float* values, int padded, float t,
                                                   float below, float above, int* count, float* sum,
                                                   int* count_below, int* count_above) {
  const __m256 tt = _mm256_set1_ps(t), tb = _mm256_set1_ps(below), ta = _mm256_set1_ps(above);
  __m256i c = _mm256_setzero_si256(), cb = _mm256_setzero_si256(), ca = _mm256_setzero_si256();
  __m256 s = _mm256_setzero_ps();
  int i = 0;
  for (; i + 8 <= padded; i += 8)
    BandStepAvx2(_mm256_loadu_ps(values + i), tt, tb, ta, &c, &cb, &ca, &s);
  // The last 4 values go into the low half, NaN into the high half: no
  // comparison holds for NaN, so the counts get nothing and the sums + 0.
  if (i < padded) {
    BandStepAvx2(_mm256_insertf128_ps(_mm256_set1_ps(std::nanf("")), _mm_loadu_ps(values + i), 0),
                 tt, tb, ta, &c, &cb, &ca, &s);
  }
  alignas(32) int ci[8], bi[8], ai[8];
  alignas(16) float si[4];
  _mm256_store_si256(reinterpret_cast<__m256i*>(ci), c);
  _mm256_store_si256(reinterpret_cast<__m256i*>(bi), cb);
  _mm256_store_si256(reinterpret_cast<__m256i*>(ai), ca);
  _mm_store_ps(si, _mm_add_ps(_mm256_castps256_ps128(s), _mm256_extractf128_ps(s, 1)));
  *count = ((ci[0] + ci[1]) + (ci[2] + ci[3])) + ((ci[4] + ci[5]) + (ci[6] + ci[7]));
  *count_below = ((bi[0] + bi[1]) + (bi[2] + bi[3])) + ((bi[4] + bi[5]) + (bi[6] + bi[7]));
  *count_above = ((ai[0] + ai[1]) + (ai[2] + ai[3])) + ((ai[4] + ai[5]) + (ai[6] + ai[7]));
  *sum = (si[0] + si[1]) + (si[2] + si[3]);
}
#endif

}  // namespace internal

void CountBand(const float* values, int padded, float t, float below, float above, int* count,
               float* sum, int* count_below, int* count_above) {
#if FLOORWATCH_HAVE_AVX2_PATH
  if (kUseAvx2) {
    internal::CountBandAvx2(values, padded, t, below, above, count, sum, count_below, count_above);
    return;
  }
#endif
  internal::CountBandSse2(values, padded, t, below, above, count, sum, count_below, count_above);
}

float SumOfKSmallestWithin(const float* values, int padded, int valid, int k, int slack,
                           float band, float guess, float* threshold) {
  if (slack <= 0 || !(band > 0.0f) || !(guess > 0.0f && guess < kNoValue)) {
    return SumOfKSmallest(values, padded, valid, k, guess, threshold);
  }
  // Bracket of the k-th value v: count(< lo) = c_lo < k <= c_hi = count(< hi),
  // so lo <= v < hi; each pass counts at three points and narrows it.
  float lo = 0.0f, hi = kNoValue;
  int c_lo = 0, c_hi = valid;
  float t = guess;
  for (int iter = 0; iter < 6; ++iter) {
    const float below = t * (1.0f - band), above = t * (1.0f + band);
    int c, cb, ca;
    float s;
    CountBand(values, padded, t, below, above, &c, &s, &cb, &ca);
    if (c == k) {
      *threshold = t;
      return s;
    }
    // Within the slack, and the k-th value and those between it and t all
    // within the band around t: count them at t. (c < k: the k-th is at or
    // above t and below t * (1 + band); c > k: below t and, as fewer than k
    // values lie below t * (1 - band), at or above that.)
    if ((c < k && k - c <= slack && ca >= k) || (c > k && c - k <= slack && cb < k)) {
      *threshold = t;
      return s + static_cast<float>(k - c) * t;
    }
    const float at[3] = {below, t, above};
    const int count[3] = {cb, c, ca};
    for (int j = 0; j < 3; ++j) {
      if (count[j] < k && at[j] > lo) lo = at[j], c_lo = count[j];
      if (count[j] >= k && at[j] < hi) hi = at[j], c_hi = count[j];
    }
    if (hi < kNoValue && hi - lo <= 1e-6f * hi) break;  // ties: the exact search handles them
    // Next trial: between the bracket's ends, where the count would reach
    // k if it grew linearly between them; with no upper end yet, as on a
    // surface (the count grows with the square of t), from the lower end.
    float next;
    if (hi < kNoValue) {
      const float w = (static_cast<float>(k - c_lo) + 0.5f) / static_cast<float>(c_hi - c_lo);
      next = lo + (hi - lo) * std::min(w, 1.0f);
    } else {
      next = c_lo > 0 ? lo * std::sqrt(static_cast<float>(k) / static_cast<float>(c_lo)) * 1.02f
                      : 2.0f * std::max(lo, t);
    }
    if (!(next > lo && next < hi)) next = hi < kNoValue ? 0.5f * (lo + hi) : 2.0f * std::max(lo, t);
    if (!(next < kNoValue)) break;  // beyond every value: the exact search
    t = next;
  }
  return SumOfKSmallest(values, padded, valid, k, t, threshold);
}

void SqrtOrNoValue(const float* squares, int padded, float* out) {
#if defined(__SSE2__)
  const __m128 limit = _mm_set1_ps(kMaxSquare), none = _mm_set1_ps(kNoValue);
  for (int i = 0; i < padded; i += 4) {
    const __m128 v = _mm_loadu_ps(squares + i);
    const __m128 ok = _mm_cmplt_ps(v, limit);  // false for NaN
    const __m128 r = _mm_sqrt_ps(_mm_and_ps(ok, v));
    _mm_storeu_ps(out + i, _mm_or_ps(_mm_and_ps(ok, r), _mm_andnot_ps(ok, none)));
  }
#else
  for (int i = 0; i < padded; ++i) {
    out[i] = squares[i] < kMaxSquare ? std::sqrt(squares[i]) : kNoValue;
  }
#endif
}

namespace internal {

// As CountBandSse2 and CountBandAvx2: the same order of additions in both
// (the first and second halves of each 8 lanes of a row in two sums, a
// row's last 4 lanes into the first), so the same bits.
void WindowDistancesSse2(const float* x_plane, const float* y_plane, const float* z_plane,
                         std::ptrdiff_t row_stride, int rows, int lanes, const uint32_t* lane_ok,
                         float x, float y, float z, float* out, int* count, float* sum) {
#if defined(__SSE2__)
  const __m128 px = _mm_set1_ps(x), py = _mm_set1_ps(y), pz = _mm_set1_ps(z);
  const __m128 limit = _mm_set1_ps(kMaxSquare), none = _mm_set1_ps(kNoValue);
  __m128i c = _mm_setzero_si128();
  __m128 s_lo = _mm_setzero_ps(), s_hi = _mm_setzero_ps();
  const auto step = [&](std::ptrdiff_t o, int at, __m128* s) {
    const __m128 dx = _mm_sub_ps(_mm_loadu_ps(x_plane + o), px);
    const __m128 dy = _mm_sub_ps(_mm_loadu_ps(y_plane + o), py);
    const __m128 dz = _mm_sub_ps(_mm_loadu_ps(z_plane + o), pz);
    const __m128 d2 =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
    const __m128 use = _mm_loadu_ps(reinterpret_cast<const float*>(lane_ok + at));
    const __m128 ok = _mm_and_ps(_mm_cmplt_ps(d2, limit), use);  // false for NaN
    const __m128 d = _mm_and_ps(ok, _mm_sqrt_ps(_mm_and_ps(ok, d2)));
    _mm_storeu_ps(out + at, _mm_or_ps(d, _mm_andnot_ps(ok, none)));
    c = _mm_sub_epi32(c, _mm_castps_si128(ok));
    *s = _mm_add_ps(*s, d);
  };
  for (int j = 0; j < rows; ++j) {
    const std::ptrdiff_t o = j * row_stride;
    int i = 0;
    for (; i + 8 <= lanes; i += 8) {
      step(o + i, j * lanes + i, &s_lo);
      step(o + i + 4, j * lanes + i + 4, &s_hi);
    }
    if (i < lanes) step(o + i, j * lanes + i, &s_lo);
  }
  alignas(16) int ci[4];
  alignas(16) float si[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(ci), c);
  _mm_store_ps(si, _mm_add_ps(s_lo, s_hi));
  *count = ci[0] + ci[1] + ci[2] + ci[3];
  *sum = (si[0] + si[1]) + (si[2] + si[3]);
#else
  *count = 0;
  *sum = 0;
  for (int j = 0; j < rows; ++j) {
    const std::ptrdiff_t o = j * row_stride;
    for (int i = 0; i < lanes; ++i) {
      const float dx = x_plane[o + i] - x, dy = y_plane[o + i] - y, dz = z_plane[o + i] - z;
      const float d2 = dx * dx + dy * dy + dz * dz;
      const bool ok = lane_ok[j * lanes + i] != 0 && d2 < kMaxSquare;
      out[j * lanes + i] = ok ? std::sqrt(d2) : kNoValue;
      *count += ok;
      *sum += ok ? out[j * lanes + i] : 0.0f;
    }
  }
#endif
}

#if FLOORWATCH_HAVE_AVX2_PATH
__attribute__((target("avx2"))) void WindowDistancesAvx2(const float* x_plane, const float* y_plane,
                                                         const float* z_plane,
                                                         std::ptrdiff_t row_stride, int rows,
                                                         int lanes, const uint32_t* lane_ok,
                                                         float x, float y, float z, float* out,
                                                         int* count, float* sum) {
  const __m256 px = _mm256_set1_ps(x), py = _mm256_set1_ps(y), pz = _mm256_set1_ps(z);
  const __m256 limit = _mm256_set1_ps(kMaxSquare), none = _mm256_set1_ps(kNoValue);
  const __m128 px4 = _mm_set1_ps(x), py4 = _mm_set1_ps(y), pz4 = _mm_set1_ps(z);
  const __m128 limit4 = _mm_set1_ps(kMaxSquare), none4 = _mm_set1_ps(kNoValue);
  __m256i c = _mm256_setzero_si256();
  __m128i c4 = _mm_setzero_si128();
  __m256 s = _mm256_setzero_ps();
  for (int j = 0; j < rows; ++j) {
    const std::ptrdiff_t o = j * row_stride;
    int i = 0;
    for (; i + 8 <= lanes; i += 8) {
      const __m256 dx = _mm256_sub_ps(_mm256_loadu_ps(x_plane + o + i), px);
      const __m256 dy = _mm256_sub_ps(_mm256_loadu_ps(y_plane + o + i), py);
      const __m256 dz = _mm256_sub_ps(_mm256_loadu_ps(z_plane + o + i), pz);
      const __m256 d2 = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)),
                                      _mm256_mul_ps(dz, dz));
      const __m256 use = _mm256_loadu_ps(reinterpret_cast<const float*>(lane_ok + j * lanes + i));
      const __m256 ok = _mm256_and_ps(_mm256_cmp_ps(d2, limit, _CMP_LT_OQ), use);
      const __m256 d = _mm256_and_ps(ok, _mm256_sqrt_ps(_mm256_and_ps(ok, d2)));
      _mm256_storeu_ps(out + j * lanes + i, _mm256_or_ps(d, _mm256_andnot_ps(ok, none)));
      c = _mm256_sub_epi32(c, _mm256_castps_si256(ok));
      s = _mm256_add_ps(s, d);
    }
    if (i < lanes) {  // the row's last 4 lanes, into the sum's low half
      const __m128 dx = _mm_sub_ps(_mm_loadu_ps(x_plane + o + i), px4);
      const __m128 dy = _mm_sub_ps(_mm_loadu_ps(y_plane + o + i), py4);
      const __m128 dz = _mm_sub_ps(_mm_loadu_ps(z_plane + o + i), pz4);
      const __m128 d2 =
          _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
      const __m128 use = _mm_loadu_ps(reinterpret_cast<const float*>(lane_ok + j * lanes + i));
      const __m128 ok = _mm_and_ps(_mm_cmplt_ps(d2, limit4), use);
      const __m128 d = _mm_and_ps(ok, _mm_sqrt_ps(_mm_and_ps(ok, d2)));
      _mm_storeu_ps(out + j * lanes + i, _mm_or_ps(d, _mm_andnot_ps(ok, none4)));
      c4 = _mm_sub_epi32(c4, _mm_castps_si128(ok));
      s = _mm256_add_ps(s, _mm256_insertf128_ps(_mm256_setzero_ps(), d, 0));
    }
  }
  alignas(32) int ci[8];
  alignas(16) int c4i[4];
  alignas(16) float si[4];
  _mm256_store_si256(reinterpret_cast<__m256i*>(ci), c);
  _mm_store_si128(reinterpret_cast<__m128i*>(c4i), c4);
  _mm_store_ps(si, _mm_add_ps(_mm256_castps256_ps128(s), _mm256_extractf128_ps(s, 1)));
  *count = ci[0] + ci[1] + ci[2] + ci[3] + ci[4] + ci[5] + ci[6] + ci[7] + c4i[0] + c4i[1] +
           c4i[2] + c4i[3];
  *sum = (si[0] + si[1]) + (si[2] + si[3]);
}
#endif


}  // namespace internal

void WindowDistances(const float* x_plane, const float* y_plane, const float* z_plane,
                     std::ptrdiff_t row_stride, int rows, int lanes, const uint32_t* lane_ok,
                     float x, float y, float z, float* out, int* count, float* sum) {
#if FLOORWATCH_HAVE_AVX2_PATH
  if (kUseAvx2) {
    internal::WindowDistancesAvx2(x_plane, y_plane, z_plane, row_stride, rows, lanes, lane_ok, x, y,
                                  z, out, count, sum);
    return;
  }
#endif
  internal::WindowDistancesSse2(x_plane, y_plane, z_plane, row_stride, rows, lanes, lane_ok, x, y,
                                z, out, count, sum);
}

bool KSmallestUsesAvx2() { return kUseAvx2; }

}  // namespace floorwatch
