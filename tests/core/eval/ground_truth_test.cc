// RecordValidated (Table V scoring) and CheckGroundTruth: frames whose labels, people.txt and poses disagree are
// refused before they are scored (scored as they are, their people would
// count as absent without a word).
#include <string>

#include <gtest/gtest.h>

#include "core/eval/evaluation.h"
#include "core/eval/frame_runner.h"
#include "core/io/sequence.h"
#include "tests/testing/temp_dir.h"

namespace floorwatch {
namespace {

using ::floorwatch::testing::TempDir;

// A 32x24 frame 1 m deep, every pixel person 1 (768 px: visible).
absl::StatusOr<Sequence> Write(const std::string& dir, bool with_pose,
                               std::vector<PersonLocation> people) {
  SequenceInfo info;
  info.name = "gt";
  info.kind = with_pose ? SequenceKind::kPatrol : SequenceKind::kStatic;
  info.camera = {32, 24, 30.0, 30.0, 15.5, 11.5};
  auto w = SequenceWriter::Create(dir, info);
  if (!w.ok()) return w.status();
  DepthImage depth;
  depth.intrinsics = info.camera;
  depth.data.assign(32 * 24, 1000);
  LabelImage labels;
  labels.width = 32;
  labels.height = 24;
  labels.data.assign(32 * 24, 1);
  const Pose pose = Pose::Identity();
  if (auto s = w->AddFrame(0.0, depth, &labels, with_pose ? &pose : nullptr); !s.ok()) return s;
  w->SetPeople(std::move(people));
  if (auto s = w->Finish(); !s.ok()) return s;
  return Sequence::Open(dir);
}

TEST(CheckGroundTruthTest, AVisiblePersonNeedsAPeopleLineAndAPose) {
  TempDir dir;
  auto good = Write(dir.path() + "/good", true, {{1, 1.0, 0.0}});
  ASSERT_TRUE(good.ok()) << good.status();
  auto frame = good->LoadFrame(0);
  ASSERT_TRUE(frame.ok()) << frame.status();
  EXPECT_TRUE(CheckGroundTruth(*good, *frame, VisibilityOptions()).ok());

  auto unlocated = Write(dir.path() + "/unlocated", true, {{2, 1.0, 0.0}});
  ASSERT_TRUE(unlocated.ok()) << unlocated.status();
  auto f2 = unlocated->LoadFrame(0);
  ASSERT_TRUE(f2.ok());
  const absl::Status s = CheckGroundTruth(*unlocated, *f2, VisibilityOptions());
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("people.txt has no line for it"), std::string::npos) << s.message();
  // The message names the label image that shows the person, not the depth image.
  EXPECT_NE(s.message().find("labels/"), std::string::npos) << s.message();
  EXPECT_EQ(s.message().find("depth/"), std::string::npos) << s.message();

  auto no_pose = Write(dir.path() + "/no_pose", false, {{1, 1.0, 0.0}});
  ASSERT_TRUE(no_pose.ok()) << no_pose.status();
  auto f3 = no_pose->LoadFrame(0);
  ASSERT_TRUE(f3.ok());
  const absl::Status p = CheckGroundTruth(*no_pose, *f3, VisibilityOptions());
  EXPECT_EQ(p.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(p.message().find("no pose"), std::string::npos) << p.message();
}

}  // namespace
}  // namespace floorwatch

namespace floorwatch {
namespace {

AlertEvent Event(AlertEventType type, uint64_t id, double x, uint64_t merged_into = 0) {
  AlertEvent e;
  e.type = type;
  e.person.id = id;
  e.person.location = Eigen::Vector3d(x, 0.0, 0.0);
  e.merged_into = merged_into;
  return e;
}

TEST(RecordValidatedTest, KeepsPeopleClearedByLookingAndDropsMergedOnes) {
  std::map<uint64_t, Eigen::Vector2d> validated;
  RecordValidated({Event(AlertEventType::kConfirmed, 1, 2.0), Event(AlertEventType::kConfirmed, 2, 3.2)},
                  &validated);
  // 2 came within 1 m of 1: the same body, merged into the older alert.
  RecordValidated({Event(AlertEventType::kUpdated, 1, 2.4), Event(AlertEventType::kCleared, 2, 3.2, 1)},
                  &validated);
  // 3 was a false confirmation, later cleared by looking at an empty place:
  // still a false positive of the patrol (Algorithm 1's set only grows).
  RecordValidated({Event(AlertEventType::kConfirmed, 3, 6.0)}, &validated);
  RecordValidated({Event(AlertEventType::kCleared, 3, 6.0)}, &validated);
  ASSERT_EQ(validated.size(), 2u);
  EXPECT_DOUBLE_EQ(validated.at(1).x(), 2.4);
  EXPECT_DOUBLE_EQ(validated.at(3).x(), 6.0);
}

}  // namespace
}  // namespace floorwatch
