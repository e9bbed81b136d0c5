// floorwatch info DATASET...: reads every sequence of the datasets and
// prints what it holds, frame by frame: points with a return, and, where a
// pose is given, the height of the floor in the map frame (which should be
// 0 m). A quick check that data is readable and its poses are right.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "client/commands.h"
#include "core/eval/matching.h"
#include "core/geometry/types.h"
#include "core/io/sequence.h"

namespace floorwatch::cli {
namespace {

// Height (map z) of the floor: the lowest 1 cm bin between -0.5 and 0.5 m
// holding at least 300 points and 1% of the frame's valid points (the floor
// is the lowest large surface; furniture tops above it may hold more
// points), refined as the median height of the points within 3 cm of it.
// NaN when no such bin exists (the floor is not in view).
double FloorHeight(const PointCloud& map_cloud) {
  constexpr int kBins = 100;
  int hist[kBins] = {0};
  size_t valid = 0;
  for (const auto& p : map_cloud.points) {
    if (!IsFinite(p)) continue;
    ++valid;
    if (p.z() < -0.5f || p.z() >= 0.5f) continue;
    ++hist[std::min(kBins - 1, static_cast<int>((p.z() + 0.5f) * 100.0f))];
  }
  const double need = std::max(300.0, 0.01 * valid);
  for (int b = 0; b < kBins; ++b) {
    if (hist[b] < need) continue;
    const float centre = -0.5f + (b + 0.5f) / 100.0f;
    std::vector<float> z;
    for (const auto& p : map_cloud.points) {
      if (IsFinite(p) && std::abs(p.z() - centre) <= 0.03f) z.push_back(p.z());
    }
    std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
    return z[z.size() / 2];
  }
  return std::numeric_limits<double>::quiet_NaN();
}

int RunInfo(const std::vector<std::string>& paths) {
  int failures = 0;
  for (const std::string& path : paths) {
    auto dirs = FindSequences(path);
    if (!dirs.ok()) {
      std::cerr << "floorwatch info: " << dirs.status().message() << "\n";
      ++failures;
      continue;
    }
    for (const std::string& dir : *dirs) {
      auto seq = Sequence::Open(dir);
      if (!seq.ok()) {
        std::cerr << "floorwatch info: " << seq.status().message() << "\n";
        ++failures;
        continue;
      }
      const SequenceInfo& info = seq->info();
      std::cout << absl::StrFormat(
          "%s: '%s' %s, %d frames, camera %dx%d fx=%.1f fy=%.1f, %d poses, %d people, map %s\n",
          dir, info.name, SequenceKindName(info.kind), seq->size(), info.camera.width,
          info.camera.height, info.camera.fx, info.camera.fy, seq->poses().size(),
          seq->people().size(),
          seq->map() ? absl::StrFormat("%dx%d @ %.3f m", seq->map()->width, seq->map()->height,
                                       seq->map()->resolution)
                     : std::string("none"));
      if (seq->size() == 0) {  // readable, but nothing to check or to run on
        std::cerr << "floorwatch info: " << dir << ": no frames (empty depth.txt?)\n";
        ++failures;
        continue;
      }
      // Ground truth: which people are visible (dataset-format.md's rule),
      // per frame and over the whole sequence.
      std::map<int, int> frames_visible;
      bool labelled = false;
      for (size_t i = 0; i < seq->size(); ++i) {
        auto frame = seq->LoadFrame(i);
        if (!frame.ok()) {
          std::cerr << "  " << frame.status().message() << "\n";
          ++failures;
          continue;
        }
        const PointCloud cloud = FrameCloud(*frame);
        const size_t valid = std::count_if(cloud.points.begin(), cloud.points.end(),
                                           [](const Eigen::Vector3f& p) { return IsFinite(p); });
        std::string floor = "no pose";
        if (frame->T_map_camera) {
          const double h = FloorHeight(TransformCloud(cloud, *frame->T_map_camera));
          floor = std::isnan(h) ? std::string("floor not in view")
                                : absl::StrFormat("floor at z = %+.3f m", h);
        }
        labelled = labelled || cloud.has_labels();
        std::string visible;
        for (const auto& [id, n] : VisiblePeopleWithPixels(cloud)) {
          ++frames_visible[id];
          absl::StrAppendFormat(&visible, "%s%d (%d px)", visible.empty() ? ", visible: " : ", ", id, n);
        }
        std::cout << absl::StrFormat("  %10.3f  %-28s %dx%d, %7d points, %s%s\n", frame->timestamp,
                                     seq->frames()[i].path, cloud.width, cloud.height, valid,
                                     floor, visible);
      }
      if (labelled) {
        std::string per;
        for (const auto& [id, n] : frames_visible) absl::StrAppendFormat(&per, " %d: %d frames;", id, n);
        std::cout << absl::StrFormat("  people visible in some frame: %d of %d (people.txt)%s\n",
                                     frames_visible.size(), seq->people().size(),
                                     per.empty() ? "" : absl::StrCat(" —", per));
      }
    }
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

void RegisterInfoCommand(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand("info", "Read sequences and print what they hold, frame by frame");
  auto paths = std::make_shared<std::vector<std::string>>();
  sub->add_option("datasets", *paths, "Sequence or dataset folders")->required();
  sub->callback([paths, exit_code] { *exit_code = RunInfo(*paths); });
}

}  // namespace floorwatch::cli
