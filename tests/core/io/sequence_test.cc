#include "core/io/sequence.h"

#include <algorithm>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/temp_dir.h"

namespace floorwatch {
namespace {

using ::floorwatch::testing::SharedDir;
using ::floorwatch::testing::TempDir;
using ::floorwatch::testing::WriteTextFile;
using ::testing::HasSubstr;

SequenceInfo SmallCamera(SequenceKind kind) {
  SequenceInfo info;
  info.name = "t";
  info.kind = kind;
  info.camera = {8, 6, 5.0, 5.0, 3.5, 2.5};
  return info;
}

DepthImage Depth(const CameraIntrinsics& cam, uint16_t mm) {
  DepthImage d;
  d.intrinsics = cam;
  d.data.assign(static_cast<size_t>(cam.width) * cam.height, mm);
  d.data[0] = 0;  // one pixel without a return
  return d;
}

TEST(SequenceTest, WrittenPatrolReadsBackWithPosesLabelsPeopleAndMap) {
  TempDir dir;
  const SequenceInfo info = SmallCamera(SequenceKind::kPatrol);
  auto w = SequenceWriter::Create(dir.path(), info);
  ASSERT_TRUE(w.ok()) << w.status();
  LabelImage labels{8, 6, std::vector<uint16_t>(48, 0)};
  labels.data[10] = 3;
  for (int i = 0; i < 3; ++i) {
    const Pose pose = MakePose(Eigen::Vector3d(i, 0, 1.16), Eigen::Quaterniond::Identity());
    ASSERT_TRUE(w->AddFrame(i / 15.0, Depth(info.camera, 1000 + i), &labels, &pose).ok());
  }
  w->SetPeople({{3, 1.5, 2.0}});
  OccupancyMap map;
  map.width = 4;
  map.height = 4;
  map.data.assign(16, 0);
  map.data[5] = 100;
  ASSERT_TRUE(w->WriteMap(map).ok());
  ASSERT_TRUE(w->Finish().ok());

  auto seq = Sequence::Open(dir.path());
  ASSERT_TRUE(seq.ok()) << seq.status();
  EXPECT_EQ(seq->size(), 3u);
  EXPECT_EQ(seq->poses().size(), 3u);
  ASSERT_EQ(seq->people().size(), 1u);
  EXPECT_EQ(seq->people()[0].id, 3);
  ASSERT_TRUE(seq->map().has_value());
  EXPECT_EQ(seq->map()->data, map.data);
  auto frame = seq->LoadFrame(2);
  ASSERT_TRUE(frame.ok()) << frame.status();
  ASSERT_TRUE(frame->depth.has_value());
  EXPECT_EQ(frame->depth->at(1, 0), 1002);
  EXPECT_EQ(frame->depth->at(0, 0), 0);
  ASSERT_TRUE(frame->T_map_camera.has_value());
  EXPECT_NEAR(frame->T_map_camera->translation().x(), 2.0, 1e-9);
  ASSERT_TRUE(frame->labels.has_value());
  EXPECT_EQ(frame->labels->data[10], 3);
  const PointCloud cloud = FrameCloud(*frame);
  EXPECT_EQ(cloud.labels[10], 3u);
  EXPECT_FALSE(IsFinite(cloud.points[0]));
  // Pixel (u=2, v=1) at 1.002 m: x = (2 - 3.5) * z / 5.
  EXPECT_NEAR(cloud.points[1 * 8 + 2].x(), (2 - 3.5) * 1.002 / 5.0, 1e-6);
  EXPECT_NEAR(cloud.points[1 * 8 + 2].z(), 1.002, 1e-6);
  EXPECT_EQ(seq->LoadFrame(3).status().code(), absl::StatusCode::kOutOfRange);
}

TEST(SequenceTest, MissingFrameFileIsNotFound) {
  TempDir dir;
  auto w = SequenceWriter::Create(dir.path(), SmallCamera(SequenceKind::kStatic));
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE(w->AddFrame(0.0, Depth(SmallCamera(SequenceKind::kStatic).camera, 900), nullptr, nullptr).ok());
  ASSERT_TRUE(w->Finish().ok());
  std::filesystem::remove(dir.file("depth/000000.png"));
  auto seq = Sequence::Open(dir.path());
  ASSERT_TRUE(seq.ok());
  auto f = seq->LoadFrame(0);
  ASSERT_EQ(f.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(f.status().message(), HasSubstr("000000.png"));
}

TEST(SequenceTest, AMissingLabelImageOfALabelledSequenceIsNotFound) {
  TempDir dir;
  const auto info = SmallCamera(SequenceKind::kStatic);
  auto w = SequenceWriter::Create(dir.path(), info);
  ASSERT_TRUE(w.ok());
  LabelImage labels;
  labels.width = info.camera.width;
  labels.height = info.camera.height;
  labels.data.assign(static_cast<size_t>(labels.width) * labels.height, 0);
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(w->AddFrame(0.1 * i, Depth(info.camera, 900), &labels, nullptr).ok());
  }
  ASSERT_TRUE(w->Finish().ok());
  std::filesystem::remove(dir.file("labels/000001.png"));
  auto seq = Sequence::Open(dir.path());
  ASSERT_TRUE(seq.ok());
  EXPECT_TRUE(seq->LoadFrame(0).ok());
  // Read as a frame without people it would be scored wrong.
  auto f = seq->LoadFrame(1);
  ASSERT_EQ(f.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(f.status().message(), HasSubstr("000001.png"));
}

TEST(SequenceTest, ImageOfTheWrongSizeIsInvalidArgument) {
  TempDir dir;
  SequenceInfo info = SmallCamera(SequenceKind::kStatic);
  auto w = SequenceWriter::Create(dir.path(), info);
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE(w->AddFrame(0.0, Depth(info.camera, 900), nullptr, nullptr).ok());
  ASSERT_TRUE(w->Finish().ok());
  info.camera.width = 16;
  ASSERT_TRUE(WriteSequenceYaml(dir.file("sequence.yaml"), info).ok());
  auto seq = Sequence::Open(dir.path());
  ASSERT_TRUE(seq.ok());
  EXPECT_EQ(seq->LoadFrame(0).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(SequenceTest, PatrolWithoutPosesAndFramesWithoutPoseAreRejected) {
  TempDir dir;
  const SequenceInfo info = SmallCamera(SequenceKind::kPatrol);
  ASSERT_TRUE(WriteSequenceYaml(dir.file("sequence.yaml"), info).ok());
  WriteTextFile(dir.file("depth.txt"), "0.0 depth/000000.png\n1.0 depth/000001.png\n");
  EXPECT_EQ(Sequence::Open(dir.path()).status().code(), absl::StatusCode::kInvalidArgument);
  WriteTextFile(dir.file("poses.txt"), "0.0 0 0 1 0 0 0 1\n");
  auto r = Sequence::Open(dir.path());
  ASSERT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), HasSubstr("no pose"));
}

TEST(SequenceTest, MapWhoseImageIsMissingFailsToOpen) {
  TempDir dir;
  SequenceInfo info = SmallCamera(SequenceKind::kStatic);
  info.map = "map.yaml";
  ASSERT_TRUE(WriteSequenceYaml(dir.file("sequence.yaml"), info).ok());
  WriteTextFile(dir.file("depth.txt"), "");
  WriteTextFile(dir.file("map.yaml"),
                "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_EQ(Sequence::Open(dir.path()).status().code(), absl::StatusCode::kNotFound);
}

TEST(DatasetTest, AFolderWhereATextFileBelongsIsInvalidArgument) {
  // Once read as an empty file: no people, no poses, "empty depth.txt?".
  for (const char* name : {"people.txt", "poses.txt"}) {
    TempDir dir;
    auto w = SequenceWriter::Create(dir.path(), SmallCamera(SequenceKind::kStatic));
    ASSERT_TRUE(w.ok());
    ASSERT_TRUE(w->Finish().ok());
    std::filesystem::remove(dir.file(name));
    std::filesystem::create_directory(dir.file(name));
    auto seq = Sequence::Open(dir.path());
    EXPECT_EQ(seq.status().code(), absl::StatusCode::kInvalidArgument) << name;
    EXPECT_THAT(std::string(seq.status().message()), ::testing::HasSubstr("not a regular file")) << name;
  }
}

TEST(DatasetTest, FindsSequencesOneLevelDeepOrItself) {
  TempDir dir;
  for (const char* name : {"b", "a"}) {
    const std::string sub = dir.file(name);
    auto w = SequenceWriter::Create(sub, SmallCamera(SequenceKind::kStatic));
    ASSERT_TRUE(w.ok());
    ASSERT_TRUE(w->Finish().ok());
  }
  auto found = FindSequences(dir.path());
  ASSERT_TRUE(found.ok());
  ASSERT_EQ(found->size(), 2u);
  EXPECT_THAT((*found)[0], ::testing::EndsWith("/a"));
  auto self = FindSequences(dir.file("a"));
  ASSERT_TRUE(self.ok());
  EXPECT_EQ(self->size(), 1u);
  TempDir empty;
  EXPECT_EQ(FindSequences(empty.path()).status().code(), absl::StatusCode::kNotFound);
  // Entries that cannot be followed are skipped, not thrown (a symlink loop
  // once aborted every command with an uncaught filesystem_error).
  std::filesystem::create_symlink("loop", dir.file("loop"));
  std::filesystem::create_symlink("missing", dir.file("dangling"));
  auto still = FindSequences(dir.path());
  ASSERT_TRUE(still.ok()) << still.status();
  EXPECT_EQ(still->size(), 2u);
}

// The real Kinect captures beside the repository.
TEST(RealDataTest, BothSequencesReadBackWithTheirEightFrames) {
  auto dirs = FindSequences(SharedDir() + "/data/real");
  ASSERT_TRUE(dirs.ok()) << dirs.status();
  ASSERT_EQ(dirs->size(), 2u);
  size_t frames = 0;
  for (const std::string& d : *dirs) {
    auto seq = Sequence::Open(d);
    ASSERT_TRUE(seq.ok()) << seq.status();
    for (size_t i = 0; i < seq->size(); ++i) {
      auto f = seq->LoadFrame(i);
      ASSERT_TRUE(f.ok()) << f.status();
      ASSERT_TRUE(f->cloud.has_value());
      EXPECT_EQ(f->cloud->width, 640);
      EXPECT_EQ(f->cloud->height, 480);
      EXPECT_EQ(f->cloud->size(), 640u * 480u);
      ++frames;
    }
  }
  EXPECT_EQ(frames, 8u);
}

TEST(RealDataTest, FloorOfTheNegativesLiesAtZeroWithTheGivenPoses) {
  auto seq = Sequence::Open(SharedDir() + "/data/real/pcl-real-negatives");
  ASSERT_TRUE(seq.ok()) << seq.status();
  ASSERT_EQ(seq->size(), 7u);
  for (size_t i = 0; i < seq->size(); ++i) {
    auto f = seq->LoadFrame(i);
    ASSERT_TRUE(f.ok());
    ASSERT_TRUE(f->T_map_camera.has_value());
    const PointCloud map_cloud = TransformCloud(*f->cloud, *f->T_map_camera);
    // The floor is the most populated 1 cm height bin near z = 0 (objects
    // standing on it spread above); it must be within 3 cm of z = 0, hold
    // many points, and few may lie more than 3 cm below it (far-range noise
    // of a Kinect v1 is a few centimetres).
    int hist[30] = {0};
    size_t below = 0, on_floor = 0;
    for (const auto& p : map_cloud.points) {
      if (!IsFinite(p) || std::abs(p.z()) >= 0.15f) continue;
      ++hist[static_cast<int>((p.z() + 0.15f) * 100.0f)];
      if (p.z() < -0.03f) ++below;
      if (std::abs(p.z()) <= 0.03f) ++on_floor;
    }
    const int peak = static_cast<int>(std::max_element(hist, hist + 30) - hist);
    const double peak_z = -0.15 + (peak + 0.5) * 0.01;
    EXPECT_NEAR(peak_z, 0.0, 0.03) << seq->frames()[i].path;
    EXPECT_GT(hist[peak], 3000) << seq->frames()[i].path;
    EXPECT_LT(static_cast<double>(below) / on_floor, 0.10) << seq->frames()[i].path;
  }
}

}  // namespace
}  // namespace floorwatch
