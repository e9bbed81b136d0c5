// Patrol: one robot's session. The reactor reads one message, answers it,
// and only then reads the next, so each stream has at most one frame in
// the server (bounded memory per session; a slow robot or a slow reader
// holds back only its own stream). Frames run on the shared worker pool.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include "absl/strings/str_cat.h"
#include "core/common/timer.h"
#include "core/geometry/types.h"
#include "server/convert.h"
#include "server/handlers/handlers.h"

namespace floorwatch::server {
namespace {

void PersonToProto(const Person& p, const std::string& alert_id, v1::ValidatedPerson* out) {
  out->set_alert_id(alert_id);
  out->mutable_position()->set_x(p.location.x());
  out->mutable_position()->set_y(p.location.y());
  out->mutable_position()->set_z(p.location.z());
  out->set_num_detections(p.detection_count);
  // Detections per second of this run's sensor time (an adopted alert's
  // earlier detections have no time in this clock; before this run detects
  // it, its times are unknown: 0).
  const bool seen = std::isfinite(p.first_seen) && std::isfinite(p.last_seen);
  const double span = seen ? p.last_seen - p.first_seen : 0.0;
  const int counted = p.detection_count - p.carried_detections;
  out->set_frequency_hz(span > 0 ? counted / span : 0.0);
  out->set_first_seen_s(seen ? p.first_seen : 0.0);
  out->set_last_seen_s(seen ? p.last_seen : 0.0);
  for (const std::string& r : p.robot_ids) out->add_robot_ids(r);
}

// The stream carries serialised messages (the service registers Patrol as
// a raw method, server/service.h): a message that does not parse as a
// PatrolRequest (bad wire format, a string that is not UTF-8) is then
// INVALID_ARGUMENT, where the typed API reports it to the reactor exactly as
// the client's end of stream (ok = false) and the robot would get OK.
class PatrolReactor final : public grpc::ServerBidiReactor<grpc::ByteBuffer, grpc::ByteBuffer>,
                            public IdleStream {
 public:
  PatrolReactor(ServiceState* state, grpc::CallbackServerContext* ctx) : state_(state), ctx_(ctx) {
    state_->RegisterStream(this);  // before mu_: the watchdog takes streams_mu, then mu_
    std::lock_guard<std::mutex> lock(mu_);
    grpc::Status auth = state_->CheckAuth(ctx);
    if (!auth.ok()) {
      FinishLocked(auth);
    } else if (state_->draining.load()) {
      FinishLocked(grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down"));
    } else {
      StartReadLocked();
    }
  }

  void OnReadDone(bool ok) override {
    std::lock_guard<std::mutex> lock(mu_);
    reading_ = false;
    if (finished_) return;
    if (!ok) {  // the robot closed its side (or the call was cancelled)
      if (session_open_ && !cancelled_ && !ctx_->IsCancelled()) {
        // The end of this robot's patrol: the site's pending validation
        // (Site::EndPatrol), its events logged before subscribers see them.
        auto ended = site_->EndPatrol(
            robot_id_, site_->active_sessions().load() - 1,
            [&](const std::vector<AlertEvent>& events) -> absl::Status {
              // A log failure keeps the events for the site's next append
              // (PublishEvents); the patrol still ends cleanly.
              state_->PublishEvents(site_->id(), events).status().IgnoreError();
              return absl::OkStatus();
            });
        if (!ended.ok()) {
          FinishLocked(ToGrpcStatus(ended.status()));
          return;
        }
      }
      FinishLocked(grpc::Status::OK);
      return;
    }
    if (state_->draining.load()) {
      FinishLocked(grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down"));
      return;
    }
    request_.Clear();
    if (!grpc::SerializationTraits<v1::PatrolRequest>::Deserialize(&read_buffer_, &request_).ok()) {
      Reject(grpc::StatusCode::INVALID_ARGUMENT,
             "a PatrolRequest could not be parsed (not the protobuf wire format of "
             "floorwatch.v1.PatrolRequest, or a string field that is not UTF-8)");
      return;
    }
    switch (request_.message_case()) {
      case v1::PatrolRequest::kStart:
        HandleStartLocked(request_.start());
        return;
      case v1::PatrolRequest::kFrame:
        HandleFrameLocked();
        return;
      default:
        Reject(grpc::StatusCode::INVALID_ARGUMENT, "PatrolRequest has neither start nor frame");
        return;
    }
  }

  void OnWriteDone(bool ok) override {
    std::lock_guard<std::mutex> lock(mu_);
    busy_ = false;
    writing_ = false;
    if (finished_) return;
    if (!ok || cancelled_) {
      FinishLocked(grpc::Status(grpc::StatusCode::CANCELLED, "stream closed"));
    } else if (state_->draining.load()) {
      FinishLocked(grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down"));
    } else {
      StartReadLocked();
    }
  }

  void OnCancel() override {
    std::lock_guard<std::mutex> lock(mu_);
    cancelled_ = true;
    if (!busy_) FinishLocked(grpc::Status(grpc::StatusCode::CANCELLED, "cancelled"));
  }

  void OnDone() override {
    state_->UnregisterStream(this);
    ReleaseSession();
    // A worker (ProcessFrame) may have called Finish under mu_ and not yet
    // released it; gRPC runs a bidi reactor's OnDone on another thread, so
    // wait for that unlock before the reactor is freed.
    { std::lock_guard<std::mutex> lock(mu_); }
    delete this;
  }

  // The idle watchdog (session_idle_timeout_s): ends the stream when it has
  // waited longer than `timeout` for the client's next message.
  // It also ends a stream whose client has not taken a response for longer
  // than `timeout` (a client alive but no longer reading: HTTP/2 flow
  // control holds the write, and the session would hold one of
  // max_sessions for ever): the call is cancelled, so the client sees
  // CANCELLED, and the session is released.
  void ExpireIfIdle(std::chrono::steady_clock::time_point now,
                    std::chrono::steady_clock::duration timeout) override {
    std::unique_lock<std::mutex> lock(mu_);
    if (finished_) return;
    if (writing_ && !write_expired_ && now - write_started_ > timeout) {
      write_expired_ = true;
      state_->counters.sessions_idle_expired.fetch_add(1);
      // Outside mu_: gRPC may run OnCancel on this thread. The reactor
      // cannot be freed meanwhile: the watchdog holds streams_mu, which
      // OnDone takes (UnregisterStream) before deleting it.
      lock.unlock();
      ctx_->TryCancel();  // OnCancel and OnWriteDone(false) end the stream
      return;
    }
    if (busy_ || !reading_ || now - read_started_ <= timeout) return;
    state_->counters.sessions_idle_expired.fetch_add(1);
    FinishLocked(grpc::Status(
        grpc::StatusCode::DEADLINE_EXCEEDED,
        absl::StrCat("no message for ", state_->config.session_idle_timeout_s(),
                     " s (session_idle_timeout_s): the session is closed; open a new Patrol stream")));
  }

  void EndIfWaiting() override {
    std::lock_guard<std::mutex> lock(mu_);
    if (finished_ || busy_ || !reading_) return;
    FinishLocked(grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down"));
  }

 private:
  void StartWriteLocked() {
    writing_ = true;
    write_started_ = std::chrono::steady_clock::now();
    bool own = false;
    write_buffer_.Clear();
    if (!grpc::SerializationTraits<v1::PatrolResponse>::Serialize(response_, &write_buffer_, &own).ok()) {
      writing_ = false;
      busy_ = false;
      FinishLocked(grpc::Status(grpc::StatusCode::INTERNAL, "could not serialise a PatrolResponse"));
      return;
    }
    StartWrite(&write_buffer_);
  }

  void StartReadLocked() {
    reading_ = true;
    read_started_ = std::chrono::steady_clock::now();
    StartRead(&read_buffer_);
  }

  // The session stops counting as active before its final status is sent:
  // a robot that has seen its stream finish and then ends another robot's
  // patrol on the site must find it gone (ServiceTest.TheEndOfAPatrol...).
  // It is counted destroyed first, so whoever sees the active count drop
  // also sees the destroyed count rise (ServiceTest.CancelledStream...).
  void ReleaseSession() {
    if (session_open_ && !released_.exchange(true)) {
      site_->EndSession(robot_id_);
      state_->counters.sessions_destroyed.fetch_add(1);
      state_->active_sessions.fetch_sub(1);
      site_->active_sessions().fetch_sub(1);
    }
  }

  void FinishLocked(const grpc::Status& status) {
    if (finished_) return;
    finished_ = true;
    ReleaseSession();
    Finish(status);
  }

  void Reject(grpc::StatusCode code, const std::string& message) {
    state_->counters.frames_rejected.fetch_add(1);
    FinishLocked(grpc::Status(code, message));
  }

  void HandleStartLocked(const v1::SessionStart& start) {
    if (session_open_) {
      Reject(grpc::StatusCode::FAILED_PRECONDITION, "second SessionStart in one Patrol stream");
      return;
    }
    if (start.robot_id().empty() || start.robot_id().size() > 128) {
      Reject(grpc::StatusCode::INVALID_ARGUMENT,
             absl::StrCat("start.robot_id must be 1..128 bytes, got ", start.robot_id().size()));
      return;
    }
    if (HasControlByte(start.robot_id())) {
      Reject(grpc::StatusCode::INVALID_ARGUMENT,
             "start.robot_id must not hold control characters (it is stored in the alert log)");
      return;
    }
    auto site = state_->sites.find(start.site_id());
    if (site == state_->sites.end()) {
      Reject(grpc::StatusCode::NOT_FOUND,
             absl::StrCat("start.site_id: unknown site/map id ", QuoteId(start.site_id())));
      return;
    }
    auto k = IntrinsicsFromProto(start.intrinsics());
    if (!k.ok()) {
      Reject(grpc::StatusCode::INVALID_ARGUMENT, absl::StrCat("start.", k.status().message()));
      return;
    }
    // The range every frame is checked against (ValidateDepthScale), checked
    // here so that a session that could take no frame is refused at its start.
    const double scale = start.depth_scale() == 0 ? 0.001 : start.depth_scale();
    if (absl::Status s = ValidateDepthScale(scale); !s.ok()) {
      Reject(grpc::StatusCode::INVALID_ARGUMENT, absl::StrCat("start.", s.message()));
      return;
    }
    // The smallest frame of these intrinsics (a 16-bit depth image and the
    // message around it: timestamp, pose, field tags, under 128 bytes) must
    // fit the server's message limit, or no frame of the session could arrive.
    constexpr uint64_t kFrameEnvelopeBytes = 128;
    const uint64_t min_frame_bytes =
        2ull * static_cast<uint64_t>(k->width) * k->height + kFrameEnvelopeBytes;
    if (min_frame_bytes > state_->config.max_frame_bytes()) {
      Reject(grpc::StatusCode::RESOURCE_EXHAUSTED,
             absl::StrCat("start.intrinsics: a ", k->width, "x", k->height, " depth frame is ",
                          min_frame_bytes, " bytes, above max_frame_bytes = ",
                          state_->config.max_frame_bytes()));
      return;
    }
    if (state_->active_sessions.fetch_add(1) >= state_->config.max_sessions()) {
      state_->active_sessions.fetch_sub(1);
      Reject(grpc::StatusCode::RESOURCE_EXHAUSTED,
             absl::StrCat("too many sessions (max_sessions = ", state_->config.max_sessions(), ")"));
      return;
    }
    if (absl::Status begun = site->second->BeginSession(start.robot_id()); !begun.ok()) {
      state_->active_sessions.fetch_sub(1);
      Reject(grpc::StatusCode::ALREADY_EXISTS, std::string(begun.message()));
      return;
    }
    session_open_ = true;
    site_ = site->second.get();
    site_->active_sessions().fetch_add(1);
    state_->counters.sessions_created.fetch_add(1);
    robot_id_ = start.robot_id();
    intrinsics_ = *k;
    depth_scale_ = scale;
    const double fps = state_->config.max_fps();
    tokens_ = std::max(2.0, fps);
    last_refill_ = std::chrono::steady_clock::now();

    response_.Clear();
    v1::SessionStarted* started = response_.mutable_started();
    started->set_session_id(absl::StrCat(state_->run_id, "-", state_->next_session.fetch_add(1)));
    started->set_site_id(site_->id());
    started->set_detector(state_->detector_name);
    started->set_max_fps(fps);
    started->set_max_frame_bytes(state_->config.max_frame_bytes());
    busy_ = true;
    StartWriteLocked();
  }

  // Token bucket: max_fps frames per second sustained, bursts of max(2, max_fps).
  bool TakeRateToken() {
    const double fps = state_->config.max_fps();
    if (fps <= 0) return true;
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last_refill_).count();
    last_refill_ = now;
    tokens_ = std::min(std::max(2.0, fps), tokens_ + dt * fps);
    if (tokens_ < 1.0) return false;
    tokens_ -= 1.0;
    return true;
  }

  void HandleFrameLocked() {
    if (!session_open_) {
      Reject(grpc::StatusCode::FAILED_PRECONDITION,
             "frame before SessionStart: the first PatrolRequest must be `start`");
      return;
    }
    const double t = request_.frame().timestamp_s();
    if (!std::isfinite(t)) {
      Reject(grpc::StatusCode::INVALID_ARGUMENT, "frame.timestamp_s is not finite");
      return;
    }
    if (have_timestamp_ && t <= last_timestamp_) {
      Reject(grpc::StatusCode::INVALID_ARGUMENT,
             absl::StrCat("frame.timestamp_s ", t, " is not after the previous frame's ",
                          last_timestamp_, " (timestamps must increase)"));
      return;
    }
    if (!TakeRateToken()) {
      Reject(grpc::StatusCode::RESOURCE_EXHAUSTED,
             absl::StrCat("frame rate above max_fps = ", state_->config.max_fps()));
      return;
    }
    have_timestamp_ = true;
    last_timestamp_ = t;
    auto frame = std::make_shared<v1::Frame>(std::move(*request_.mutable_frame()));
    const auto received = std::chrono::steady_clock::now();
    busy_ = true;
    state_->FrameStarted();
    const bool queued = state_->pool->TrySubmit(
        [this, frame, received](int worker) { ProcessFrame(worker, *frame, received); });
    if (!queued) {
      busy_ = false;
      state_->FrameDone();
      Reject(grpc::StatusCode::RESOURCE_EXHAUSTED, "server busy: worker queue is full");
    }
  }

  void ProcessFrame(int worker, const v1::Frame& in, std::chrono::steady_clock::time_point received) {
    const auto started = std::chrono::steady_clock::now();
    v1::PatrolResponse response;
    grpc::Status status = Compute(worker, in, response.mutable_frame());
    v1::StageTimings* t = response.mutable_frame()->mutable_timings();
    t->set_queue_ms(std::chrono::duration<double, std::milli>(started - received).count());
    t->set_total_ms(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - received)
            .count());
    std::lock_guard<std::mutex> lock(mu_);
    state_->FrameDone();
    if (cancelled_) {
      busy_ = false;
      FinishLocked(grpc::Status(grpc::StatusCode::CANCELLED, "cancelled"));
      return;
    }
    if (!status.ok()) {
      busy_ = false;
      state_->counters.frames_rejected.fetch_add(1);
      FinishLocked(status);
      return;
    }
    state_->counters.frames_processed.fetch_add(1);
    response_ = std::move(response);
    StartWriteLocked();  // busy_ stays true until OnWriteDone
  }

  grpc::Status Compute(int worker, const v1::Frame& in, v1::FrameResult* out) {
    Stopwatch watch;
    auto frame = FrameFromProto(in, intrinsics_, depth_scale_, /*require_pose=*/true);
    if (!frame.ok()) return ToGrpcStatus(frame.status());
    const double decode_ms = watch.Lap();
    DetectRequest request;
    request.keep_patches = in.want_patches();
    auto result = state_->detectors[worker]->Detect(*frame, request);
    if (!result.ok()) return ToGrpcStatus(result.status());
    const double detect_ms = watch.Lap();
    // The events are logged under the site's lock: with several robots on
    // one site, the log keeps the fusion's order (a person's CONFIRMED is
    // never logged after its CLEARED).
    // When the log refuses them, the events are kept and logged before the
    // site's next ones (PublishEvents), and the frame is still answered,
    // without them and with a diagnostic: detection goes on while the alert
    // log's disk is full.
    std::vector<v1::AlertEvent> logged;
    absl::Status log_error;
    auto fused = site_->AddFrame(robot_id_, *frame, intrinsics_, result->detections,
                                 [&](const std::vector<AlertEvent>& events) -> absl::Status {
                                   auto stored = state_->PublishEvents(site_->id(), events);
                                   if (!stored.ok()) {
                                     log_error = stored.status();
                                     return absl::OkStatus();
                                   }
                                   logged = std::move(*stored);
                                   return absl::OkStatus();
                                 });
    if (!fused.ok()) return ToGrpcStatus(fused.status());
    const double fusion_ms = watch.Lap();  // includes logging this frame's alert events
    result->detections = std::move(fused->verified);
    DetectionResultToProto(*result, in.want_patches(), out);
    out->set_frame_index(frame_index_++);
    for (v1::AlertEvent& e : logged) *out->add_alerts() = std::move(e);
    for (std::string& d : fused->diagnostics) out->add_diagnostics(std::move(d));
    if (!log_error.ok()) out->add_diagnostics(std::string(log_error.message()));
    for (const Person& p : fused->people) {
      PersonToProto(p, state_->AlertId(site_->id(), p.id), out->add_people());
    }
    v1::StageTimings* t = out->mutable_timings();
    t->set_decode_ms(decode_ms);
    if (t->detector_total_ms() == 0) t->set_detector_total_ms(detect_ms);
    t->set_fusion_ms(fusion_ms);  // includes the map check, which the fusion runs
    return grpc::Status::OK;
  }

  ServiceState* const state_;
  grpc::CallbackServerContext* const ctx_;
  std::mutex mu_;
  v1::PatrolRequest request_;
  v1::PatrolResponse response_;
  grpc::ByteBuffer read_buffer_;   // the next PatrolRequest, serialised
  grpc::ByteBuffer write_buffer_;  // response_, serialised
  bool finished_ = false;
  bool cancelled_ = false;
  bool busy_ = false;  // a frame is being processed or a response written
  bool reading_ = false;  // waiting for the client's next message, since read_started_
  std::chrono::steady_clock::time_point read_started_;
  bool writing_ = false;  // a response is being written, since write_started_
  bool write_expired_ = false;  // the watchdog cancelled the call for it
  std::chrono::steady_clock::time_point write_started_;
  // Session.
  bool session_open_ = false;
  std::atomic<bool> released_{false};  // the active-session counts were decremented
  Site* site_ = nullptr;
  std::string robot_id_;
  CameraIntrinsics intrinsics_;
  double depth_scale_ = 0.001;
  bool have_timestamp_ = false;
  double last_timestamp_ = 0.0;
  uint64_t frame_index_ = 0;
  double tokens_ = 0.0;
  std::chrono::steady_clock::time_point last_refill_;
};

}  // namespace

grpc::ServerBidiReactor<grpc::ByteBuffer, grpc::ByteBuffer>* NewPatrolHandler(
    ServiceState* state, grpc::CallbackServerContext* ctx) {
  return new PatrolReactor(state, ctx);
}

}  // namespace floorwatch::server
