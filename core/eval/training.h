// Training of the two SVMs of the single-view detector (§IV of the paper):
// samples from labelled frames, class balancing by subsampling negatives,
// 10-fold cross-validation over a log2 grid of C and gamma, final models.
//
//   TrainingOptions opts;
//   opts.datasets = {"out/train/part1", "out/train/lab-a"};
//   FW_ASSIGN_OR_RETURN(TrainingReport report, TrainModels(opts, &models, &progress));
//   FW_RETURN_IF_ERROR(SaveModelSet(models, "models/mine"));
//
// Labels:
//  * a patch is positive when at least `patch_positive_fraction` (0.5, "most
//    of its points") of its points carry a person label, negative when at
//    most `patch_negative_fraction` (0.1) do; patches in between are
//    ambiguous (a body's edge against the floor or furniture) and are not
//    used;
//  * a cluster (of positive patches, found with the trained patch SVM) is
//    positive when it is matched one-to-one to a visible person within
//    1.0 m, negative otherwise (a second cluster on the same body counts as
//    a false detection in evaluation, so it is a negative here too); a
//    cluster whose footprint (grown by 0.3 m) holds two or more people is
//    not used (merged bodies are neither class); and a matched cluster is a
//    positive only when at least half of its patches are person patches
//    (patch rule above), a negative when fewer than 20 % are, and not used
//    in between (a body merged with the furniture it lies against);
// Balancing: negatives are subsampled to `negatives_per_positive` times the
// positives (the paper balances "the number of positive and negative
// samples"); both classes are capped so that training stays tractable.
#ifndef FLOORWATCH_CORE_EVAL_TRAINING_H_
#define FLOORWATCH_CORE_EVAL_TRAINING_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/classify/model_set.h"
#include "core/classify/svm.h"
#include "core/detect/detection.h"
#include "core/eval/frame_runner.h"
#include "core/eval/matching.h"
#include "floorwatch/v1/options.pb.h"

namespace floorwatch {


struct SampleSet {
  std::vector<std::vector<float>> x;
  std::vector<int> y;          // +1 / -1
  std::vector<int64_t> group;  // cross-validation group per sample (see TrainingOptions)
  size_t positives() const;
  size_t negatives() const { return y.size() - positives(); }
  void Add(std::vector<float> features, int label, int64_t group_id = 0) {
    x.push_back(std::move(features));
    y.push_back(label);
    group.push_back(group_id);
  }
  void Append(const SampleSet& other);
};

// Keeps every positive (at most max_positives, subsampled) and at most
// negatives_per_positive * positives negatives; deterministic for `seed`.
// Hard-negative mining (TrainingOptions::hard_negative_share): the balanced
// set `Balance(samples, negatives_per_positive, max_positives, seed)` with up
// to `share` of its negatives replaced by the negatives of `samples` that
// `model` scores highest, among those with a positive decision value.
// Deterministic; `mined` receives how many were put in.
SampleSet BalanceWithHardNegatives(const SampleSet& samples, double negatives_per_positive,
                                   size_t max_positives, uint64_t seed, const SvmClassifier& model,
                                   double share, size_t* mined = nullptr);

SampleSet Balance(const SampleSet& samples, double negatives_per_positive, size_t max_positives,
                  uint64_t seed);

// The log2 grid of C and gamma, libsvm grid.py style.
struct GridSearchOptions {
  double log2c_min = -5, log2c_max = 13, log2c_step = 2;
  double log2g_min = -15, log2g_max = 3, log2g_step = 2;
  int folds = 10;
  uint64_t seed = 1;
  int threads = 2;
  // Cross-validation runs on at most this many samples (stratified
  // subsample); the final model is trained on the whole balanced set.
  size_t max_cv_samples = 3000;
  // Folds made of whole sample groups (CrossValidateGrouped) when the
  // samples carry at least `folds` distinct groups; sample-wise otherwise.
  bool grouped = true;
  // Model selection: among the grid points whose cross-validated F0.5 is
  // within this of the best, the simplest one (smallest C, then smallest
  // gamma) is chosen -- the one-standard-error rule of thumb, which prefers
  // the smoother model when the data cannot tell them apart.
  double select_tolerance = 0.01;
  // FeatureScaling's modes for every model the search trains (empty =
  // plain min/max).
  std::vector<ScaleMode> scale_modes;
};

// A log2 grid's ranges alone (GridSearchOptions has the rest).
struct GridRange {
  double log2c_min = -5, log2c_max = 13, log2c_step = 2;
  double log2g_min = -15, log2g_max = 3, log2g_step = 2;
};

struct GridPoint {
  double C = 0;
  double gamma = 0;
  CvMetrics cv;
};

struct GridSearchResult {
  std::vector<GridPoint> grid;  // every point, C-major order
  GridPoint best;               // see GridSearchOptions::select_tolerance
  GridPoint top;                // the highest F0.5 (then accuracy)
  size_t cv_samples = 0;
  size_t cv_groups = 0;         // distinct groups among the CV samples
  bool grouped = false;         // folds were made of whole groups
};

// INVALID_ARGUMENT when the samples cannot be cross-validated (one class,
// fewer samples of a class than folds) or the grid is empty.
absl::StatusOr<GridSearchResult> GridSearch(const SampleSet& samples,
                                            const GridSearchOptions& options,
                                            const ProgressFn& progress = nullptr,
                                            const std::string& stage = "grid search");

struct TrainingOptions {
  std::vector<std::string> datasets;  // dataset or sequence folders
  // Written to metadata.yaml as the models' cluster decision threshold
  // (ModelSet::cluster_threshold) when set; chosen outside training, on
  // validation data (scripts/train-default-models.sh).
  std::optional<double> cluster_threshold;
  int frame_stride = 1;               // use every k-th frame of each sequence
  size_t max_frames_per_sequence = 0;  // 0 = all
  double patch_positive_fraction = 0.5;
  double patch_negative_fraction = 0.1;
  double negatives_per_positive = 1.0;
  // The cluster SVM's own ratio (unset: negatives_per_positive). More patch
  // negatives show the patch SVM more kinds of surface; the cluster SVM's
  // balance moves its sign, the detector's decision rule.
  std::optional<double> cluster_negatives_per_positive;
  // Hard-negative mining for the patch SVM (bootstrapping, as in Dalal and
  // Triggs' HOG detector): a first SVM (the paper's C and gamma) trained on
  // the balanced set scores every negative patch; up to this share of the
  // balanced set's negatives are then the highest-scoring negatives that it
  // calls positive, the rest stay random. The balance is unchanged; the
  // grid search and the final SVM use the mined set. Random negatives are
  // mostly walls and furniture planes, which teach little; the hard ones are
  // bags, blankets, cushions and sitting people's legs. 0 = random only.
  double hard_negative_share = 0.0;
  size_t max_patch_positives = 6000;
  // Beyond the paper, opt-in: bagging of the patch SVM. This many balanced
  // sets are drawn from the patch samples (the first with `seed`, as
  // without bagging), each gets an SVM with the C and gamma the grid chose
  // and one common scaling, and the patch SVM is their average, saved as
  // one libsvm model (SvmClassifier::Average). Two trainings of one recipe
  // differ as much as the changes measured between them (docs/results.md),
  // and a bag of K draws varies less; each member adds its support vectors
  // to every frame's patch classification. The cross-fit patch SVMs that
  // make the cluster samples are bagged the same way. 1 = one SVM.
  int patch_bags = 1;
  size_t max_cluster_positives = 3000;
  // The cluster SVM's grid-point choice: the simplest within this F0.5 of
  // the best; unset = grid.select_tolerance, as the patch SVM.
  std::optional<double> cluster_select_tolerance;
  bool search = true;          // cross-validate the grid; false: the paper's C and gamma
  // Cross-validation groups: frames frame/cv_group_frames of one sequence
  // form a group (150 frames = 10 s of a 15 Hz patrol), so folds hold out
  // whole stretches of patrol rather than single patches of shared frames.
  int cv_group_frames = 150;
  // The cluster SVM is trained on clusters made with patch SVMs that did not
  // see the frame (cross-fitting over this many folds of groups): the final
  // patch SVM is near-perfect on its own training frames, so clusters made
  // with it would teach the cluster SVM a patch decision-value histogram it
  // never sees on new data. 1 = no cross-fitting.
  int crossfit_folds = 3;
  // Cluster samples are collected once per offset, each time with
  // ClassifierOptions::patch_decision_offset set to it (0 = as in use). A
  // positive offset imitates a patch SVM that fires too often, as it does on
  // data unlike its training data; the cluster SVM then learns that a big
  // block of furniture with many weak positive patches is not a person,
  // rather than relying on the patch SVM's calibration.
  std::vector<double> cluster_decision_offsets = {0.0};
  // Beyond the paper, opt-in: the cluster samples of a patrol sequence come
  // from every k-th of its frames only (the patch samples from all). A
  // static sequence is a new scene and view in every frame; a patrol at
  // 15 Hz shows one scene's bodies and clutter again and again in nearly
  // the same view, so without this the cluster SVM's samples are most of
  // them repeats of a few scenes' clusters and it learns those scenes'
  // clutter. 1 = every frame (the paper's clusters of Part 2 frames; the
  // paper used about 15 % of them).
  int cluster_patrol_stride = 1;
  // Beyond the paper, opt-in: the cluster SVM is also trained on the parts
  // the rejected-cluster split (ClassifierOptions::
  // rejected_split_tolerance_m) makes at this tolerance, metres, so that it
  // has seen a body cut from the clutter beside it, and the clutter
  // without the body (DetectRequest::part_clusters_tolerance_m). A part is
  // labelled like any cluster: positive within 1 m of a person with at
  // least half its patches on people, negative with under 20 %. 0 = off.
  double cluster_part_samples_tolerance_m = 0.0;
  // Beyond the paper, opt-in: the cluster SVM scales its five patch counts
  // (positive patches and the four decision bins; kClusterLog1pFeatures) as
  // log(1 + n) before min/max, so that 5 and 15 patches are as far apart
  // as 50 and 150 (FeatureScaling). Recorded in cluster.scale, so the
  // detector applies it by itself.
  bool cluster_log_counts = false;
  // Beyond the paper, opt-in: every feature of the patch SVM / of the
  // cluster SVM scaled by its training quantiles (ScaleMode::kQuantile)
  // instead of its min/max; for the cluster SVM this overrides
  // cluster_log_counts. Recorded in the .scale files.
  bool patch_quantile_scaling = false;
  bool cluster_quantile_scaling = false;
  GridSearchOptions grid;
  // The cluster SVM's own C and gamma ranges (unset: grid's, as the patch
  // SVM's). Two trainings of one recipe differ on held-out data mostly by
  // the cluster SVM's pick, which cross-validation on the training data
  // makes within its noise (docs/results.md); this narrows the pick.
  std::optional<GridRange> cluster_grid;
  v1::DetectorOptions detector;
  VisibilityOptions visibility;
  int threads = 2;             // frames processed in parallel
  uint64_t seed = 1;
  std::string command_line;    // recorded in the metadata
};

struct SvmTrainingSummary {
  size_t samples = 0;      // before balancing
  size_t positives = 0;
  size_t used = 0;         // after balancing
  size_t used_positives = 0;
  size_t hard_negatives = 0;  // mined negatives among the used ones
  GridSearchResult search;  // empty grid when !search
  double C = 0, gamma = 0;
  int bags = 1;               // members averaged into the final model
  size_t support_vectors = 0;  // of the final model
  CvMetrics training_fit;  // the final model on its (first bag's) training set
};

struct TrainingReport {
  std::vector<std::string> sequences;
  size_t frames = 0;
  SvmTrainingSummary patch;
  SvmTrainingSummary cluster;
  int crossfit_folds = 1;  // patch SVMs used to make the cluster samples
  double seconds = 0;
};

// Trains both SVMs and fills `models` (with metadata.yaml describing the
// data, grid, chosen parameters, feature version and revision).
absl::StatusOr<TrainingReport> TrainModels(const TrainingOptions& options, ModelSet* models,
                                           const ProgressFn& progress = nullptr);

// The samples of one detection result: patch samples by the label rules
// above, cluster samples by matching cluster centroids to the visible people
// (`people_xy`, map frame). Exposed for tests and evaluation.
void CollectPatchSamples(const DetectionResult& result, double positive_fraction,
                         double negative_fraction, SampleSet* out);
void CollectClusterSamples(const DetectionResult& result,
                           const std::vector<Eigen::Vector2d>& people_xy, SampleSet* out);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_EVAL_TRAINING_H_
