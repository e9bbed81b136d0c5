// floorwatch train --data DIR... --out MODELS_DIR: the two SVMs of the
// single-view detector from labelled sequences (see core/eval/training.h).
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "client/cli_checks.h"
#include "client/commands.h"
#include "core/classify/model_set.h"
#include "core/common/options_io.h"
#include "core/eval/training.h"

namespace floorwatch::cli {
namespace {

struct TrainArgs {
  std::vector<std::string> data;
  std::string out;
  std::string config;
  int stride = 1;
  size_t max_frames = 0;
  bool no_search = false;
  int folds = 10;
  int threads = 2;
  uint64_t seed = 1;
  size_t cv_samples = 3000;
  double neg_ratio = 1.0;
  std::optional<double> cluster_neg_ratio;  // unset: neg_ratio
  double hard_negatives = 0.0;
  size_t max_patch_positives = 6000;
  size_t max_cluster_positives = 3000;
  int patch_bags = 1;
  std::vector<double> cluster_offsets = {0.0};
  double cluster_part_samples = 0.0;
  bool cluster_log_counts = false;
  bool patch_quantile_scaling = false;
  bool cluster_quantile_scaling = false;
  int crossfit_folds = 3;
  int cluster_patrol_stride = 1;
  int group_frames = 150;
  double select_tolerance = 0.01;
  double cluster_select_tolerance = std::numeric_limits<double>::quiet_NaN();  // NaN = as select_tolerance
  double cluster_threshold = std::numeric_limits<double>::quiet_NaN();  // NaN = not given
  bool ungrouped = false;
  std::string log2c = "-5:13:2";
  std::string log2g = "-15:3:2";
  std::string cluster_log2c;  // empty: --log2c
  std::string cluster_log2g;  // empty: --log2g
};

// "MIN:MAX:STEP" -> the three numbers; false when malformed.
bool ParseRange(const std::string& text, double* lo, double* hi, double* step) {
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> *lo >> c1 >> *hi >> c2 >> *step) || c1 != ':' || c2 != ':') return false;
  std::string rest;
  if (in >> rest) return false;
  return std::isfinite(*lo) && std::isfinite(*hi) && std::isfinite(*step) && *step > 0 && *hi >= *lo;
}

void PrintSummary(const char* name, const SvmTrainingSummary& s) {
  std::cout << absl::StrFormat(
      "%s SVM: %d samples (%d positive), trained on %d (%d positive%s), C=%.4g gamma=%.4g\n", name,
      s.samples, s.positives, s.used, s.used_positives,
      s.hard_negatives > 0 ? absl::StrFormat(", %d mined hard negatives", s.hard_negatives) : "",
      s.C, s.gamma);
  if (!s.search.grid.empty()) {
    const CvMetrics& m = s.search.best.cv;
    std::cout << absl::StrFormat(
        "  %d-point grid, %d-sample %s cross-validation: chosen accuracy %.3f precision %.3f "
        "recall %.3f F0.5 %.3f (top F0.5 %.3f at C=%.4g gamma=%.4g)\n",
        s.search.grid.size(), s.search.cv_samples,
        s.search.grouped ? absl::StrFormat("%d-group", s.search.cv_groups) : std::string("sample-wise"),
        m.accuracy, m.precision, m.recall, m.f05, s.search.top.cv.f05, s.search.top.C,
        s.search.top.gamma);
  }
}

int RunTrain(const TrainArgs& a, const std::string& command_line) {
  TrainingOptions opts;
  opts.datasets = a.data;
  opts.frame_stride = a.stride;
  opts.max_frames_per_sequence = a.max_frames;
  opts.search = !a.no_search;
  opts.grid.folds = a.folds;
  opts.grid.threads = a.threads;
  opts.grid.max_cv_samples = a.cv_samples;
  opts.threads = a.threads;
  opts.seed = a.seed;
  opts.negatives_per_positive = a.neg_ratio;
  opts.cluster_negatives_per_positive = a.cluster_neg_ratio;
  opts.hard_negative_share = a.hard_negatives;
  opts.max_patch_positives = a.max_patch_positives;
  opts.patch_bags = a.patch_bags;
  opts.max_cluster_positives = a.max_cluster_positives;
  opts.cluster_decision_offsets = a.cluster_offsets;
  opts.cluster_part_samples_tolerance_m = a.cluster_part_samples;
  opts.cluster_log_counts = a.cluster_log_counts;
  opts.patch_quantile_scaling = a.patch_quantile_scaling;
  opts.cluster_quantile_scaling = a.cluster_quantile_scaling;
  opts.crossfit_folds = a.crossfit_folds;
  opts.cluster_patrol_stride = a.cluster_patrol_stride;
  opts.cv_group_frames = a.group_frames;
  opts.grid.select_tolerance = a.select_tolerance;
  if (!std::isnan(a.cluster_select_tolerance)) opts.cluster_select_tolerance = a.cluster_select_tolerance;
  if (!std::isnan(a.cluster_threshold)) opts.cluster_threshold = a.cluster_threshold;
  opts.grid.grouped = !a.ungrouped;
  if (!ParseRange(a.log2c, &opts.grid.log2c_min, &opts.grid.log2c_max, &opts.grid.log2c_step) ||
      !ParseRange(a.log2g, &opts.grid.log2g_min, &opts.grid.log2g_max, &opts.grid.log2g_step)) {
    std::cerr << "floorwatch train: --log2c/--log2g must be MIN:MAX:STEP with MIN <= MAX and STEP > 0"
                 " (got '" << a.log2c << "', '" << a.log2g << "')\n";
    return 2;
  }
  if (!a.cluster_log2c.empty() || !a.cluster_log2g.empty()) {
    GridRange r;
    const std::string c = a.cluster_log2c.empty() ? a.log2c : a.cluster_log2c;
    const std::string g = a.cluster_log2g.empty() ? a.log2g : a.cluster_log2g;
    if (!ParseRange(c, &r.log2c_min, &r.log2c_max, &r.log2c_step) ||
        !ParseRange(g, &r.log2g_min, &r.log2g_max, &r.log2g_step)) {
      std::cerr << "floorwatch train: --cluster-log2c/--cluster-log2g must be MIN:MAX:STEP with MIN <= "
                   "MAX and STEP > 0 (got '" << c << "', '" << g << "')\n";
      return 2;
    }
    opts.cluster_grid = r;
  }
  opts.command_line = command_line;
  if (!a.config.empty()) {
    const absl::Status s = MergeOptionsFromYamlFile(a.config, &opts.detector);
    if (!s.ok()) {
      std::cerr << "floorwatch train: " << s.message() << "\n";
      return 2;
    }
  }
  ModelSet models;
  auto report = TrainModels(opts, &models, StderrProgress());
  if (!report.ok()) {
    std::cerr << "floorwatch train: " << report.status().message() << "\n";
    return 1;
  }
  const absl::Status saved = SaveModelSet(models, a.out);
  if (!saved.ok()) {
    std::cerr << "floorwatch train: " << saved.message() << "\n";
    return 1;
  }
  std::cout << absl::StrFormat("trained on %d frames of %d sequences in %.0f s\n", report->frames,
                               report->sequences.size(), report->seconds);
  PrintSummary("patch", report->patch);
  PrintSummary("cluster", report->cluster);
  std::cout << "models written to " << a.out << "\n";
  return 0;
}

}  // namespace

void RegisterTrainCommand(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("train", "Train the patch and cluster SVMs from labelled sequences");
  auto a = std::make_shared<TrainArgs>();
  sub->add_option("--data", a->data, "Dataset or sequence folders (labelled)")->required();
  sub->add_option("--out", a->out, "Models folder to write")->required();
  sub->add_option("--config", a->config, "Detector options YAML (DetectorOptions; unknown keys are errors)");
  sub->add_option("--stride", a->stride, "Use every k-th frame")->check(CLI::PositiveNumber);
  sub->add_option("--max-frames", a->max_frames, "At most this many frames per sequence (0 = all)");
  sub->add_flag("--no-search", a->no_search, "Skip cross-validation; use the paper's C and gamma");
  sub->add_option("--folds", a->folds, "Cross-validation folds")->check(CLI::Range(2, 100));
  sub->add_option("--cv-samples", a->cv_samples, "Samples used for cross-validation per SVM");
  sub->add_option("--neg-ratio", a->neg_ratio, "Negatives kept per positive")->check(FinitePositive());
  sub->add_option("--cluster-neg-ratio", a->cluster_neg_ratio,
                  "Negatives kept per positive for the cluster SVM (default: --neg-ratio)")
      ->check(FinitePositive());
  sub->add_option("--hard-negatives", a->hard_negatives,
                  "Share of the patch SVM's negatives mined as hard negatives (0 = all random)")
      ->check(FiniteRange(0.0, 1.0));
  sub->add_option("--max-patch-positives", a->max_patch_positives,
                  "Patch positives used for training at most (subsampled; negatives follow --neg-ratio)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--patch-bags", a->patch_bags,
                  "Bagging: average this many patch SVMs, each on its own balanced draw of the "
                  "patch samples (1 = one SVM; each adds its support vectors to every frame)")
      ->check(CLI::Range(1, 16));
  sub->add_option("--max-cluster-positives", a->max_cluster_positives,
                  "Cluster positives used for training at most (subsampled; negatives follow --neg-ratio)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--cluster-offsets", a->cluster_offsets,
                  "Patch decision offsets, one pass of cluster samples each (e.g. 0,0.5)")
      ->delimiter(',')
      ->check(FiniteRange(-5.0, 5.0));
  sub->add_option("--cluster-part-samples", a->cluster_part_samples,
                  "Also train the cluster SVM on the parts of each cluster at this tolerance, m, as "
                  "the rejected-cluster split makes them (0 = off)")
      ->check(FiniteRange(0.0, 10.0));
  sub->add_flag("--cluster-log-counts", a->cluster_log_counts,
                "Scale the cluster SVM's patch counts as log(1 + n) before min/max (recorded in "
                "cluster.scale)");
  sub->add_flag("--patch-quantile-scaling", a->patch_quantile_scaling,
                "Scale each patch feature by its training quantiles instead of its min/max "
                "(recorded in patch.scale)");
  sub->add_flag("--cluster-quantile-scaling", a->cluster_quantile_scaling,
                "Scale each cluster feature by its training quantiles (overrides "
                "--cluster-log-counts; recorded in cluster.scale)");
  sub->add_option("--threads", a->threads, "Worker threads")->check(CLI::Range(1, 64));
  sub->add_option("--seed", a->seed, "Random seed (subsampling, folds)");
  sub->add_option("--crossfit-folds", a->crossfit_folds,
                  "Folds of frame groups for the patch SVMs that make the cluster samples (1 = none)")
      ->check(CLI::Range(1, 20));
  sub->add_option("--cluster-patrol-stride", a->cluster_patrol_stride,
                  "Cluster SVM samples from every k-th frame of each patrol sequence only (static "
                  "sequences and the patch SVM use every frame; 1 = all)")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--group-frames", a->group_frames,
                  "Frames of one sequence per cross-validation group")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--ungrouped", a->ungrouped, "Sample-wise cross-validation folds (not by frame group)");
  sub->add_option("--select-tolerance", a->select_tolerance,
                  "Choose the simplest grid point within this F0.5 of the best")
      ->check(FiniteRange(0.0, 1.0));
  sub->add_option("--cluster-select-tolerance", a->cluster_select_tolerance,
                  "As --select-tolerance, for the cluster SVM only (default: --select-tolerance)")
      ->check(FiniteRange(0.0, 1.0));
  sub->add_option("--cluster-threshold", a->cluster_threshold,
                  "Cluster SVM decision threshold to record in metadata.yaml (chosen on validation data; "
                  "default: none, the options' 0)")
      ->check(FiniteRange(-10.0, 10.0));
  sub->add_option("--log2c", a->log2c, "C grid, log2 MIN:MAX:STEP");
  sub->add_option("--log2g", a->log2g, "gamma grid, log2 MIN:MAX:STEP");
  sub->add_option("--cluster-log2c", a->cluster_log2c,
                  "The cluster SVM's C grid, log2 MIN:MAX:STEP (default: --log2c)");
  sub->add_option("--cluster-log2g", a->cluster_log2g,
                  "The cluster SVM's gamma grid, log2 MIN:MAX:STEP (default: --log2g)");
  sub->callback([a, exit_code] {
    std::string cmd = "floorwatch train";
    for (const auto& d : a->data) cmd += " --data " + d;
    cmd += " --out " + a->out;
    if (a->stride != 1) cmd += " --stride " + std::to_string(a->stride);
    if (a->max_frames) cmd += " --max-frames " + std::to_string(a->max_frames);
    if (a->no_search) cmd += " --no-search";
    if (a->folds != 10) cmd += " --folds " + std::to_string(a->folds);
    if (a->cv_samples != 3000) cmd += " --cv-samples " + std::to_string(a->cv_samples);
    if (a->neg_ratio != 1.0) cmd += " --neg-ratio " + std::to_string(a->neg_ratio);
    if (a->cluster_neg_ratio) cmd += " --cluster-neg-ratio " + std::to_string(*a->cluster_neg_ratio);
    if (a->hard_negatives != 0.0) cmd += " --hard-negatives " + std::to_string(a->hard_negatives);
    if (a->max_patch_positives != 6000) {
      cmd += " --max-patch-positives " + std::to_string(a->max_patch_positives);
    }
    if (a->patch_bags != 1) cmd += " --patch-bags " + std::to_string(a->patch_bags);
    if (a->max_cluster_positives != 3000) {
      cmd += " --max-cluster-positives " + std::to_string(a->max_cluster_positives);
    }
    if (a->cluster_offsets != std::vector<double>{0.0}) {
      std::string list;
      for (double v : a->cluster_offsets) list += (list.empty() ? "" : ",") + absl::StrFormat("%g", v);
      cmd += " --cluster-offsets " + list;
    }
    if (a->cluster_part_samples > 0) cmd += absl::StrFormat(" --cluster-part-samples %g", a->cluster_part_samples);
    if (a->cluster_log_counts) cmd += " --cluster-log-counts";
    if (a->patch_quantile_scaling) cmd += " --patch-quantile-scaling";
    if (a->cluster_quantile_scaling) cmd += " --cluster-quantile-scaling";
    if (!a->config.empty()) cmd += " --config " + a->config;
    if (a->crossfit_folds != 3) cmd += " --crossfit-folds " + std::to_string(a->crossfit_folds);
    if (a->cluster_patrol_stride != 1) {
      cmd += " --cluster-patrol-stride " + std::to_string(a->cluster_patrol_stride);
    }
    if (a->group_frames != 150) cmd += " --group-frames " + std::to_string(a->group_frames);
    if (a->ungrouped) cmd += " --ungrouped";
    if (a->select_tolerance != 0.01) cmd += " --select-tolerance " + std::to_string(a->select_tolerance);
    if (!std::isnan(a->cluster_select_tolerance)) {
      cmd += absl::StrFormat(" --cluster-select-tolerance %g", a->cluster_select_tolerance);
    }
    if (!std::isnan(a->cluster_threshold)) cmd += absl::StrFormat(" --cluster-threshold %g", a->cluster_threshold);
    if (a->log2c != "-5:13:2") cmd += " --log2c " + a->log2c;
    if (a->log2g != "-15:3:2") cmd += " --log2g " + a->log2g;
    if (!a->cluster_log2c.empty()) cmd += " --cluster-log2c " + a->cluster_log2c;
    if (!a->cluster_log2g.empty()) cmd += " --cluster-log2g " + a->cluster_log2g;
    cmd += " --seed " + std::to_string(a->seed);
    *exit_code = RunTrain(*a, cmd);
  });
}

}  // namespace floorwatch::cli
