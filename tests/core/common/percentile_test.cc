#include "core/common/percentile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace floorwatch {
namespace {

// The definitions written out on a sorted copy.
double SortedNearestRank(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(q * v.size());
  return v[rank < 1 ? 0 : std::min(v.size(), static_cast<size_t>(rank)) - 1];
}
double SortedInterpolated(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t lo = static_cast<size_t>(pos);
  const size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

TEST(PercentileTest, EmptySampleGivesZero) {
  EXPECT_EQ(NearestRankPercentile({}, 0.5), 0.0);
  EXPECT_EQ(InterpolatedPercentile({}, 0.99), 0.0);
}

TEST(PercentileTest, NearestRankOfOneToHundred) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);  // reversed on purpose
  EXPECT_EQ(NearestRankPercentile(v, 0.0), 1.0);
  EXPECT_EQ(NearestRankPercentile(v, 0.5), 50.0);
  EXPECT_EQ(NearestRankPercentile(v, 0.99), 99.0);
  EXPECT_EQ(NearestRankPercentile(v, 0.995), 100.0);
  EXPECT_EQ(NearestRankPercentile(v, 1.0), 100.0);
}

TEST(PercentileTest, InterpolatedMedianOfEvenSampleIsBetweenTheMiddleValues) {
  EXPECT_DOUBLE_EQ(InterpolatedPercentile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(InterpolatedPercentile({4, 1, 3, 2}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(InterpolatedPercentile({4, 1, 3, 2}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(InterpolatedPercentile({7}, 0.3), 7.0);
}

TEST(PercentileTest, OutOfRangeQuantilesAreClamped) {
  const std::vector<double> v = {3, 1, 2};
  EXPECT_EQ(NearestRankPercentile(v, -1.0), 1.0);
  EXPECT_EQ(NearestRankPercentile(v, 2.0), 3.0);
  EXPECT_EQ(InterpolatedPercentile(v, 5.0), 3.0);
  EXPECT_EQ(InterpolatedPercentile(v, std::nan("")), 1.0);
}

TEST(PercentileTest, MatchesTheSortedDefinitionsOnRandomSamples) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(0.0, 200.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> v(1 + rng() % 50);
    for (double& x : v) x = trial % 3 == 0 ? std::floor(value(rng) / 20) : value(rng);  // ties too
    for (double q : {0.0, 0.01, 0.1, 0.25, 0.5, 0.9, 0.95, 0.99, 1.0}) {
      EXPECT_EQ(NearestRankPercentile(v, q), SortedNearestRank(v, q))
          << "n " << v.size() << " q " << q;
      EXPECT_NEAR(InterpolatedPercentile(v, q), SortedInterpolated(v, q), 1e-12)
          << "n " << v.size() << " q " << q;
    }
  }
}

}  // namespace
}  // namespace floorwatch
