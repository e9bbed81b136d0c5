#include "core/fusion/view.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/core/fusion/test_views.h"

namespace floorwatch {
namespace {

using testing::ConstantDepth;
using testing::LookingAlong;
using testing::MakeView;
using testing::SmallCamera;

const Pose kLookingAlongX = LookingAlong({0, 0, 0.5}, 0.0);

TEST(ObservePointTest, PointInFrontWithFarBackgroundIsObserved) {
  auto wall = ConstantDepth(5.0);
  CameraView view = MakeView(0, kLookingAlongX, wall.get());
  ASSERT_TRUE(ValidateCameraView(view).ok());
  EXPECT_EQ(ObservePoint(view, {2.0, 0.0, 0.15}, {}), Visibility::kObserved);
}

TEST(ObservePointTest, PointBehindOrBesideTheCameraIsOutsideTheView) {
  auto wall = ConstantDepth(5.0);
  CameraView view = MakeView(0, kLookingAlongX, wall.get());
  EXPECT_EQ(ObservePoint(view, {-2.0, 0.0, 0.15}, {}), Visibility::kOutsideView);
  // 2 m ahead, 3 m to the side: beyond the 64 px / f = 50 px field of view.
  EXPECT_EQ(ObservePoint(view, {2.0, 3.0, 0.15}, {}), Visibility::kOutsideView);
  // Turning the camera towards it brings it in.
  CameraView turned = MakeView(0, LookingAlong({0, 0, 0.5}, std::atan2(3.0, 2.0)), wall.get());
  EXPECT_EQ(ObservePoint(turned, {2.0, 3.0, 0.15}, {}), Visibility::kObserved);
}

TEST(ObservePointTest, RangeLimitsApply) {
  auto wall = ConstantDepth(9.0);
  CameraView view = MakeView(0, kLookingAlongX, wall.get());
  EXPECT_EQ(ObservePoint(view, {6.0, 0.0, 0.3}, {}), Visibility::kOutOfRange);  // > 4.5 m
  EXPECT_EQ(ObservePoint(view, {0.3, 0.0, 0.45}, {}), Visibility::kOutOfRange);  // < 0.5 m
  v1::FusionOptions far;
  far.set_view_max_range_m(8.0);
  EXPECT_EQ(ObservePoint(view, {6.0, 0.0, 0.3}, far), Visibility::kObserved);
}

TEST(ObservePointTest, NearerDepthOccludes) {
  auto obstacle = ConstantDepth(1.0);
  CameraView view = MakeView(0, kLookingAlongX, obstacle.get());
  EXPECT_EQ(ObservePoint(view, {2.0, 0.0, 0.15}, {}), Visibility::kOccluded);
  // Within the tolerance (0.3 m) it is the thing itself, not an occluder.
  auto itself = ConstantDepth(1.8);
  CameraView v2 = MakeView(0, kLookingAlongX, itself.get());
  EXPECT_EQ(ObservePoint(v2, {2.0, 0.0, 0.15}, {}), Visibility::kObserved);
}

TEST(ObservePointTest, NoReturnsMeansNoData) {
  auto none = ConstantDepth(0.0);
  CameraView view = MakeView(0, kLookingAlongX, none.get());
  EXPECT_EQ(ObservePoint(view, {2.0, 0.0, 0.15}, {}), Visibility::kNoData);
}

TEST(ObservePointTest, OrganisedCloudGivesTheSameAnswerAsTheDepthImage) {
  auto wall = ConstantDepth(5.0);
  PointCloud far_cloud = DepthToCloud(*wall);
  auto obstacle = ConstantDepth(1.0);
  PointCloud near_cloud = DepthToCloud(*obstacle);
  CameraView view = MakeView(0, kLookingAlongX, nullptr);
  view.cloud = &far_cloud;
  ASSERT_TRUE(ValidateCameraView(view).ok());
  EXPECT_EQ(ObservePoint(view, {2.0, 0.0, 0.15}, {}), Visibility::kObserved);
  view.cloud = &near_cloud;
  EXPECT_EQ(ObservePoint(view, {2.0, 0.0, 0.15}, {}), Visibility::kOccluded);
}

TEST(ValidateCameraViewTest, RejectsViewsWithoutDataOrWithWrongSizes) {
  CameraView empty = MakeView(0, kLookingAlongX, nullptr);
  EXPECT_EQ(ValidateCameraView(empty).code(), absl::StatusCode::kInvalidArgument);

  auto depth = ConstantDepth(2.0);
  depth->data.pop_back();
  CameraView wrong = MakeView(0, kLookingAlongX, depth.get());
  EXPECT_EQ(ValidateCameraView(wrong).code(), absl::StatusCode::kInvalidArgument);

  PointCloud unorganised;
  unorganised.width = 64 * 48;
  unorganised.height = 1;
  unorganised.points.assign(64 * 48, Eigen::Vector3f(0, 0, 1));
  CameraView flat = MakeView(0, kLookingAlongX, nullptr);
  flat.cloud = &unorganised;
  EXPECT_EQ(ValidateCameraView(flat).code(), absl::StatusCode::kInvalidArgument);

  auto ok = ConstantDepth(2.0);
  CameraView nan_time = MakeView(NAN, kLookingAlongX, ok.get());
  EXPECT_EQ(ValidateCameraView(nan_time).code(), absl::StatusCode::kInvalidArgument);
}

TEST(MakeCameraViewTest, NeedsAPoseAndUsesTheDepthIntrinsics) {
  Frame frame;
  frame.timestamp = 3.0;
  frame.depth = *ConstantDepth(2.0);
  EXPECT_EQ(MakeCameraView(frame, SmallCamera()).status().code(),
            absl::StatusCode::kFailedPrecondition);
  frame.T_map_camera = kLookingAlongX;
  absl::StatusOr<CameraView> view = MakeCameraView(frame, CameraIntrinsics::KinectV2());
  ASSERT_TRUE(view.ok()) << view.status();
  EXPECT_EQ(view->intrinsics, SmallCamera());
  EXPECT_EQ(view->depth, &*frame.depth);
  EXPECT_DOUBLE_EQ(view->timestamp, 3.0);
}

}  // namespace
}  // namespace floorwatch
