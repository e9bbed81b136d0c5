// floorwatch eval --data DIR... [--models DIR] [--json FILE] [--report FILE.md]
// [--pr-plot FILE.png] [--frames-log FILE.jsonl] [--config FILE] [--fusion-config FILE] [--map-config FILE]: the paper's
// tables on labelled data.
#include <iostream>

#include "absl/strings/str_format.h"
#include "client/commands.h"
#include "core/classify/model_set.h"
#include "core/common/options_io.h"
#include "core/detect/detector.h"
#include "core/eval/evaluation.h"
#include "core/eval/plot.h"
#include "core/io/text_formats.h"
#include "core/map/map_verification.h"

namespace floorwatch::cli {
namespace {

struct EvalArgs {
  std::vector<std::string> data;
  std::string models = kDefaultModelsDir;
  std::string json, report, pr_plot, frames_log, config, fusion_config, map_config;
  int stride = 1;
  size_t max_frames = 0;
  int threads = 2;
  bool reference = false;
};

int RunEval(const EvalArgs& a) {
  auto models = LoadModelSet(a.models);
  if (!models.ok()) {
    std::cerr << "floorwatch eval: " << models.status().message() << "\n";
    return 2;
  }
  EvaluationOptions opts;
  opts.datasets = a.data;
  opts.models_name = a.models;
  opts.frame_stride = a.stride;
  opts.max_frames_per_sequence = a.max_frames;
  opts.threads = a.threads;
  opts.reference_detector = a.reference;
  opts.keep_frame_records = !a.frames_log.empty();
  if (!a.config.empty()) {
    const absl::Status s = MergeOptionsFromYamlFile(a.config, &opts.detector);
    if (!s.ok()) {
      std::cerr << "floorwatch eval: " << s.message() << "\n";
      return 2;
    }
  }
  // Options out of range: said once here, naming --config, not by the
  // first frame after the progress bar has started.
  if (auto s = ValidateDetectorOptions(EffectiveDetectorOptions(opts.detector, *models)); !s.ok()) {
    std::cerr << "floorwatch eval: " << s.message() << " (the options of " << a.models
              << "/metadata.yaml" << (a.config.empty() ? "" : " under those of --config " + a.config)
              << ")\n";
    return 2;
  }
  if (!a.fusion_config.empty()) {
    absl::Status s = MergeOptionsFromYamlFile(a.fusion_config, &opts.fusion);
    if (s.ok()) s = ValidateFusionOptions(opts.fusion);
    if (!s.ok()) {
      std::cerr << "floorwatch eval: " << s.message() << "\n";
      return 2;
    }
  }
  if (!a.map_config.empty()) {
    absl::Status s = MergeOptionsFromYamlFile(a.map_config, &opts.map);
    if (s.ok()) s = ValidateMapVerificationOptions(opts.map);
    if (!s.ok()) {
      std::cerr << "floorwatch eval: " << s.message() << "\n";
      return 2;
    }
  }
  auto report = Evaluate(opts, *models, StderrProgress());
  if (!report.ok()) {
    std::cerr << "floorwatch eval: " << report.status().message() << "\n";
    return 1;
  }
  std::cout << ReportTables(*report);
  int rc = 0;
  auto write = [&](const std::string& path, const std::string& text) {
    if (path.empty()) return;
    const absl::Status s = WriteStringToFile(path, text);
    if (!s.ok()) {
      std::cerr << "floorwatch eval: " << s.message() << "\n";
      rc = 1;
    }
  };
  write(a.json, ReportJson(*report));
  write(a.report, ReportMarkdown(*report));
  write(a.frames_log, FrameRecordsJsonl(*report));
  if (!a.pr_plot.empty()) {
    std::vector<PlotSeries> series;
    const std::array<uint8_t, 3> colours[] = {{20, 90, 220}, {220, 60, 30}, {20, 160, 60}, {150, 40, 170}};
    size_t k = 0;
    for (const DatasetReport& d : report->datasets) {
      for (const auto& [name, curve] : {std::pair{"SV", &d.pr_single_view}, std::pair{"B", &d.pr_baseline}}) {
        PlotSeries s{absl::StrFormat("%s %s", name, d.name), colours[k++ % 4], {}};
        for (const PrPoint& p : *curve) s.points.emplace_back(p.recall, p.precision);
        series.push_back(std::move(s));
      }
    }
    const absl::Status s = WriteLinePlot(a.pr_plot, "PRECISION-RECALL", "RECALL", "PRECISION", series);
    if (!s.ok()) {
      std::cerr << "floorwatch eval: " << s.message() << "\n";
      rc = 1;
    }
  }
  return rc;
}

}  // namespace

void RegisterEvalCommand(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("eval", "Score baseline, single-view, map verification and multi-view on labelled data");
  auto a = std::make_shared<EvalArgs>();
  sub->add_option("--data", a->data, "Dataset or sequence folders (labelled)")->required();
  sub->add_option("--models", a->models, "Models folder")->capture_default_str();
  sub->add_option("--json", a->json, "Write the figures as JSON (the keys of ../shared/docs/reports.md)");
  sub->add_option("--report", a->report, "Write the tables as Markdown");
  sub->add_option("--pr-plot", a->pr_plot, "Write a precision-recall plot (PNG)");
  sub->add_option("--frames-log", a->frames_log,
                  "Write one JSON line per frame: each visible person, the single-view stage that lost "
                  "them, and each false detection (README, \"Error analysis\")");
  sub->add_option("--config", a->config, "Detector options YAML");
  sub->add_option("--fusion-config", a->fusion_config,
                  "Multi-view FusionOptions YAML for Table V (default: the paper's values)");
  sub->add_option("--map-config", a->map_config,
                  "MapVerificationOptions YAML for the map-verified rows (default: the paper's)");
  sub->add_option("--stride", a->stride, "Use every k-th frame")->check(CLI::PositiveNumber);
  sub->add_option("--max-frames", a->max_frames, "At most this many frames per sequence (0 = all)");
  sub->add_option("--threads", a->threads, "Worker threads")->check(CLI::Range(1, 64));
  sub->add_flag("--reference", a->reference,
                "Score the stock-PCL reference build of the detector in the single-view rows (slow)");
  sub->callback([a, exit_code] { *exit_code = RunEval(*a); });
}

}  // namespace floorwatch::cli
