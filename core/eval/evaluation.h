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
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/classify/model_set.h"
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
};

struct EvaluationReport {
  std::string models;
  std::vector<DatasetReport> datasets;
  bool has_patch_labels = false;
  CvMetrics patch, cluster;  // Table II over every dataset
  std::vector<StageStats> runtime;  // single-view stages over every frame
  double fps = 0;                   // 1000 / mean total ms, one thread per frame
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

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_EVAL_EVALUATION_H_
