// floorwatch train --data DIR... --out MODELS_DIR: the two SVMs of the
// single-view detector from labelled sequences (see core/eval/training.h).
#include <iostream>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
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
};

void PrintSummary(const char* name, const SvmTrainingSummary& s) {
  std::cout << absl::StrFormat("%s SVM: %d samples (%d positive), trained on %d (%d positive), C=%.4g gamma=%.4g\n",
                               name, s.samples, s.positives, s.used, s.used_positives, s.C, s.gamma);
  if (!s.search.grid.empty()) {
    const CvMetrics& m = s.search.best.cv;
    std::cout << absl::StrFormat(
        "  %d-point grid, %d-sample cross-validation: best accuracy %.3f precision %.3f recall %.3f F0.5 %.3f\n",
        s.search.grid.size(), s.search.cv_samples, m.accuracy, m.precision, m.recall, m.f05);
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
  sub->add_option("--neg-ratio", a->neg_ratio, "Negatives kept per positive")->check(CLI::PositiveNumber);
  sub->add_option("--threads", a->threads, "Worker threads")->check(CLI::Range(1, 64));
  sub->add_option("--seed", a->seed, "Random seed (subsampling, folds)");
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
    if (!a->config.empty()) cmd += " --config " + a->config;
    cmd += " --seed " + std::to_string(a->seed);
    *exit_code = RunTrain(*a, cmd);
  });
}

}  // namespace floorwatch::cli
