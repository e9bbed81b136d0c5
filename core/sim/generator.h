// Whole simulated sequences and datasets in the floorwatch format
// (../shared/docs/dataset-format.md), and the presets of `floorwatch sim`.
//
// Presets (each one a function of the seed only; same seed -> byte-identical
// files):
//   demo        ONE patrol sequence in OUT: a Lab-B-like room, 150 frames.
//   part1       ONE static sequence in OUT: pedestal frames as the paper's
//               Part 1 — subjects x 12 lying poses x views (10 x 12 x 3 =
//               360) plus negative frames, each frame a new scene
//               (Lab A or apartment), each body its own id.
//   lab-a       a DATASET folder OUT/lab_a_patrol_N (4 patrols x 1000 frames).
//   lab-b       a DATASET folder OUT/lab_b_patrol_N (4 patrols x 600 frames).
//   apartments  a DATASET folder OUT/apartment_N (6 patrols x 600 frames).
// --frames overrides the frames per sequence (part1: the total), --sequences
// the number of sequences of a dataset preset.
//
//   SimRequest req;
//   req.preset = "demo"; req.seed = 1; req.out = "out/demo";
//   FW_RETURN_IF_ERROR(RunPreset(req, &std::cerr));
#ifndef FLOORWATCH_CORE_SIM_GENERATOR_H_
#define FLOORWATCH_CORE_SIM_GENERATOR_H_

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/sim/body.h"
#include "core/sim/scene.h"
#include "floorwatch/v1/sim_options.pb.h"

namespace floorwatch::sim {

struct SimRequest {
  std::string preset;
  uint64_t seed = 1;
  std::string out;
  int frames = 0;      // 0 = the preset's default
  int sequences = 0;   // 0 = the preset's default
  bool preview = false;  // also write <sequence>/preview/*.png
  v1::SimOptions options;
};

// The names of the presets, for --help.
std::vector<std::string> PresetNames();

// Writes the preset's sequence(s). A progress bar goes to `progress` when
// not null. INVALID_ARGUMENT for an unknown preset or bad options,
// NOT_FOUND when the body mesh cannot be found, INTERNAL on write errors.
// `progress_tty`: redraw one progress line in place (a terminal); otherwise
// write a line at each tenth, so that logs stay short.
absl::Status RunPreset(const SimRequest& request, std::ostream* progress, bool progress_tty = true);

// The options a preset runs with: the request's, plus what the preset sets
// itself where the request leaves it unset (demo: the sensor pitched 8
// degrees down). What `floorwatch sim --print-config` prints, with the
// declared defaults filled in.
v1::SimOptions PresetOptions(const SimRequest& request);

// Where the MakeHuman files are: options.body().mesh_dir() when set, else
// ../shared/data/meshes/makehuman relative to the working directory or the
// source tree. NOT_FOUND when none has base.obj.
absl::StatusOr<std::string> FindMeshDir(const v1::SimOptions& options);

// Progress over a whole run, printed as a bar with frames/s.
class Progress {
 public:
  // `tty`: redraw one line in place; otherwise one line at each tenth.
  Progress(std::ostream* out, int total, bool tty = true);
  void Step(int n = 1);
  void Done();

 private:
  void Print();
  std::ostream* out_;
  int total_;
  bool tty_;
  int done_ = 0;
  int last_tenth_ = -1;
  double start_s_;
  double last_print_s_ = -1;
};

// One patrol sequence in `dir`: scene of `kind` with options.patrol().people()
// fallen people, a planned path, `frames` frames, map, poses, labels, people.
absl::Status GeneratePatrol(EnvironmentKind kind, uint64_t seed, int frames, const std::string& dir,
                            const std::string& name, const v1::SimOptions& options,
                            const BodyModel& body, bool preview, Progress* progress);

// One static sequence of pedestal frames in `dir` (`frames` <= 0: subjects x
// 12 x views plus negatives).
absl::Status GenerateStatic(uint64_t seed, int frames, const std::string& dir, const std::string& name,
                            const v1::SimOptions& options, const BodyModel& body, bool preview,
                            Progress* progress);

}  // namespace floorwatch::sim

#endif  // FLOORWATCH_CORE_SIM_GENERATOR_H_
