// floorwatch detect SEQUENCE [--models DIR] [--method sv|baseline|reference]
//   [--json FILE] [--patches] [--debug-png DIR] [--config FILE]
// floorwatch detect --print-config [--models DIR] [--method M] [--config FILE]
// Runs a single-view detector on every frame of a sequence (or of every
// sequence of a dataset folder) and prints one line per frame; with --json,
// writes one JSON object per frame per line (../shared/docs/reports.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "client/commands.h"
#include "core/classify/model_set.h"
#include "core/common/options_io.h"
#include "core/detect/detector.h"
#include "core/eval/matching.h"
#include "core/io/image_io.h"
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
  bool patches = false;    // add every patch and cluster to the JSON
  std::string debug_png;   // folder for a top view of each frame's patches
  bool print_config = false;  // print the options the detector runs with, and exit
};

// The sequence's name as a part of a file name in --debug-png DIR: every
// byte but letters, digits, '-', '_' and '.' becomes '_', and a leading '.'
// too, so that a name such as "../x" cannot write outside DIR.
std::string FileNamePart(const std::string& name) {
  std::string out = name.empty() ? "sequence" : name;
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    if (!ok) c = '_';
  }
  if (out[0] == '.') out[0] = '_';
  return out;
}

// A top view (x right, y up, 1 px = 2 cm) of one frame's patches and
// clusters, for seeing what the patch SVM takes for a person: grey =
// negative patch, orange = positive but dropped by the neighbour filter,
// red = kept positive; cluster boxes green when detected, blue when the
// cluster SVM rejected them. The map or camera origin is a black cross;
// the people of people.txt (ground truth, when the sequence has it) are
// magenta circles of the 1 m matching radius.
RasterImage TopView(const DetectionResult& r, const std::vector<PersonLocation>& people) {
  constexpr double kRes = 0.02;
  double x0 = -0.5, x1 = 0.5, y0 = -0.5, y1 = 0.5;
  for (const PatchResult& p : r.patches) {
    x0 = std::min(x0, double(p.centroid.x()) - 0.5);
    x1 = std::max(x1, double(p.centroid.x()) + 0.5);
    y0 = std::min(y0, double(p.centroid.y()) - 0.5);
    y1 = std::max(y1, double(p.centroid.y()) + 0.5);
  }
  RasterImage img;
  img.width = std::min(2000, static_cast<int>((x1 - x0) / kRes) + 1);
  img.height = std::min(2000, static_cast<int>((y1 - y0) / kRes) + 1);
  img.channels = 3;
  img.samples.assign(static_cast<size_t>(img.width) * img.height * 3, 255);
  auto put = [&](double x, double y, int rr, int gg, int bb) {
    const int u = static_cast<int>((x - x0) / kRes), v = img.height - 1 - static_cast<int>((y - y0) / kRes);
    if (u < 0 || v < 0 || u >= img.width || v >= img.height) return;
    uint16_t* px = &img.samples[(static_cast<size_t>(v) * img.width + u) * 3];
    px[0] = rr, px[1] = gg, px[2] = bb;
  };
  for (const PatchResult& p : r.patches) {
    int rr = 170, gg = 170, bb = 170;
    if (p.kept) rr = 220, gg = 30, bb = 30;
    else if (p.positive) rr = 250, gg = 150, bb = 0;
    for (int du = -2; du <= 2; ++du)
      for (int dv = -2; dv <= 2; ++dv) put(p.centroid.x() + du * kRes, p.centroid.y() + dv * kRes, rr, gg, bb);
  }
  for (const Detection& c : r.clusters) {
    const bool det = std::any_of(r.detections.begin(), r.detections.end(), [&](const Detection& d) {
      return (d.centroid - c.centroid).norm() < 1e-6;
    });
    const Eigen::Vector3d e = c.obb.extents / 2;
    for (int side = 0; side < 4; ++side) {
      for (double t = -1; t <= 1; t += kRes / 4) {
        const double a = side < 2 ? t : (side == 2 ? -1 : 1), b = side < 2 ? (side == 0 ? -1 : 1) : t;
        const Eigen::Vector3d q = c.obb.center + c.obb.axes.col(0) * a * e.x() + c.obb.axes.col(1) * b * e.y();
        put(q.x(), q.y(), 0, det ? 170 : 0, det ? 0 : 220);
      }
    }
  }
  for (double t = -0.1; t <= 0.1; t += kRes / 2) put(t, 0, 0, 0, 0), put(0, t, 0, 0, 0);
  if (r.in_map_frame) {
    for (const PersonLocation& p : people) {
      for (double a = 0; a < 2 * M_PI; a += kRes / 2) put(p.x + std::cos(a), p.y + std::sin(a), 200, 0, 200);
      for (double t = -0.1; t <= 0.1; t += kRes / 2) put(p.x + t, p.y, 200, 0, 200), put(p.x, p.y + t, 200, 0, 200);
    }
  }
  return img;
}

int RunDetect(const DetectArgs& a) {
  if (a.sequence.empty() && !a.print_config) {
    std::cerr << "floorwatch detect: SEQUENCE is required (a sequence folder or a dataset of "
                 "sequences; see --help)\n";
    return 2;
  }
  v1::DetectorOptions options;
  if (!a.config.empty()) {
    if (auto s = MergeOptionsFromYamlFile(a.config, &options); !s.ok()) {
      std::cerr << "floorwatch detect: " << s.message() << "\n";
      return 1;
    }
  }
  std::unique_ptr<DetectorInterface> detector;
  // Options out of range: said once here, not once per frame.
  const std::string from_config = a.config.empty() ? "" : " (in --config " + a.config + ")";
  if (auto s = ValidateDetectorOptions(options); !s.ok()) {
    std::cerr << "floorwatch detect: " << s.message() << from_config << "\n";
    return 1;
  }
  if (a.method == "baseline") {
    if (a.print_config) {
      std::cout << OptionsToJson(options) << "\n";
      return 0;
    }
    detector = CreateBaselineDetector(options);
  } else if (a.method == "sv" || a.method == "reference") {
    auto models = LoadModelSet(a.models);
    if (!models.ok()) {
      std::cerr << "floorwatch detect: cannot load models: " << models.status().message()
                << " (train them with `floorwatch train`, or pass --models DIR)\n";
      return 1;
    }
    if (auto s = ValidateDetectorOptions(EffectiveDetectorOptions(options, *models)); !s.ok()) {
      std::cerr << "floorwatch detect: " << s.message() << " (the options of " << a.models
                << "/metadata.yaml" << (a.config.empty() ? "" : " under those of --config " + a.config)
                << ")\n";
      return 1;
    }
    if (a.print_config) {
      std::cout << OptionsToJson(EffectiveDetectorOptions(options, *models)) << "\n";
      return 0;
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
  if (!a.debug_png.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.debug_png, ec);
    if (ec) {
      std::cerr << "floorwatch detect: cannot create " << a.debug_png << ": " << ec.message() << "\n";
      return 1;
    }
  }
  const bool keep_patches = a.patches || !a.debug_png.empty();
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
      auto r = detector->Detect(*frame, DetectRequest{keep_patches, a.patches, false});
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
        std::string extra;
        if (a.patches) {
          std::vector<std::string> ps, cs;
          for (size_t k = 0; k < r->patches.size(); ++k) {
            const PatchResult& p = r->patches[k];
            const std::string features =
                k < r->patch_features.size()
                    ? absl::StrFormat(", \"features\": [%s]",
                                      absl::StrJoin(r->patch_features[k], ", ",
                                                    [](std::string* o, float v) {
                                                      absl::StrAppendFormat(o, "%.5g", v);
                                                    }))
                    : std::string();
            ps.push_back(absl::StrFormat(
                "{\"x\": %.3f, \"y\": %.3f, \"z\": %.3f, \"decision\": %.3f, \"positive\": %s, "
                "\"kept\": %s, \"cluster\": %d, \"points\": %d, \"person\": %d, "
                "\"person_fraction\": %.2f%s}",
                p.centroid.x(), p.centroid.y(), p.centroid.z(), p.decision,
                p.positive ? "true" : "false", p.kept ? "true" : "false", p.cluster, p.num_points,
                p.label, p.label != 0 ? p.label_fraction : 0.0f, features));
          }
          for (size_t k = 0; k < r->clusters.size(); ++k) {
            const Detection& c = r->clusters[k];
            // The cluster SVM's input (9, 12, 15 or 18 values,
            // core/features/cluster_features.h and cluster_context.h).
            const std::string features =
                k < r->cluster_features.size()
                    ? absl::StrFormat(", \"features\": [%s]",
                                      absl::StrJoin(r->cluster_features[k], ", ",
                                                    [](std::string* o, float v) {
                                                      absl::StrAppendFormat(o, "%.5g", v);
                                                    }))
                    : std::string();
            cs.push_back(absl::StrFormat(
                "{\"x\": %.4f, \"y\": %.4f, \"z\": %.4f, \"score\": %.4f, \"positive\": %s, "
                "\"obb\": {\"w\": %.3f, \"d\": %.3f, \"h\": %.3f}, \"num_positive\": %d, "
                "\"num_patches\": %d%s}",
                c.centroid.x(), c.centroid.y(), c.centroid.z(), c.score, c.positive ? "true" : "false",
                c.obb.extents.x(),
                c.obb.extents.y(), c.obb.extents.z(), c.num_positive, c.num_patches, features));
          }
          // The ground truth of the frame, where it has labels: each visible
          // person (docs/dataset-format.md) with its in-range pixels and its
          // floor distance from the camera.
          std::vector<std::string> vs;
          const PointCloud cloud = FrameCloud(*frame);
          for (const auto& [id, n] : VisiblePeopleWithPixels(cloud)) {
            for (const PersonLocation& person : seq->people()) {
              if (person.id != id) continue;
              double range = -1.0;
              if (frame->T_map_camera) {
                range = std::hypot(person.x - frame->T_map_camera->translation().x(),
                                   person.y - frame->T_map_camera->translation().y());
              }
              vs.push_back(absl::StrFormat(
                  "{\"id\": %d, \"x\": %.3f, \"y\": %.3f, \"pixels\": %d, \"range\": %.2f}", id,
                  person.x, person.y, n, range));
            }
          }
          extra = absl::StrFormat(", \"patches\": [%s], \"clusters\": [%s], \"visible_people\": [%s]",
                                  absl::StrJoin(ps, ", "), absl::StrJoin(cs, ", "),
                                  absl::StrJoin(vs, ", "));
        }
        json << absl::StrFormat(
            "{\"sequence\": %s, \"frame\": %d, \"timestamp\": %.6f, \"in_map_frame\": %s, "
            "\"method\": %s, \"detections\": [%s], \"diagnostics\": [%s], \"total_ms\": %.3f%s}\n",
            JsonString(seq->info().name), i, r->timestamp, r->in_map_frame ? "true" : "false",
            JsonString(detector->name()), absl::StrJoin(items, ", "), absl::StrJoin(diags, ", "),
            r->timings.total_ms, extra);
      }
      if (!a.debug_png.empty()) {
        const std::string path =
            absl::StrFormat("%s/%s_%06d.png", a.debug_png, FileNamePart(seq->info().name), i);
        if (auto s = WritePng(path, TopView(*r, seq->people())); !s.ok()) {
          std::cerr << "floorwatch detect: " << s.message() << "\n";
          ++failures;
        }
      }
    }
  }
  std::cout << absl::StrFormat("%d frame(s), %d with a detection, %d error(s)\n", frames,
                               with_detections, failures);
  if (frames == 0) {
    std::cerr << "floorwatch detect: " << a.sequence
              << (failures > 0 ? ": no frame could be read and detected (the errors above)\n"
                               : ": no frames (empty depth.txt?)\n");
    return 1;
  }
  return failures > 0 ? 1 : 0;
}

}  // namespace

void RegisterDetectCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<DetectArgs>();
  auto* sub = app.add_subcommand("detect", "Run the single-view detector on a sequence");
  sub->add_option("sequence", args->sequence,
                  "Sequence folder (or a dataset of sequences); required except with --print-config");
  sub->add_option("--models", args->models, "Models folder (default models/default)");
  sub->add_option("--method", args->method, "sv (default), baseline or reference (stock PCL)");
  sub->add_option("--json", args->json, "Write one JSON object per frame per line to FILE");
  sub->add_option("--config", args->config, "YAML DetectorOptions overriding the paper's values");
  sub->add_flag("--patches", args->patches, "Also write every patch and cluster to the --json lines");
  sub->add_flag("--print-config", args->print_config,
                "Print the options the detector runs with as JSON (the paper's values, under the models' "
                "metadata.yaml options, under --config) and exit");
  sub->add_option("--debug-png", args->debug_png,
                  "Write a top view of each frame's patches and clusters to DIR/<sequence>_<frame>.png");
  sub->callback([args, exit_code] { *exit_code = RunDetect(*args); });
}

}  // namespace floorwatch::cli
