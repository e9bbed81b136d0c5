#include "core/classify/rbf_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

namespace floorwatch {
namespace {

// Relative error of a float result against the double-precision exp.
double RelErr(float got, double x) {
  const double want = std::exp(x);
  return std::abs(static_cast<double>(got) - want) / want;
}

TEST(ExpNonPositiveTest, WithinTwoUlpOfExpOverTheWholeRange) {
  // A fine grid over [-87, 0] and random points, through the 4-lane path
  // and the scalar tail alike (n is not a multiple of 4).
  std::vector<float> x;
  for (int i = 0; i <= 870001; ++i) x.push_back(-87.0f * static_cast<float>(i) / 870001.0f);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-87.0f, 0.0f);
  for (int i = 0; i < 100003; ++i) x.push_back(u(rng));
  std::vector<float> y = x;
  ExpNonPositive(y.data(), static_cast<int>(y.size()));
  double worst = 0.0;
  for (size_t i = 0; i < x.size(); ++i) worst = std::max(worst, RelErr(y[i], x[i]));
  // 2 ulp of a float is 2 * 2^-23 relative at worst (1.2e-7 at the bottom of a binade).
  EXPECT_LT(worst, 2.4e-7) << "worst relative error " << worst;
}

TEST(ExpNonPositiveTest, ExactAtZeroAndClampedFarBelow) {
  std::vector<float> v = {0.0f, -0.0f, -87.0f, -88.0f, -1000.0f, -INFINITY, -1e30f};
  ExpNonPositive(v.data(), static_cast<int>(v.size()));
  EXPECT_EQ(v[0], 1.0f);
  EXPECT_EQ(v[1], 1.0f);
  EXPECT_LT(RelErr(v[2], -87.0), 2.4e-7);
  for (size_t i = 3; i < v.size(); ++i) {
    EXPECT_EQ(v[i], v[2]) << i;  // exp(-87): positive, finite, below the sums' rounding
    EXPECT_GT(v[i], 0.0f);
  }
}

TEST(ExpNonPositiveTest, NanStaysNanAndPositiveArgumentsClampToOne) {
  // In the 4 lanes (first 4) and in the scalar tail (last 3) alike.
  std::vector<float> v = {NAN, 5.0f, 1e30f, INFINITY, NAN, 5.0f, INFINITY};
  ExpNonPositive(v.data(), static_cast<int>(v.size()));
  for (int i : {0, 4}) EXPECT_TRUE(std::isnan(v[i])) << i;
  for (int i : {1, 2, 3, 5, 6}) EXPECT_EQ(v[i], 1.0f) << i;
}

TEST(RbfFromDotsTest, ANanDotGivesNanInLanesAndTail) {
  std::vector<float> dots = {0.5f, NAN, 0.5f, 0.5f, 0.5f, NAN};
  const std::vector<float> norms(dots.size(), 1.0f);
  RbfFromDots(dots.data(), norms.data(), static_cast<int>(dots.size()), 1.0f, 0.5f);
  EXPECT_TRUE(std::isnan(dots[1]));
  EXPECT_TRUE(std::isnan(dots[5]));
  EXPECT_NEAR(dots[0], std::exp(-0.5 * 1.0), 1e-6);  // |x|^2 + |s|^2 - 2 x.s = 1
  EXPECT_NEAR(dots[4], std::exp(-0.5 * 1.0), 1e-6);
}

TEST(ExpNonPositiveTest, LanesAndTailAgreeBitForBit) {
  // The same values through the SSE lanes (offset 0) and the scalar tail
  // (a call of 3) must round the same.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-40.0f, 0.0f);
  for (int trial = 0; trial < 2000; ++trial) {
    float lanes[4], tail[3];
    for (int j = 0; j < 3; ++j) lanes[j] = tail[j] = u(rng);
    lanes[3] = -1.0f;
    ExpNonPositive(lanes, 4);
    ExpNonPositive(tail, 3);
    for (int j = 0; j < 3; ++j) ASSERT_EQ(lanes[j], tail[j]) << trial << " " << j;
  }
}

TEST(RbfFromDotsTest, EqualsTheKernelFromTheVectors) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  constexpr int kDims = 16;
  constexpr int kN = 203;  // a tail after the 4-lane blocks
  const float gamma = 0.5f;
  std::vector<float> x(kDims), sv(kN * kDims), dots(kN), norms(kN);
  for (float& v : x) v = u(rng);
  for (float& v : sv) v = u(rng);
  sv.resize(kN * kDims);
  // One support vector equal to the sample: |x - s| = 0, kernel 1, even
  // though x.x + s.s - 2 x.s rounds to a tiny negative or positive value.
  for (int d = 0; d < kDims; ++d) sv[5 * kDims + d] = x[d];
  float x_norm = 0.0f;
  for (float v : x) x_norm += v * v;
  for (int j = 0; j < kN; ++j) {
    float dot = 0.0f, nrm = 0.0f;
    for (int d = 0; d < kDims; ++d) {
      dot += x[d] * sv[j * kDims + d];
      nrm += sv[j * kDims + d] * sv[j * kDims + d];
    }
    dots[j] = dot;
    norms[j] = nrm;
  }
  RbfFromDots(dots.data(), norms.data(), kN, x_norm, gamma);
  for (int j = 0; j < kN; ++j) {
    double d2 = 0.0;
    for (int d = 0; d < kDims; ++d) {
      const double t = static_cast<double>(x[d]) - sv[j * kDims + d];
      d2 += t * t;
    }
    // The float expansion of |x - s|^2 loses ~1e-6 absolute; the kernel
    // value moves by gamma times that.
    EXPECT_NEAR(dots[j], std::exp(-gamma * d2), 4e-6) << j;
  }
  EXPECT_NEAR(dots[5], 1.0f, 1e-6);
  EXPECT_LE(dots[5], 1.0f);
}

}  // namespace
}  // namespace floorwatch

#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
namespace floorwatch {
namespace {

// The AVX2 path computes every value with the SSE2 path's operations in
// their order: the same bits for every length (lanes of 8, of 4 and the
// scalar tail), over dot products that give arguments from 0 to far below
// -87, with NaN dots and zero distances.
TEST(RbfFromDotsTest, TheAvx2AndSse2PathsGiveTheSameBits) {
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937 rng(31);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), norm(0.0f, 16.0f);
  for (int n = 0; n <= 70; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<float> dots(n), norms(n);
      for (int j = 0; j < n; ++j) dots[j] = 8.0f * u(rng), norms[j] = norm(rng);
      if (n > 0) dots[rng() % n] = std::nanf("");
      const float x_norm = norm(rng), gamma = std::ldexp(1.0f, static_cast<int>(rng() % 8) - 3);
      std::vector<float> a = dots, b = dots;
      internal::RbfFromDotsSse2(a.data(), norms.data(), n, x_norm, gamma);
      internal::RbfFromDotsAvx2(b.data(), norms.data(), n, x_norm, gamma);
      for (int j = 0; j < n; ++j) {
        uint32_t ba, bb;
        std::memcpy(&ba, &a[j], 4);
        std::memcpy(&bb, &b[j], 4);
        ASSERT_EQ(ba, bb) << "n " << n << " at " << j << ": " << a[j] << " against " << b[j];
      }
    }
  }
}

}  // namespace
}  // namespace floorwatch
#endif
