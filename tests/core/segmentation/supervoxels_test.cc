#include "core/segmentation/supervoxels.h"

#include <set>

#include <gtest/gtest.h>

namespace floorwatch {
namespace {

TEST(SupervoxelsTest, EmptyInputGivesNoPatches) {
  auto p = Supervoxelize({}, v1::SupervoxelOptions());
  ASSERT_TRUE(p.ok());
  EXPECT_TRUE(p->empty());
}

TEST(SupervoxelsTest, SplitsAPlaneIntoSeedSizedPatchesCoveringItsPoints) {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 120; ++i) {
    for (int j = 0; j < 60; ++j) pts.emplace_back(0.01f * i, 0.01f * j, 0.2f);  // 1.2 x 0.6 m
  }
  auto p = Supervoxelize(pts, v1::SupervoxelOptions());
  ASSERT_TRUE(p.ok()) << p.status();
  // Seeds every 0.12 m: about 10 x 5 patches.
  EXPECT_GE(p->size(), 20u);
  EXPECT_LE(p->size(), 80u);
  std::set<int> covered;
  for (const Patch& patch : *p) {
    EXPECT_FALSE(patch.points.empty());
    EXPECT_NEAR(patch.centroid.z(), 0.2f, 1e-4);
    for (int i : patch.points) EXPECT_TRUE(covered.insert(i).second) << "point in two patches";
  }
  EXPECT_GT(covered.size(), pts.size() * 9 / 10);
}

TEST(SupervoxelsTest, SeparatePatchesForTwoFarApartPlanes) {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 20; ++i) for (int j = 0; j < 20; ++j) pts.emplace_back(0.01f * i, 0.01f * j, 0.1f);
  for (int i = 0; i < 20; ++i) for (int j = 0; j < 20; ++j) pts.emplace_back(3 + 0.01f * i, 0.01f * j, 0.1f);
  auto p = Supervoxelize(pts, v1::SupervoxelOptions());
  ASSERT_TRUE(p.ok());
  for (const Patch& patch : *p) {
    bool left = false, right = false;
    for (int i : patch.points) (pts[i].x() < 1 ? left : right) = true;
    EXPECT_FALSE(left && right);
  }
}

}  // namespace
}  // namespace floorwatch
