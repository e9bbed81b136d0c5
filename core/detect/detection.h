// The output types of the single-view detector (§III-A of the paper) and
// the interface the server, the evaluation and the benchmarks use.
//
//   std::unique_ptr<DetectorInterface> detector = ...;   // see detector.h
//   FW_ASSIGN_OR_RETURN(DetectionResult r, detector->Detect(frame));
//   for (const Detection& d : r.detections) { ... d.centroid ... }
#ifndef FLOORWATCH_CORE_DETECT_DETECTION_H_
#define FLOORWATCH_CORE_DETECT_DETECTION_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/geometry/types.h"

namespace floorwatch {

// An oriented bounding box. `axes` columns are unit vectors; `extents` the
// full side lengths along them, metres.
struct OrientedBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();
};

// One detected fallen person (a positive cluster of positive patches).
struct Detection {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // map frame (camera frame when no pose), m
  OrientedBox obb;                                      // same frame as centroid
  double score = 0.0;       // cluster-SVM decision value; > threshold = person
  bool positive = false;    // the score passed the cluster's threshold (DetectionResult::clusters)
  int num_patches = 0;      // patches inside the cluster's extent
  int num_positive = 0;     // positive patches forming the cluster
  // Map verification (§III-B); true until a map check rejects it.
  bool map_ok = true;
  std::string map_reason;   // why it was rejected ("occupied 100%", "unknown cell", ...)
};

// A supervoxel patch after the patch SVM, for debugging and training.
struct PatchResult {
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  // map frame (camera frame when no pose)
  float decision = 0.0f;   // patch-SVM decision value, positive = person part
  bool positive = false;   // decision >= patch threshold
  bool kept = false;       // positive and survived the neighbour filter
  int cluster = -1;        // index into DetectionResult::clusters, -1 if none
  int num_points = 0;
  uint32_t label = 0;      // majority ground-truth person id (0 = none), when labels known
  float label_fraction = 0.0f;  // share of the patch's points with that label
};

// Per-stage wall times, milliseconds.
struct StageTimings {
  double preprocess_ms = 0;
  double supervoxels_ms = 0;
  double patch_features_ms = 0;
  double patch_svm_ms = 0;
  double clustering_ms = 0;  // neighbour filter + Euclidean clustering
  double cluster_features_ms = 0;
  double cluster_svm_ms = 0;
  double total_ms = 0;
};

struct DetectionResult {
  double timestamp = 0.0;
  bool in_map_frame = false;   // true when the frame had a pose
  std::vector<Detection> detections;       // positive clusters only
  std::vector<Detection> clusters;         // every classified cluster (positive or not)
  std::vector<PatchResult> patches;
  std::vector<std::vector<float>> patch_features;    // when requested, one per patch
  std::vector<std::vector<float>> cluster_features;  // when requested, one per cluster
  // Only with DetectRequest::part_clusters_tolerance_m (training): per
  // cluster, -1 for the detector's own clusters, else the index of the
  // cluster it is a part of; and each cluster's member patches (indices
  // into `patches`). Parts come after the detector's own clusters, and the
  // patches' `cluster` index names their own cluster, not a part.
  std::vector<int> cluster_parent;
  std::vector<std::vector<int>> cluster_members;
  StageTimings timings;
  std::vector<std::string> diagnostics;    // human-readable notes ("no floor in view", ...)
  Plane floor;                             // the floor used, in the output frame
  size_t input_points = 0;
  size_t roi_points = 0;                   // after crop, floor and outlier removal
};

// What Detect() should keep besides detections.
struct DetectRequest {
  bool keep_patches = true;
  bool keep_features = false;
  // Stop after the cluster features: clusters come back with their features
  // (keep_features) and score 0, none is classified and `detections` stays
  // empty. For training the cluster SVM. The same happens when the models
  // have no cluster SVM (with a diagnostic).
  bool skip_cluster_svm = false;
  // For training the cluster SVM on what the rejected-cluster split
  // (ClassifierOptions::rejected_split_tolerance_m) shows it: when > 0 and
  // clusters are not classified, every cluster that single linkage at this
  // tolerance cuts into two or more parts of min_cluster_patches or more
  // (with at least twice that many members) is reported again as its
  // parts, after the detector's own clusters (cluster_parent).
  double part_clusters_tolerance_m = 0.0;
};

// A single-view detector. Implementations are final; create with the
// factories in detector.h (supervoxel detector, baseline, stock reference).
class DetectorInterface {
 public:
  virtual ~DetectorInterface() = default;
  // Processes one frame (depth image or cloud, optical frame, with its pose
  // when known). Bad frame data gives INVALID_ARGUMENT; a frame with nothing
  // to find (empty, all NaN, no floor) is OK with a diagnostic.
  virtual absl::StatusOr<DetectionResult> Detect(const Frame& frame,
                                                 const DetectRequest& request = {}) = 0;
  virtual std::string name() const = 0;
};

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_DETECT_DETECTION_H_
