#include "core/classify/rbf_kernel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/common/cpu_features.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
// An AVX2 path, chosen at run time (the build keeps Debian's flags, SSE2 on
// x86-64), as in core/preprocess/k_smallest.cc.
#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
#define FLOORWATCH_HAVE_AVX2_PATH 1
#include <immintrin.h>
#else
#define FLOORWATCH_HAVE_AVX2_PATH 0
#endif

namespace floorwatch {
namespace {

constexpr float kLo = -87.0f;
constexpr float kLog2e = 1.44269504088896341f;
constexpr float kLn2Hi = 0.693359375f;  // exact in 8 bits: k * kLn2Hi is exact
constexpr float kLn2Lo = -2.12194440e-4f;
// Cephes expf: exp(r) ~ 1 + r + r^2 (p0 r^5 + p1 r^4 + ... + p5), |r| <= ln2/2.
constexpr float kP0 = 1.9875691500e-4f;
constexpr float kP1 = 1.3981999507e-3f;
constexpr float kP2 = 8.3334519073e-3f;
constexpr float kP3 = 4.1665795894e-2f;
constexpr float kP4 = 1.6666665459e-1f;
constexpr float kP5 = 5.0000001201e-1f;

// Both paths clamp to [kLo, 0] (positive arguments would overflow the
// exponent bits) and pass NaN through: std::max / std::min return their
// first argument when the comparison is false, as _mm_max_ps(c, x) /
// _mm_min_ps(c, x) return their second.
inline float ExpScalar(float x) {
  if (std::isnan(x)) return x;  // the int conversion below is undefined for NaN
  x = std::min(std::max(x, kLo), 0.0f);
  const float k = std::nearbyint(x * kLog2e);
  const float r = (x - k * kLn2Hi) - k * kLn2Lo;
  float p = kP0;
  p = p * r + kP1;
  p = p * r + kP2;
  p = p * r + kP3;
  p = p * r + kP4;
  p = p * r + kP5;
  const float y = (p * r) * r + r + 1.0f;
  const int32_t bits = (static_cast<int32_t>(k) + 127) << 23;
  float scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return y * scale;
}

#if defined(__SSE2__)
inline __m128 Exp4(__m128 x) {
  x = _mm_min_ps(_mm_setzero_ps(), _mm_max_ps(_mm_set1_ps(kLo), x));  // NaN stays NaN
  // Round to nearest (the default MXCSR mode) in one conversion.
  const __m128i ki = _mm_cvtps_epi32(_mm_mul_ps(x, _mm_set1_ps(kLog2e)));
  const __m128 k = _mm_cvtepi32_ps(ki);
  const __m128 r = _mm_sub_ps(_mm_sub_ps(x, _mm_mul_ps(k, _mm_set1_ps(kLn2Hi))),
                              _mm_mul_ps(k, _mm_set1_ps(kLn2Lo)));
  __m128 p = _mm_set1_ps(kP0);
  p = _mm_add_ps(_mm_mul_ps(p, r), _mm_set1_ps(kP1));
  p = _mm_add_ps(_mm_mul_ps(p, r), _mm_set1_ps(kP2));
  p = _mm_add_ps(_mm_mul_ps(p, r), _mm_set1_ps(kP3));
  p = _mm_add_ps(_mm_mul_ps(p, r), _mm_set1_ps(kP4));
  p = _mm_add_ps(_mm_mul_ps(p, r), _mm_set1_ps(kP5));
  const __m128 y = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_mul_ps(p, r), r), r), _mm_set1_ps(1.0f));
  const __m128 scale = _mm_castsi128_ps(_mm_slli_epi32(_mm_add_epi32(ki, _mm_set1_epi32(127)), 23));
  return _mm_mul_ps(y, scale);
}
#endif

#if FLOORWATCH_HAVE_AVX2_PATH
// Exp4's operations, 8 lanes at a time (no FMA: the same roundings, so the
// same bits).
__attribute__((target("avx2"))) inline __m256 Exp8(__m256 x) {
  x = _mm256_min_ps(_mm256_setzero_ps(), _mm256_max_ps(_mm256_set1_ps(kLo), x));
  const __m256i ki = _mm256_cvtps_epi32(_mm256_mul_ps(x, _mm256_set1_ps(kLog2e)));
  const __m256 k = _mm256_cvtepi32_ps(ki);
  const __m256 r = _mm256_sub_ps(_mm256_sub_ps(x, _mm256_mul_ps(k, _mm256_set1_ps(kLn2Hi))),
                                 _mm256_mul_ps(k, _mm256_set1_ps(kLn2Lo)));
  __m256 p = _mm256_set1_ps(kP0);
  p = _mm256_add_ps(_mm256_mul_ps(p, r), _mm256_set1_ps(kP1));
  p = _mm256_add_ps(_mm256_mul_ps(p, r), _mm256_set1_ps(kP2));
  p = _mm256_add_ps(_mm256_mul_ps(p, r), _mm256_set1_ps(kP3));
  p = _mm256_add_ps(_mm256_mul_ps(p, r), _mm256_set1_ps(kP4));
  p = _mm256_add_ps(_mm256_mul_ps(p, r), _mm256_set1_ps(kP5));
  const __m256 y =
      _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(p, r), r), r), _mm256_set1_ps(1.0f));
  const __m256 scale =
      _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_add_epi32(ki, _mm256_set1_epi32(127)), 23));
  return _mm256_mul_ps(y, scale);
}
#endif

// Decided once, when the library is loaded (core/common/cpu_features.h;
// before that, the SSE2 path: the same bits).
const bool kUseAvx2 = Avx2Enabled();

}  // namespace

namespace internal {

void RbfFromDotsSse2(float* dots, const float* sv_norms, int n, float x_norm, float gamma) {
  int j = 0;
#if defined(__SSE2__)
  const __m128 xn = _mm_set1_ps(x_norm);
  const __m128 mg = _mm_set1_ps(-gamma);
  const __m128 m2 = _mm_set1_ps(-2.0f);
  const __m128 zero = _mm_setzero_ps();
  for (; j + 4 <= n; j += 4) {
    // The same operations, in the same order, as the scalar tail below.
    const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_loadu_ps(dots + j), m2),
                                            _mm_loadu_ps(sv_norms + j)),
                                 xn);
    _mm_storeu_ps(dots + j, Exp4(_mm_mul_ps(_mm_max_ps(zero, d2), mg)));  // as std::max(d2, 0)
  }
#endif
  for (; j < n; ++j) {
    const float d2 = (dots[j] * -2.0f + sv_norms[j]) + x_norm;
    dots[j] = ExpScalar(std::max(d2, 0.0f) * -gamma);
  }
}

#if FLOORWATCH_HAVE_AVX2_PATH
__attribute__((target("avx2"))) void RbfFromDotsAvx2(float* dots, const float* sv_norms, int n,
                                                     float x_norm, float gamma) {
  const __m256 xn = _mm256_set1_ps(x_norm);
  const __m256 mg = _mm256_set1_ps(-gamma);
  const __m256 m2 = _mm256_set1_ps(-2.0f);
  const __m256 zero = _mm256_setzero_ps();
  int j = 0;
  for (; j + 8 <= n; j += 8) {
    const __m256 d2 = _mm256_add_ps(
        _mm256_add_ps(_mm256_mul_ps(_mm256_loadu_ps(dots + j), m2), _mm256_loadu_ps(sv_norms + j)),
        xn);
    _mm256_storeu_ps(dots + j, Exp8(_mm256_mul_ps(_mm256_max_ps(zero, d2), mg)));
  }
  // The rest (< 8) as the SSE2 path does them.
  RbfFromDotsSse2(dots + j, sv_norms + j, n - j, x_norm, gamma);
}
#endif

}  // namespace internal

bool RbfKernelUsesAvx2() { return kUseAvx2; }

void ExpNonPositive(float* v, int n) {
  int j = 0;
#if defined(__SSE2__)
  for (; j + 4 <= n; j += 4) _mm_storeu_ps(v + j, Exp4(_mm_loadu_ps(v + j)));
#endif
  for (; j < n; ++j) v[j] = ExpScalar(v[j]);
}

void RbfFromDots(float* dots, const float* sv_norms, int n, float x_norm, float gamma) {
#if FLOORWATCH_HAVE_AVX2_PATH
  if (kUseAvx2) {
    internal::RbfFromDotsAvx2(dots, sv_norms, n, x_norm, gamma);
    return;
  }
#endif
  internal::RbfFromDotsSse2(dots, sv_norms, n, x_norm, gamma);
}

}  // namespace floorwatch
