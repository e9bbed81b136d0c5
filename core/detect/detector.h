// The single-view detectors of §III-A and their factories.
//
//   v1::DetectorOptions options;                          // the paper's values
//   FW_ASSIGN_OR_RETURN(ModelSet models, LoadModelSet("models/default"));
//   std::unique_ptr<DetectorInterface> det = CreateSupervoxelDetector(options, models);
//   FW_ASSIGN_OR_RETURN(DetectionResult r, det->Detect(frame));
//
// Three detectors:
//  * CreateSupervoxelDetector: the paper's pipeline, fast build —
//    Preprocess (core/preprocess) -> Supervoxelize (core/segmentation) ->
//    PatchFeatures -> patch SVM -> NeighbourFilter -> EuclideanClusters ->
//    DescribeCluster -> cluster SVM.
//  * CreateReferenceDetector: the same detector from stock PCL filters in the
//    paper's order (PreprocessReference: PassThrough crop, SACSegmentation x2,
//    ExtractIndices, StatisticalOutlierRemoval on the full-resolution cloud;
//    then the same SupervoxelClustering and classifiers). For the bench.
//  * CreateBaselineDetector: the paper's baseline — the same pre-processing,
//    Euclidean clusters at 0.10 m (on 3 cm voxel centroids), each accepted by
//    rules on its OBB and position (BaselineOptions): at least
//    min_cluster_points points, OBB width (longer horizontal side) in
//    [min_length_m, max_length_m], depth (shorter horizontal side) in
//    [min_width_m, max_width_m], top height in [min_top_height_m,
//    max_top_height_m], bottom height <= max_bottom_height_m. Its score is
//    the smallest slack of these rules in metres (> 0 = every rule holds),
//    so it can be thresholded like an SVM score.
//
// Models: the supervoxel and reference detectors work with whatever the
// ModelSet holds — no patch SVM: patches (with features and ground-truth
// labels when requested) but no classification; patch SVM only: patches
// classified and clusters returned with their features, unclassified; both:
// full detection. Each missing stage is reported in `diagnostics`. The
// thresholds are ClassifierOptions' unless the ModelSet's metadata sets them.
//
// Frames: detections, clusters and patch centroids are in the map frame when
// the frame has a pose, in the camera optical frame otherwise
// (DetectionResult::in_map_frame). Detect() never throws; bad frame data is
// INVALID_ARGUMENT, empty / NaN / floorless frames are OK with a diagnostic.
// Detectors are not thread-safe; make one per thread (models are shared).
#ifndef FLOORWATCH_CORE_DETECT_DETECTOR_H_
#define FLOORWATCH_CORE_DETECT_DETECTOR_H_

#include <memory>

#include "core/classify/model_set.h"
#include "core/detect/detection.h"
#include "floorwatch/v1/options.pb.h"

namespace floorwatch {

std::unique_ptr<DetectorInterface> CreateSupervoxelDetector(const v1::DetectorOptions& options,
                                                            const ModelSet& models);
std::unique_ptr<DetectorInterface> CreateReferenceDetector(const v1::DetectorOptions& options,
                                                           const ModelSet& models);
std::unique_ptr<DetectorInterface> CreateBaselineDetector(const v1::DetectorOptions& options);

// INVALID_ARGUMENT naming the first option out of its range (a size or
// count that is not positive, a minimum above its maximum, a window or a
// resolution that would exhaust memory or PCL's octree). Every detector's
// Detect checks its options with it first, so a bad --config or server
// config fails with this error and never reaches PCL.
absl::Status ValidateDetectorOptions(const v1::DetectorOptions& options);

// The options the supervoxel and reference detectors run with: the models'
// own (ModelSet::detector_options, the options they were trained with) with
// every field the caller set explicitly applied over them, and the models'
// top-level patch and cluster thresholds (metadata.yaml) where neither sets
// one. The baseline
// does not use models and runs with the caller's options as given.
v1::DetectorOptions EffectiveDetectorOptions(const v1::DetectorOptions& options,
                                             const ModelSet& models);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_DETECT_DETECTOR_H_
