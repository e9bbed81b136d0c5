#include "core/preprocess/k_smallest.h"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace floorwatch {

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

void CountBand(const float* values, int padded, float t, float below, float above, int* count,
               float* sum, int* count_below, int* count_above) {
#if defined(__SSE2__)
  const __m128 tt = _mm_set1_ps(t), tb = _mm_set1_ps(below), ta = _mm_set1_ps(above);
  __m128i c = _mm_setzero_si128(), cb = _mm_setzero_si128(), ca = _mm_setzero_si128();
  __m128 s = _mm_setzero_ps();
  for (int i = 0; i < padded; i += 4) {
    const __m128 v = _mm_loadu_ps(values + i);
    const __m128 lt = _mm_cmplt_ps(v, tt);
    c = _mm_sub_epi32(c, _mm_castps_si128(lt));
    cb = _mm_sub_epi32(cb, _mm_castps_si128(_mm_cmplt_ps(v, tb)));
    ca = _mm_sub_epi32(ca, _mm_castps_si128(_mm_cmplt_ps(v, ta)));
    s = _mm_add_ps(s, _mm_and_ps(lt, v));
  }
  alignas(16) int ci[4], bi[4], ai[4];
  alignas(16) float si[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(ci), c);
  _mm_store_si128(reinterpret_cast<__m128i*>(bi), cb);
  _mm_store_si128(reinterpret_cast<__m128i*>(ai), ca);
  _mm_store_ps(si, s);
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

void WindowDistances(const float* x_plane, const float* y_plane, const float* z_plane,
                     std::ptrdiff_t row_stride, int rows, int lanes, const uint32_t* lane_ok,
                     float x, float y, float z, float* out, int* count, float* sum) {
#if defined(__SSE2__)
  const __m128 px = _mm_set1_ps(x), py = _mm_set1_ps(y), pz = _mm_set1_ps(z);
  const __m128 limit = _mm_set1_ps(kMaxSquare), none = _mm_set1_ps(kNoValue);
  __m128i c = _mm_setzero_si128();
  __m128 sm = _mm_setzero_ps();
  for (int j = 0; j < rows; ++j) {
    const std::ptrdiff_t o = j * row_stride;
    for (int i = 0; i < lanes; i += 4) {
      const __m128 dx = _mm_sub_ps(_mm_loadu_ps(x_plane + o + i), px);
      const __m128 dy = _mm_sub_ps(_mm_loadu_ps(y_plane + o + i), py);
      const __m128 dz = _mm_sub_ps(_mm_loadu_ps(z_plane + o + i), pz);
      const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
      const __m128 use = _mm_loadu_ps(reinterpret_cast<const float*>(lane_ok + j * lanes + i));
      const __m128 ok = _mm_and_ps(_mm_cmplt_ps(d2, limit), use);  // false for NaN
      const __m128 d = _mm_and_ps(ok, _mm_sqrt_ps(_mm_and_ps(ok, d2)));
      _mm_storeu_ps(out + j * lanes + i, _mm_or_ps(d, _mm_andnot_ps(ok, none)));
      c = _mm_sub_epi32(c, _mm_castps_si128(ok));
      sm = _mm_add_ps(sm, d);
    }
  }
  alignas(16) int ci[4];
  alignas(16) float si[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(ci), c);
  _mm_store_ps(si, sm);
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

}  // namespace floorwatch
