// Runs a function over the frames of a set of sequences on a few threads,
// in a deterministic way: each frame's output goes to its own slot, so the
// result does not depend on scheduling.
//
//   FW_ASSIGN_OR_RETURN(auto seqs, OpenDatasets({"out/test"}));
//   std::vector<FrameRef> refs = ListFrames(seqs, /*stride=*/1, /*max=*/0);
//   FW_RETURN_IF_ERROR(ForEachFrame(seqs, refs, 2, [&](int thread, size_t i,
//                                   const Sequence& seq, const Frame& frame) {
//     ... write results[i] ...
//     return absl::OkStatus();
//   }, progress, "detect"));
#ifndef FLOORWATCH_CORE_EVAL_FRAME_RUNNER_H_
#define FLOORWATCH_CORE_EVAL_FRAME_RUNNER_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/eval/matching.h"
#include "core/io/sequence.h"

namespace floorwatch {

using ProgressFn = std::function<void(const std::string& stage, size_t done, size_t total)>;

struct OpenedSequence {
  std::string dataset;  // the dataset folder's name (the --data argument's basename)
  Sequence sequence;
};

// Opens every sequence of every dataset (FindSequences); errors name the folder.
absl::StatusOr<std::vector<std::unique_ptr<OpenedSequence>>> OpenDatasets(
    const std::vector<std::string>& datasets);

struct FrameRef {
  size_t sequence = 0;  // index into the opened sequences
  size_t frame = 0;     // index into that sequence's frames
};

// Every `stride`-th frame of each sequence, at most `max_per_sequence` (0 = all).
std::vector<FrameRef> ListFrames(const std::vector<std::unique_ptr<OpenedSequence>>& sequences,
                                 int stride, size_t max_per_sequence);

using FrameFn = std::function<absl::Status(int thread, size_t index, const OpenedSequence& seq,
                                           const Frame& frame)>;

// Loads and processes refs[i] for every i on `threads` threads; returns the
// first error (by frame order) and stops early on errors.
absl::Status ForEachFrame(const std::vector<std::unique_ptr<OpenedSequence>>& sequences,
                          const std::vector<FrameRef>& refs, int threads, const FrameFn& fn,
                          const ProgressFn& progress = nullptr, const std::string& stage = "frames");

// The map-frame (x, y) of the people visible in a frame (labels, see
// VisiblePeople) that people.txt locates, with their visible pixels and
// ids when asked for.
std::vector<Eigen::Vector2d> VisiblePeopleXY(const Sequence& seq, const Frame& frame,
                                             const VisibilityOptions& options,
                                             std::vector<int>* pixels = nullptr,
                                             std::vector<int>* ids = nullptr,
                                             std::vector<ImageBox>* boxes = nullptr);

// The ground truth of a frame agrees with itself: every person its labels
// show as visible has a people.txt entry, and people.txt's map-frame
// positions have the frame's pose to be compared with detections.
// INVALID_ARGUMENT naming the frame and what is missing otherwise (scored
// as they are, such frames count their people as absent, silently).
absl::Status CheckGroundTruth(const Sequence& seq, const Frame& frame,
                              const VisibilityOptions& options);

// A progress bar on stderr ("stage [#####     ] 42/100"), redrawn in place
// when stderr is a terminal and every 10% otherwise.
ProgressFn StderrProgress();

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_EVAL_FRAME_RUNNER_H_
