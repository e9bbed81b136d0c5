// Test helper: ray-cast depth frames of simple scenes (a floor, walls and
// axis-aligned boxes in the map frame) seen by a level Kinect-v2-like
// camera, with per-pixel person labels. Known answers for detector tests.
#ifndef FLOORWATCH_TESTS_CORE_DETECT_SYNTHETIC_SCENE_H_
#define FLOORWATCH_TESTS_CORE_DETECT_SYNTHETIC_SCENE_H_

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/types.h"

namespace floorwatch::testing {

struct Box {
  Eigen::Vector3d lo, hi;  // map frame, m
  uint16_t label = 0;      // person id (0 = not a person)
};

struct Scene {
  bool floor = true;                  // the plane z = 0
  std::vector<Box> boxes;
  std::optional<double> wall_x;       // a wall x = wall_x facing the camera
};

// T_map_camera of a camera at `height` m, looking along +x, pitched down by
// `pitch_deg` (positive = down).
inline Pose LevelCamera(double height, double pitch_deg = 0.0) {
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, -1, 0);  // optical x -> map -y
  R.col(1) = Eigen::Vector3d(0, 0, -1);  // optical y -> map -z
  R.col(2) = Eigen::Vector3d(1, 0, 0);   // optical z -> map x
  const Eigen::Matrix3d pitch =
      Eigen::AngleAxisd(pitch_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Pose T = Pose::Identity();
  T.linear() = pitch * R;
  T.translation() = Eigen::Vector3d(0, 0, height);
  return T;
}

inline bool RayBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box& b, double* t) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return false;
      continue;
    }
    double n = (b.lo[a] - o[a]) / d[a], f = (b.hi[a] - o[a]) / d[a];
    if (n > f) std::swap(n, f);
    t0 = std::max(t0, n);
    t1 = std::min(t1, f);
    if (t0 > t1) return false;
  }
  *t = t0;
  return t0 > 0;
}

// A depth frame (and labels) of the scene. `stride` > 1 renders fewer pixels
// (others stay 0) for speed.
inline Frame RenderFrame(const Scene& scene, const Pose& T_map_camera, bool with_pose = true,
                         CameraIntrinsics K = CameraIntrinsics::KinectV2()) {
  Frame f;
  DepthImage depth;
  depth.intrinsics = K;
  depth.data.assign(static_cast<size_t>(K.width) * K.height, 0);
  LabelImage labels;
  labels.width = K.width;
  labels.height = K.height;
  labels.data.assign(depth.data.size(), 0);
  const Eigen::Vector3d o = T_map_camera.translation();
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d ray_c((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      const Eigen::Vector3d d = T_map_camera.linear() * ray_c;  // t = depth along z
      double best = std::numeric_limits<double>::infinity();
      uint16_t label = 0;
      if (scene.floor && d.z() < -1e-9) {
        const double t = -o.z() / d.z();
        if (t > 0) best = t;
      }
      if (scene.wall_x && d.x() > 1e-9) {
        const double t = (*scene.wall_x - o.x()) / d.x();
        if (t > 0 && t < best) best = t;
      }
      for (const Box& b : scene.boxes) {
        double t;
        if (RayBox(o, d, b, &t) && t < best) {
          best = t;
          label = b.label;
        }
      }
      if (std::isfinite(best) && best < 8.0) {
        depth.data[static_cast<size_t>(v) * K.width + u] = static_cast<uint16_t>(std::lround(best * 1000.0));
        labels.data[static_cast<size_t>(v) * K.width + u] = label;
      }
    }
  }
  f.depth = std::move(depth);
  f.labels = std::move(labels);
  if (with_pose) f.T_map_camera = T_map_camera;
  f.source = "synthetic";
  return f;
}

// A lying person as three boxes (torso+head, legs), ~1.7 m long, 0.25 m high,
// along +y at distance x from the camera.
inline void AddLyingPerson(Scene* s, double x, double y, uint16_t label) {
  s->boxes.push_back({{x - 0.2, y - 0.85, 0.0}, {x + 0.2, y + 0.05, 0.25}, label});
  s->boxes.push_back({{x - 0.15, y + 0.05, 0.0}, {x + 0.15, y + 0.85, 0.18}, label});
}

}  // namespace floorwatch::testing

#endif  // FLOORWATCH_TESTS_CORE_DETECT_SYNTHETIC_SCENE_H_
