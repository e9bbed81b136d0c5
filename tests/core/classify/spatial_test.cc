#include "core/classify/spatial.h"

#include <gtest/gtest.h>

namespace floorwatch {
namespace {

TEST(NeighbourFilterTest, NeedsFivePositiveNeighboursWithinHalfAMetre) {
  std::vector<Eigen::Vector3f> pts;
  std::vector<bool> pos;
  // A tight group of 6 positives: each has 5 neighbours.
  for (int i = 0; i < 6; ++i) {
    pts.emplace_back(0.05f * i, 0, 0);
    pos.push_back(true);
  }
  // A group of 5: each has only 4.
  for (int i = 0; i < 5; ++i) {
    pts.emplace_back(10 + 0.05f * i, 0, 0);
    pos.push_back(true);
  }
  // Negatives do not count as neighbours.
  for (int i = 0; i < 3; ++i) {
    pts.emplace_back(10.1f, 0.1f * i, 0);
    pos.push_back(false);
  }
  // Just over 0.5 m from the first group: no neighbour.
  pts.emplace_back(0.125f, 0.5f, 0);
  pos.push_back(true);
  const auto kept = NeighbourFilter(pts, pos, 0.5, 5);
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(kept[i]) << i;
  for (int i = 6; i < 14; ++i) EXPECT_FALSE(kept[i]) << i;
}

TEST(EuclideanClustersTest, SingleLinkageAtTheTolerance) {
  std::vector<Eigen::Vector3f> pts = {{0, 0, 0}, {0.9f, 0, 0}, {1.8f, 0, 0}, {3.0f, 0, 0}, {3.5f, 0, 0},
                                      {0.9f, 0.5f, 0}};
  const auto c = EuclideanClusters(pts, {}, 1.0);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0], (std::vector<int>{0, 1, 2, 5}));
  EXPECT_EQ(c[1], (std::vector<int>{3, 4}));
  std::vector<bool> use = {true, false, true, true, true, true};
  const auto d = EuclideanClusters(pts, use, 1.0);
  ASSERT_EQ(d.size(), 4u);  // without point 1: {0} {2} {3, 4} {5} (5 is 1.03 m from 0 and 2)
}

// Two 1.7 m bodies of patch centroids 0.12 m apart, lying end to end with a
// 1.4 m gap, bridged by three stray positives 0.8 m apart (a bag, a
// cushion): one 1.0 m cluster 4.8 m long.
std::vector<Eigen::Vector3f> TwoBodiesAndABridge() {
  std::vector<Eigen::Vector3f> pts;
  for (int body = 0; body < 2; ++body) {
    const float x0 = body == 0 ? 0.0f : 3.1f;
    for (int i = 0; i < 15; ++i) {
      for (int j = 0; j < 3; ++j) pts.emplace_back(x0 + 0.12f * i, 0.12f * j, 0.15f);
    }
  }
  for (int k = 1; k <= 3; ++k) pts.emplace_back(1.68f + 0.35f * k, 0.12f, 0.2f);
  return pts;
}

TEST(SplitLongClustersTest, ABridgedPairOfBodiesComesApartAtHalfTheTolerance) {
  const std::vector<Eigen::Vector3f> pts = TwoBodiesAndABridge();
  const auto merged = EuclideanClusters(pts, {}, 1.0);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_NEAR(ClusterLength(pts, merged[0]), 3.1 + 1.68, 0.05);
  const auto parts = SplitLongClusters(pts, merged, 1.0, 2.5, 0.25);
  // At 0.5 m the bridge still links (0.35 m steps); at 0.25 m it does not:
  // the two bodies (45 patches each) and the three bridge points alone.
  ASSERT_EQ(parts.size(), 5u);
  EXPECT_EQ(parts[0].size(), 45u);
  EXPECT_EQ(parts[0].front(), 0);
  EXPECT_EQ(parts[1].size(), 45u);
  EXPECT_EQ(parts[1].front(), 45);
  for (size_t k = 2; k < 5; ++k) EXPECT_EQ(parts[k].size(), 1u);
  for (const auto& p : parts) EXPECT_LE(ClusterLength(pts, p), 2.5);
  // 0 = the paper: unchanged. A body alone is never split.
  EXPECT_EQ(SplitLongClusters(pts, merged, 1.0, 0.0, 0.25), merged);
  std::vector<bool> one(pts.size(), false);
  for (int i = 0; i < 45; ++i) one[i] = true;
  const auto body = EuclideanClusters(pts, one, 1.0);
  EXPECT_EQ(SplitLongClusters(pts, body, 1.0, 2.5, 0.25), body);
  // A minimum tolerance above 0.35 m leaves the bridged pair whole; a
  // non-positive one still ends.
  EXPECT_EQ(SplitLongClusters(pts, merged, 1.0, 2.5, 0.5).size(), 1u);
  EXPECT_EQ(SplitLongClusters(pts, merged, 1.0, 2.5, 0.0).size(), 5u);
}

TEST(SuppressNearDetectionsTest, KeepsTheBestOfDetectionsWithinTheRadius) {
  // Two parts of one body 0.65 m apart (0.5 and 1.2), a third 1.5 m from the
  // better one, and a fourth exactly 1.0 m from the third (inclusive).
  const std::vector<Eigen::Vector2d> xy = {{0.0, 0.0}, {0.65, 0.0}, {2.15, 0.0}, {2.15, 1.0}};
  const std::vector<double> score = {0.5, 1.2, 0.3, 0.9};
  EXPECT_EQ(SuppressNearDetections(xy, score, 1.0), (std::vector<int>{1, 3}));
  // 0 (the paper) and a negative radius keep all; a small one keeps the
  // pair 0.65 m apart.
  EXPECT_EQ(SuppressNearDetections(xy, score, 0.0), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(SuppressNearDetections(xy, score, -1.0), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(SuppressNearDetections(xy, score, 0.5), (std::vector<int>{0, 1, 2, 3}));
  // Ties go to the lower index; a suppressed detection suppresses nothing
  // (greedy: the middle one goes, the last, 0.9 m from it and 1.8 m from
  // the first, stays).
  EXPECT_EQ(SuppressNearDetections({{0, 0}, {0.5, 0}}, {1.0, 1.0}, 1.0), (std::vector<int>{0}));
  EXPECT_EQ(SuppressNearDetections({{0, 0}, {0.9, 0}, {1.8, 0}}, {2.0, 1.0, 0.5}, 1.0),
            (std::vector<int>{0, 2}));
  EXPECT_TRUE(SuppressNearDetections({}, {}, 1.0).empty());
}

}  // namespace
}  // namespace floorwatch
