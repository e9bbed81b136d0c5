// §III-A pre-processing: region of interest between the floor and 0.66 m,
// two RANSAC floor planes (nearer / farther than 3 m) whose points are
// removed, and a statistical outlier removal (k = 50, std 0.3).
//
//   PointCloud cloud = FrameCloud(frame);                 // optical frame
//   FW_ASSIGN_OR_RETURN(Roi roi, Preprocess(cloud, frame.T_map_camera, opts));
//   for (size_t i = 0; i < roi.points.size(); ++i) { roi.points[i]; roi.height[i]; }
//
// Frames: every output point is in the *work frame*: the map frame when a
// pose is given (z up, floor z = 0 up to the pose's error); otherwise a frame
// built from the floor found with the level-sensor prior (origin below the
// camera on that floor, z up, x along the camera's horizontal optical axis).
// `T_work_camera` maps optical-frame points into it, and `T_out_work` maps
// work-frame points into the output frame of the detector (identity with a
// pose: the map frame; the inverse of T_work_camera without one: the camera
// optical frame).
//
// Heights: `height[i]` is the signed distance, metres, of point i to the
// fitted floor plane of its range band (near / far), or to the prior floor
// where a plane could not be fitted.
//
// Failure modes: INVALID_ARGUMENT for malformed input (labels of the wrong
// size, a non-finite pose). Frames with nothing usable (empty, all NaN, no
// floor found without a pose, floor out of view) are OK: the Roi is empty or
// partial and `diagnostics` says why.
//
// Speed: the stock StatisticalOutlierRemoval on the full-resolution ROI
// (a k-d tree and 50-NN queries per point) costs ~200 ms per Kinect frame.
// Here, on organised clouds, the 50 nearest neighbours of a point are looked
// for among the ROI points of its (2r+1)^2 pixel window (r = 5 by default:
// 120 candidates), which is where a depth image's nearest 3-D neighbours are;
// the rest of the test (mean distance > global mean + 0.3 std => outlier) is
// the stock one. Unorganised clouds: the stock test on the centroids of
// outlier_voxel_m (2 cm) voxels, each voxel's verdict applied to its points.
#ifndef FLOORWATCH_CORE_PREPROCESS_PREPROCESS_H_
#define FLOORWATCH_CORE_PREPROCESS_PREPROCESS_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "absl/status/statusor.h"
#include "core/geometry/types.h"
#include "floorwatch/v1/options.pb.h"

namespace floorwatch {

// A fitted floor plane and how it was obtained.
struct FloorFit {
  Plane plane;            // work frame, normal up
  bool fitted = false;    // false: the prior floor (z = 0 of the work frame)
  int inliers = 0;        // RANSAC inliers among the sampled candidates
};

// The region of interest of one frame.
struct Roi {
  std::vector<Eigen::Vector3f> points;  // work frame, metres
  std::vector<float> height;            // metres above its floor plane
  std::vector<uint32_t> labels;         // person id per point, when the input had labels
  std::vector<int> pixel;               // index into the input cloud, per point
  FloorFit near_floor;                  // range < floor_split_m
  FloorFit far_floor;                   // range >= floor_split_m
  Eigen::Isometry3d T_work_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_out_work = Eigen::Isometry3d::Identity();
  bool has_pose = false;
  bool floor_found = false;             // a floor (pose or fitted) is known
  size_t input_points = 0;              // finite input points
  size_t cropped_points = 0;            // after the crop, before floor removal
  size_t floor_points = 0;              // removed as floor
  size_t outlier_points = 0;            // removed by the outlier filter
  std::vector<std::string> diagnostics;
  bool has_labels() const { return !labels.empty(); }
};

// Which outlier filter Preprocess runs.
enum class OutlierFilter {
  kFast,   // image-window neighbours (organised clouds), the default
  kStock,  // pcl::StatisticalOutlierRemoval on the full-resolution ROI
  kNone,
};

// The detector's pre-processing. `cloud` in the optical frame, organised or
// not; `T_map_camera` when known.
absl::StatusOr<Roi> Preprocess(const PointCloud& cloud, const std::optional<Pose>& T_map_camera,
                               const v1::PreprocessOptions& options,
                               OutlierFilter filter = OutlierFilter::kFast);

// The stock-PCL reference of the same stage, in the paper's order: crop
// (pcl::PassThrough on the height in the work frame), pcl::SACSegmentation on
// the near and on the far floor candidates, pcl::ExtractIndices to remove
// their inliers, pcl::StatisticalOutlierRemoval (k = 50, std 0.3) on the
// full-resolution result. Same output conventions as Preprocess.
absl::StatusOr<Roi> PreprocessReference(const PointCloud& cloud,
                                        const std::optional<Pose>& T_map_camera,
                                        const v1::PreprocessOptions& options);

// Finds the floor in an optical-frame cloud from the level-sensor prior: the
// largest plane whose normal is within prior_max_tilt_deg of the camera's up
// (-y) and which lies prior_min_height_m..prior_max_height_m below the
// camera, with few points below it. Returns T_work_camera (floor z = 0, z
// up) or NOT_FOUND when no such plane has floor_min_inliers points.
absl::StatusOr<Eigen::Isometry3d> FindFloorFromPrior(const PointCloud& cloud,
                                                     const v1::PreprocessOptions& options);

// Fits a plane to `points` with RANSAC (threshold metres, iterations, fixed
// seed) constrained to normals within max_tilt_deg of `up` and, when
// `anchor` is given, to pass within max_anchor_distance metres of it; then
// refines it by least squares on its inliers. NOT_FOUND when fewer than
// min_inliers.
absl::StatusOr<FloorFit> FitFloorPlane(const std::vector<Eigen::Vector3f>& points,
                                       const Eigen::Vector3d& up, double threshold,
                                       int iterations, double max_tilt_deg, int min_inliers,
                                       uint32_t seed, const Eigen::Vector3d* anchor = nullptr,
                                       double max_anchor_distance = 0.0);

// The fast statistical outlier test on an organised layout: `index_image`
// (width*height, -1 = no point) holds indices into `points`. Returns a keep
// flag per point. Exposed for tests.
//
// `pixel_pitch` (optional, metres per pixel at each point: its optical depth
// / the focal length) stands in for the neighbours the window cannot see:
// when fewer than k candidates are found, the missing ones count at
// (radius_px + 1) * pitch, the nearest they can be outside the window. A
// small clump of stray points (flying pixels, speckle) then has the large
// mean distance the stock 3-D k-NN test gives it, instead of the small mean
// of its few close companions.
//
// `normalise` (optional, one positive divisor per point, e.g. its depth)
// divides each point's mean distance before the test
// (PreprocessOptions::outlier_range_normalised): points sparse for their
// range are outliers, rather than all far points.
//
// `k_slack` (PreprocessOptions::outlier_window_k_slack): each sum of the k
// nearest is SumOfKSmallestWithin's with that slack; 0 = exact.
std::vector<bool> WindowOutlierFilter(const std::vector<Eigen::Vector3f>& points,
                                      const std::vector<int>& index_image, int width, int height,
                                      int k, double stddev_mul, int radius_px,
                                      int step_px = 1,
                                      const std::vector<float>* pixel_pitch = nullptr,
                                      const std::vector<float>* normalise = nullptr,
                                      int k_slack = 0);

// The depth smoothing of PreprocessOptions::depth_smoothing_radius_px: for
// each index in `pixels` (into an organised optical-frame cloud), the
// bilateral average of the optical depth z over the valid pixels of its
// (2r+1)x(2r+1) window: spatial Gaussian of r/2 px, range Gaussian of
// sigma_at_1m_m * max(1, z^2) m, cut at 3 sigma. NaN for an invalid pixel
// or an unorganised cloud. Exposed for tests.
std::vector<float> SmoothedDepths(const PointCloud& cloud, const std::vector<int>& pixels,
                                  int radius_px, double sigma_at_1m_m);

// The focal length, pixels, of an organised optical-frame cloud, from the
// horizontal spread of its points (u = fx * x / z + cx) over sampled pairs of
// valid pixels in the same row; 0 when it cannot be told.
double EstimateFocalLength(const PointCloud& cloud);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_PREPROCESS_PREPROCESS_H_
