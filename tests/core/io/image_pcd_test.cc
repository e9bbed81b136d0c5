#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/io/image_io.h"
#include "core/io/pcd_io.h"
#include "core/io/text_formats.h"
#include "tests/testing/temp_dir.h"

namespace floorwatch {
namespace {

using ::floorwatch::testing::TempDir;
using ::floorwatch::testing::WriteTextFile;
using ::testing::HasSubstr;

RasterImage Gradient16(int w, int h) {
  RasterImage img;
  img.width = w;
  img.height = h;
  img.bit_depth = 16;
  img.max_value = 65535;
  for (int i = 0; i < w * h; ++i) img.samples.push_back(static_cast<uint16_t>(i * 977 % 65536));
  return img;
}

TEST(PngTest, Gray16RoundTripsExactly) {
  TempDir dir;
  const RasterImage img = Gradient16(37, 23);
  ASSERT_TRUE(WritePng(dir.file("d.png"), img).ok());
  auto back = ReadGray16Png(dir.file("d.png"));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->width, 37);
  EXPECT_EQ(back->height, 23);
  EXPECT_EQ(back->samples, img.samples);
}

TEST(PngTest, Gray8AndRgbRoundTrip) {
  TempDir dir;
  RasterImage g8;
  g8.width = 4;
  g8.height = 3;
  g8.samples = {0, 1, 2, 3, 100, 101, 102, 103, 252, 253, 254, 255};
  ASSERT_TRUE(WritePng(dir.file("g.png"), g8).ok());
  auto back = ReadPng(dir.file("g.png"));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->bit_depth, 8);
  EXPECT_EQ(back->samples, g8.samples);
  RasterImage rgb;
  rgb.width = 2;
  rgb.height = 1;
  rgb.channels = 3;
  rgb.samples = {255, 0, 0, 0, 128, 255};
  ASSERT_TRUE(WritePng(dir.file("c.png"), rgb).ok());
  auto cb = ReadPng(dir.file("c.png"));
  ASSERT_TRUE(cb.ok());
  EXPECT_EQ(cb->channels, 3);
  EXPECT_EQ(cb->samples, rgb.samples);
}

TEST(PngTest, EightBitDepthPngIsRejectedForDepth) {
  TempDir dir;
  RasterImage g8;
  g8.width = 2;
  g8.height = 2;
  g8.samples = {1, 2, 3, 4};
  ASSERT_TRUE(WritePng(dir.file("g.png"), g8).ok());
  auto r = ReadGray16Png(dir.file("g.png"));
  ASSERT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), HasSubstr("16-bit"));
  EXPECT_THAT(r.status().message(), HasSubstr("g.png"));
  EXPECT_THAT(r.status().message(), HasSubstr("this one is 8-bit"));
}

TEST(PngTest, OneBitPngIsReadAndNamedAsOneBitWhenRejectedForDepth) {
  TempDir dir;
  // A 4x2 1-bit grey PNG, each row 1 0 1 0.
  static const char kOneBit[] =
      "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x04\x00"
      "\x00\x00\x02\x01\x00\x00\x00\x00\x57\xd3\x40\xce\x00\x00\x00\x0c\x49\x44\x41\x54\x78"
      "\x9c\x63\x58\xc0\xb0\x00\x00\x02\x84\x01\x41\x46\x8b\x1d\x8c\x00\x00\x00\x00\x49\x45"
      "\x4e\x44\xae\x42\x60\x82";
  WriteTextFile(dir.file("b.png"), std::string(kOneBit, sizeof(kOneBit) - 1));
  auto any = ReadPng(dir.file("b.png"));
  ASSERT_TRUE(any.ok()) << any.status();
  EXPECT_EQ(any->file_bit_depth, 1);
  EXPECT_EQ(any->bit_depth, 8);  // expanded
  EXPECT_EQ(any->samples, (std::vector<uint16_t>{255, 0, 255, 0, 255, 0, 255, 0}));
  auto r = ReadGray16Png(dir.file("b.png"));
  ASSERT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), HasSubstr("this one is 1-bit with 1 channel"));
}

TEST(PngTest, TruncatedPngIsDataLoss) {
  TempDir dir;
  ASSERT_TRUE(WritePng(dir.file("d.png"), Gradient16(64, 64)).ok());
  auto full = ReadFileToString(dir.file("d.png"));
  ASSERT_TRUE(full.ok());
  WriteTextFile(dir.file("t.png"), full->substr(0, full->size() / 2));
  auto r = ReadPng(dir.file("t.png"));
  ASSERT_EQ(r.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(r.status().message(), HasSubstr("t.png"));
}

TEST(PngTest, AHeaderClaimingMorePixelsThanTheFileHoldsIsRefusedBeforeAllocating) {
  TempDir dir;
  ASSERT_TRUE(WritePng(dir.file("d.png"), Gradient16(64, 64)).ok());
  auto full = ReadFileToString(dir.file("d.png"));
  ASSERT_TRUE(full.ok());
  // IHDR's width and height (bytes 16..23), set to 100000 x 100000: the
  // file's 8 kB could never inflate to 20 GB of rows. (The chunk CRC no
  // longer matches; libpng checks it only after the header has been read.)
  std::string big = *full;
  const unsigned char side[4] = {0x00, 0x01, 0x86, 0xA0};
  for (int i = 0; i < 4; ++i) big[16 + i] = big[20 + i] = static_cast<char>(side[i]);
  WriteTextFile(dir.file("big.png"), big);
  auto r = ReadPng(dir.file("big.png"));
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.status().message(), HasSubstr("big.png"));
}

TEST(PgmTest, AHeaderClaimingMoreSamplesThanTheFileHoldsIsDataLoss) {
  TempDir dir;
  WriteTextFile(dir.file("big.pgm"), "P5\n100000 100000\n255\nabc");
  auto r = ReadPgm(dir.file("big.pgm"));
  ASSERT_EQ(r.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(r.status().message(), HasSubstr("big.pgm"));
  WriteTextFile(dir.file("big2.pgm"), "P2\n3000 3000\n255\n1 2 3\n");
  EXPECT_EQ(ReadPgm(dir.file("big2.pgm")).status().code(), absl::StatusCode::kDataLoss);
}

TEST(PngTest, NotAPngAndMissingFile) {
  TempDir dir;
  WriteTextFile(dir.file("x.png"), "hello, not an image");
  EXPECT_EQ(ReadPng(dir.file("x.png")).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ReadPng(dir.file("none.png")).status().code(), absl::StatusCode::kNotFound);
}

TEST(PgmTest, BinaryAndAsciiRead) {
  TempDir dir;
  RasterImage img;
  img.width = 3;
  img.height = 2;
  img.samples = {0, 205, 254, 10, 20, 30};
  ASSERT_TRUE(WritePgm(dir.file("m.pgm"), img).ok());
  auto back = ReadPgm(dir.file("m.pgm"));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->samples, img.samples);
  WriteTextFile(dir.file("a.pgm"), "P2\n# comment\n3 2\n255\n0 205 254\n10 20 30\n");
  auto ascii = ReadPgm(dir.file("a.pgm"));
  ASSERT_TRUE(ascii.ok()) << ascii.status();
  EXPECT_EQ(ascii->samples, img.samples);
  WriteTextFile(dir.file("t.pgm"), "P5\n3 2\n255\nab");
  EXPECT_EQ(ReadPgm(dir.file("t.pgm")).status().code(), absl::StatusCode::kDataLoss);
}

PointCloud SmallCloud(bool organised, bool labels) {
  PointCloud c;
  c.width = organised ? 3 : 6;
  c.height = organised ? 2 : 1;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  c.points = {{0.1f, 0.2f, 1.0f}, {-0.5f, 0.25f, 2.5f}, {nan, nan, nan},
              {1.0f, -1.0f, 3.0f}, {0.0f, 0.0f, 0.5f}, {2.0f, 0.1f, 4.25f}};
  if (labels) c.labels = {0, 1, 0, 2, 2, 0};
  return c;
}

class PcdRoundTripTest : public ::testing::TestWithParam<PcdEncoding> {};

TEST_P(PcdRoundTripTest, PointsLabelsAndOrganisationSurvive) {
  TempDir dir;
  const PointCloud c = SmallCloud(true, true);
  ASSERT_TRUE(WritePcd(dir.file("c.pcd"), c, GetParam()).ok());
  auto back = ReadPcd(dir.file("c.pcd"));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->width, 3);
  EXPECT_EQ(back->height, 2);
  ASSERT_EQ(back->size(), c.size());
  for (size_t i = 0; i < c.size(); ++i) {
    if (IsFinite(c.points[i])) {
      EXPECT_TRUE(back->points[i].isApprox(c.points[i], 1e-6f)) << i;
    } else {
      EXPECT_FALSE(IsFinite(back->points[i])) << i;
    }
  }
  EXPECT_EQ(back->labels, c.labels);
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, PcdRoundTripTest,
                         ::testing::Values(PcdEncoding::kAscii, PcdEncoding::kBinary,
                                           PcdEncoding::kBinaryCompressed));

TEST(PcdTest, UnlabelledUnorganisedCloudRoundTrips) {
  TempDir dir;
  ASSERT_TRUE(WritePcd(dir.file("u.pcd"), SmallCloud(false, false), PcdEncoding::kBinary).ok());
  auto back = ReadPcd(dir.file("u.pcd"));
  ASSERT_TRUE(back.ok());
  EXPECT_FALSE(back->organised());
  EXPECT_FALSE(back->has_labels());
  EXPECT_EQ(back->size(), 6u);
}

TEST(PcdTest, MissingZFieldIsInvalidArgumentNamingIt) {
  TempDir dir;
  WriteTextFile(dir.file("noz.pcd"),
                "# .PCD v0.7\nVERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\n"
                "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2\n3 4\n");
  auto r = ReadPcd(dir.file("noz.pcd"));
  ASSERT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), HasSubstr("'z'"));
}

TEST(PcdTest, AsciiDataWithMissingValuesOrPointsIsRefused) {
  TempDir dir;
  const std::string header =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n";
  WriteTextFile(dir.file("ok.pcd"), header + "1 2 3\n4 5 6\n\n7 8 9\n");
  auto ok = ReadPcd(dir.file("ok.pcd"));
  ASSERT_TRUE(ok.ok()) << ok.status();
  EXPECT_FLOAT_EQ(ok->points[2].z(), 9.0f);
  // PCL would read the short line's z as 0: a point on the camera.
  WriteTextFile(dir.file("short.pcd"), header + "1 2 3\n4 5\n7 8 9\n");
  auto s = ReadPcd(dir.file("short.pcd"));
  EXPECT_EQ(s.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.status().message(), HasSubstr("data line 2 has 2 values, the header needs 3"));
  WriteTextFile(dir.file("long.pcd"), header + "1 2 3 4\n4 5 6\n7 8 9\n");
  EXPECT_EQ(ReadPcd(dir.file("long.pcd")).status().code(), absl::StatusCode::kInvalidArgument);
  WriteTextFile(dir.file("cut.pcd"), header + "1 2 3\n4 5 6\n");
  auto c = ReadPcd(dir.file("cut.pcd"));
  EXPECT_EQ(c.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(c.status().message(), HasSubstr("2 of 3 points"));
}

// Found by tests/fuzz (pcd): a header line of only blanks (a space, a
// tab, a lone "\r" of a CRLF file) made PCL's PCDReader end the header
// there and read through a null pointer. Such a line, a header keyword
// given twice and a field description before FIELDS are refused before
// PCL sees the file; an empty line is still fine.
TEST(PcdTest, BlankHeaderLinesAndKeywordsTwiceOrBeforeFieldsAreRefused) {
  TempDir dir;
  const std::string body =
      "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
      "POINTS 1\nDATA ascii\n1 2 3\n";
  WriteTextFile(dir.file("ok.pcd"), "VERSION 0.7\nFIELDS x y z\n" + body);
  ASSERT_TRUE(ReadPcd(dir.file("ok.pcd")).ok());
  WriteTextFile(dir.file("early.pcd"), "VERSION 0.7\nSIZE 4 4 4\nFIELDS x y z\n" + body);
  auto early = ReadPcd(dir.file("early.pcd"));
  EXPECT_EQ(early.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(early.status().message(), HasSubstr("SIZE before FIELDS"));
  WriteTextFile(dir.file("twice.pcd"), "VERSION 0.7\nFIELDS x y z\nFIELDS x y z\n" + body);
  auto twice = ReadPcd(dir.file("twice.pcd"));
  EXPECT_EQ(twice.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(twice.status().message(), HasSubstr("FIELDS given twice"));
  WriteTextFile(dir.file("columns.pcd"), "VERSION 0.7\nCOLUMNS x y z\nFIELDS x y z\n" + body);
  EXPECT_EQ(ReadPcd(dir.file("columns.pcd")).status().code(), absl::StatusCode::kInvalidArgument);
  for (const char* blank : {" ", "\t", "\r"}) {
    WriteTextFile(dir.file("blank.pcd"), "VERSION 0.7\n" + std::string(blank) + "\nFIELDS x y z\n" + body);
    auto b = ReadPcd(dir.file("blank.pcd"));
    EXPECT_EQ(b.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(b.status().message(), HasSubstr("only blanks"));
  }
  WriteTextFile(dir.file("empty-line.pcd"), "VERSION 0.7\n\nFIELDS x y z\n" + body);
  EXPECT_TRUE(ReadPcd(dir.file("empty-line.pcd")).ok());
  // The inputs the fuzzer found.
  for (const char* found : {"found-blank-header-line", "found-blank-header-line-2"}) {
    EXPECT_EQ(ReadPcd(::floorwatch::testing::SourceDir() + "/tests/fuzz/corpus/pcd/" + found).status().code(),
              absl::StatusCode::kInvalidArgument)
        << found;
  }
}

// Found by tests/fuzz (pcd): a binary body holding the bytes "COLUMNS"
// made PCL's PCDReader (no longer used to read) take it for a header line
// and allocate a string of 100 TB, then crash. The body is read as the
// header describes it: x as float64, y, z float32, label uint32.
TEST(PcdTest, ABinaryBodyIsReadAsItsHeaderSaysWhateverItsBytes) {
  auto cloud =
      ReadPcd(::floorwatch::testing::SourceDir() + "/tests/fuzz/corpus/pcd/found-binary-body-with-header-words");
  ASSERT_TRUE(cloud.ok()) << cloud.status();
  EXPECT_EQ(cloud->width, 4);
  EXPECT_EQ(cloud->height, 3);
  EXPECT_EQ(cloud->points.size(), 12u);
  EXPECT_EQ(cloud->labels.size(), 12u);
}

TEST(PcdTest, GarbageAndMissingFiles) {
  TempDir dir;
  WriteTextFile(dir.file("g.pcd"), "not a point cloud\n");
  EXPECT_EQ(ReadPcd(dir.file("g.pcd")).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ReadPcd(dir.file("none.pcd")).status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace floorwatch

namespace floorwatch {
namespace {

TEST(PcdTest, TruncatedBinaryAndCompressedDataAreDataLoss) {
  floorwatch::testing::TempDir dir;
  PointCloud c;
  c.width = 100;
  c.height = 1;
  for (int i = 0; i < 100; ++i) c.points.emplace_back(i * 0.01f, 0.5f, 1.0f + i * 0.001f);
  for (auto enc : {PcdEncoding::kBinary, PcdEncoding::kBinaryCompressed}) {
    ASSERT_TRUE(WritePcd(dir.file("c.pcd"), c, enc).ok());
    auto full = ReadFileToString(dir.file("c.pcd"));
    ASSERT_TRUE(full.ok());
    // Keep the header and a third of the data (PCL pads files to a page, so
    // cutting the tail alone may cut only padding).
    const size_t data_start = full->find('\n', full->find("DATA ")) + 1;
    floorwatch::testing::WriteTextFile(dir.file("t.pcd"), full->substr(0, data_start + 400));
    EXPECT_EQ(ReadPcd(dir.file("t.pcd")).status().code(), absl::StatusCode::kDataLoss);
  }
}

}  // namespace
}  // namespace floorwatch
