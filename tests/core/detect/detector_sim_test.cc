// End to end on simulated frames: the simulator's static preset (people lying
// on the floor, labelled), through the detector without models (as training
// uses it) and the baseline.
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "core/detect/detector.h"
#include "core/features/feature_defs.h"
#include "core/io/sequence.h"
#include "core/sim/generator.h"

namespace floorwatch {
namespace {

TEST(DetectorSimTest, SimulatedStaticFramesGiveLabelledPersonPatches) {
  std::string tmpl = (std::filesystem::temp_directory_path() / "fw-detsim-XXXXXX").string();
  const std::string dir = ::mkdtemp(tmpl.data());
  sim::SimRequest req;
  req.preset = "part1";
  req.seed = 3;
  req.frames = 6;
  req.out = dir + "/part1";
  std::ostringstream progress;
  const absl::Status made = sim::RunPreset(req, &progress);
  ASSERT_TRUE(made.ok()) << made;
  auto seq = Sequence::Open(req.out);
  ASSERT_TRUE(seq.ok()) << seq.status();
  auto det = CreateSupervoxelDetector({}, {});
  auto baseline = CreateBaselineDetector({});
  int person_patches = 0, frames_with_floor = 0;
  for (size_t i = 0; i < seq->size(); ++i) {
    auto frame = seq->LoadFrame(i);
    ASSERT_TRUE(frame.ok()) << frame.status();
    DetectRequest r;
    r.keep_features = true;
    auto result = det->Detect(*frame, r);
    ASSERT_TRUE(result.ok()) << result.status();
    ASSERT_EQ(result->patch_features.size(), result->patches.size());
    for (const auto& f : result->patch_features) {
      ASSERT_EQ(f.size(), static_cast<size_t>(kPatchFeatureCount));
      for (float v : f) ASSERT_TRUE(std::isfinite(v));
    }
    for (const PatchResult& p : result->patches) person_patches += p.label != 0 && p.label_fraction >= 0.5f;
    frames_with_floor += std::abs(result->floor.normal.z()) > 0.99;
    EXPECT_TRUE(baseline->Detect(*frame).ok());
  }
  EXPECT_GT(person_patches, 10);
  EXPECT_GE(frames_with_floor, static_cast<int>(seq->size()) - 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace floorwatch
