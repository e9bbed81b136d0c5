#include "core/io/text_formats.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/temp_dir.h"

namespace floorwatch {
namespace {

using ::floorwatch::testing::TempDir;
using ::floorwatch::testing::WriteTextFile;
using ::testing::HasSubstr;

constexpr char kGoodYaml[] = R"(format: floorwatch-sequence/1
name: lab_b_patrol_1
kind: patrol
camera:
  width: 512
  height: 424
  fx: 365.5
  fy: 365.5
  cx: 254.9
  cy: 205.4
depth_scale: 0.001
map: map.yaml
)";

TEST(SequenceYamlTest, ParsesTheDocumentedExample) {
  auto info = ParseSequenceYaml(kGoodYaml, "sequence.yaml");
  ASSERT_TRUE(info.ok()) << info.status();
  EXPECT_EQ(info->name, "lab_b_patrol_1");
  EXPECT_EQ(info->kind, SequenceKind::kPatrol);
  EXPECT_EQ(info->camera, CameraIntrinsics::KinectV2());
  EXPECT_DOUBLE_EQ(info->depth_scale, 0.001);
  EXPECT_EQ(info->map, "map.yaml");
}

TEST(SequenceYamlTest, RoundTrips) {
  TempDir dir;
  SequenceInfo info;
  info.name = "round trip";
  info.kind = SequenceKind::kStatic;
  info.camera = {640, 480, 525.0, 524.5, 319.5, 239.5};
  info.depth_scale = 0.0002;
  info.map = "m.yaml";
  ASSERT_TRUE(WriteSequenceYaml(dir.file("sequence.yaml"), info).ok());
  auto back = ReadSequenceYaml(dir.file("sequence.yaml"));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->name, info.name);
  EXPECT_EQ(back->kind, info.kind);
  EXPECT_EQ(back->camera, info.camera);
  EXPECT_DOUBLE_EQ(back->depth_scale, info.depth_scale);
  EXPECT_EQ(back->map, info.map);
}

TEST(SequenceYamlTest, UnknownKeyIsAnErrorNamingKeyAndLine) {
  const std::string text = std::string(kGoodYaml) + "depht_scale: 0.001\n";
  auto info = ParseSequenceYaml(text, "seq/sequence.yaml");
  ASSERT_EQ(info.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(info.status().message(), HasSubstr("seq/sequence.yaml:13"));
  EXPECT_THAT(info.status().message(), HasSubstr("depht_scale"));
}

TEST(SequenceYamlTest, AKeyGivenTwiceIsAnErrorNamingKeyAndLine) {
  // yaml-cpp keeps both; a lookup would quietly take one of them.
  const std::string text = std::string(kGoodYaml) + "kind: static\n";
  auto info = ParseSequenceYaml(text, "seq/sequence.yaml");
  ASSERT_EQ(info.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(info.status().message(), HasSubstr("seq/sequence.yaml:13"));
  EXPECT_THAT(info.status().message(), HasSubstr("'kind' given twice"));
}

// Found by tests/fuzz (sequence_files): a key that is itself a mapping
// whose key is a mapping made the duplicate-key check throw through to
// std::terminate (and keys nested 40 deep, once that was fixed, took
// exponential time: tests/fuzz/corpus/sequence_files/found-*).
TEST(SequenceYamlTest, AKeyThatIsAMappingIsAnErrorNotACrash) {
  const std::string text = std::string(kGoodYaml) + "? {? {a: 1} : 2} : 3\n";
  auto info = ParseSequenceYaml(text, "seq/sequence.yaml");
  ASSERT_EQ(info.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(info.status().message(), HasSubstr("seq/sequence.yaml:13"));
  EXPECT_THAT(info.status().message(), HasSubstr("a key must be a plain name"));
  auto camera = ParseSequenceYaml(
      "format: floorwatch-sequence/1\ncamera: {? [w] : 512}\n", "s.yaml");
  ASSERT_EQ(camera.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(camera.status().message(), HasSubstr("s.yaml:2: a key must be a plain name"));
}

TEST(SequenceYamlTest, UnknownCameraKeyIsAnError) {
  std::string text = kGoodYaml;
  text.replace(text.find("  fx:"), 5, "  fz:");
  auto info = ParseSequenceYaml(text, "s.yaml");
  EXPECT_EQ(info.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(info.status().message(), HasSubstr("camera.fz"));
}

TEST(SequenceYamlTest, BadYamlSyntaxIsInvalidArgument) {
  auto info = ParseSequenceYaml("format: [unclosed\nname: x\n", "bad.yaml");
  EXPECT_EQ(info.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(info.status().message(), HasSubstr("bad.yaml"));
}

TEST(SequenceYamlTest, WrongFormatMissingCameraAndBadValuesAreRejected) {
  EXPECT_EQ(ParseSequenceYaml("format: other/2\ncamera: {}\n", "a").status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(ParseSequenceYaml("format: floorwatch-sequence/1\n", "a").status().message(),
              HasSubstr("camera"));
  std::string neg = kGoodYaml;
  neg.replace(neg.find("depth_scale: 0.001"), 18, "depth_scale: -1");
  EXPECT_EQ(ParseSequenceYaml(neg, "a").status().code(), absl::StatusCode::kInvalidArgument);
  // Metres per unit in [1e-6, 1]: 1000 (millimetres read as kilometres) or
  // 1e-300 would give depths no sensor measures.
  for (const char* bad : {"depth_scale: 1000", "depth_scale: 1e-300", "depth_scale: .nan"}) {
    std::string y = kGoodYaml;
    y.replace(y.find("depth_scale: 0.001"), 18, bad);
    auto info = ParseSequenceYaml(y, "a");
    EXPECT_EQ(info.status().code(), absl::StatusCode::kInvalidArgument) << bad;
    EXPECT_THAT(info.status().message(), HasSubstr("depth_scale")) << bad;
  }
  std::string kind = kGoodYaml;
  kind.replace(kind.find("kind: patrol"), 12, "kind: walk");
  EXPECT_EQ(ParseSequenceYaml(kind, "a").status().code(), absl::StatusCode::kInvalidArgument);
  std::string width = kGoodYaml;
  width.replace(width.find("width: 512"), 10, "width: abc");
  EXPECT_EQ(ParseSequenceYaml(width, "a").status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(SequenceYamlTest, MissingFileIsNotFound) {
  EXPECT_EQ(ReadSequenceYaml("/nonexistent/sequence.yaml").status().code(),
            absl::StatusCode::kNotFound);
}

TEST(DepthListTest, RoundTripsAndSkipsComments) {
  TempDir dir;
  std::vector<FrameEntry> frames = {{0.0, "depth/000000.png"}, {0.066667, "depth/000001.png"},
                                    {12.5, "clouds/000002.pcd"}};
  ASSERT_TRUE(WriteDepthList(dir.file("depth.txt"), frames).ok());
  auto back = ReadDepthList(dir.file("depth.txt"));
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_EQ(back->size(), 3u);
  EXPECT_NEAR((*back)[1].timestamp, 0.066667, 1e-9);
  EXPECT_EQ((*back)[2].path, "clouds/000002.pcd");
}

TEST(DepthListTest, TimestampsGoingBackAreAnErrorWithTheLine) {
  TempDir dir;
  WriteTextFile(dir.file("depth.txt"), "# c\n1.0 a.png\n2.0 b.png\n1.5 c.png\n");
  auto r = ReadDepthList(dir.file("depth.txt"));
  ASSERT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), HasSubstr("depth.txt:4"));
}

TEST(DepthListTest, EqualTimestampsAndBadLinesAreErrors) {
  TempDir dir;
  WriteTextFile(dir.file("a.txt"), "1.0 a.png\n1.0 b.png\n");
  EXPECT_EQ(ReadDepthList(dir.file("a.txt")).status().code(), absl::StatusCode::kInvalidArgument);
  WriteTextFile(dir.file("b.txt"), "1.0\n");
  EXPECT_EQ(ReadDepthList(dir.file("b.txt")).status().code(), absl::StatusCode::kInvalidArgument);
  WriteTextFile(dir.file("c.txt"), "x a.png\n");
  EXPECT_EQ(ReadDepthList(dir.file("c.txt")).status().code(), absl::StatusCode::kInvalidArgument);
  WriteTextFile(dir.file("d.txt"), "nan a.png\n");
  EXPECT_EQ(ReadDepthList(dir.file("d.txt")).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(PosesTest, RoundTripsTumFormat) {
  TempDir dir;
  std::vector<TimedPose> poses;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d(0.2, 0.5, 1).normalized()));
    poses.push_back({i * 0.5, MakePose(Eigen::Vector3d(i, -2.0 * i, 1.16), q)});
  }
  ASSERT_TRUE(WritePoses(dir.file("poses.txt"), poses).ok());
  auto back = ReadPoses(dir.file("poses.txt"));
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_EQ(back->size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE((*back)[i].T_map_camera.isApprox(poses[i].T_map_camera, 1e-6));
    EXPECT_DOUBLE_EQ((*back)[i].timestamp, poses[i].timestamp);
  }
  EXPECT_NE(FindPose(*back, 0.5004), nullptr);
  EXPECT_EQ(FindPose(*back, 0.502), nullptr);
}

TEST(PosesTest, NonUnitQuaternionIsAnError) {
  TempDir dir;
  WriteTextFile(dir.file("poses.txt"), "0.0 0 0 1.16 0 0 0 1\n1.0 0 0 1.16 0 0 0 2\n");
  auto r = ReadPoses(dir.file("poses.txt"));
  ASSERT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), HasSubstr("poses.txt:2"));
  EXPECT_THAT(r.status().message(), HasSubstr("unit"));
}

TEST(PosesTest, WrongFieldCountAndBackwardTimeAreErrors) {
  TempDir dir;
  WriteTextFile(dir.file("a.txt"), "0.0 0 0 1.16 0 0 0\n");
  EXPECT_EQ(ReadPoses(dir.file("a.txt")).status().code(), absl::StatusCode::kInvalidArgument);
  WriteTextFile(dir.file("b.txt"), "1.0 0 0 0 0 0 0 1\n0.5 0 0 0 0 0 0 1\n");
  EXPECT_EQ(ReadPoses(dir.file("b.txt")).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(PeopleTest, RoundTripsAndRejectsDuplicates) {
  TempDir dir;
  ASSERT_TRUE(WritePeople(dir.file("people.txt"), {{1, 2.5, -1.25}, {7, 0, 3}}).ok());
  auto back = ReadPeople(dir.file("people.txt"));
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_EQ(back->size(), 2u);
  EXPECT_EQ((*back)[1].id, 7);
  EXPECT_DOUBLE_EQ((*back)[0].y, -1.25);
  WriteTextFile(dir.file("dup.txt"), "1 0 0\n1 2 2\n");
  EXPECT_EQ(ReadPeople(dir.file("dup.txt")).status().code(), absl::StatusCode::kInvalidArgument);
  WriteTextFile(dir.file("neg.txt"), "-1 0 0\n");
  EXPECT_EQ(ReadPeople(dir.file("neg.txt")).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace floorwatch
