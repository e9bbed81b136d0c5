#include "core/preprocess/k_smallest.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace floorwatch
