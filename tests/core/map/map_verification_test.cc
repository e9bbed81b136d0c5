#include "core/map/map_verification.h"

#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "core/io/map_io.h"
#include "tests/testing/temp_dir.h"

namespace floorwatch {
namespace {

// 20 x 10 cells of 0.1 m, lower-left corner at (-1, -0.5): x in [-1, 1),
// y in [-0.5, 0.5). All free except a few hand-set cells.
OccupancyMap HandMadeMap() {
  OccupancyMap map;
  map.width = 20;
  map.height = 10;
  map.resolution = 0.1;
  map.origin_x = -1.0;
  map.origin_y = -0.5;
  map.data.assign(200, OccupancyMap::kFree);
  map.at(2, 3) = OccupancyMap::kUnknown;  // centre (-0.75, -0.15)
  map.at(5, 5) = 100;                     // centre (-0.45, 0.05)
  map.at(6, 6) = 29;                      // centre (-0.35, 0.15)
  map.at(7, 7) = 30;                      // centre (-0.25, 0.25)
  return map;
}

MapVerifier MakeVerifier(const v1::MapVerificationOptions& options = {}) {
  absl::StatusOr<MapVerifier> v = MapVerifier::Create(HandMadeMap(), options);
  EXPECT_TRUE(v.ok()) << v.status();
  return std::move(*v);
}

Detection At(double x, double y) {
  Detection d;
  d.centroid = {x, y, 0.15};
  d.obb.center = d.centroid;
  d.obb.extents = {0.05, 0.05, 0.2};
  return d;
}

TEST(MapVerifierTest, AcceptsDetectionOnFreeCell) {
  MapVerifier v = MakeVerifier();
  Detection d = At(0.55, -0.25);
  EXPECT_TRUE(v.Verify(&d));
  EXPECT_TRUE(d.map_ok);
  EXPECT_TRUE(d.map_reason.empty());
}

TEST(MapVerifierTest, RejectsUnknownCellAndKeepsTheDetectionFlagged) {
  MapVerifier v = MakeVerifier();
  std::vector<Detection> ds = {At(-0.75, -0.15), At(0.3, 0.3)};
  EXPECT_EQ(v.VerifyAll(&ds), 1);
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_FALSE(ds[0].map_ok);
  EXPECT_EQ(ds[0].map_reason, "unknown cell");
  EXPECT_TRUE(ds[1].map_ok);
}

TEST(MapVerifierTest, OccupiedThresholdIsInclusiveAtK) {
  MapVerifier v = MakeVerifier();
  Detection full = At(-0.45, 0.05), below = At(-0.35, 0.15), at_k = At(-0.25, 0.25);
  EXPECT_FALSE(v.Verify(&full));
  EXPECT_EQ(full.map_reason, "occupied 100%");
  EXPECT_TRUE(v.Verify(&below));  // 0.29 < K = 0.30
  EXPECT_FALSE(v.Verify(&at_k));  // 0.30 >= K
  EXPECT_EQ(at_k.map_reason, "occupied 30%");
}

TEST(MapVerifierTest, ThresholdIsAnOption) {
  v1::MapVerificationOptions options;
  options.set_occupied_threshold(0.25);
  MapVerifier v = MakeVerifier(options);
  Detection d = At(-0.35, 0.15);  // 29%
  EXPECT_FALSE(v.Verify(&d));
}

TEST(MapVerifierTest, UsesTheCentroidAndIgnoresHeight) {
  MapVerifier v = MakeVerifier();
  Detection d = At(-0.45, 0.05);
  d.centroid.z() = 3.0;
  EXPECT_FALSE(v.Verify(&d));
  Detection e = At(-0.55, 0.05);  // the free neighbour of the occupied cell
  EXPECT_TRUE(v.Verify(&e));
}

TEST(MapVerifierTest, OutsideTheMapIsRejectedByDefault) {
  MapVerifier v = MakeVerifier();
  Detection d = At(1.2, 0.0);
  EXPECT_FALSE(v.Verify(&d));
  EXPECT_EQ(d.map_reason, "outside the map");

  v1::MapVerificationOptions options;
  options.set_reject_outside(false);
  MapVerifier as_unknown = MakeVerifier(options);
  Detection e = At(1.2, 0.0);
  EXPECT_FALSE(as_unknown.Verify(&e));
  EXPECT_EQ(e.map_reason, "unknown cell (outside the map)");

  options.set_reject_unknown(false);
  MapVerifier lenient = MakeVerifier(options);
  Detection f = At(1.2, 0.0), g = At(-0.75, -0.15);
  EXPECT_TRUE(lenient.Verify(&f));
  EXPECT_TRUE(lenient.Verify(&g));
}

TEST(MapVerifierTest, KeepsAnEarlierRejection) {
  MapVerifier v = MakeVerifier();
  Detection d = At(0.5, 0.0);
  d.map_ok = false;
  d.map_reason = "no pose";
  EXPECT_FALSE(v.Verify(&d));
  EXPECT_EQ(d.map_reason, "no pose");
  std::vector<Detection> ds = {d};
  EXPECT_EQ(v.VerifyAll(&ds), 0);  // not rejected by this call
}

TEST(MapVerifierTest, RejectsNonFiniteCentroid) {
  MapVerifier v = MakeVerifier();
  Detection d = At(NAN, 0.0);
  EXPECT_FALSE(v.Verify(&d));
  EXPECT_EQ(d.map_reason, "non-finite centroid");
}

TEST(MapVerifierTest, RotatedOriginIsHonoured) {
  OccupancyMap map = HandMadeMap();
  map.origin_x = 0.0;
  map.origin_y = 0.0;
  map.origin_yaw = M_PI / 2;  // grid x axis along map +y
  map.data.assign(200, OccupancyMap::kFree);
  map.at(15, 2) = 100;  // grid (1.55, 0.25) -> map (-0.25, 1.55)
  absl::StatusOr<MapVerifier> v = MapVerifier::Create(std::move(map), {});
  ASSERT_TRUE(v.ok());
  EXPECT_FALSE(v->CheckPoint(-0.25, 1.55).ok);
  EXPECT_TRUE(v->CheckPoint(-0.25, 1.45).ok);
  EXPECT_FALSE(v->CheckPoint(1.55, 0.25).inside);
}

TEST(MapVerifierTest, FootprintCheckRejectsABoxLyingOnFurniture) {
  // Centroid on a free cell, but most of the 1.6 m box lies on an occupied row.
  OccupancyMap map = HandMadeMap();
  for (int col = 0; col < 20; ++col) map.at(col, 4) = 100;  // y in [-0.1, 0)
  map.at(10, 4) = OccupancyMap::kFree;                       // under the centroid
  Detection d;
  d.centroid = {0.05, -0.05, 0.2};
  d.obb.center = d.centroid;
  d.obb.extents = {1.6, 0.08, 0.3};

  absl::StatusOr<MapVerifier> centroid_only = MapVerifier::Create(map, {});
  ASSERT_TRUE(centroid_only.ok());
  Detection a = d;
  EXPECT_TRUE(centroid_only->Verify(&a));

  v1::MapVerificationOptions options;
  options.set_check_footprint(true);
  absl::StatusOr<MapVerifier> footprint = MapVerifier::Create(map, options);
  ASSERT_TRUE(footprint.ok());
  Detection b = d;
  EXPECT_FALSE(footprint->Verify(&b));
  EXPECT_NE(b.map_reason.find("footprint"), std::string::npos) << b.map_reason;

  // The same box on the free row above is accepted.
  Detection c = d;
  c.centroid.y() = c.obb.center.y() = 0.25;
  EXPECT_TRUE(footprint->Verify(&c)) << c.map_reason;
}

TEST(MapVerifierTest, InvalidOptionsAndMapsAreInvalidArgument) {
  v1::MapVerificationOptions options;
  options.set_occupied_threshold(0.0);
  absl::StatusOr<MapVerifier> v = MapVerifier::Create(HandMadeMap(), options);
  EXPECT_EQ(v.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(v.status().message().find("occupied_threshold"), std::string::npos);

  OccupancyMap bad = HandMadeMap();
  bad.data.pop_back();
  EXPECT_EQ(MapVerifier::Create(bad, {}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(MapVerifier::Create(OccupancyMap(), {}).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(MapVerifierTest, WorksOnAMapLoadedFromNav2Files) {
  testing::TempDir dir;
  OccupancyMap map = HandMadeMap();
  ASSERT_TRUE(SaveMapTrinary(dir.file("map.yaml"), map).ok());
  absl::StatusOr<OccupancyMap> loaded = LoadMapYaml(dir.file("map.yaml"));
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  absl::StatusOr<MapVerifier> v = MapVerifier::Create(*loaded, {});
  ASSERT_TRUE(v.ok());
  EXPECT_FALSE(v->CheckPoint(-0.45, 0.05).ok);   // occupied
  EXPECT_FALSE(v->CheckPoint(-0.75, -0.15).ok);  // unknown
  EXPECT_TRUE(v->CheckPoint(0.5, 0.2).ok);       // free
}

}  // namespace
}  // namespace floorwatch
