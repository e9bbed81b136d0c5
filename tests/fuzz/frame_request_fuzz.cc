// A DetectFrame request as the server decodes it
// (server/handlers/detect_frame_handler.cc): the bytes parsed as
// v1::DetectFrameRequest, its intrinsics and frame converted, the frame run
// through the single-view detector with models/default, its result encoded
// and, when it has a pose, checked against a small occupancy map. Whatever a
// client sends must end as a result or a status, never a crash.
#include <cstddef>
#include <cstdint>
#include <memory>

#include <pcl/console/print.h>

#include "core/detect/detector.h"
#include "core/map/map_verification.h"
#include "floorwatch/v1/detector.pb.h"
#include "server/convert.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

floorwatch::DetectorInterface* Detector() {
  static auto* det =
      floorwatch::CreateSupervoxelDetector(floorwatch::v1::DetectorOptions(), floorwatch::fuzz::DefaultModels())
          .release();
  return det;
}

// A 6 x 6 m map around the synthetic scene: free, with the cabinet occupied.
const floorwatch::MapVerifier& Verifier() {
  static const floorwatch::MapVerifier* verifier = [] {
    floorwatch::OccupancyMap map;
    map.resolution = 0.05;
    map.width = 120;
    map.height = 120;
    map.origin_x = -1.0;
    map.origin_y = -3.0;
    map.data.assign(static_cast<size_t>(map.width) * map.height, floorwatch::OccupancyMap::kFree);
    for (int y = 0; y < map.height; ++y) {
      for (int x = 0; x < map.width; ++x) {
        const double mx = map.origin_x + (x + 0.5) * map.resolution;
        const double my = map.origin_y + (y + 0.5) * map.resolution;
        if (mx > 2.4 && mx < 2.9 && my > 0.7 && my < 1.2) map.at(x, y) = floorwatch::OccupancyMap::kOccupied;
      }
    }
    auto v = floorwatch::MapVerifier::Create(std::move(map), floorwatch::v1::MapVerificationOptions());
    if (!v.ok()) std::abort();
    return new floorwatch::MapVerifier(*std::move(v));
  }();
  return *verifier;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  Detector();
  Verifier();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  floorwatch::v1::DetectFrameRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;
  auto k = floorwatch::server::IntrinsicsFromProto(request.intrinsics());
  floorwatch::fuzz::Report("intrinsics", k);
  if (!k.ok()) return 0;
  auto frame = floorwatch::server::FrameFromProto(request.frame(), *k, request.depth_scale(),
                                                  /*require_pose=*/false);
  floorwatch::fuzz::Report("frame", frame);
  if (!frame.ok()) return 0;
  floorwatch::DetectRequest dr;
  dr.keep_patches = request.frame().want_patches();
  auto result = Detector()->Detect(*frame, dr);
  floorwatch::fuzz::Report("detect", result);
  if (!result.ok()) return 0;
  if (frame->T_map_camera.has_value()) Verifier().VerifyAll(&result->detections);
  floorwatch::v1::FrameResult out;
  floorwatch::server::DetectionResultToProto(*result, dr.keep_patches, &out);
  (void)out.SerializeAsString();
  return 0;
}
