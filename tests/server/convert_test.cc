// The API's frame encoding (server/convert.h), shared by the client and the
// server: what FrameToProto writes, FrameFromProto reads back, and the
// checks on what a client sends.
#include "server/convert.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace floorwatch::server {
namespace {

CameraIntrinsics SmallCamera() { return {4, 3, 5.0, 6.0, 1.5, 1.0}; }

Pose SomePose() {
  return MakePose(
      Eigen::Vector3d(1.0, -2.0, 0.5),
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())));
}

TEST(ConvertTest, QuoteIdEscapesAndCutsLongIds) {
  EXPECT_EQ(QuoteId("home-1"), "'home-1'");
  EXPECT_EQ(QuoteId("a\nb"), "'a\\nb'");  // a newline cannot forge a log line
  const std::string cut = QuoteId(std::string(65, 'z'));
  EXPECT_EQ(cut, "'" + std::string(64, 'z') + "...' (65 bytes)");
  EXPECT_EQ(QuoteId(std::string(64, 'z')), "'" + std::string(64, 'z') + "'");
}

TEST(ConvertTest, DepthFrameRoundTripsThroughTheWireFormat) {
  Frame f;
  f.timestamp = 12.25;
  f.T_map_camera = SomePose();
  DepthImage d;
  d.intrinsics = SmallCamera();
  d.depth_scale = 0.001;
  for (int i = 0; i < 12; ++i) d.data.push_back(static_cast<uint16_t>(1000 + 517 * i));
  f.depth = d;
  v1::Frame wire;
  FrameToProto(f, &wire);
  EXPECT_EQ(wire.timestamp_s(), 12.25);
  ASSERT_TRUE(wire.has_depth());
  ASSERT_EQ(wire.depth().data().size(), 24u);
  // Little-endian uint16, row-major.
  EXPECT_EQ(static_cast<uint8_t>(wire.depth().data()[2]), (1517 & 0xff));
  EXPECT_EQ(static_cast<uint8_t>(wire.depth().data()[3]), (1517 >> 8));

  auto back = FrameFromProto(wire, SmallCamera(), 0.001, /*require_pose=*/true);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->timestamp, 12.25);
  ASSERT_TRUE(back->depth.has_value());
  EXPECT_EQ(back->depth->data, d.data);
  ASSERT_TRUE(back->T_map_camera.has_value());
  EXPECT_TRUE(back->T_map_camera->isApprox(*f.T_map_camera, 1e-12));
}

TEST(ConvertTest, CloudFrameRoundTripsWithNaNsAndShape) {
  Frame f;
  f.timestamp = 3.0;
  PointCloud c;
  c.width = 4;
  c.height = 3;
  for (int i = 0; i < 12; ++i) {
    c.points.emplace_back(0.1f * i, -0.2f * i,
                          i == 5 ? std::numeric_limits<float>::quiet_NaN() : 1.0f + i);
  }
  f.cloud = c;
  v1::Frame wire;
  FrameToProto(f, &wire);
  EXPECT_FALSE(wire.has_pose());
  ASSERT_TRUE(wire.has_cloud());
  EXPECT_EQ(wire.cloud().width(), 4);
  EXPECT_EQ(wire.cloud().height(), 3);
  EXPECT_EQ(wire.cloud().xyz().size(), 12u * 12u);
  auto back = FrameFromProto(wire, SmallCamera(), 0, /*require_pose=*/false);
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_TRUE(back->cloud.has_value());
  ASSERT_EQ(back->cloud->points.size(), 12u);
  for (int i = 0; i < 12; ++i) {
    const Eigen::Vector3f& p = back->cloud->points[i];
    EXPECT_EQ(p.x(), c.points[i].x());
    if (i == 5) {
      EXPECT_TRUE(std::isnan(p.z()));
    } else {
      EXPECT_EQ(p.z(), c.points[i].z());
    }
  }
  // A Patrol needs the pose.
  EXPECT_EQ(FrameFromProto(wire, SmallCamera(), 0, /*require_pose=*/true).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(ConvertTest, ImageBytesNotMatchingTheIntrinsicsAreInvalidArgument) {
  v1::Frame wire;
  wire.set_timestamp_s(1.0);
  wire.mutable_depth()->set_data(std::string(22, '\0'));  // 4x3 needs 24
  auto truncated = FrameFromProto(wire, SmallCamera(), 0.001, false);
  EXPECT_EQ(truncated.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(truncated.status().message().find("truncated"), std::string::npos);
  wire.mutable_depth()->set_data(std::string(26, '\0'));
  auto oversized = FrameFromProto(wire, SmallCamera(), 0.001, false);
  EXPECT_NE(oversized.status().message().find("oversized"), std::string::npos);
  // An organised cloud of another size than the intrinsics.
  v1::Frame cloud;
  cloud.mutable_cloud()->set_width(2);
  cloud.mutable_cloud()->set_height(2);
  cloud.mutable_cloud()->set_xyz(std::string(48, '\0'));
  EXPECT_EQ(FrameFromProto(cloud, SmallCamera(), 0.001, false).status().code(),
            absl::StatusCode::kInvalidArgument);
  // A depth scale outside [1e-6, 1] m per unit (0 means the default 0.001).
  wire.mutable_depth()->set_data(std::string(24, '\0'));
  EXPECT_TRUE(FrameFromProto(wire, SmallCamera(), 0.0, false).ok());
  for (double bad : {-0.001, 2.0, 1e-9, std::nan("")}) {
    auto scaled = FrameFromProto(wire, SmallCamera(), bad, false);
    EXPECT_EQ(scaled.status().code(), absl::StatusCode::kInvalidArgument) << bad;
    EXPECT_NE(scaled.status().message().find("depth_scale"), std::string::npos) << bad;
  }
  // Neither depth nor cloud.
  v1::Frame empty;
  EXPECT_EQ(FrameFromProto(empty, SmallCamera(), 0.001, false).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(ConvertTest, PoseChecksRejectNaNAndNonUnitQuaternions) {
  v1::Pose p;
  PoseToProto(SomePose(), &p);
  EXPECT_TRUE(PoseFromProto(p).ok());
  v1::Pose nan = p;
  nan.mutable_translation()->set_y(std::nan(""));
  EXPECT_EQ(PoseFromProto(nan).status().code(), absl::StatusCode::kInvalidArgument);
  v1::Pose scaled = p;
  scaled.mutable_rotation()->set_w(p.rotation().w() * 1.01);
  EXPECT_EQ(PoseFromProto(scaled).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(ConvertTest, IntrinsicsRoundTripAndAreValidated) {
  v1::CameraIntrinsics k;
  IntrinsicsToProto(SmallCamera(), &k);
  auto back = IntrinsicsFromProto(k);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->width, 4);
  EXPECT_EQ(back->fy, 6.0);
  k.set_fx(0);
  EXPECT_EQ(IntrinsicsFromProto(k).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(ConvertTest, AbslCodesMapToTheSameGrpcCodes) {
  EXPECT_TRUE(ToGrpcStatus(absl::OkStatus()).ok());
  const grpc::Status s = ToGrpcStatus(absl::ResourceExhaustedError("too many"));
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_EQ(s.error_message(), "too many");
}

}  // namespace
}  // namespace floorwatch::server
