// Evaluation of every method as §IV of the paper does it, on labelled
// datasets: Table II (the two classifiers), Tables III/IV (baseline,
// single-view, single-view + map verification, counted per frame), Table V
// (multi-view per patrol after the whole patrol), the runtime table and a
// precision-recall sweep of the cluster-SVM threshold.
//
//   EvaluationOptions opts;
//   opts.datasets = {"out/test/lab-b"};
//   FW_ASSIGN_OR_RETURN(ModelSet models, LoadModelSet("models/default"));
//   FW_ASSIGN_OR_RETURN(EvaluationReport r, Evaluate(opts, models, StderrProgress()));
//   std::cout << ReportTables(r);
//   WriteStringToFile("eval.json", ReportJson(r));
#ifndef FLOORWATCH_CORE_EVAL_EVALUATION_H_
#define FLOORWATCH_CORE_EVAL_EVALUATION_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/classify/model_set.h"
#include "core/detect/detection.h"
#include "core/eval/frame_runner.h"
#include "core/eval/matching.h"
#include "core/fusion/fusion.h"
#include "floorwatch/v1/options.pb.h"

namespace floorwatch {

struct EvaluationOptions {
  std::vector<std::string> datasets;
  std::string models_name;  // for the report
  int frame_stride = 1;
  size_t max_frames_per_sequence = 0;  // 0 = all
  int threads = 2;
  v1::DetectorOptions detector;
  v1::MapVerificationOptions map;
  v1::FusionOptions fusion;
  VisibilityOptions visibility;
  double match_distance_m = 1.0;
  double patch_positive_fraction = 0.5;  // as in training
  double patch_negative_fraction = 0.1;
  // Score the stock-PCL reference build (CreateReferenceDetector) in the
  // single-view rows instead of the fast pipeline: the same models, for
  // checking that the fast pre-processing keeps the accuracy.
  bool reference_detector = false;
  // Keep a record of every frame (EvaluationReport::frames) for
  // FrameRecordsJsonl: each visible person and where the single-view
  // detector lost them, and each false detection.
  bool keep_frame_records = false;
};

// Where the single-view detector lost a visible person, in the order of its
// stages (TracePerson). The person's patches are those whose points are
// mostly theirs (the training's patch_positive_fraction).
enum class SingleViewStage {
  kFound,            // a detection matched the person
  kNoPatches,        // no patch is mostly the person: the crop, floor or outlier removal took them
  kPatchSvm,         // patches, none positive
  kNeighbourFilter,  // positive patches, none with enough positive neighbours
  kClustering,       // kept patches, but in no cluster of min_cluster_patches
  kClusterSvm,       // in clusters the cluster SVM rejected
  kMatching,         // in a positive cluster, but no detection matched within 1 m (placed too far,
                     // suppressed as the same body, or matched to someone else)
};
constexpr int kSingleViewStages = 7;
const char* SingleViewStageName(SingleViewStage stage);

struct PersonTrace {
  SingleViewStage stage = SingleViewStage::kNoPatches;
  int patches = 0;   // patches mostly of the person
  int positive = 0;  // of them, positive
  int kept = 0;      // of them, kept by the neighbour filter
  std::optional<double> best_cluster_score;  // the highest cluster decision over their patches
  // That cluster's patches, and the share of them that are mostly this person.
  int cluster_patches = 0;
  double cluster_own_share = 0;
};

// Traces person `id` through one frame's result (kept patches with labels,
// DetectRequest::keep_patches); `matched` = a detection was matched to them.
PersonTrace TracePerson(const DetectionResult& result, int id, bool matched,
                        double patch_positive_fraction = 0.5);

// One frame of floorwatch eval --frames-log.
struct PersonRecord {
  int id = 0;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();  // people.txt, map frame
  int pixels = 0;                                // valid in-range labelled pixels
  double distance_m = 0;                         // on the floor, from the camera
  ImageBox image_box;                            // where the pixels lie, the image edges they touch
  PersonTrace single_view;
  bool baseline_found = false;
  bool map_found = false;         // single view + map verification found them
  std::string map_reason;         // why map verification rejected their detection
};
struct FalseDetectionRecord {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double score = 0;
  int num_patches = 0;
  double person_share = 0;        // share of the cluster's patches that are mostly a person
  double nearest_person_m = -1;   // to any person of people.txt, -1 when none
  bool map_ok = true;
  std::string map_reason;
};
struct FrameRecord {
  std::string dataset, sequence, source;
  size_t frame = 0;
  double timestamp = 0;
  std::vector<PersonRecord> people;
  std::vector<FalseDetectionRecord> false_detections;  // single view, before map verification
};

struct PrPoint {
  double threshold = 0;
  double precision = 0;
  double recall = 0;
};

struct MultiViewRow {
  std::string sequence;
  MultiViewScore score;
};

struct StageStats {
  std::string stage;
  double median_ms = 0;
  double mean_ms = 0;
  double p99_ms = 0;
};

struct DatasetReport {
  std::string name;
  size_t frames = 0;
  size_t frames_with_people = 0;
  DetectionMetrics baseline, single_view, single_view_map;
  std::vector<MultiViewRow> multi_view;
  std::vector<PrPoint> pr_single_view, pr_baseline;
  // Single-view recall by how much of the person is in view (valid
  // in-range labelled pixels): visible people and those found, per bucket
  // [200, 1000), [1000, 3000), [3000, 10000), [10000, inf).
  static constexpr int kPixelBuckets = 4;
  int bucket_people[kPixelBuckets] = {0, 0, 0, 0};
  int bucket_found[kPixelBuckets] = {0, 0, 0, 0};
  // Visible person-frames by the single-view stage that lost them
  // (SingleViewStage order; [0] = found), and those found in single view
  // that map verification then rejected.
  int stage_people[kSingleViewStages] = {0, 0, 0, 0, 0, 0, 0};
  int map_rejected_people = 0;
};

struct EvaluationReport {
  std::string models;
  std::vector<DatasetReport> datasets;
  bool has_patch_labels = false;
  CvMetrics patch, cluster;  // Table II over every dataset
  std::vector<StageStats> runtime;  // single-view stages over every frame
  double fps = 0;                   // 1000 / mean total ms, one thread per frame
  std::vector<FrameRecord> frames;  // EvaluationOptions::keep_frame_records, in frame order
};

// FAILED_PRECONDITION when the models lack either SVM.
// Table V's set of people validated during a patrol, from the fusion's
// events in order (Algorithm 1's set only grows): CONFIRMED and UPDATED put a
// person at its location; CLEARED by looking keeps it (at its last
// location); CLEARED by a merge drops it (it was the older alert's body).
void RecordValidated(const std::vector<AlertEvent>& events,
                     std::map<uint64_t, Eigen::Vector2d>* validated);

absl::StatusOr<EvaluationReport> Evaluate(const EvaluationOptions& options, const ModelSet& models,
                                          const ProgressFn& progress = nullptr);

// The tables as text for people, in the paper's layout.
std::string ReportTables(const EvaluationReport& report);
// The JSON of ../shared/docs/reports.md (floorwatch eval --json).
std::string ReportJson(const EvaluationReport& report);
// Markdown with the tables, for docs/results.md.
std::string ReportMarkdown(const EvaluationReport& report);
// The frame records as JSON lines, one frame per line (docs/evaluation.md).
std::string FrameRecordsJsonl(const EvaluationReport& report);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_EVAL_EVALUATION_H_
