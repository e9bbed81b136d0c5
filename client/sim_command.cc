// floorwatch sim: makes simulated Kinect v2 data in the floorwatch dataset
// format (core/sim/generator.h): patrols of a robot through Lab-A-like,
// Lab-B-like and apartment scenes, and Part-1-like static pedestal frames.
#include <cstdint>
#include <iostream>
#include <string>

#include <unistd.h>

#include "absl/strings/str_join.h"
#include "client/commands.h"
#include "core/common/options_io.h"
#include "core/sim/generator.h"

namespace floorwatch::cli {

void RegisterSimCommand(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand(
      "sim",
      "Simulate a Kinect v2 on a patrolling robot (depth, labels, poses, people, map).\n"
      "Presets: demo (ONE Lab-B-like patrol sequence in OUT, 150 frames, < 30 s),\n"
      "  part1 (ONE static sequence in OUT: 10 subjects x 15 floor poses x 3 views + 15% negatives),\n"
      "  lab-a (DATASET folder OUT/lab_a_patrol_N: 4 x 1000 frames),\n"
      "  lab-b (DATASET folder OUT/lab_b_patrol_N: 4 x 600 frames),\n"
      "  apartments (DATASET folder OUT/apartment_N: 6 x 600 frames).\n"
      "Same seed -> byte-identical files.");
  struct Args {
    std::string preset = "demo";
    uint64_t seed = 1;
    std::string out;
    int frames = 0;
    int sequences = 0;
    std::string config;
    bool preview = false;
    bool print_config = false;
  };
  auto args = std::make_shared<Args>();
  sub->add_option("--preset", args->preset, "demo | part1 | lab-a | lab-b | apartments")
      ->capture_default_str();
  // CLI11 would wrap -1 and saturate 2^64 and beyond to the same seed.
  sub->add_option("--seed", args->seed, "random seed, 0..2^63 (everything follows from it)")
      ->capture_default_str()
      ->check(CLI::Range(static_cast<uint64_t>(0), static_cast<uint64_t>(1) << 63));
  sub->add_option("--out", args->out, "output folder (a sequence or a dataset, see above)");
  // Bounded so a typo cannot fill the disk (a Kinect v2 frame with its
  // labels is ~220 kB: 100,000 frames are ~22 GB).
  sub->add_option("--frames", args->frames,
                  "frames per sequence (part1: total frames); 0 = the preset's default (at most 100000)")
      ->check(CLI::Range(0, 100000));
  sub->add_option("--sequences", args->sequences, "sequences of a dataset preset; 0 = default (at most 1000)")
      ->check(CLI::Range(0, 1000));
  sub->add_option("--config", args->config,
                  "YAML file overriding floorwatch.v1.SimOptions fields (unknown key = error)");
  sub->add_flag("--preview", args->preview,
                "also write PNG previews in <sequence>/preview/ (frames, patrol map)");
  sub->add_flag("--print-config", args->print_config, "print the effective options as JSON and exit");
  sub->callback([args, exit_code] {
    floorwatch::sim::SimRequest req;
    req.preset = args->preset;
    req.seed = args->seed;
    req.out = args->out;
    req.frames = args->frames;
    req.sequences = args->sequences;
    req.preview = args->preview;
    if (!args->config.empty()) {
      const absl::Status s = MergeOptionsFromYamlFile(args->config, &req.options);
      if (!s.ok()) {
        std::cerr << "floorwatch sim: " << s.message() << "\n";
        *exit_code = 2;
        return;
      }
    }
    if (args->print_config) {
      std::cout << OptionsToJson(floorwatch::sim::PresetOptions(req)) << "\n";
      *exit_code = 0;
      return;
    }
    if (req.out.empty()) {
      std::cerr << "floorwatch sim: --out is required\n";
      *exit_code = 2;
      return;
    }
    const absl::Status s = floorwatch::sim::RunPreset(req, &std::cerr, ::isatty(STDERR_FILENO) != 0);
    if (!s.ok()) {
      std::cerr << "\nfloorwatch sim: " << s.message()
                << (s.code() == absl::StatusCode::kInvalidArgument && !args->config.empty()
                        ? " (options from --config " + args->config + ")"
                        : "")
                << "\n";
      *exit_code = s.code() == absl::StatusCode::kInvalidArgument ? 2 : 1;
      return;
    }
    *exit_code = 0;
  });
}

}  // namespace floorwatch::cli
