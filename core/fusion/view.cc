#include "core/fusion/view.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace floorwatch {

absl::Status ValidateCameraView(const CameraView& view) {
  if (!std::isfinite(view.timestamp)) {
    return absl::InvalidArgumentError("camera view: timestamp is not finite");
  }
  if (!view.T_map_camera.matrix().allFinite()) {
    return absl::InvalidArgumentError("camera view: pose is not finite");
  }
  absl::Status s = view.intrinsics.Validate();
  if (!s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("camera view: ", s.message()));
  }
  const int w = view.intrinsics.width, h = view.intrinsics.height;
  if (view.depth != nullptr) {
    if (view.depth->width() != w || view.depth->height() != h ||
        view.depth->data.size() != static_cast<size_t>(w) * h) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "camera view: depth image is %dx%d (%d values), intrinsics say %dx%d",
          view.depth->width(), view.depth->height(), view.depth->data.size(), w, h));
    }
    if (!(view.depth->depth_scale > 0)) {
      return absl::InvalidArgumentError("camera view: depth_scale is not positive");
    }
    return absl::OkStatus();
  }
  if (view.cloud != nullptr) {
    if (!view.cloud->organised() || view.cloud->width != w || view.cloud->height != h ||
        view.cloud->points.size() != static_cast<size_t>(w) * h) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "camera view: cloud is %dx%d (%d points), needs an organised %dx%d cloud",
          view.cloud->width, view.cloud->height, view.cloud->points.size(), w, h));
    }
    return absl::OkStatus();
  }
  return absl::InvalidArgumentError("camera view: neither a depth image nor a cloud");
}

absl::StatusOr<CameraView> MakeCameraView(const Frame& frame, const CameraIntrinsics& camera) {
  if (!frame.T_map_camera.has_value()) {
    return absl::FailedPreconditionError(
        absl::StrFormat("camera view of %s: the frame has no pose", frame.source));
  }
  CameraView view;
  view.timestamp = frame.timestamp;
  view.T_map_camera = *frame.T_map_camera;
  if (frame.depth.has_value()) {
    view.depth = &*frame.depth;
    view.intrinsics = frame.depth->intrinsics;
  } else if (frame.cloud.has_value()) {
    view.cloud = &*frame.cloud;
    view.intrinsics = camera;
  }
  absl::Status s = ValidateCameraView(view);
  if (!s.ok()) return absl::InvalidArgumentError(absl::StrCat(frame.source, ": ", s.message()));
  return view;
}

const char* VisibilityName(Visibility v) {
  switch (v) {
    case Visibility::kObserved: return "observed";
    case Visibility::kOutsideView: return "outside the view";
    case Visibility::kOutOfRange: return "out of range";
    case Visibility::kOccluded: return "occluded";
    case Visibility::kNoData: return "no data";
  }
  return "?";
}

Visibility ObservePoint(const CameraView& view, const Eigen::Vector3d& p_map,
                        const v1::FusionOptions& options) {
  const Eigen::Vector3d p = view.T_map_camera.inverse() * p_map;
  if (!(p.z() > 0)) return Visibility::kOutsideView;
  const CameraIntrinsics& k = view.intrinsics;
  const double u = k.fx * p.x() / p.z() + k.cx;
  const double v = k.fy * p.y() / p.z() + k.cy;
  const int r = std::max(0, options.view_window_px());
  // Pixel (i, j) covers [i - 0.5, i + 0.5) around its centre, as DepthToCloud.
  const long long ui = std::llround(u), vi = std::llround(v);
  if (!std::isfinite(u) || !std::isfinite(v) || ui < r || vi < r || ui >= k.width - r ||
      vi >= k.height - r) {
    return Visibility::kOutsideView;
  }
  if (p.z() < options.view_min_range_m() || p.z() > options.view_max_range_m()) {
    return Visibility::kOutOfRange;
  }
  std::vector<double> depths;
  depths.reserve(static_cast<size_t>((2 * r + 1) * (2 * r + 1)));
  int total = 0;
  for (long long y = vi - r; y <= vi + r; ++y) {
    for (long long x = ui - r; x <= ui + r; ++x) {
      ++total;
      double z = 0.0;
      if (view.depth != nullptr) {
        z = view.depth->MetresAt(static_cast<int>(x), static_cast<int>(y));
      } else {
        const Eigen::Vector3f& q = view.cloud->points[static_cast<size_t>(y) * k.width + x];
        z = IsFinite(q) ? q.z() : 0.0;
      }
      if (z > 0 && std::isfinite(z)) depths.push_back(z);
    }
  }
  if (depths.empty() || 2 * depths.size() < static_cast<size_t>(total)) {
    return Visibility::kNoData;
  }
  const size_t mid = depths.size() / 2;
  std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(mid),
                   depths.end());
  const double median = depths[mid];
  if (median < p.z() - options.occlusion_tolerance_m()) return Visibility::kOccluded;
  return Visibility::kObserved;
}

}  // namespace floorwatch
