// The option files a user or an operator writes: the first byte picks
// what the input up to its first NUL is —
//   0: a detector config (detect/eval --config, the server's `detector:`);
//      when ValidateDetectorOptions accepts it, the detector runs with it
//      on a small synthetic frame (its promise: valid options never crash
//      PCL or exhaust memory);
//   1: fusion options (the server's `fusion:`, eval/fuse --fusion-config);
//      when valid, the detections after the NUL (x, y, dt, score as four
//      float32 each) go through the multi-view analyser, validated every
//      validation period;
//   2: map-verification options (the server's `map_verification:`);
//   3: a whole server config file (LoadServerConfig, ValidateServerConfig).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include <pcl/console/print.h>

#include "core/common/options_io.h"
#include "core/detect/detector.h"
#include "core/fusion/fusion.h"
#include "core/fusion/multi_view.h"
#include "core/map/map_verification.h"
#include "floorwatch/v1/options.pb.h"
#include "server/config.h"
#include "server/config.pb.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

const floorwatch::Frame& TestFrame() {
  static const auto* frame = new floorwatch::Frame(floorwatch::fuzz::SyntheticFrame(128, 106));
  return *frame;
}

void RunDetector(const std::string& yaml) {
  floorwatch::v1::DetectorOptions options;
  const absl::Status parsed = floorwatch::MergeOptionsFromYaml(yaml, &options, "config");
  floorwatch::fuzz::Report("detector options", parsed);
  if (!parsed.ok()) return;
  const auto& models = floorwatch::fuzz::DefaultModels();
  const absl::Status valid =
      floorwatch::ValidateDetectorOptions(floorwatch::EffectiveDetectorOptions(options, models));
  floorwatch::fuzz::Report("validate", valid);
  if (!valid.ok()) return;
  auto det = floorwatch::CreateSupervoxelDetector(options, models);
  floorwatch::fuzz::Report("detect", det->Detect(TestFrame()));
  auto baseline = floorwatch::CreateBaselineDetector(options);
  floorwatch::fuzz::Report("baseline", baseline->Detect(TestFrame()));
}

void RunFusion(const std::string& yaml, std::string_view records) {
  floorwatch::v1::FusionOptions options;
  const absl::Status parsed = floorwatch::MergeOptionsFromYaml(yaml, &options, "fusion");
  floorwatch::fuzz::Report("fusion options", parsed);
  if (!parsed.ok()) return;
  const absl::Status valid = floorwatch::ValidateFusionOptions(options);
  floorwatch::fuzz::Report("validate", valid);
  if (!valid.ok()) return;
  floorwatch::MultiViewAnalyser analyser(options);
  double t = 0, next_validation = options.validation_period_s();
  for (size_t i = 0; i + 16 <= records.size(); i += 16) {
    float v[4];
    std::memcpy(v, records.data() + i, 16);
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) || !std::isfinite(v[3])) continue;
    // Detections come from frames within the sensor's range, timestamps
    // increase (the server refuses the rest before fusion).
    if (std::abs(v[0]) > 1e4f || std::abs(v[1]) > 1e4f) continue;
    t += std::min(60.0, std::abs(static_cast<double>(v[2])));
    analyser.Add({{v[0], v[1], 0.0}, t, "robot", v[3]});
    if (t >= next_validation) {
      (void)analyser.Validate(t);
      next_validation = t + options.validation_period_s();
    }
  }
  const size_t validated = analyser.Validate(t + options.max_age_s()).size();
  floorwatch::fuzz::Report(validated > 0 ? "fusion validated a cluster" : "fusion validated none",
                           absl::OkStatus());
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  floorwatch::fuzz::DefaultModels();
  TestFrame();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  auto [head, tail] = floorwatch::fuzz::SplitAtNul(data + 1, size - 1);
  const std::string yaml(head);
  switch (data[0] % 4) {
    case 0:
      RunDetector(yaml);
      break;
    case 1:
      RunFusion(yaml, tail);
      break;
    case 2: {
      floorwatch::v1::MapVerificationOptions options;
      const absl::Status parsed = floorwatch::MergeOptionsFromYaml(yaml, &options, "map_verification");
      floorwatch::fuzz::Report("map options", parsed);
      if (parsed.ok()) floorwatch::fuzz::Report("validate", floorwatch::ValidateMapVerificationOptions(options));
      break;
    }
    default: {
      floorwatch::server::ServerConfig config;
      const absl::Status loaded =
          floorwatch::server::LoadServerConfig(floorwatch::fuzz::WriteScratch("server.yaml", yaml), &config);
      floorwatch::fuzz::Report("server config", loaded);
      if (loaded.ok()) floorwatch::fuzz::Report("validate", floorwatch::server::ValidateServerConfig(config));
      break;
    }
  }
  return 0;
}
