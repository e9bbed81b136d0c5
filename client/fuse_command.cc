// floorwatch fuse SEQUENCE... [--models DIR] [--method sv|baseline|reference|labels]
//   [--config FILE] [--fusion-config FILE] [--map-config FILE] [--verbose]
// Runs the single-view detector on the frames of one or more patrol
// sequences of the same site (each sequence is one robot, named after the
// sequence), verifies the detections against the site's map and fuses them
// (core/fusion/fusion.h), printing the alert events in order with their
// sensor times, then the people still active and, when the sequences list
// them, the ground-truth people.
//
// Frames of several sequences are interleaved by (timestamp, robot id): the
// order SiteFusion documents as deterministic.
//
// --method labels replaces the detector by the sequence's ground-truth labels
// (one detection per labelled person with enough visible points, at the
// centroid of those points): it shows the map check, Algorithm 1 and the
// alert lifecycle on a patrol independently of the detector's quality.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <utility>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "client/commands.h"
#include "core/classify/model_set.h"
#include "core/common/options_io.h"
#include "core/detect/detector.h"
#include "core/fusion/fusion.h"
#include "core/io/sequence.h"

namespace floorwatch::cli {
namespace {

struct FuseArgs {
  std::vector<std::string> sequences;
  std::string models = kDefaultModelsDir;
  std::string method = "sv";
  std::string config;
  std::string fusion_config;
  std::string map_config;
  bool verbose = false;
  int label_min_points = 500;
};

std::string Describe(const AlertEvent& e) {
  const Person& p = e.person;
  std::string s = absl::StrFormat(
      "t=%9.3f  %-9s person %llu at (%.2f, %.2f)  robot %s  detections %d  confidence %.2f",
      e.timestamp, AlertEventTypeName(e.type), static_cast<unsigned long long>(p.id),
      p.location.x(), p.location.y(), e.robot_id.empty() ? "-" : e.robot_id, p.detection_count,
      p.confidence);
  if (e.type == AlertEventType::kUpdated) {
    s += absl::StrFormat("  moved %.2f m%s", e.moved_m, e.moved ? " (moved)" : "");
  }
  if (e.type == AlertEventType::kCleared && e.merged_into != 0) {
    s += absl::StrFormat("  merged into person %llu",
                         static_cast<unsigned long long>(e.merged_into));
  } else if (e.type == AlertEventType::kCleared) {
    s += absl::StrFormat("  last seen t=%.3f, looked at for %.1f s", p.last_seen,
                         p.looked_empty_s);
  }
  return s;
}

// One detection per person id with at least `min_points` labelled points in
// the frame, in the map frame (needs a pose).
DetectionResult DetectFromLabels(const Frame& frame, int min_points) {
  DetectionResult r;
  r.timestamp = frame.timestamp;
  r.in_map_frame = frame.T_map_camera.has_value();
  PointCloud cloud = FrameCloud(frame);
  if (!cloud.has_labels() || !r.in_map_frame) {
    r.diagnostics.push_back(r.in_map_frame ? "no labels" : "no pose");
    return r;
  }
  std::map<uint32_t, std::pair<Eigen::Vector3d, int>> sums;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.labels[i] == 0 || !IsFinite(cloud.points[i])) continue;
    auto& [sum, n] = sums[cloud.labels[i]];
    if (n == 0) sum.setZero();
    sum += *frame.T_map_camera * cloud.points[i].cast<double>();
    ++n;
  }
  for (const auto& [id, sn] : sums) {
    if (sn.second < min_points) continue;
    Detection d;
    d.centroid = sn.first / sn.second;
    d.obb.center = d.centroid;
    d.score = 1.0;
    d.num_positive = sn.second;
    r.detections.push_back(d);
  }
  return r;
}

struct RobotSequence {
  std::string robot_id;
  Sequence sequence;
};

int RunFuse(const FuseArgs& a) {
  v1::DetectorOptions detector_options;
  if (!a.config.empty()) {
    if (auto s = MergeOptionsFromYamlFile(a.config, &detector_options); !s.ok()) {
      std::cerr << "floorwatch fuse: " << s.message() << "\n";
      return 1;
    }
  }
  v1::FusionOptions fusion_options;
  if (!a.fusion_config.empty()) {
    if (auto s = MergeOptionsFromYamlFile(a.fusion_config, &fusion_options); !s.ok()) {
      std::cerr << "floorwatch fuse: " << s.message() << "\n";
      return 1;
    }
  }
  v1::MapVerificationOptions map_options;
  if (!a.map_config.empty()) {
    if (auto s = MergeOptionsFromYamlFile(a.map_config, &map_options); !s.ok()) {
      std::cerr << "floorwatch fuse: " << s.message() << "\n";
      return 1;
    }
  }
  std::unique_ptr<DetectorInterface> detector;
  if (a.method == "labels") {
    // no detector: ground-truth labels
  } else if (a.method == "baseline") {
    detector = CreateBaselineDetector(detector_options);
  } else if (a.method == "sv" || a.method == "reference") {
    auto models = LoadModelSet(a.models);
    if (!models.ok()) {
      std::cerr << "floorwatch fuse: cannot load models: " << models.status().message()
                << " (train them with `floorwatch train`, pass --models DIR, or use "
                   "--method baseline)\n";
      return 1;
    }
    detector = a.method == "sv" ? CreateSupervoxelDetector(detector_options, *models)
                                : CreateReferenceDetector(detector_options, *models);
  } else {
    std::cerr << "floorwatch fuse: --method must be sv, baseline, reference or labels\n";
    return 1;
  }

  std::vector<RobotSequence> robots;
  for (const std::string& dir : a.sequences) {
    auto seq = Sequence::Open(dir);
    if (!seq.ok()) {
      std::cerr << "floorwatch fuse: " << seq.status().message() << "\n";
      return 1;
    }
    if (seq->poses().empty()) {
      std::cerr << "floorwatch fuse: " << dir
                << ": no poses.txt: multi-view fusion needs every frame's pose in the map frame\n";
      return 1;
    }
    if (seq->frames().empty()) {
      std::cerr << "floorwatch fuse: " << dir << ": no frames in depth.txt\n";
      return 1;
    }
    std::string id = seq->info().name.empty() ? dir : seq->info().name;
    for (const RobotSequence& r : robots) {
      if (r.robot_id == id) id += absl::StrFormat("#%d", robots.size());
    }
    robots.push_back({id, std::move(*seq)});
  }
  // One site, one map: sequences whose maps differ are of other sites and
  // would be verified against the wrong map and fused as one.
  std::optional<OccupancyMap> map;
  std::string map_of;
  for (const RobotSequence& r : robots) {
    if (!r.sequence.map().has_value()) continue;
    const OccupancyMap& m = *r.sequence.map();
    if (!map.has_value()) {
      map = m;
      map_of = r.robot_id;
      continue;
    }
    if (m.width != map->width || m.height != map->height || m.resolution != map->resolution ||
        m.origin_x != map->origin_x || m.origin_y != map->origin_y ||
        m.origin_yaw != map->origin_yaw || m.data != map->data) {
      std::cerr << "floorwatch fuse: " << r.robot_id << " and " << map_of
                << " have different maps: fuse takes the sequences of one site (fuse each site on "
                   "its own)\n";
      return 2;
    }
  }
  if (!map.has_value()) {
    std::cerr << "floorwatch fuse: no sequence has a map; detections are not map-verified\n";
  }
  auto site = SiteFusion::Create(fusion_options, map_options, map);
  if (!site.ok()) {
    std::cerr << "floorwatch fuse: " << site.status().message() << "\n";
    return 1;
  }

  // Interleave by (timestamp, robot id).
  struct Item {
    double t;
    size_t robot;
    size_t frame;
  };
  std::vector<Item> order;
  for (size_t r = 0; r < robots.size(); ++r) {
    const auto& frames = robots[r].sequence.frames();
    for (size_t i = 0; i < frames.size(); ++i) order.push_back({frames[i].timestamp, r, i});
  }
  std::stable_sort(order.begin(), order.end(), [&](const Item& x, const Item& y) {
    if (x.t != y.t) return x.t < y.t;
    return robots[x.robot].robot_id < robots[y.robot].robot_id;
  });

  int failures = 0, events = 0;
  size_t detections = 0, rejected = 0;
  double last_t = -std::numeric_limits<double>::infinity();
  std::string last_robot;
  // --verbose: after each validation, the clusters still pending and what
  // holds them (their detections, span and looks; docs/fusion.md).
  uint64_t validations_printed = 0;
  auto print_pending_after_validation = [&](double t) {
    const FusionSnapshot snap = (*site)->Snapshot();
    if (snap.validations == validations_printed) return;
    validations_printed = snap.validations;
    for (const ClusterSummary& c : snap.clusters) {
      const double span = c.last_time - c.first_time;
      std::cout << absl::StrFormat(
          "t=%9.3f  pending cluster %llu at (%.2f, %.2f): %d detection(s) over %.2f s, %d look(s)%s\n",
          t, static_cast<unsigned long long>(c.id), c.location.x(), c.location.y(),
          c.num_detections, span, c.num_looks,
          c.num_looks > 0 ? absl::StrFormat(" (%.2f detections per look)",
                                            static_cast<double>(c.num_detections) / c.num_looks)
                          : std::string());
    }
  };
  for (const Item& item : order) {
    const RobotSequence& rs = robots[item.robot];
    auto frame = rs.sequence.LoadFrame(item.frame);
    if (!frame.ok()) {
      std::cerr << "floorwatch fuse: " << frame.status().message() << "\n";
      ++failures;
      continue;
    }
    DetectRequest request;
    request.keep_patches = false;
    absl::StatusOr<DetectionResult> result =
        detector ? detector->Detect(*frame, request) : DetectFromLabels(*frame, a.label_min_points);
    if (!result.ok()) {
      std::cerr << "floorwatch fuse: " << result.status().message() << "\n";
      ++failures;
      continue;
    }
    FrameObservation obs;
    obs.timestamp = frame->timestamp;
    obs.in_map_frame = result->in_map_frame;
    obs.detections = result->detections;
    if (frame->T_map_camera.has_value()) {
      auto view = MakeCameraView(*frame, rs.sequence.info().camera);
      if (view.ok()) obs.view = *view;
    }
    std::vector<Detection> verified;
    auto out = (*site)->AddFrame(rs.robot_id, obs, &verified);
    if (!out.ok()) {
      std::cerr << "floorwatch fuse: " << out.status().message() << "\n";
      ++failures;
      continue;
    }
    detections += verified.size();
    for (const Detection& d : verified) rejected += !d.map_ok;
    if (a.verbose && !verified.empty()) {
      std::vector<std::string> ds;
      for (const Detection& d : verified) {
        ds.push_back(absl::StrFormat("(%.2f, %.2f | %.2f%s)", d.centroid.x(), d.centroid.y(),
                                     d.score, d.map_ok ? "" : " rejected: " + d.map_reason));
      }
      std::cout << absl::StrFormat("t=%9.3f  %s frame %d: %s\n", frame->timestamp, rs.robot_id,
                                   item.frame, absl::StrJoin(ds, " "));
    }
    if (a.verbose && obs.view.has_value()) {
      std::vector<std::string> seen;
      for (const Person& p : (*site)->People()) {
        seen.push_back(absl::StrFormat(
            "person %llu %s (looked %.1f s)", static_cast<unsigned long long>(p.id),
            VisibilityName(ObservePoint(*obs.view, p.location, fusion_options)),
            p.looked_empty_s));
      }
      if (!seen.empty()) {
        std::cout << absl::StrFormat("t=%9.3f  %s view: %s\n", frame->timestamp, rs.robot_id,
                                     absl::StrJoin(seen, ", "));
      }
    }
    for (const AlertEvent& e : *out) {
      std::cout << Describe(e) << "\n";
      ++events;
    }
    if (a.verbose) print_pending_after_validation(frame->timestamp);
    last_t = std::max(last_t, frame->timestamp);
    last_robot = rs.robot_id;
  }
  // Flush the validation that would follow the last frame.
  if (std::isfinite(last_t)) {
    const double flush = (*site)->Snapshot().next_validation;
    auto out = (*site)->AdvanceTo(flush, last_robot);
    if (out.ok()) {
      for (const AlertEvent& e : *out) {
        std::cout << Describe(e) << "  (end-of-patrol validation)\n";
        ++events;
      }
      if (a.verbose) print_pending_after_validation(flush);
    }
  }

  const FusionSnapshot snap = (*site)->Snapshot();
  std::cout << absl::StrFormat(
      "%d frame(s) from %d robot(s), %d detection(s), %d rejected by the map, %d event(s), "
      "%d validation(s), %d error(s)\n",
      snap.frames, robots.size(), detections, rejected, events, snap.validations, failures);
  for (const Person& p : snap.people) {
    std::cout << absl::StrFormat(
        "active: person %llu at (%.2f, %.2f), first seen t=%.3f, last seen t=%.3f, "
        "%d detection(s), confidence %.2f, robots %s\n",
        static_cast<unsigned long long>(p.id), p.location.x(), p.location.y(), p.first_seen,
        p.last_seen, p.detection_count, p.confidence, absl::StrJoin(p.robot_ids, ","));
  }
  std::vector<std::pair<double, double>> printed;  // a site's people, once
  for (const RobotSequence& r : robots) {
    for (const PersonLocation& gt : r.sequence.people()) {
      if (std::find(printed.begin(), printed.end(), std::make_pair(gt.x, gt.y)) !=
          printed.end()) {
        continue;
      }
      printed.emplace_back(gt.x, gt.y);
      double best = std::numeric_limits<double>::infinity();
      for (const Person& p : snap.people) {
        best = std::min(best, std::hypot(p.location.x() - gt.x, p.location.y() - gt.y));
      }
      std::cout << absl::StrFormat("ground truth (%s): person %d at (%.2f, %.2f)%s\n", r.robot_id,
                                   gt.id, gt.x, gt.y,
                                   std::isfinite(best)
                                       ? absl::StrFormat(", nearest active person %.2f m", best)
                                       : std::string(", no active person"));
    }
  }
  return failures > 0 ? 1 : 0;
}

}  // namespace

void RegisterFuseCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<FuseArgs>();
  auto* sub = app.add_subcommand(
      "fuse", "Detect, map-verify and fuse a patrol (one robot per sequence); print alert events");
  sub->add_option("sequences", args->sequences, "Patrol sequence folder(s) of one site")
      ->required();
  sub->add_option("--models", args->models, "Models folder (default models/default)");
  sub->add_option("--method", args->method,
                  "sv (default), baseline, reference (stock PCL), or labels (ground truth "
                  "as detections, to show the fusion alone)");
  sub->add_option("--label-min-points", args->label_min_points,
                  "--method labels: fewest visible points of a person to detect it (500)")
      ->check(CLI::Range(1, 100000000));
  sub->add_option("--config", args->config, "DetectorOptions YAML");
  sub->add_option("--fusion-config", args->fusion_config, "FusionOptions YAML");
  sub->add_option("--map-config", args->map_config, "MapVerificationOptions YAML");
  sub->add_flag("--verbose", args->verbose,
                "Also print each frame's detections with their map verdicts, whether "
                "each active person's place is observed by the frame, and after each "
                "validation the clusters still pending (detections, span, looks)");
  sub->callback([args, exit_code] { *exit_code = RunFuse(*args); });
}

}  // namespace floorwatch::cli
