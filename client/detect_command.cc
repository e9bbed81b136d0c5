// floorwatch detect SEQUENCE [--models DIR] [--method sv|baseline|reference]
//   [--json FILE] [--config FILE]
// Runs a single-view detector on every frame of a sequence (or of every
// sequence of a dataset folder) and prints one line per frame; with --json,
// writes one JSON object per frame per line (../shared/docs/reports.md).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "client/commands.h"
#include "core/classify/model_set.h"
#include "core/common/options_io.h"
#include "core/detect/detector.h"
#include "core/io/sequence.h"

namespace floorwatch::cli {
namespace {

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += absl::StrFormat("\\u%04x", c);
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

struct DetectArgs {
  std::string sequence;
  std::string models = kDefaultModelsDir;
  std::string method = "sv";
  std::string json;
  std::string config;
};

int RunDetect(const DetectArgs& a) {
  v1::DetectorOptions options;
  if (!a.config.empty()) {
    if (auto s = MergeOptionsFromYamlFile(a.config, &options); !s.ok()) {
      std::cerr << "floorwatch detect: " << s.message() << "\n";
      return 1;
    }
  }
  std::unique_ptr<DetectorInterface> detector;
  if (a.method == "baseline") {
    detector = CreateBaselineDetector(options);
  } else if (a.method == "sv" || a.method == "reference") {
    auto models = LoadModelSet(a.models);
    if (!models.ok()) {
      std::cerr << "floorwatch detect: cannot load models: " << models.status().message()
                << " (train them with `floorwatch train`, or pass --models DIR)\n";
      return 1;
    }
    detector = a.method == "sv" ? CreateSupervoxelDetector(options, *models)
                                : CreateReferenceDetector(options, *models);
  } else {
    std::cerr << "floorwatch detect: --method must be sv, baseline or reference\n";
    return 1;
  }
  auto dirs = FindSequences(a.sequence);
  if (!dirs.ok()) {
    std::cerr << "floorwatch detect: " << dirs.status().message() << "\n";
    return 1;
  }
  std::ofstream json;
  if (!a.json.empty()) {
    json.open(a.json, std::ios::trunc);
    if (!json) {
      std::cerr << "floorwatch detect: cannot write " << a.json << "\n";
      return 1;
    }
  }
  int failures = 0, frames = 0, with_detections = 0;
  for (const std::string& dir : *dirs) {
    auto seq = Sequence::Open(dir);
    if (!seq.ok()) {
      std::cerr << "floorwatch detect: " << seq.status().message() << "\n";
      ++failures;
      continue;
    }
    for (size_t i = 0; i < seq->size(); ++i) {
      auto frame = seq->LoadFrame(i);
      if (!frame.ok()) {
        std::cerr << "floorwatch detect: " << frame.status().message() << "\n";
        ++failures;
        continue;
      }
      auto r = detector->Detect(*frame, DetectRequest{false, false, false});
      if (!r.ok()) {
        std::cerr << "floorwatch detect: " << r.status().message() << "\n";
        ++failures;
        continue;
      }
      ++frames;
      with_detections += !r->detections.empty();
      std::string dets;
      for (const Detection& d : r->detections) {
        dets += absl::StrFormat(" (%.2f, %.2f, %.2f | %.2f)", d.centroid.x(), d.centroid.y(),
                                d.centroid.z(), d.score);
      }
      std::cout << absl::StrFormat("%s #%d t=%.3f: %d detection(s)%s, %d cluster(s), %d roi points, %.1f ms%s%s\n",
                                   seq->info().name, i, r->timestamp, r->detections.size(), dets,
                                   r->clusters.size(), r->roi_points, r->timings.total_ms,
                                   r->diagnostics.empty() ? "" : " — ",
                                   absl::StrJoin(r->diagnostics, "; "));
      if (json.is_open()) {
        std::vector<std::string> items, diags;
        for (const Detection& d : r->detections) {
          items.push_back(absl::StrFormat(
              "{\"x\": %.4f, \"y\": %.4f, \"z\": %.4f, \"score\": %.4f, \"map_ok\": %s, "
              "\"obb\": {\"w\": %.3f, \"d\": %.3f, \"h\": %.3f}, \"num_positive\": %d}",
              d.centroid.x(), d.centroid.y(), d.centroid.z(), d.score, d.map_ok ? "true" : "false",
              d.obb.extents.x(), d.obb.extents.y(), d.obb.extents.z(), d.num_positive));
        }
        for (const auto& s : r->diagnostics) diags.push_back(JsonString(s));
        json << absl::StrFormat(
            "{\"sequence\": %s, \"frame\": %d, \"timestamp\": %.6f, \"in_map_frame\": %s, "
            "\"method\": %s, \"detections\": [%s], \"diagnostics\": [%s], \"total_ms\": %.3f}\n",
            JsonString(seq->info().name), i, r->timestamp, r->in_map_frame ? "true" : "false",
            JsonString(detector->name()), absl::StrJoin(items, ", "), absl::StrJoin(diags, ", "),
            r->timings.total_ms);
      }
    }
  }
  std::cout << absl::StrFormat("%d frame(s), %d with a detection, %d error(s)\n", frames,
                               with_detections, failures);
  return failures > 0 ? 1 : 0;
}

}  // namespace

void RegisterDetectCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<DetectArgs>();
  auto* sub = app.add_subcommand("detect", "Run the single-view detector on a sequence");
  sub->add_option("sequence", args->sequence, "Sequence folder (or a dataset of sequences)")->required();
  sub->add_option("--models", args->models, "Models folder (default models/default)");
  sub->add_option("--method", args->method, "sv (default), baseline or reference (stock PCL)");
  sub->add_option("--json", args->json, "Write one JSON object per frame per line to FILE");
  sub->add_option("--config", args->config, "YAML DetectorOptions overriding the paper's values");
  sub->callback([args, exit_code] { *exit_code = RunDetect(*args); });
}

}  // namespace floorwatch::cli
