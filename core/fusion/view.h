// What a camera saw in one frame, for the alert lifecycle's clearing rule:
// "is this map point observed, unoccluded, in this view?".
//
//   CameraView view = MakeCameraView(frame, seq.info().camera).value();
//   if (ObservePoint(view, person.location, options) == Visibility::kObserved) ...
//
// A map point P is observed by a view when, with p = T_map_camera^-1 * P in
// the camera optical frame (x right, y down, z forward, metres):
//   * it is in range: view_min_range_m <= p.z <= view_max_range_m;
//   * it projects inside the image (pinhole intrinsics, pixels), at least
//     view_window_px from the border;
//   * the sensor saw that far: in the (2 view_window_px + 1)^2 window around
//     the projected pixel, at least half the pixels have a return, and the
//     median of their depths (optical-axis z, metres) is >= p.z -
//     occlusion_tolerance_m. A nearer median means something in front hides
//     P (occluded); too few returns means the view says nothing (no data).
// The depth is taken from the view's depth image, or from the z of its
// organised cloud (optical frame, same pixel layout as the intrinsics).
#ifndef FLOORWATCH_CORE_FUSION_VIEW_H_
#define FLOORWATCH_CORE_FUSION_VIEW_H_

#include <string>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/geometry/types.h"
#include "floorwatch/v1/options.pb.h"

namespace floorwatch {

// One frame's view. Non-owning: `depth` / `cloud` must outlive every call
// that is given the view (SiteFusion::AddFrame does not keep it).
struct CameraView {
  double timestamp = 0.0;                  // sensor clock, seconds
  Pose T_map_camera = Pose::Identity();    // p_map = T_map_camera * p_camera
  CameraIntrinsics intrinsics;             // of the depth image / organised cloud
  const DepthImage* depth = nullptr;       // either a depth image
  const PointCloud* cloud = nullptr;       // or an organised cloud, optical frame
};

// INVALID_ARGUMENT when the view has neither depth nor cloud, invalid
// intrinsics, a depth/cloud whose size differs from the intrinsics, an
// unorganised cloud, a non-finite pose or timestamp.
absl::Status ValidateCameraView(const CameraView& view);

// A view of a frame: FAILED_PRECONDITION when the frame has no pose;
// INVALID_ARGUMENT as ValidateCameraView. For a cloud frame, `camera` gives
// the intrinsics (a depth frame uses its own). The view points into `frame`.
absl::StatusOr<CameraView> MakeCameraView(const Frame& frame, const CameraIntrinsics& camera);

enum class Visibility {
  kObserved,     // in the field of view, in range, and not hidden
  kOutsideView,  // behind the camera or projects outside the image
  kOutOfRange,   // nearer than view_min_range_m or farther than view_max_range_m
  kOccluded,     // something nearer hides it
  kNoData,       // too few returns around it to tell
};
const char* VisibilityName(Visibility v);

// Whether map point `p_map` (metres) is observed by `view` (see above). The
// view must be valid (ValidateCameraView); uses the view_* and
// occlusion_tolerance_m fields of `options`.
Visibility ObservePoint(const CameraView& view, const Eigen::Vector3d& p_map,
                        const v1::FusionOptions& options);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_FUSION_VIEW_H_
