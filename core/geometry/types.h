// Core value types shared by every stage of floorwatch.
//
// Frames and units (REP 103 / REP 105, see ../shared/docs/dataset-format.md):
//   * camera optical frame: x right, y down, z forward, metres;
//   * map frame: z up, the floor is the plane z = 0, metres;
//   * a pose `T_map_camera` maps camera points to map points:
//       p_map = T_map_camera * p_camera.
//
// Example:
//   DepthImage depth = ...;                         // 16-bit, millimetres
//   PointCloud cloud = DepthToCloud(depth);         // organised, optical frame
//   PointCloud in_map = TransformCloud(cloud, pose);
#ifndef FLOORWATCH_CORE_GEOMETRY_TYPES_H_
#define FLOORWATCH_CORE_GEOMETRY_TYPES_H_

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "absl/status/status.h"

namespace floorwatch {

// Pinhole intrinsics of a depth image, pixels.
struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;

  // Kinect v2 depth camera as used by the paper (512x424).
  static CameraIntrinsics KinectV2() { return {512, 424, 365.5, 365.5, 254.9, 205.4}; }

  // INVALID_ARGUMENT unless width/height are in 1..16384, focal lengths are
  // finite and positive, and the principal point is finite and within the
  // image give or take its size (cx in [-width, 2 width], likewise cy).
  absl::Status Validate() const;
  bool operator==(const CameraIntrinsics& o) const {
    return width == o.width && height == o.height && fx == o.fx && fy == o.fy && cx == o.cx &&
           cy == o.cy;
  }
};

// INVALID_ARGUMENT unless metres per depth unit is in [1e-6, 1] (a
// micrometre .. a metre; Kinect v2 images are 0.001).
absl::Status ValidateDepthScale(double depth_scale);

// A 16-bit depth image: depth along the optical axis, metres = value *
// depth_scale, 0 = no return. Row-major, data.size() == width * height.
struct DepthImage {
  CameraIntrinsics intrinsics;
  double depth_scale = 0.001;  // metres per unit
  std::vector<uint16_t> data;

  int width() const { return intrinsics.width; }
  int height() const { return intrinsics.height; }
  uint16_t at(int u, int v) const { return data[static_cast<size_t>(v) * intrinsics.width + u]; }
  // Metres at pixel (u, v); 0 where there is no return.
  float MetresAt(int u, int v) const { return static_cast<float>(at(u, v) * depth_scale); }
};

// Per-pixel person instance ids: 0 = not a person, k > 0 = person k.
struct LabelImage {
  int width = 0;
  int height = 0;
  std::vector<uint16_t> data;
  uint16_t at(int u, int v) const { return data[static_cast<size_t>(v) * width + u]; }
};

// An XYZ cloud in metres. Organised when height > 1 (points in image order,
// invalid points NaN); unorganised when height == 1. `labels`, when not
// empty, has one person id per point (0 = not a person).
struct PointCloud {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> points;
  std::vector<uint32_t> labels;

  size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool organised() const { return height > 1; }
  bool has_labels() const { return !labels.empty(); }
};

inline bool IsFinite(const Eigen::Vector3f& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

// T_map_camera: p_map = pose * p_camera.
using Pose = Eigen::Isometry3d;

// Limits of the inputs every entry point enforces (INVALID_ARGUMENT beyond):
// a pose translation component, metres (a site map is far smaller; beyond
// this the detector's single-precision work frame loses centimetres, and
// far beyond it overflows to inf), and a sensor timestamp, seconds (1e10 s
// is year 2286 as Unix time; beyond it a timestamp is taken for the wrong
// unit, and the fusion's validation schedule counts periods up to it).
inline constexpr double kMaxPoseTranslationM = 1e6;
inline constexpr double kMaxTimestampS = 1e10;

// A hash key of the voxel of side 1 / inv_side holding p: each axis's
// voxel index floor(p * inv_side) in 21 bits (two's complement, so voxels
// 2^21 apart share a key; callers hash points of a range-limited region,
// far smaller). The index goes through int64 because a float converted
// straight to an unsigned type is undefined when negative (UBSan's
// float-cast-overflow); out-of-range values are clamped, never undefined.
inline uint64_t PackVoxelKey(const Eigen::Vector3f& p, double inv_side) {
  auto axis = [inv_side](float v) -> uint64_t {
    const double i = std::floor(static_cast<double>(v) * inv_side);
    const double bounded = i > 4e18 ? 4e18 : (i < -4e18 ? -4e18 : (i == i ? i : 0.0));
    return static_cast<uint64_t>(static_cast<int64_t>(bounded)) & 0x1FFFFF;
  };
  return (axis(p.x()) << 42) | (axis(p.y()) << 21) | axis(p.z());
}

// A plane n.p + d = 0 with |n| = 1; SignedDistance > 0 on the side n points to.
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0.0;

  double SignedDistance(const Eigen::Vector3d& p) const { return normal.dot(p) + d; }
  double SignedDistance(const Eigen::Vector3f& p) const {
    return SignedDistance(Eigen::Vector3d(p.cast<double>()));
  }
  // The same plane with its normal flipped to make normal.dot(up) >= 0.
  Plane OrientedTowards(const Eigen::Vector3d& up) const {
    return normal.dot(up) >= 0 ? *this : Plane{-normal, -d};
  }
  // Plane through `point` with the given normal (normalised here).
  static Plane FromPointNormal(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  // This plane expressed in another frame: if `T` maps frame A to B, and this
  // plane is in A, the result is in B.
  Plane Transformed(const Eigen::Isometry3d& T) const;
};

// A timestamped frame of a sequence: either a depth image or a cloud, in the
// camera optical frame, with its pose when known and optional labels.
struct Frame {
  double timestamp = 0.0;  // seconds, sensor clock
  std::optional<Pose> T_map_camera;
  std::optional<DepthImage> depth;
  std::optional<PointCloud> cloud;  // camera optical frame
  std::optional<LabelImage> labels;  // for depth frames; clouds carry labels inline
  std::string source;                // file it was read from, for messages
  std::string labels_source;         // file `labels` was read from, for messages
};

// Back-projects a depth image to an organised cloud in the optical frame;
// pixels without a return become NaN. Labels, when given (same size), are
// copied into the cloud.
PointCloud DepthToCloud(const DepthImage& depth, const LabelImage* labels = nullptr);

// The points of a frame in the optical frame: its cloud, or its depth image
// back-projected (with labels).
PointCloud FrameCloud(const Frame& frame);

// Applies T to every finite point; NaN points stay NaN. Keeps organisation and labels.
PointCloud TransformCloud(const PointCloud& cloud, const Eigen::Isometry3d& T);

// INVALID_ARGUMENT if the quaternion's norm differs from 1 by more than
// `tolerance`, or any component of q or t is not finite.
absl::Status ValidatePose(const Eigen::Vector3d& t, const Eigen::Quaterniond& q,
                          double tolerance = 1e-3);

// Builds a pose from translation and (normalised) quaternion.
Pose MakePose(const Eigen::Vector3d& t, const Eigen::Quaterniond& q);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_GEOMETRY_TYPES_H_
