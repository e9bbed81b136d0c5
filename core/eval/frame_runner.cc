#include "core/eval/frame_runner.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

#include "absl/strings/str_cat.h"
#include "core/common/status_macros.h"

namespace floorwatch {

absl::StatusOr<std::vector<std::unique_ptr<OpenedSequence>>> OpenDatasets(
    const std::vector<std::string>& datasets) {
  std::vector<std::unique_ptr<OpenedSequence>> out;
  for (const std::string& d : datasets) {
    FW_ASSIGN_OR_RETURN(std::vector<std::string> dirs, FindSequences(d));
    std::string name = std::filesystem::path(d).lexically_normal().filename().string();
    if (name.empty()) name = std::filesystem::path(d).lexically_normal().parent_path().filename().string();
    for (const std::string& dir : dirs) {
      auto seq = Sequence::Open(dir);
      if (!seq.ok()) return seq.status();
      out.push_back(std::make_unique<OpenedSequence>(OpenedSequence{name, std::move(*seq)}));
    }
  }
  return out;
}

std::vector<FrameRef> ListFrames(const std::vector<std::unique_ptr<OpenedSequence>>& sequences,
                                 int stride, size_t max_per_sequence) {
  std::vector<FrameRef> refs;
  stride = std::max(stride, 1);
  for (size_t s = 0; s < sequences.size(); ++s) {
    size_t taken = 0;
    for (size_t f = 0; f < sequences[s]->sequence.size(); f += stride) {
      if (max_per_sequence > 0 && taken >= max_per_sequence) break;
      refs.push_back({s, f});
      ++taken;
    }
  }
  return refs;
}

absl::Status ForEachFrame(const std::vector<std::unique_ptr<OpenedSequence>>& sequences,
                          const std::vector<FrameRef>& refs, int threads, const FrameFn& fn,
                          const ProgressFn& progress, const std::string& stage) {
  threads = std::max(1, std::min<int>(threads, static_cast<int>(std::max<size_t>(refs.size(), 1))));
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::vector<absl::Status> errors(refs.size());
  std::mutex progress_mu;
  auto worker = [&](int thread) {
    while (!failed.load()) {
      const size_t i = next.fetch_add(1);
      if (i >= refs.size()) break;
      const OpenedSequence& seq = *sequences[refs[i].sequence];
      auto frame = seq.sequence.LoadFrame(refs[i].frame);
      absl::Status s = frame.ok() ? fn(thread, i, seq, *frame) : frame.status();
      if (!s.ok()) {
        errors[i] = s;
        failed.store(true);
      }
      const size_t d = done.fetch_add(1) + 1;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mu);
        progress(stage, d, refs.size());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
  for (const absl::Status& s : errors) {
    if (!s.ok()) return s;
  }
  return absl::OkStatus();
}

std::vector<Eigen::Vector2d> VisiblePeopleXY(const Sequence& seq, const Frame& frame,
                                             const VisibilityOptions& options,
                                             std::vector<int>* pixels, std::vector<int>* ids,
                                             std::vector<ImageBox>* boxes) {
  std::vector<Eigen::Vector2d> xy;
  if (pixels) pixels->clear();
  if (ids) ids->clear();
  if (boxes) boxes->clear();
  const PointCloud cloud = FrameCloud(frame);
  for (const auto& [id, n] : VisiblePeopleWithPixels(cloud, options)) {
    for (const PersonLocation& p : seq.people()) {
      if (p.id != id) continue;
      xy.emplace_back(p.x, p.y);
      if (pixels) pixels->push_back(n);
      if (ids) ids->push_back(id);
      if (boxes) boxes->push_back(PersonImageBox(cloud, id, options));
    }
  }
  return xy;
}

absl::Status CheckGroundTruth(const Sequence& seq, const Frame& frame,
                              const VisibilityOptions& options) {
  if (!frame.labels) return absl::OkStatus();
  const std::string& labels = frame.labels_source.empty() ? frame.source : frame.labels_source;
  const PointCloud cloud = FrameCloud(frame);
  for (const auto& [id, n] : VisiblePeopleWithPixels(cloud, options)) {
    bool located = false;
    for (const PersonLocation& p : seq.people()) located |= p.id == id;
    if (!located) {
      return absl::InvalidArgumentError(absl::StrCat(
          labels, ": the labels show person ", id, " (", n,
          " pixels) but the sequence's people.txt has no line for it"));
    }
    if (!frame.T_map_camera) {
      return absl::InvalidArgumentError(absl::StrCat(
          frame.source, ": person ", id,
          " is visible but the frame has no pose: people.txt is in the map frame (add poses.txt)"));
    }
  }
  return absl::OkStatus();
}

ProgressFn StderrProgress() {
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  auto last_decile = std::make_shared<int>(-1);
  auto last_stage = std::make_shared<std::string>();
  return [tty, last_decile, last_stage](const std::string& stage, size_t done, size_t total) {
    if (total == 0) return;
    if (stage != *last_stage) {
      *last_stage = stage;
      *last_decile = -1;
    }
    const int decile = static_cast<int>(10 * done / total);
    if (!tty && decile == *last_decile && done != total) return;
    *last_decile = decile;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done / total);
    std::string bar(filled, '#');
    bar.resize(kWidth, ' ');
    std::fprintf(stderr, "%s%-24s [%s] %zu/%zu%s", tty ? "\r" : "", stage.c_str(), bar.c_str(),
                 done, total, (!tty || done == total) ? "\n" : "");
    std::fflush(stderr);
  };
}

}  // namespace floorwatch
