#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/features/cluster_features.h"
#include "core/features/obb.h"
#include "core/features/patch_features.h"

namespace floorwatch {
namespace {

std::vector<int> All(size_t n) {
  std::vector<int> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<int>(i);
  return v;
}

TEST(EigenvalueTest, PlaneHasZeroSmallestEigenvalueAndItsNormal) {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 21; ++i) {
    for (int j = 0; j < 21; ++j) pts.emplace_back(0.01f * i, 0.005f * j, 0.3f);  // 0.2 x 0.1 m
  }
  const Eigenvalues ev = ScatterEigenvalues(pts, All(pts.size()));
  EXPECT_NEAR(ev.l0, 0.0, 1e-10);
  // Uniform grid over [0, L]: variance L^2/12 * (n+1)/(n-1).
  EXPECT_NEAR(ev.l2, 0.2 * 0.2 / 12 * 22 / 20, 1e-6);
  EXPECT_NEAR(ev.l1, 0.1 * 0.1 / 12 * 22 / 20, 1e-6);
  EXPECT_NEAR(std::abs(ev.normal.z()), 1.0, 1e-6);
}

TEST(EigenvalueTest, LineHasOneNonZeroEigenvalue) {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i <= 10; ++i) pts.emplace_back(0.1f * i, 0.1f * i, 0.0f);
  const Eigenvalues ev = ScatterEigenvalues(pts, All(pts.size()));
  EXPECT_NEAR(ev.l0, 0.0, 1e-10);
  EXPECT_NEAR(ev.l1, 0.0, 1e-10);
  // Points at t*(1,1,0)/sqrt2 * sqrt2 ... spread along the diagonal: 11 points,
  // spacing 0.1*sqrt2, population variance (n^2-1)/12 * h^2.
  EXPECT_NEAR(ev.l2, (121.0 - 1) / 12 * 0.02, 1e-6);
}

TEST(ObbTest, BoxRotatedAboutTheVerticalGivesItsSides) {
  std::vector<Eigen::Vector3f> pts;
  const double yaw = 0.6;
  const Eigen::Matrix3f R = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> ux(-0.9f, 0.9f), uy(-0.25f, 0.25f), uz(0.0f, 0.3f);
  for (int i = 0; i < 3000; ++i) pts.push_back(R * Eigen::Vector3f(ux(rng), uy(rng), uz(rng)) + Eigen::Vector3f(2, 1, 0));
  // The corners too, so the extents are exact.
  for (float x : {-0.9f, 0.9f}) for (float y : {-0.25f, 0.25f}) for (float z : {0.0f, 0.3f})
    pts.push_back(R * Eigen::Vector3f(x, y, z) + Eigen::Vector3f(2, 1, 0));
  const OrientedBox box = GravityAlignedObb(pts, Eigen::Vector3d::UnitZ());
  // PCA axes of random samples are within ~2 degrees of the true sides.
  EXPECT_NEAR(box.extents.x(), 1.8, 0.03);   // width: the longer horizontal side
  EXPECT_NEAR(box.extents.y(), 0.5, 0.04);   // depth
  EXPECT_NEAR(box.extents.z(), 0.3, 1e-5);   // height
  EXPECT_NEAR(box.center.x(), 2.0, 0.01);
  EXPECT_NEAR(box.center.y(), 1.0, 0.01);
  EXPECT_NEAR(box.center.z(), 0.15, 1e-5);
  EXPECT_NEAR(std::abs(box.axes.col(0).dot(R.col(0).cast<double>())), 1.0, 1e-3 + 1 - std::cos(2 * M_PI / 180));
  EXPECT_NEAR(box.axes.determinant(), 1.0, 1e-9);
  EXPECT_TRUE(ObbContains(box, Eigen::Vector3d(2, 1, 0.1)));
  EXPECT_FALSE(ObbContains(box, Eigen::Vector3d(2, 1, 0.5)));
}

TEST(PatchFeaturesTest, HorizontalSquarePatch) {
  Patch p;
  std::vector<Eigen::Vector3f> pts;
  std::vector<float> h;
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 5; ++j) {
      pts.emplace_back(0.01f * i, 0.01f * j, 0.2f);
      h.push_back(0.2f);
    }
  }
  p.points = All(pts.size());
  p.voxel_normals = {Eigen::Vector3f::UnitZ(), -Eigen::Vector3f::UnitZ()};
  const std::vector<float> f = PatchFeatures(pts, h, p, Eigen::Vector3d::UnitZ());
  ASSERT_EQ(f.size(), static_cast<size_t>(kPatchFeatureCount));
  EXPECT_NEAR(f[0], 0.0f, 1e-9);         // compactness of a plane
  EXPECT_NEAR(f[3], 0.0f, 1e-3);         // parallel to the floor (sign of normals ignored)
  EXPECT_NEAR(f[4], 0.0f, 1e-3);
  EXPECT_NEAR(f[5], 0.2f, 1e-6);         // top
  EXPECT_NEAR(f[6], 0.2f, 1e-6);         // bottom
  EXPECT_NEAR(f[7], 0.10f, 1e-4);        // W
  EXPECT_NEAR(f[8], 0.0f, 1e-6);         // H
  EXPECT_NEAR(f[9], 0.05f, 1e-4);        // D
  EXPECT_NEAR(f[12], 0.005f, 1e-5);      // W*D
  EXPECT_NEAR(f[14], 0.5f, 1e-3);        // D/W
  for (float v : f) EXPECT_TRUE(std::isfinite(v));
}

TEST(PatchFeaturesTest, ShapeFromVoxelCentroidsAveragesAxialNoiseAway) {
  // A 12 x 12 cm level patch at 0.2 m with 1 cm of noise in height, as
  // 2 x 2 voxels of 6 cm whose centroids are their points' means.
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  Patch p;
  std::vector<Eigen::Vector3f> pts;
  // Eigen's default constructor leaves a vector uninitialised, `= {}` too:
  // zeroed explicitly (the ASan build's stack showed the garbage).
  Eigen::Vector3f sum[2][2];
  for (auto& row : sum) {
    for (auto& v : row) v.setZero();
  }
  int count[2][2] = {};
  for (int i = 0; i < 24; ++i) {
    for (int j = 0; j < 24; ++j) {
      const Eigen::Vector3f q(0.005f * i, 0.005f * j, 0.2f + noise(rng));
      pts.push_back(q);
      sum[i / 12][j / 12] += q;
      ++count[i / 12][j / 12];
    }
  }
  p.points = All(pts.size());
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) p.voxel_centroids.push_back(sum[a][b] / count[a][b]);
  }
  p.voxel_normals = {Eigen::Vector3f::UnitZ()};
  const std::vector<float> raw = PatchFeatures(pts, {}, p, Eigen::Vector3d::UnitZ());
  const std::vector<float> vox = PatchFeatures(pts, {}, p, Eigen::Vector3d::UnitZ(), true);
  EXPECT_NEAR(raw[0], 1e-4f, 2e-5f);  // the noise variance, (1 cm)^2
  EXPECT_LT(vox[0], raw[0] / 20);     // 144 points a voxel: variance / 144 at most a few times
  // Only features 0-2 change; with fewer than 3 voxels the points are used.
  for (int k = 3; k < kPatchFeatureCount; ++k) EXPECT_EQ(raw[k], vox[k]) << k;
  p.voxel_centroids.resize(2);
  EXPECT_EQ(PatchFeatures(pts, {}, p, Eigen::Vector3d::UnitZ(), true), raw);
}

TEST(PatchFeaturesTest, VerticalPatchIsAtNinetyDegrees) {
  Patch p;
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i <= 10; ++i) for (int j = 0; j <= 10; ++j) pts.emplace_back(1.0f, 0.01f * i, 0.1f + 0.01f * j);
  p.points = All(pts.size());
  p.voxel_normals = {Eigen::Vector3f::UnitX()};
  const std::vector<float> f = PatchFeatures(pts, {}, p, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(f[3], 90.0f, 1e-3);
  EXPECT_NEAR(f[5], 0.2f, 1e-5);
  EXPECT_NEAR(f[6], 0.1f, 1e-5);
  EXPECT_NEAR(f[8], 0.1f, 1e-5);
}

// Patches for the context features: only the centroid (x, y) and the Table
// I features they read (3: angle mean, 5: top height) matter.
Patch PatchAt(float x, float y) {
  Patch p;
  p.centroid = Eigen::Vector3f(x, y, 0.2f);
  return p;
}

std::vector<float> TableIWith(float angle_mean, float top) {
  std::vector<float> f(kPatchFeatureCount, 0.0f);
  f[3] = angle_mean;
  f[5] = top;
  return f;
}

TEST(PatchContextFeaturesTest, NeighboursWithinTheRadiusAlongTheFloor) {
  // Three patches within 0.4 m of the first (one 0.3 m above it: along the
  // floor only x-y counts), one 0.41 m away, one far. Equal point counts.
  std::vector<Patch> patches = {PatchAt(0, 0), PatchAt(0.2f, 0), PatchAt(0, 0.39f),
                                PatchAt(0.41f, 0), PatchAt(5, 5)};
  for (Patch& p : patches) p.points.assign(10, 0);
  patches[1].centroid.z() = 0.5f;
  std::vector<std::vector<float>> f = {TableIWith(10, 0.20f), TableIWith(20, 0.40f),
                                       TableIWith(30, 0.30f), TableIWith(80, 0.60f),
                                       TableIWith(5, 0.10f)};
  AppendPatchContextFeatures(patches, 0.4, &f);
  ASSERT_EQ(f[0].size(), static_cast<size_t>(PatchFeatureCount(true)));
  EXPECT_EQ(PatchFeatureCount(true), 21);
  // Patch 0: itself, 1 and 2. Tops 0.2, 0.4, 0.3: max 0.4, mean 0.3,
  // population std sqrt(((0.1)^2 + 0 + (0.1)^2) / 3); angles 10, 20, 30.
  EXPECT_NEAR(f[0][16], 3.0f, 1e-5);
  EXPECT_NEAR(f[0][17], 0.40f, 1e-6);
  EXPECT_NEAR(f[0][18], 0.30f, 1e-6);
  EXPECT_NEAR(f[0][19], std::sqrt(0.02f / 3.0f), 1e-5);
  EXPECT_NEAR(f[0][20], 20.0f, 1e-4);
  // Patch 3 (0.41, 0): patch 1 (0.21 away) and patch 2 (sqrt(0.41^2 +
  // 0.39^2) = 0.566 away, out); patch 0 is 0.41 away, out.
  EXPECT_NEAR(f[3][16], 2.0f, 1e-5);
  EXPECT_NEAR(f[3][17], 0.60f, 1e-6);
  // The lone patch sees itself only: its own top, no spread.
  EXPECT_NEAR(f[4][16], 1.0f, 1e-6);
  EXPECT_NEAR(f[4][18], 0.10f, 1e-6);
  EXPECT_FLOAT_EQ(f[4][19], 0.0f);
  // Table I's 16 are left as they were.
  EXPECT_FLOAT_EQ(f[2][5], 0.30f);
}

TEST(PatchContextFeaturesTest, SparseFragmentsAroundABodyWeighLittle) {
  // A 200-point patch at top 0.3 m, 45 degrees, and four 2-point fragments
  // of floor around it (top 0.05 m, 10 degrees).
  std::vector<Patch> patches = {PatchAt(0, 0), PatchAt(0.1f, 0), PatchAt(-0.1f, 0), PatchAt(0, 0.1f),
                                PatchAt(0, -0.1f)};
  patches[0].points.assign(200, 0);
  for (size_t i = 1; i < patches.size(); ++i) patches[i].points.assign(2, 0);
  std::vector<std::vector<float>> f = {TableIWith(45, 0.3f), TableIWith(10, 0.05f),
                                       TableIWith(10, 0.05f), TableIWith(10, 0.05f),
                                       TableIWith(10, 0.05f)};
  AppendPatchContextFeatures(patches, 0.4, &f);
  // Worth (208)^2 / (200^2 + 4 * 4) = 1.08 patches, not 5.
  EXPECT_NEAR(f[0][16], 208.0 * 208.0 / (40000.0 + 16.0), 1e-3);
  EXPECT_NEAR(f[0][17], 0.30f, 1e-6);  // the highest top is not weighted
  EXPECT_NEAR(f[0][18], (200 * 0.3 + 8 * 0.05) / 208.0, 1e-5);
  EXPECT_NEAR(f[0][20], (200 * 45.0 + 8 * 10.0) / 208.0, 1e-3);
}

TEST(PatchContextFeaturesTest, NeighboursAcrossGridCellsAndNegativeCoordinates) {
  // 0.05 m apart across the cell boundaries at 0 (cells of 0.4 m).
  std::vector<Patch> patches = {PatchAt(-0.02f, -0.02f), PatchAt(0.02f, 0.02f),
                                PatchAt(-0.02f, 0.02f)};
  std::vector<std::vector<float>> f(3, TableIWith(0, 0.1f));
  AppendPatchContextFeatures(patches, 0.4, &f);
  for (const auto& v : f) EXPECT_NEAR(v[16], 3.0f, 1e-5);  // empty patches weigh 1 point
}

TEST(PatchContextFeaturesTest, NonFinitePatchGetsZeros) {
  std::vector<Patch> patches = {PatchAt(0, 0), PatchAt(NAN, 0)};
  std::vector<std::vector<float>> f(2, TableIWith(0, 0.1f));
  AppendPatchContextFeatures(patches, 0.4, &f);
  EXPECT_NEAR(f[0][16], 1.0f, 1e-6);  // the NaN patch is nobody's neighbour
  for (int k = 16; k < 21; ++k) EXPECT_FLOAT_EQ(f[1][k], 0.0f);
}

TEST(ClusterFeaturesTest, HistogramBinsFollowThePaper) {
  EXPECT_EQ(DecisionBin(0.0), 0);
  EXPECT_EQ(DecisionBin(0.2499), 0);
  EXPECT_EQ(DecisionBin(0.25), 1);
  EXPECT_EQ(DecisionBin(0.4999), 1);
  EXPECT_EQ(DecisionBin(0.5), 2);
  EXPECT_EQ(DecisionBin(0.999), 2);
  EXPECT_EQ(DecisionBin(1.0), 3);
  EXPECT_EQ(DecisionBin(7.0), 3);
  EXPECT_EQ(DecisionBin(-0.1), 0);
}

TEST(ClusterFeaturesTest, CountsSharesAndBins) {
  // Five patches of one point each on a line; members 0..3, patch 4 inside
  // the box (negative), far patch 5 outside.
  std::vector<Eigen::Vector3f> pts = {{0, 0, 0.1f}, {0.4f, 0, 0.1f}, {0.8f, 0, 0.1f}, {1.2f, 0, 0.2f},
                                      {0.6f, 0, 0.15f}, {5, 5, 0.1f}};
  std::vector<Patch> patches(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    patches[i].points = {static_cast<int>(i)};
    patches[i].centroid = pts[i];
  }
  std::vector<float> dec = {0.1f, 0.3f, 0.7f, 1.5f, -1.0f, -1.0f};
  ClusterFeatureInput in{&pts, &patches, &dec, Eigen::Vector3d::UnitZ()};
  const ClusterDescription c = DescribeCluster(in, {0, 1, 2, 3});
  ASSERT_EQ(c.features.size(), static_cast<size_t>(kClusterFeatureCount));
  EXPECT_NEAR(c.features[0], 1.2f, 1e-5);  // W
  EXPECT_NEAR(c.features[1], 0.1f, 1e-5);  // H
  EXPECT_NEAR(c.features[3], 4.0f, 0);
  EXPECT_EQ(c.num_patches, 5);
  EXPECT_NEAR(c.features[4], 0.8f, 1e-6);
  EXPECT_EQ(c.features[5], 1.0f);
  EXPECT_EQ(c.features[6], 1.0f);
  EXPECT_EQ(c.features[7], 1.0f);
  EXPECT_EQ(c.features[8], 1.0f);
}

TEST(ClusterFeaturesTest, ShareByPointsWeighsEachPatchByItsPoints) {
  // Two member patches of 10 points each along x, and inside their box two
  // negative fragments of 1 point each; one more negative far away.
  std::vector<Eigen::Vector3f> pts;
  std::vector<Patch> patches(5);
  auto add = [&](int patch, Eigen::Vector3f p) {
    patches[patch].points.push_back(static_cast<int>(pts.size()));
    pts.push_back(p);
  };
  for (int i = 0; i < 10; ++i) add(0, {0.02f * i, 0, 0.1f + 0.01f * (i % 2)});
  for (int i = 0; i < 10; ++i) add(1, {0.8f + 0.02f * i, 0, 0.1f + 0.01f * (i % 2)});
  add(2, {0.4f, 0, 0.105f});
  add(3, {0.5f, 0, 0.105f});
  add(4, {5, 5, 0.1f});
  for (Patch& p : patches) {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (int k : p.points) sum += pts[k];
    p.centroid = sum / static_cast<float>(p.points.size());
  }
  std::vector<float> dec = {0.6f, 0.6f, -1.0f, -1.0f, -1.0f};
  ClusterFeatureInput in{&pts, &patches, &dec, Eigen::Vector3d::UnitZ()};
  const ClusterDescription by_patch = DescribeCluster(in, {0, 1});
  EXPECT_EQ(by_patch.num_patches, 4);
  EXPECT_NEAR(by_patch.features[4], 0.5f, 1e-6);  // 2 of 4 patches
  in.share_by_points = true;
  const ClusterDescription by_points = DescribeCluster(in, {0, 1});
  EXPECT_NEAR(by_points.features[4], 20.0f / 22.0f, 1e-6);  // 20 of 22 points
  // The other features are the same.
  for (int k = 0; k < kClusterFeatureCount; ++k) {
    if (k != 4) {
      EXPECT_EQ(by_points.features[k], by_patch.features[k]) << k;
    }
  }
}

TEST(ClusterFeaturesTest, HeightProfileOfTheMembersPoints) {
  // One member patch of 10 points at heights 0.04, 0.14, ..., 0.94 m and a
  // negative patch whose points must not count.
  std::vector<Eigen::Vector3f> pts;
  std::vector<float> heights;
  for (int i = 0; i < 10; ++i) {
    pts.emplace_back(0.1f * i, 0, 0.04f + 0.1f * i);
    heights.push_back(0.04f + 0.1f * i);
  }
  pts.emplace_back(0.3f, 0, 0.6f);
  heights.push_back(0.6f);
  std::vector<Patch> patches(2);
  for (int i = 0; i < 10; ++i) patches[0].points.push_back(i);
  patches[0].centroid = {0.45f, 0, 0.5f};
  patches[1].points = {10};
  patches[1].centroid = pts[10];
  std::vector<float> dec = {0.6f, -1.0f};
  ClusterFeatureInput in{&pts, &patches, &dec, Eigen::Vector3d::UnitZ(), &heights, true};
  const ClusterDescription c = DescribeCluster(in, {0});
  ASSERT_EQ(c.features.size(), static_cast<size_t>(kClusterFeatureCountWithHeights));
  EXPECT_EQ(c.features[7], 1.0f);                     // the paper's 9 come first, unchanged
  EXPECT_NEAR(c.features[9], 0.49f, 1e-6);            // mean of 0.04..0.94
  EXPECT_NEAR(c.features[10], 0.84f, 1e-6);           // 9th of 10 (nearest rank)
  EXPECT_NEAR(c.features[11], 0.1f, 1e-6);            // 0.04
  EXPECT_NEAR(c.features[12], 0.1f, 1e-6);            // 0.14
  EXPECT_NEAR(c.features[13], 0.2f, 1e-6);            // 0.24, 0.34
  EXPECT_NEAR(c.features[14], 0.6f, 1e-6);            // 0.44 .. 0.94
  EXPECT_NEAR(c.features[11] + c.features[12] + c.features[13] + c.features[14], 1.0f, 1e-6);
  EXPECT_STREQ(kClusterFeatureNames[10], "height_p90");

  // Without the option (or without heights) the paper's 9.
  in.height_features = false;
  EXPECT_EQ(DescribeCluster(in, {0}).features.size(), static_cast<size_t>(kClusterFeatureCount));
  in.height_features = true;
  in.heights = nullptr;
  EXPECT_EQ(DescribeCluster(in, {0}).features.size(), static_cast<size_t>(kClusterFeatureCount));
}

TEST(ClusterFeaturesTest, SpreadIsTheStandardDeviationOverTheMembers) {
  // Three patches of 16 features; feature k of patch i is i * (k + 1), and
  // patch 2 is not a member.
  std::vector<std::vector<float>> f(3, std::vector<float>(kPatchFeatureCount));
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < kPatchFeatureCount; ++k) f[i][k] = static_cast<float>(i * (k + 1));
  }
  f[2].push_back(99.0f);  // a longer input (context features after Table I's) is fine
  const std::vector<float> s = ClusterSpread(f, {0, 1});
  ASSERT_EQ(s.size(), static_cast<size_t>(kClusterSpreadFeatureCount));
  // Members 0 and 1: values 0 and k + 1, population standard deviation
  // (k + 1) / 2, for k = 3, 5, 6, 7, 8, 9, 13 in that order.
  const float expected[] = {2.0f, 3.0f, 3.5f, 4.0f, 4.5f, 5.0f, 7.0f};
  for (int j = 0; j < kClusterSpreadFeatureCount; ++j) {
    EXPECT_FLOAT_EQ(s[j], expected[j]) << j;
    EXPECT_EQ(kClusterSpreadSources[j] + 1, 2 * expected[j]);
  }
  // All three: values 0, k + 1, 2 (k + 1): sqrt(2/3) (k + 1).
  const std::vector<float> t = ClusterSpread(f, {0, 1, 2});
  EXPECT_NEAR(t[0], std::sqrt(2.0 / 3.0) * 4.0, 1e-5);
  // One member, or alike members: no spread.
  for (float v : ClusterSpread(f, {1})) EXPECT_EQ(v, 0.0f);
  std::vector<std::vector<float>> same(4, f[1]);
  for (float v : ClusterSpread(same, {0, 1, 2, 3})) EXPECT_NEAR(v, 0.0f, 1e-6);
  for (float v : ClusterSpread(f, {})) EXPECT_EQ(v, 0.0f);
}

}  // namespace
}  // namespace floorwatch
