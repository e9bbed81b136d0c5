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

}  // namespace
}  // namespace floorwatch
