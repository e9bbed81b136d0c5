// Hand-made camera views for the fusion tests: a small pinhole depth camera
// at a map position looking horizontally along a yaw, seeing a constant depth.
#ifndef FLOORWATCH_TESTS_CORE_FUSION_TEST_VIEWS_H_
#define FLOORWATCH_TESTS_CORE_FUSION_TEST_VIEWS_H_

#include <cmath>
#include <memory>

#include "core/fusion/view.h"
#include "core/geometry/types.h"

namespace floorwatch::testing {

inline CameraIntrinsics SmallCamera() { return {64, 48, 50.0, 50.0, 31.5, 23.5}; }

// T_map_camera of a level camera at `position` whose optical axis points
// along map yaw `yaw` (radians): camera z -> (cos, sin, 0), x -> (sin, -cos, 0),
// y -> (0, 0, -1).
inline Pose LookingAlong(const Eigen::Vector3d& position, double yaw) {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(std::sin(yaw), -std::cos(yaw), 0);
  r.col(1) = Eigen::Vector3d(0, 0, -1);
  r.col(2) = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0);
  Pose pose = Pose::Identity();
  pose.linear() = r;
  pose.translation() = position;
  return pose;
}

// A depth image of constant depth (metres; 0 = no return).
inline std::shared_ptr<DepthImage> ConstantDepth(double metres) {
  auto depth = std::make_shared<DepthImage>();
  depth->intrinsics = SmallCamera();
  depth->data.assign(64 * 48, static_cast<uint16_t>(std::lround(metres * 1000.0)));
  return depth;
}

inline CameraView MakeView(double t, const Pose& pose, const DepthImage* depth) {
  CameraView view;
  view.timestamp = t;
  view.T_map_camera = pose;
  view.intrinsics = SmallCamera();
  view.depth = depth;
  return view;
}

}  // namespace floorwatch::testing

#endif  // FLOORWATCH_TESTS_CORE_FUSION_TEST_VIEWS_H_
