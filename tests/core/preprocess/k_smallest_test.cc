#include "core/preprocess/k_smallest.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <random>
#include <tuple>
#include <vector>

#include "core/preprocess/preprocess.h"

namespace floorwatch {
namespace {

// Values padded to a multiple of 4 with "no value", as the filter lays them out.
std::vector<float> Padded(std::vector<float> v) {
  v.resize((v.size() + 3) / 4 * 4, kNoValue);
  return v;
}

double SortedSum(std::vector<float> v, int k) {
  std::sort(v.begin(), v.end());
  return std::accumulate(v.begin(), v.begin() + k, 0.0);
}

TEST(CountAndSumBelowTest, CountsStrictlyBelow) {
  const std::vector<float> v = Padded({0.5f, 1.0f, 2.0f, 1.0f, 3.0f, 0.0f});
  int c = -1;
  float s = -1;
  CountAndSumBelow(v.data(), static_cast<int>(v.size()), 1.0f, &c, &s);
  EXPECT_EQ(c, 2);  // 0.5 and 0.0; 1.0 is not below 1.0
  EXPECT_FLOAT_EQ(s, 0.5f);
  CountAndSumBelow(v.data(), static_cast<int>(v.size()), kNoValue, &c, &s);
  EXPECT_EQ(c, 6);  // the pad is not counted
  EXPECT_FLOAT_EQ(s, 7.5f);
}

TEST(SumOfKSmallestTest, MatchesSortingOnRandomWindows) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> near(0.0f, 0.05f), far(0.5f, 3.0f);
  std::uniform_int_distribution<int> size(60, 168);
  float guess = 0.0f;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = size(rng);
    std::vector<float> v;
    // A surface around the point plus a share of background far away, as at
    // an object's edge.
    const int far_share = trial % 4;  // 0..3 quarters
    for (int i = 0; i < n; ++i) v.push_back(i * 4 < n * far_share ? far(rng) : near(rng));
    std::vector<float> p = Padded(v);
    const int missing = trial % 5;  // pixels without a point inside the window
    for (int i = 0; i < missing; ++i) p[i] = kNoValue;
    std::vector<float> valid(p.begin(), p.end());
    valid.erase(std::remove(valid.begin(), valid.end(), kNoValue), valid.end());
    const int k = std::min<int>(50, static_cast<int>(valid.size()) - 1);
    // Guesses: none, the previous window's (as in the filter), and a bad one.
    const float guesses[] = {0.0f, guess, 1000.0f};
    for (float g : guesses) {
      float t = 0.0f;
      const float s = SumOfKSmallest(p.data(), static_cast<int>(p.size()),
                                     static_cast<int>(valid.size()), k, g, &t);
      ASSERT_NEAR(s, SortedSum(valid, k), 1e-4 * SortedSum(valid, k) + 1e-6)
          << "trial " << trial << " guess " << g;
      int c;
      float below;
      CountAndSumBelow(p.data(), static_cast<int>(p.size()), t, &c, &below);
      EXPECT_EQ(c, k) << "the returned threshold has k values below it";
      guess = t;
    }
  }
}

TEST(SumOfKSmallestTest, TiesAtTheKthValueCountAtTheirValue) {
  // 10 values at 0.1, then 20 at exactly 0.2 (duplicate points), then more.
  std::vector<float> v(10, 0.1f);
  v.insert(v.end(), 20, 0.2f);
  v.insert(v.end(), 10, 0.4f);
  const std::vector<float> p = Padded(v);
  for (int k : {5, 10, 15, 29, 30, 35}) {
    float t;
    const float s = SumOfKSmallest(p.data(), static_cast<int>(p.size()), 40, k, 0.0f, &t);
    EXPECT_NEAR(s, SortedSum(v, k), 1e-5) << "k " << k;
  }
}

// Every value twice (points seen twice): ties among the values the search
// steps through near the k-th, on either side of it, from every guess.
TEST(SumOfKSmallestTest, PairsOfEqualValuesAroundTheKth) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> d(0.01f, 0.2f);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<float> v;
    for (int i = 0; i < 60; ++i) v.insert(v.end(), 2, d(rng));
    std::shuffle(v.begin(), v.end(), rng);
    const std::vector<float> p = Padded(v);
    const int k = 20 + trial % 60;
    std::vector<float> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    for (float g : {0.0f, sorted[k - 3], sorted[k], sorted[k + 4], 5.0f}) {
      float t;
      const float s = SumOfKSmallest(p.data(), static_cast<int>(p.size()), 120, k, g, &t);
      ASSERT_NEAR(s, SortedSum(v, k), 1e-5) << "trial " << trial << " k " << k << " guess " << g;
    }
  }
}

TEST(SumOfKSmallestTest, ZeroDistancesAndHugeOutliers) {
  std::vector<float> v = {0.0f, 0.0f, 0.0f, 1e6f, 2e6f, 0.001f, 0.002f};
  const std::vector<float> p = Padded(v);
  float t;
  EXPECT_NEAR(SumOfKSmallest(p.data(), 8, 7, 3, 0.0f, &t), 0.0, 1e-9);
  EXPECT_NEAR(SumOfKSmallest(p.data(), 8, 7, 5, 0.5f, &t), 0.003, 1e-7);
  EXPECT_NEAR(SumOfKSmallest(p.data(), 8, 7, 6, 0.5f, &t), 1e6 + 0.003, 1.0);
}

TEST(CountBandTest, CountsBelowEachOfTheThreeThresholds) {
  const std::vector<float> v = Padded({0.5f, 1.0f, 2.0f, 1.0f, 3.0f, 0.0f, 0.98f});
  int c = -1, cb = -1, ca = -1;
  float s = -1;
  CountBand(v.data(), static_cast<int>(v.size()), 1.0f, 0.99f, 1.01f, &c, &s, &cb, &ca);
  EXPECT_EQ(c, 3);   // 0.5, 0.0, 0.98
  EXPECT_EQ(cb, 3);  // the same: nothing in [0.99, 1.0)
  EXPECT_EQ(ca, 5);  // and both 1.0
  EXPECT_FLOAT_EQ(s, 1.48f);
}

#if defined(__SSE2__) && defined(__x86_64__) && defined(__GNUC__)
bool CpuHasAvx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}

uint32_t Bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

// The AVX2 path adds in the SSE2 path's order: the same counts and the same
// bits of the sum on every length (multiples of 4 and of 8), with values
// near each threshold, ties, zeros and "no value".
TEST(CountBandTest, TheAvx2AndSse2PathsGiveTheSameBits) {
  if (!CpuHasAvx2()) GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(0.0f, 0.1f);
  for (int padded = 4; padded <= 132; padded += 4) {
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<float> v(padded);
      for (float& x : v) x = u(rng);
      v[rng() % padded] = kNoValue;
      v[rng() % padded] = 0.0f;
      v[rng() % padded] = v[rng() % padded];
      const float t = v[rng() % padded];
      int c1, b1, a1, c2, b2, a2;
      float s1, s2;
      internal::CountBandSse2(v.data(), padded, t, 0.98f * t, 1.02f * t, &c1, &s1, &b1, &a1);
      internal::CountBandAvx2(v.data(), padded, t, 0.98f * t, 1.02f * t, &c2, &s2, &b2, &a2);
      ASSERT_EQ(c1, c2) << padded;
      ASSERT_EQ(b1, b2) << padded;
      ASSERT_EQ(a1, a2) << padded;
      ASSERT_EQ(Bits(s1), Bits(s2)) << padded << ": " << s1 << " against " << s2;
    }
  }
}

// The same for the window distances: every output value, the count and the
// sum's bits, on windows 4 to 20 lanes wide with holes (NaN), far points and
// masked lanes.
TEST(WindowDistancesTest, TheAvx2AndSse2PathsGiveTheSameBits) {
  if (!CpuHasAvx2()) GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937 rng(22);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f), u01(0.0f, 1.0f);
  const int stride = 24, rows = 11;
  std::vector<float> X(stride * rows), Y(stride * rows), Z(stride * rows);
  for (int lanes = 4; lanes <= 20; lanes += 4) {
    for (int trial = 0; trial < 50; ++trial) {
      for (size_t i = 0; i < X.size(); ++i) {
        X[i] = u(rng), Y[i] = u(rng), Z[i] = u01(rng) < 0.1f ? std::nanf("") : u(rng);
        if (u01(rng) < 0.02f) X[i] = 1e7f;  // beyond kMaxSquare
      }
      std::vector<uint32_t> ok(rows * lanes);
      for (uint32_t& m : ok) m = u01(rng) < 0.9f ? ~0u : 0u;
      std::vector<float> o1(rows * lanes), o2(rows * lanes);
      int c1, c2;
      float s1, s2;
      internal::WindowDistancesSse2(X.data(), Y.data(), Z.data(), stride, rows, lanes, ok.data(),
                                    0.1f, -0.2f, 0.3f, o1.data(), &c1, &s1);
      internal::WindowDistancesAvx2(X.data(), Y.data(), Z.data(), stride, rows, lanes, ok.data(),
                                    0.1f, -0.2f, 0.3f, o2.data(), &c2, &s2);
      ASSERT_EQ(c1, c2) << lanes;
      ASSERT_EQ(Bits(s1), Bits(s2)) << lanes << ": " << s1 << " against " << s2;
      for (size_t i = 0; i < o1.size(); ++i)
        ASSERT_EQ(Bits(o1[i]), Bits(o2[i])) << lanes << " at " << i;
    }
  }
}
#endif

// The bound: the result is never above the exact sum, and below it by at
// most slack * band / (1 - band) * v_k (v_k: the k-th smallest value), as
// the threshold it stops at lies within the band of v_k.
// With `tied` the values at the k-th are equal and the exact search's
// threshold need not have k values below it (SumOfKSmallest).
void ExpectWithinSlack(const std::vector<float>& p, int valid, int k, int slack, float band,
                       float guess, const std::vector<float>& valid_values, const char* what,
                       bool tied = false) {
  float t = -1.0f;
  const float s = SumOfKSmallestWithin(p.data(), static_cast<int>(p.size()), valid, k, slack, band,
                                       guess, &t);
  const double exact = SortedSum(valid_values, k);
  std::vector<float> sorted = valid_values;
  std::sort(sorted.begin(), sorted.end());
  const double vk = sorted[k - 1];
  const double rounding = 1e-5 * exact + 1e-6;
  EXPECT_LE(s, exact + rounding) << what;
  EXPECT_GE(s, exact - slack * band / (1.0 - band) * vk - rounding) << what;
  EXPECT_GE(s, 0.0f) << what;
  int c;
  float below;
  CountAndSumBelow(p.data(), static_cast<int>(p.size()), t, &c, &below);
  if (!tied) {
    EXPECT_LE(std::abs(c - k), slack) << what << ": the threshold has k +- slack values below it";
  }
}

TEST(SumOfKSmallestWithinTest, WithinTheBoundOnRandomWindows) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> near(0.0f, 0.05f), far(0.5f, 3.0f);
  std::uniform_int_distribution<int> size(60, 168);
  float guess = 0.01f;
  int exact_hits = 0, trials = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = size(rng);
    std::vector<float> v;
    const int far_share = trial % 4;  // an object's edge: background beyond a gap
    for (int i = 0; i < n; ++i) v.push_back(i * 4 < n * far_share ? far(rng) : near(rng));
    std::vector<float> p = Padded(v);
    const int k = std::min<int>(50, n - 1);
    for (float g : {guess, 1000.0f, 1e-4f}) {
      float t;
      const float s = SumOfKSmallestWithin(p.data(), static_cast<int>(p.size()), n, k, 2, 0.02f, g, &t);
      ExpectWithinSlack(p, n, k, 2, 0.02f, g, v, "random window");
      exact_hits += std::abs(s - SortedSum(v, k)) <= 1e-5 * SortedSum(v, k) + 1e-6;
      ++trials;
      if (g == guess) guess = t;
    }
  }
  // Not every answer is the exact one (else the slack would do nothing).
  EXPECT_LT(exact_hits, trials);
}

TEST(SumOfKSmallestWithinTest, AGapAtTheKthGivesTheExactSum) {
  // 48 near values, then the background 1 m away: the 49th and 50th nearest
  // are far, and counting them at a threshold near the surface would make an
  // edge point look like a surface point.
  std::vector<float> v;
  for (int i = 0; i < 48; ++i) v.push_back(0.01f + 0.0002f * static_cast<float>(i));
  for (int i = 0; i < 40; ++i) v.push_back(1.0f + 0.01f * static_cast<float>(i));
  const std::vector<float> p = Padded(v);
  for (float g : {0.0197f, 0.02f, 0.03f, 0.5f}) {
    float t;
    const float s = SumOfKSmallestWithin(p.data(), static_cast<int>(p.size()), 88, 50, 2, 0.02f, g, &t);
    EXPECT_NEAR(s, SortedSum(v, 50), 1e-5) << "guess " << g;
  }
  // A trial among the far values: there the band is 2 % of 1 m, and the
  // bound holds.
  for (float g : {0.99f, 1.005f, 1.02f}) ExpectWithinSlack(p, 88, 50, 2, 0.02f, g, v, "far guess");
}

TEST(SumOfKSmallestWithinTest, AGapAfterTheKthGivesTheExactSum) {
  // 50 near values, then the background from 0.985 m on: with a guess
  // among the far values (the previous pixel across a depth edge), the
  // 51st and 52nd lie within 2 % below t = 1, but the 50th does not, and
  // counting from t would take 2 * (t - 0.99) off, as much as a near
  // distance (a review's case).
  std::vector<float> v;
  for (int i = 0; i < 50; ++i) v.push_back(0.01f + 0.0002f * static_cast<float>(i));
  for (int i = 0; i < 40; ++i) v.push_back(0.985f + 0.01f * static_cast<float>(i));
  const std::vector<float> p = Padded(v);
  for (float g : {1.0f, 0.999f, 1.004f, 0.0199f}) {
    float t;
    const float s = SumOfKSmallestWithin(p.data(), static_cast<int>(p.size()), 90, 50, 2, 0.02f, g, &t);
    EXPECT_NEAR(s, SortedSum(v, 50), 1e-5) << "guess " << g;
    ExpectWithinSlack(p, 90, 50, 2, 0.02f, g, v, "gap after the k-th");
  }
  // k = 1 with a zero distance (a duplicate point) before the gap: never
  // below 0.
  const std::vector<float> z = Padded({0.0f, 0.99f, 0.995f, 1.0f, 1.2f});
  float t;
  EXPECT_NEAR(SumOfKSmallestWithin(z.data(), static_cast<int>(z.size()), 5, 1, 2, 0.02f, 1.0f, &t),
              0.0, 1e-9);
}

TEST(SumOfKSmallestWithinTest, NoSlackOrNoGuessIsTheExactSearch) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> d(0.0f, 0.1f);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<float> v(120);
    for (float& x : v) x = d(rng);
    const std::vector<float> p = Padded(v);
    for (auto [slack, band, g] : {std::tuple{0, 0.02f, 0.05f}, std::tuple{2, 0.0f, 0.05f},
                                  std::tuple{2, 0.02f, 0.0f}}) {
      float t1, t2;
      const float within =
          SumOfKSmallestWithin(p.data(), static_cast<int>(p.size()), 120, 50, slack, band, g, &t1);
      const float exact = SumOfKSmallest(p.data(), static_cast<int>(p.size()), 120, 50, g, &t2);
      EXPECT_EQ(within, exact);
      EXPECT_EQ(t1, t2);
    }
  }
}

TEST(SumOfKSmallestWithinTest, TiedValuesAtTheKth) {
  std::vector<float> v(10, 0.1f);
  v.insert(v.end(), 20, 0.2f);
  v.insert(v.end(), 10, 0.4f);
  const std::vector<float> p = Padded(v);
  for (int k : {5, 10, 15, 29, 30, 35}) {
    for (float g : {0.1f, 0.2f, 0.3f}) {
      ExpectWithinSlack(p, 40, k, 2, 0.02f, g, v, "ties", /*tied=*/true);
    }
  }
}

TEST(SqrtOrNoValueTest, MissingAndFarAreNoValue) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> sq = {4.0f, nan, 2e12f, 0.0f};
  std::vector<float> out(4);
  SqrtOrNoValue(sq.data(), 4, out.data());
  EXPECT_FLOAT_EQ(out[0], 2.0f);
  EXPECT_EQ(out[1], kNoValue);
  EXPECT_EQ(out[2], kNoValue);
  EXPECT_FLOAT_EQ(out[3], 0.0f);
}

// The window filter against a plain implementation of its definition (the
// k nearest of the window by sorting, mean + s * std), on a rough surface
// with holes, edges and flying pixels: the same points kept.
TEST(WindowOutlierFilterTest, FullWindowMatchesSortingDefinition) {
  const int w = 64, h = 48, k = 50;
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.004f);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  std::vector<Eigen::Vector3f> pts;
  std::vector<int> index(w * h, -1);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (u01(rng) < 0.1f) continue;  // holes
      float z = u < 30 ? 1.5f : 3.0f;  // a depth edge
      if (u01(rng) < 0.02f) z = 0.5f + 3.0f * u01(rng);  // flying pixels
      index[v * w + u] = static_cast<int>(pts.size());
      pts.emplace_back(z * (u - 32) / 365.0f, z * (v - 24) / 365.0f, z + noise(rng));
    }
  }
  for (const auto& [r, sd] : std::vector<std::pair<int, double>>{{6, 0.0}, {6, 0.3}, {4, 0.0}}) {
    const std::vector<bool> keep = WindowOutlierFilter(pts, index, w, h, k, sd, r, 1);
    std::vector<double> mean(pts.size());
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const int i = index[v * w + u];
        if (i < 0) continue;
        std::vector<float> d;
        for (int dv = -r; dv <= r; ++dv) {
          for (int du = -r; du <= r; ++du) {
            const int uu = u + du, vv = v + dv;
            if ((du == 0 && dv == 0) || uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
            const int j = index[vv * w + uu];
            if (j >= 0) d.push_back((pts[j] - pts[i]).norm());
          }
        }
        const int kk = std::min<int>(k, static_cast<int>(d.size()));
        mean[i] = kk > 0 ? SortedSum(d, kk) / kk : std::numeric_limits<double>::infinity();
      }
    }
    double s = 0, s2 = 0;
    int valid = 0;
    for (double m : mean) {
      if (!std::isfinite(m)) continue;
      s += m, s2 += m * m, ++valid;
    }
    const double mu = s / valid, limit = mu + sd * std::sqrt(s2 / valid - mu * mu);
    int differ = 0, dropped = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
      const bool want = mean[i] <= limit;
      // Float rounding may flip a point whose mean is within 1e-5 of the limit.
      if (want != keep[i] && std::abs(mean[i] - limit) > 1e-5 * limit) ++differ;
      dropped += !want;
    }
    EXPECT_EQ(differ, 0) << "radius " << r << ", stddev_mul " << sd;
    EXPECT_GT(dropped, 20);  // the flying pixels at least
  }
}

// With a slack of 2 (PreprocessOptions::outlier_window_k_slack) each
// point's mean may be below the exact one by slack * band * t / k (t: about
// its k-th distance), and the frame's limit by the mean of that: a point
// may only change sides within those margins of the limit.
TEST(WindowOutlierFilterTest, WithASlackOnlyPointsAtTheLimitChangeSides) {
  const int w = 160, h = 120, k = 50, r = 5, slack = 2;
  const float band = 0.02f;  // kKSlackBand in preprocess.cc
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 0.004f);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  std::vector<Eigen::Vector3f> pts;
  std::vector<int> index(w * h, -1);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (u01(rng) < 0.1f) continue;
      // A surface receding from 1 m to 4 m (every spacing between), a
      // depth edge, flying pixels.
      float z = u < 70 ? 1.0f + 3.0f * v / h : 2.5f;
      if (u01(rng) < 0.02f) z = 0.5f + 3.0f * u01(rng);
      index[v * w + u] = static_cast<int>(pts.size());
      pts.emplace_back(z * (u - 80) / 365.0f, z * (v - 60) / 365.0f, z + z * noise(rng));
    }
  }
  const std::vector<bool> exact = WindowOutlierFilter(pts, index, w, h, k, 0.0, r, 1);
  const std::vector<bool> within =
      WindowOutlierFilter(pts, index, w, h, k, 0.0, r, 1, nullptr, nullptr, slack);
  std::vector<double> mean(pts.size()), margin(pts.size(), 0.0);
  double s = 0, margins = 0;
  int valid = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const int i = index[v * w + u];
      if (i < 0) continue;
      std::vector<float> d;
      for (int dv = -r; dv <= r; ++dv) {
        for (int du = -r; du <= r; ++du) {
          const int uu = u + du, vv = v + dv;
          if ((du == 0 && dv == 0) || uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
          const int j = index[vv * w + uu];
          if (j >= 0) d.push_back((pts[j] - pts[i]).norm());
        }
      }
      const int kk = std::min<int>(k, static_cast<int>(d.size()));
      if (kk == 0) continue;
      std::sort(d.begin(), d.end());
      mean[i] = SortedSum(d, kk) / kk;
      const float t = d[std::min<size_t>(kk + slack, d.size()) - 1] * (1.0f + band);
      margin[i] = slack * band * t / kk;
      s += mean[i], margins += margin[i], ++valid;
    }
  }
  const double limit = s / valid, shift = margins / valid;
  int changed = 0, allowed = 0, dropped = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    dropped += !within[i];
    if (within[i] == exact[i]) continue;
    ++changed;
    allowed += std::abs(mean[i] - limit) <= margin[i] + shift + 1e-5 * limit;
  }
  EXPECT_EQ(changed, allowed) << "only points within the margins of the limit change sides";
  EXPECT_LT(changed, static_cast<int>(pts.size()) / 100);
  // The scene (fixed seed) has points at the limit: some do change sides,
  // so the slack was used (5 of 17,246 when this test was written).
  EXPECT_GE(changed, 1);
  EXPECT_GT(dropped, 20);  // the flying pixels at least
}

}  // namespace
}  // namespace floorwatch
