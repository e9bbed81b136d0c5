#include "core/geometry/types.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace floorwatch {
namespace {

TEST(DepthToCloudTest, BackProjectsThroughThePinholeModel) {
  DepthImage d;
  d.intrinsics = {4, 3, 2.0, 4.0, 1.5, 1.0};
  d.depth_scale = 0.001;
  d.data.assign(12, 2000);
  d.data[5] = 0;
  const PointCloud c = DepthToCloud(d);
  EXPECT_EQ(c.width, 4);
  EXPECT_EQ(c.height, 3);
  // (u=3, v=2): x = (3 - 1.5) * 2 / 2 = 1.5, y = (2 - 1) * 2 / 4 = 0.5.
  EXPECT_NEAR(c.points[2 * 4 + 3].x(), 1.5f, 1e-6f);
  EXPECT_NEAR(c.points[2 * 4 + 3].y(), 0.5f, 1e-6f);
  EXPECT_NEAR(c.points[2 * 4 + 3].z(), 2.0f, 1e-6f);
  EXPECT_FALSE(IsFinite(c.points[5]));
  EXPECT_FALSE(c.has_labels());
}

TEST(TransformCloudTest, LevelCameraAtHeightPutsItsOpticalAxisAlongMapX) {
  // A camera 1.16 m up looking along map +x: optical z -> map x, optical x
  // (right) -> map -y, optical y (down) -> map -z.
  Eigen::Matrix3d R;
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(0, 0, 1.16);
  PointCloud c;
  c.width = 2;
  c.height = 1;
  c.points = {{0.0f, 1.16f, 3.0f}, {std::nanf(""), 0, 0}};
  const PointCloud m = TransformCloud(c, T);
  EXPECT_NEAR(m.points[0].x(), 3.0f, 1e-6f);
  EXPECT_NEAR(m.points[0].z(), 0.0f, 1e-6f);  // a floor point
  EXPECT_FALSE(IsFinite(m.points[1]));
}

TEST(PlaneTest, TransformKeepsPointsOnThePlane) {
  const Plane p = Plane::FromPointNormal({0, 0, 0.5}, {0, 0.1, 1});
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(1, 2, 3);
  const Plane q = p.Transformed(T);
  const Eigen::Vector3d on(0.3, 0.0, 0.5);
  ASSERT_NEAR(p.SignedDistance(on), 0.0, 1e-12);
  EXPECT_NEAR(q.SignedDistance(T * on), 0.0, 1e-12);
  EXPECT_NEAR(q.normal.norm(), 1.0, 1e-12);
  EXPECT_GT(p.OrientedTowards(-Eigen::Vector3d::UnitZ()).normal.z(), -1.01);
  EXPECT_LT(p.OrientedTowards(-Eigen::Vector3d::UnitZ()).normal.z(), 0.0);
}

TEST(PoseTest, ValidatesQuaternionsAndFiniteness) {
  EXPECT_TRUE(ValidatePose({0, 0, 1}, Eigen::Quaterniond(1, 0, 0, 0)).ok());
  EXPECT_EQ(ValidatePose({0, 0, 1}, Eigen::Quaterniond(2, 0, 0, 0)).code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ValidatePose({std::nan(""), 0, 1}, Eigen::Quaterniond(1, 0, 0, 0)).code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(IntrinsicsTest, RejectsNonsense) {
  EXPECT_TRUE(CameraIntrinsics::KinectV2().Validate().ok());
  EXPECT_FALSE((CameraIntrinsics{0, 424, 365, 365, 250, 200}).Validate().ok());
  EXPECT_FALSE((CameraIntrinsics{512, 424, -1, 365, 250, 200}).Validate().ok());
  EXPECT_FALSE((CameraIntrinsics{512, 424, 365, 365, std::nan(""), 200}).Validate().ok());
  // A principal point off the image by up to its size is a shifted or
  // cropped sensor; farther (or a sign error, a value in metres) is refused.
  EXPECT_TRUE((CameraIntrinsics{512, 424, 365, 365, -512, 848}).Validate().ok());
  EXPECT_TRUE((CameraIntrinsics{512, 424, 365, 365, 1024, -424}).Validate().ok());
  EXPECT_FALSE((CameraIntrinsics{512, 424, 365, 365, -513, 200}).Validate().ok());
  EXPECT_FALSE((CameraIntrinsics{512, 424, 365, 365, 250, 849}).Validate().ok());
  EXPECT_FALSE((CameraIntrinsics{512, 424, 365, 365, 1e12, 200}).Validate().ok());
}

TEST(DepthScaleTest, AcceptsMicrometresToMetresPerUnit) {
  EXPECT_TRUE(ValidateDepthScale(0.001).ok());
  EXPECT_TRUE(ValidateDepthScale(1e-6).ok());
  EXPECT_TRUE(ValidateDepthScale(1.0).ok());
  for (double bad : {0.0, -0.001, 9e-7, 1.5, 1e300, std::nan(""), HUGE_VAL}) {
    const absl::Status s = ValidateDepthScale(bad);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << bad;
    EXPECT_NE(s.message().find("depth_scale"), std::string::npos) << bad;
  }
}

}  // namespace
}  // namespace floorwatch

namespace floorwatch {
namespace {

// The voxel hash of the outlier filter and the baseline: found by the
// options fuzz target (tests/fuzz), whose UBSan flagged the negative float
// converted straight to uint32 that this replaced.
TEST(PackVoxelKeyTest, NegativeCoordinatesGetTheirOwnVoxels) {
  const double inv = 1.0 / 0.1;
  // Two's complement in 21 bits: voxel -1 is 0x1FFFFF on its axis.
  EXPECT_EQ(PackVoxelKey({-0.05f, 0.0f, 0.0f}, inv), uint64_t{0x1FFFFF} << 42);
  EXPECT_EQ(PackVoxelKey({0.0f, -0.05f, 0.25f}, inv), (uint64_t{0x1FFFFF} << 21) | 2);
  // Points of one voxel share a key, either side of zero they do not.
  EXPECT_EQ(PackVoxelKey({-0.31f, 1.02f, 0.4f}, inv), PackVoxelKey({-0.39f, 1.09f, 0.49f}, inv));
  EXPECT_NE(PackVoxelKey({-0.01f, 0.0f, 0.0f}, inv), PackVoxelKey({0.01f, 0.0f, 0.0f}, inv));
  EXPECT_NE(PackVoxelKey({0.0f, 0.0f, -0.01f}, inv), PackVoxelKey({0.0f, 0.0f, 0.01f}, inv));
  // Each axis has its own bits.
  EXPECT_NE(PackVoxelKey({0.15f, 0.0f, 0.0f}, inv), PackVoxelKey({0.0f, 0.15f, 0.0f}, inv));
  EXPECT_NE(PackVoxelKey({0.0f, 0.15f, 0.0f}, inv), PackVoxelKey({0.0f, 0.0f, 0.15f}, inv));
  // Out of any range a caller has, and NaN: a key, not undefined behaviour.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(PackVoxelKey({nan, 0.0f, 0.0f}, inv), PackVoxelKey({0.0f, 0.0f, 0.0f}, inv));
  (void)PackVoxelKey({3e38f, -3e38f, 0.0f}, inv);
}

}  // namespace
}  // namespace floorwatch
