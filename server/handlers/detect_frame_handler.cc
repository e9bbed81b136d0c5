// DetectFrame: one stateless frame on the worker pool (no session, no
// fusion); the map check runs when a known site is named and a pose given.
#include "absl/strings/str_cat.h"
#include "core/common/timer.h"
#include "server/convert.h"
#include "server/handlers/handlers.h"

namespace floorwatch::server {

grpc::ServerUnaryReactor* HandleDetectFrame(ServiceState* state, grpc::CallbackServerContext* ctx,
                                            const v1::DetectFrameRequest* request,
                                            v1::DetectFrameResponse* response) {
  grpc::ServerUnaryReactor* reactor = ctx->DefaultReactor();
  state->counters.detect_frame_calls.fetch_add(1);
  grpc::Status auth = state->CheckAuth(ctx);
  if (!auth.ok()) {
    reactor->Finish(auth);
    return reactor;
  }
  if (state->draining.load()) {
    reactor->Finish(grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down"));
    return reactor;
  }
  auto reject = [&](grpc::StatusCode code, const std::string& message) {
    state->counters.frames_rejected.fetch_add(1);
    reactor->Finish(grpc::Status(code, message));
    return reactor;
  };
  auto k = IntrinsicsFromProto(request->intrinsics());
  if (!k.ok()) return reject(grpc::StatusCode::INVALID_ARGUMENT, std::string(k.status().message()));
  Site* site = nullptr;
  if (!request->site_id().empty()) {
    auto it = state->sites.find(request->site_id());
    if (it == state->sites.end()) {
      return reject(grpc::StatusCode::NOT_FOUND,
                    absl::StrCat("site_id: unknown site/map id ", QuoteId(request->site_id())));
    }
    site = it->second.get();
  }
  const CameraIntrinsics intrinsics = *k;
  const auto received = std::chrono::steady_clock::now();
  state->FrameStarted();
  const bool queued = state->pool->TrySubmit([state, reactor, request, response, site, intrinsics,
                                              received](int worker) {
    const auto started = std::chrono::steady_clock::now();
    Stopwatch watch;
    grpc::Status status;
    auto frame = FrameFromProto(request->frame(), intrinsics, request->depth_scale(),
                                /*require_pose=*/false);
    if (!frame.ok()) {
      status = ToGrpcStatus(frame.status());
    } else {
      const double decode_ms = watch.Lap();
      DetectRequest dr;
      dr.keep_patches = request->frame().want_patches();
      auto result = state->detectors[worker]->Detect(*frame, dr);
      if (!result.ok()) {
        status = ToGrpcStatus(result.status());
      } else {
        const double detect_ms = watch.Lap();
        if (site != nullptr && frame->T_map_camera.has_value()) site->Verify(&result->detections);
        const double map_ms = watch.Lap();
        v1::FrameResult* out = response->mutable_result();
        DetectionResultToProto(*result, dr.keep_patches, out);
        v1::StageTimings* t = out->mutable_timings();
        t->set_decode_ms(decode_ms);
        if (t->detector_total_ms() == 0) t->set_detector_total_ms(detect_ms);
        t->set_map_check_ms(map_ms);
        t->set_queue_ms(std::chrono::duration<double, std::milli>(started - received).count());
        t->set_total_ms(std::chrono::duration<double, std::milli>(
                            std::chrono::steady_clock::now() - received)
                            .count());
        response->set_detector(state->detector_name);
      }
    }
    if (status.ok()) {
      state->counters.frames_processed.fetch_add(1);
    } else {
      state->counters.frames_rejected.fetch_add(1);
    }
    state->FrameDone();
    reactor->Finish(status);
  });
  if (!queued) {
    state->FrameDone();
    return reject(grpc::StatusCode::RESOURCE_EXHAUSTED, "server busy: worker queue is full");
  }
  return reactor;
}

}  // namespace floorwatch::server
