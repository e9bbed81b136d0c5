// The cluster context features (core/features/cluster_context.h) on small
// constructed depth images: a block seen in the open, beside a nearer
// surface, at the image border and beside pixels without a return.
#include "core/features/cluster_context.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace floorwatch {
namespace {

constexpr int kW = 80, kH = 60;
constexpr double kF = 60.0;  // focal length, px; cx = 40, cy = 30

// An organised optical-frame cloud with every pixel at `depth`.
PointCloud Wall(float depth) {
  PointCloud c;
  c.width = kW;
  c.height = kH;
  c.points.resize(kW * kH);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      c.points[v * kW + u] = Eigen::Vector3f((u - 40) * depth / kF, (v - 30) * depth / kF, depth);
    }
  }
  return c;
}

void Fill(PointCloud* c, int u0, int u1, int v0, int v1, float depth) {
  for (int v = v0; v < v1; ++v) {
    for (int u = u0; u < u1; ++u) {
      c->points[v * kW + u] = Eigen::Vector3f((u - 40) * depth / kF, (v - 30) * depth / kF, depth);
    }
  }
}

// One cluster of one patch: the pixels [u0, u1) x [v0, v1).
struct Block {
  std::vector<int> pixel;
  std::vector<Patch> patches{1};
  Block(int u0, int u1, int v0, int v1) {
    for (int v = v0; v < v1; ++v) {
      for (int u = u0; u < u1; ++u) {
        patches[0].points.push_back(static_cast<int>(pixel.size()));
        pixel.push_back(v * kW + u);
      }
    }
  }
};

std::array<float, 3> Context(const PointCloud& cloud, const Block& b, double focal = kF) {
  ClusterContextInput in;
  in.cloud = &cloud;
  in.pixel = &b.pixel;
  in.patches = &b.patches;
  in.focal_px = focal;
  ClusterContextScratch scratch;
  return ClusterContext(in, {0}, &scratch);
}

TEST(ClusterContextTest, BlockInTheOpenHasNoContext) {
  PointCloud c = Wall(5.0f);
  Fill(&c, 30, 50, 40, 50, 3.0f);  // low in the image: heights about 0 to 0.5 m
  const auto f = Context(c, Block(30, 50, 40, 50));
  EXPECT_EQ(f[0], 0.0f);
  EXPECT_EQ(f[1], 0.0f);
  EXPECT_EQ(f[2], 0.0f);
}

TEST(ClusterContextTest, NearerSurfaceBesideTheBlockIsAnOccluder) {
  PointCloud c = Wall(5.0f);
  Fill(&c, 30, 50, 40, 50, 3.0f);
  Fill(&c, 50, 70, 35, 55, 2.0f);  // 1 m nearer, right of the block
  const auto f = Context(c, Block(30, 50, 40, 50));
  // r = round(60 * 0.1 / 3) = 2 px: the 2 rightmost columns' right probes
  // (20 of the 200 px x 4 probes, less the ones inside) hit the occluder.
  EXPECT_GT(f[2], 0.05f);
  EXPECT_LT(f[2], 0.5f);
  EXPECT_EQ(f[0], 0.0f);
  EXPECT_EQ(f[1], 0.0f);
  // The same surface beside the block, or one behind it, is not.
  PointCloud same = Wall(5.0f);
  Fill(&same, 30, 50, 40, 50, 3.0f);
  Fill(&same, 50, 70, 35, 55, 3.1f);
  EXPECT_EQ(Context(same, Block(30, 50, 40, 50))[2], 0.0f);
}

TEST(ClusterContextTest, ImageBorderAndMissingReturnsAreTold) {
  PointCloud c = Wall(5.0f);
  Fill(&c, 0, 20, 50, 60, 3.0f);  // in the bottom left corner
  const auto f = Context(c, Block(0, 20, 50, 60));
  // The 2 columns and 2 rows along the border probe out of the image.
  EXPECT_GT(f[0], 0.1f);
  EXPECT_EQ(f[1], 0.0f);
  EXPECT_EQ(f[2], 0.0f);
  // No return below the block.
  PointCloud holes = Wall(5.0f);
  Fill(&holes, 30, 50, 40, 50, 3.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 50; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) holes.points[v * kW + u] = Eigen::Vector3f(nan, nan, nan);
  }
  const auto g = Context(holes, Block(30, 50, 40, 50));
  EXPECT_GT(g[1], 0.05f);
  EXPECT_EQ(g[0], 0.0f);
  EXPECT_EQ(g[2], 0.0f);
}

TEST(ClusterContextTest, UnorganisedCloudOrUnknownFocalLengthGivesZeros) {
  PointCloud c = Wall(5.0f);
  Fill(&c, 0, 20, 40, 50, 3.0f);
  const Block b(0, 20, 40, 50);
  const auto f = Context(c, b, 0.0);
  EXPECT_EQ(f[0] + f[1] + f[2], 0.0f);
  PointCloud flat = c;
  flat.width = kW * kH;
  flat.height = 1;
  const auto g = Context(flat, b);
  EXPECT_EQ(g[0] + g[1] + g[2], 0.0f);
}

TEST(ClusterContextTest, ScratchIsReusedAcrossClustersWithoutLeaking) {
  // The stamp of one cluster must not hide another's surroundings.
  PointCloud c = Wall(5.0f);
  Fill(&c, 0, 20, 40, 50, 3.0f);
  Fill(&c, 30, 50, 40, 50, 3.0f);
  Block a(0, 20, 40, 50), b(30, 50, 40, 50);
  ClusterContextInput in;
  in.cloud = &c;
  in.patches = &a.patches;
  in.pixel = &a.pixel;
  in.focal_px = kF;
  ClusterContextScratch scratch;
  const auto fa = ClusterContext(in, {0}, &scratch);
  in.patches = &b.patches;
  in.pixel = &b.pixel;
  const auto fb = ClusterContext(in, {0}, &scratch);
  EXPECT_GT(fa[0], 0.0f);
  EXPECT_EQ(fb[0] + fb[1] + fb[2], 0.0f);
}

}  // namespace
}  // namespace floorwatch
