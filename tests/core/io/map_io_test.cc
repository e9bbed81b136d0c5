// Golden tests of the nav2 map maths: each expected cell value is worked out
// by hand from nav2_map_server's loadMapFromFile formulas.
#include "core/io/map_io.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/io/image_io.h"
#include "tests/testing/temp_dir.h"

namespace floorwatch {
namespace {

using ::floorwatch::testing::TempDir;
using ::floorwatch::testing::WriteTextFile;

RasterImage Gray(int w, int h, std::vector<uint16_t> v) {
  RasterImage img;
  img.width = w;
  img.height = h;
  img.samples = std::move(v);
  return img;
}

TEST(MapMathTest, TrinaryThresholdsAsNav2) {
  // occ = 1 - v/255; occupied when occ > 0.65, free when occ < 0.196.
  // 205 -> occ = 50/255 = 0.19608 (not < 0.196) -> unknown.
  MapLoadParameters p{MapMode::kTrinary, false, 0.65, 0.196};
  OccupancyMap m = MapFromImage(Gray(4, 1, {0, 254, 205, 89}), p);
  // 89 -> occ = 166/255 = 0.651 > 0.65 -> occupied
  EXPECT_EQ(m.at(0, 0), 100);
  EXPECT_EQ(m.at(1, 0), 0);
  EXPECT_EQ(m.at(2, 0), -1);
  EXPECT_EQ(m.at(3, 0), 100);
}

TEST(MapMathTest, NegateInvertsShade) {
  MapLoadParameters p{MapMode::kTrinary, true, 0.65, 0.196};
  OccupancyMap m = MapFromImage(Gray(2, 1, {0, 254}), p);
  EXPECT_EQ(m.at(0, 0), 0);    // black is free when negated
  EXPECT_EQ(m.at(1, 0), 100);  // white is occupied
}

TEST(MapMathTest, ScaleModeInterpolates) {
  // v = 128: occ = 127/255 = 0.498039; (0.498039 - 0.25) / 0.4 * 100 = 62.01 -> 62.
  MapLoadParameters p{MapMode::kScale, false, 0.65, 0.25};
  OccupancyMap m = MapFromImage(Gray(3, 1, {128, 0, 255}), p);
  EXPECT_EQ(m.at(0, 0), 62);
  EXPECT_EQ(m.at(1, 0), 100);
  EXPECT_EQ(m.at(2, 0), 0);
}

TEST(MapMathTest, ScaleModeTransparentIsUnknown) {
  RasterImage img;
  img.width = 2;
  img.height = 1;
  img.channels = 2;  // gray + alpha
  img.samples = {0, 255, 0, 100};
  MapLoadParameters p{MapMode::kScale, false, 0.65, 0.25};
  OccupancyMap m = MapFromImage(img, p);
  EXPECT_EQ(m.at(0, 0), 100);
  EXPECT_EQ(m.at(1, 0), -1);
}

TEST(MapMathTest, TrinaryAveragesAlphaLikeNav2) {
  // RGBA (254,254,254, alpha 0): shade = (3*254 + 0) / 4 / 255 = 0.747,
  // occ = 0.253 -> between the thresholds -> unknown.
  RasterImage img;
  img.width = 1;
  img.height = 1;
  img.channels = 4;
  img.samples = {254, 254, 254, 0};
  OccupancyMap m = MapFromImage(img, {MapMode::kTrinary, false, 0.65, 0.196});
  EXPECT_EQ(m.at(0, 0), -1);
  img.samples[3] = 255;  // opaque: occ = 1/255 -> free
  EXPECT_EQ(MapFromImage(img, {MapMode::kTrinary, false, 0.65, 0.196}).at(0, 0), 0);
}

TEST(MapMathTest, RawModeUsesValuesAsPercent) {
  OccupancyMap m = MapFromImage(Gray(3, 1, {37, 100, 150}), {MapMode::kRaw, false, 0.65, 0.25});
  EXPECT_EQ(m.at(0, 0), 37);
  EXPECT_EQ(m.at(1, 0), 100);
  EXPECT_EQ(m.at(2, 0), -1);
}

TEST(MapMathTest, FirstImageRowIsTheTopOfTheMap) {
  // Image rows: top row {0, 0}, bottom row {254, 254}.
  OccupancyMap m = MapFromImage(Gray(2, 2, {0, 0, 254, 254}), {MapMode::kTrinary, false, 0.65, 0.196});
  EXPECT_EQ(m.at(0, 0), 0);    // data row 0 = bottom = free
  EXPECT_EQ(m.at(0, 1), 100);  // data row 1 = top = occupied
}

TEST(MapMathTest, WorldToCellHonoursOriginAndYaw) {
  OccupancyMap m;
  m.width = 4;
  m.height = 2;
  m.resolution = 0.5;
  m.origin_x = -1.0;
  m.origin_y = -2.0;
  m.data.assign(8, 0);
  int c, r;
  ASSERT_TRUE(m.WorldToCell(-0.9, -1.9, &c, &r));
  EXPECT_EQ(c, 0);
  EXPECT_EQ(r, 0);
  ASSERT_TRUE(m.WorldToCell(0.95, -1.05, &c, &r));
  EXPECT_EQ(c, 3);
  EXPECT_EQ(r, 1);
  EXPECT_FALSE(m.WorldToCell(1.01, -1.9, &c, &r));
  EXPECT_FALSE(m.WorldToCell(-1.01, -1.9, &c, &r));
  EXPECT_EQ(m.ValueAt(5, 5), OccupancyMap::kUnknown);
  const Eigen::Vector2d centre = m.CellCenter(3, 1);
  EXPECT_NEAR(centre.x(), 0.75, 1e-12);
  EXPECT_NEAR(centre.y(), -1.25, 1e-12);

  m.origin_yaw = M_PI / 2;  // grid x axis along map +y
  ASSERT_TRUE(m.WorldToCell(-1.0 - 0.1, -2.0 + 0.6, &c, &r));
  EXPECT_EQ(c, 1);
  EXPECT_EQ(r, 0);
  const Eigen::Vector2d rc = m.CellCenter(c, r);
  ASSERT_TRUE(m.WorldToCell(rc.x(), rc.y(), &c, &r));
  EXPECT_EQ(c, 1);
  EXPECT_EQ(r, 0);
}

TEST(MapIoTest, SavedTrinaryMapLoadsBackWithTheSameCells) {
  TempDir dir;
  OccupancyMap m;
  m.width = 5;
  m.height = 3;
  m.resolution = 0.05;
  m.origin_x = -3.5;
  m.origin_y = 1.25;
  m.origin_yaw = 0.1;
  m.data = {0, 0, 100, -1, 0, 100, 100, 0, -1, -1, 0, 0, 0, 100, 0};
  ASSERT_TRUE(SaveMapTrinary(dir.file("map.yaml"), m).ok());
  auto back = LoadMapYaml(dir.file("map.yaml"));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->width, 5);
  EXPECT_EQ(back->height, 3);
  EXPECT_EQ(back->data, m.data);
  EXPECT_DOUBLE_EQ(back->resolution, 0.05);
  EXPECT_DOUBLE_EQ(back->origin_x, -3.5);
  EXPECT_NEAR(back->origin_yaw, 0.1, 1e-9);
}

TEST(MapIoTest, ReadsNav2YamlWithBoolNegateAndPngImage) {
  TempDir dir;
  ASSERT_TRUE(WritePng(dir.file("img.png"), Gray(2, 1, {0, 254})).ok());
  WriteTextFile(dir.file("m.yaml"),
                "image: img.png\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: false\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\nextra_tool_key: 1\n");
  auto m = LoadMapYaml(dir.file("m.yaml"));
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->at(0, 0), 100);
  EXPECT_EQ(m->at(1, 0), 0);
}

TEST(MapIoTest, MissingImageIsNotFound) {
  TempDir dir;
  WriteTextFile(dir.file("m.yaml"),
                "image: gone.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  auto m = LoadMapYaml(dir.file("m.yaml"));
  ASSERT_EQ(m.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(m.status().message(), ::testing::HasSubstr("gone.pgm"));
}

TEST(MapIoTest, BadMetadataIsInvalidArgument) {
  TempDir dir;
  const std::string base = "image: i.pgm\nresolution: 0.05\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n";
  WriteTextFile(dir.file("a.yaml"), base + "origin: [0, 0]\n");
  EXPECT_EQ(LoadMapYaml(dir.file("a.yaml")).status().code(), absl::StatusCode::kInvalidArgument);
  WriteTextFile(dir.file("b.yaml"), "image: i.pgm\nresolution: 0.05\norigin: [0,0,0]\n");
  EXPECT_EQ(LoadMapYaml(dir.file("b.yaml")).status().code(), absl::StatusCode::kInvalidArgument);
  WriteTextFile(dir.file("c.yaml"), base + "origin: [0, 0, 0]\nmode: fancy\n");
  EXPECT_EQ(LoadMapYaml(dir.file("c.yaml")).status().code(), absl::StatusCode::kInvalidArgument);
  WriteTextFile(dir.file("d.yaml"), "image: [unclosed\n");
  EXPECT_EQ(LoadMapYaml(dir.file("d.yaml")).status().code(), absl::StatusCode::kInvalidArgument);
  // Thresholds out of [0, 1], free above occupied, NaN: the scale mode
  // divides by their difference.
  for (const char* t : {"occupied_thresh: 0.1\nfree_thresh: 0.9\n", "occupied_thresh: .nan\nfree_thresh: 0.2\n",
                        "occupied_thresh: 0.5\nfree_thresh: 0.5\n", "occupied_thresh: 1.5\nfree_thresh: 0.2\n"}) {
    WriteTextFile(dir.file("e.yaml"), std::string("image: i.pgm\nresolution: 0.05\nnegate: 0\norigin: [0, 0, 0]\n") + t);
    auto m = LoadMapYaml(dir.file("e.yaml"));
    EXPECT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument) << t;
    EXPECT_THAT(std::string(m.status().message()), ::testing::HasSubstr("free_thresh")) << t;
  }
  // Cells of 1 mm .. 10 m, an origin within 1e6 m: a resolution of 1e-300
  // would put every point of a room into cells billions apart, 1e300 the
  // whole world into one cell.
  for (const char* r : {"0", "-0.05", "1e-300", "0.0009", "11", "1e300", ".nan", ".inf"}) {
    WriteTextFile(dir.file("f.yaml"), std::string("image: i.pgm\nresolution: ") + r +
                                          "\nnegate: 0\norigin: [0, 0, 0]\n"
                                          "occupied_thresh: 0.65\nfree_thresh: 0.2\n");
    auto m = LoadMapYaml(dir.file("f.yaml"));
    EXPECT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument) << r;
    EXPECT_THAT(std::string(m.status().message()), ::testing::HasSubstr("resolution")) << r;
  }
  for (const char* o : {"[1e7, 0, 0]", "[0, -2e6, 0]", "[0, 0, .nan]", "[.inf, 0, 0]"}) {
    WriteTextFile(dir.file("g.yaml"), std::string("image: i.pgm\nresolution: 0.05\nnegate: 0\norigin: ") + o +
                                          "\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
    auto m = LoadMapYaml(dir.file("g.yaml"));
    EXPECT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument) << o;
    EXPECT_THAT(std::string(m.status().message()), ::testing::HasSubstr("origin")) << o;
  }
}

}  // namespace
}  // namespace floorwatch
