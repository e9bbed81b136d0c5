// The cluster context features (core/features/cluster_context.h) on small
// constructed depth images: a block seen in the open, beside a nearer
// surface, at the image border and beside pixels without a return; and the
// cut features of blocks the image's edges cut off.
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

std::array<float, 2> Cut(const Block& b, int edge_px = 3, int width = kW, int height = kH) {
  ClusterCutInput in{width, height, &b.pixel, &b.patches, edge_px};
  ClusterCutScratch scratch;
  return ClusterCut(in, {0}, &scratch);
}

TEST(ClusterCutTest, BlockInTheOpenIsNotCut) {
  const auto f = Cut(Block(30, 50, 30, 50));
  EXPECT_EQ(f[0], 0.0f);
  EXPECT_EQ(f[1], 0.0f);
  // Ending 3 rows above the bottom (rows 54-56): not within the 3 bottom rows.
  EXPECT_EQ(Cut(Block(30, 50, 40, kH - 3))[0], 0.0f);
}

TEST(ClusterCutTest, BottomEdgeAcrossTheWholeBlockOrAPartOfIt) {
  // A block down to the last row: every one of its 20 columns is cut.
  const auto whole = Cut(Block(30, 50, 40, kH));
  EXPECT_FLOAT_EQ(whole[0], 1.0f);
  EXPECT_EQ(whole[1], 0.0f);
  // An L: a 40-column bar at rows 40-44 and a 10-column leg down to the
  // edge; 10 of the 40 columns it spans are cut.
  Block l(20, 60, 40, 45);
  const Block leg(20, 30, 45, kH);
  for (int p : leg.pixel) {
    l.patches[0].points.push_back(static_cast<int>(l.pixel.size()));
    l.pixel.push_back(p);
  }
  EXPECT_FLOAT_EQ(Cut(l)[0], 10.0f / 40.0f);
  // edge_px widens the band: the bar's rows 40-44 are within 20 rows.
  EXPECT_FLOAT_EQ(Cut(l, 20)[0], 1.0f);
}

TEST(ClusterCutTest, SideEdgesCountRowsOfTheSpan) {
  // Rows 10-49 spanned; the left edge reached in rows 10-19 only.
  Block b(0, 5, 10, 20);
  const Block rest(20, 25, 20, 50);
  for (int p : rest.pixel) {
    b.patches[0].points.push_back(static_cast<int>(b.pixel.size()));
    b.pixel.push_back(p);
  }
  const auto f = Cut(b);
  EXPECT_EQ(f[0], 0.0f);
  EXPECT_FLOAT_EQ(f[1], 10.0f / 40.0f);
  // The right edge as well.
  EXPECT_FLOAT_EQ(Cut(Block(kW - 2, kW, 10, 30))[1], 1.0f);
  // The bottom right corner is both.
  const auto corner = Cut(Block(kW - 10, kW, kH - 10, kH));
  EXPECT_FLOAT_EQ(corner[0], 1.0f);
  EXPECT_FLOAT_EQ(corner[1], 1.0f);
}

TEST(ClusterCutTest, NoImageOrPixelsOutsideItGiveZeros) {
  const Block b(30, 50, 40, kH);
  // An unorganised cloud (height 1) has no edges to cut.
  EXPECT_EQ(Cut(b, 3, kW * kH, 1)[0], 0.0f);
  // Pixel indices beyond the image are skipped, not read.
  Block bad(30, 50, 40, kH);
  for (int& p : bad.pixel) p += kW * kH;
  const auto f = Cut(bad);
  EXPECT_EQ(f[0] + f[1], 0.0f);
  // An empty cluster.
  Block none(0, 0, 0, 0);
  const auto g = Cut(none);
  EXPECT_EQ(g[0] + g[1], 0.0f);
}

}  // namespace
}  // namespace floorwatch
