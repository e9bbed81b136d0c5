#include "core/geometry/types.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace floorwatch {

absl::Status CameraIntrinsics::Validate() const {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    return absl::InvalidArgumentError(
        absl::StrCat("camera size ", width, "x", height, " is not in 1..16384"));
  }
  if (!std::isfinite(fx) || !std::isfinite(fy) || fx <= 0 || fy <= 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("camera focal lengths must be finite and positive, got fx=", fx, " fy=", fy));
  }
  // Within the image, give or take its size (a cropped or shifted sensor).
  if (!std::isfinite(cx) || !std::isfinite(cy) || cx < -width || cx > 2.0 * width || cy < -height ||
      cy > 2.0 * height) {
    return absl::InvalidArgumentError(absl::StrCat(
        "camera principal point (", cx, ", ", cy, ") must be finite and within the image's size of it"));
  }
  return absl::OkStatus();
}

Plane Plane::FromPointNormal(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  Plane p;
  p.normal = normal.normalized();
  p.d = -p.normal.dot(point);
  return p;
}

Plane Plane::Transformed(const Eigen::Isometry3d& T) const {
  // A point on the plane, moved, with the rotated normal.
  const Eigen::Vector3d on_plane = -d * normal;
  return FromPointNormal(T * on_plane, T.linear() * normal);
}

PointCloud DepthToCloud(const DepthImage& depth, const LabelImage* labels) {
  const CameraIntrinsics& k = depth.intrinsics;
  PointCloud cloud;
  cloud.width = k.width;
  cloud.height = k.height;
  const size_t n = static_cast<size_t>(k.width) * k.height;
  cloud.points.resize(n);
  const bool with_labels = labels != nullptr && labels->width == k.width &&
                           labels->height == k.height && labels->data.size() == n;
  if (with_labels) cloud.labels.resize(n);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inv_fx = static_cast<float>(1.0 / k.fx);
  const float inv_fy = static_cast<float>(1.0 / k.fy);
  const float cx = static_cast<float>(k.cx), cy = static_cast<float>(k.cy);
  const float scale = static_cast<float>(depth.depth_scale);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const size_t i = static_cast<size_t>(v) * k.width + u;
      const uint16_t raw = i < depth.data.size() ? depth.data[i] : 0;
      if (raw == 0) {
        cloud.points[i] = Eigen::Vector3f(nan, nan, nan);
      } else {
        const float z = raw * scale;
        cloud.points[i] = Eigen::Vector3f((u - cx) * z * inv_fx, (v - cy) * z * inv_fy, z);
      }
      if (with_labels) cloud.labels[i] = labels->data[i];
    }
  }
  return cloud;
}

PointCloud FrameCloud(const Frame& frame) {
  if (frame.cloud) return *frame.cloud;
  if (frame.depth) {
    return DepthToCloud(*frame.depth, frame.labels ? &*frame.labels : nullptr);
  }
  return PointCloud{};
}

PointCloud TransformCloud(const PointCloud& cloud, const Eigen::Isometry3d& T) {
  PointCloud out = cloud;
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  for (auto& p : out.points) {
    if (IsFinite(p)) p = R * p + t;
  }
  return out;
}

absl::Status ValidateDepthScale(double depth_scale) {
  if (!(depth_scale >= 1e-6 && depth_scale <= 1.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("depth_scale ", depth_scale, " is not in [1e-6, 1] m per unit"));
  }
  return absl::OkStatus();
}

absl::Status ValidatePose(const Eigen::Vector3d& t, const Eigen::Quaterniond& q, double tolerance) {
  if (!t.allFinite() || !q.coeffs().allFinite()) {
    return absl::InvalidArgumentError("pose has a non-finite component");
  }
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > tolerance) {
    return absl::InvalidArgumentError(
        absl::StrCat("pose quaternion is not unit (norm ", norm, ")"));
  }
  return absl::OkStatus();
}

Pose MakePose(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  Pose pose = Pose::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() = t;
  return pose;
}

}  // namespace floorwatch
