// The FallDetector service: the state shared by the RPC handlers (config,
// worker pool with one detector per worker, sites, sessions, alert log and
// its subscribers, counters) and the grpc::CallbackService that dispatches
// each RPC to its handler in server/handlers/.
//
//   auto service = std::make_unique<FallDetectorService>(config);
//   builder.RegisterService(service.get());
//   FW_RETURN_IF_ERROR(service->Load(std::move(deps)));  // UNAVAILABLE until then
//   ...
//   service->BeginDrain();          // on SIGTERM: refuse new work
//   service->WaitIdle(deadline);    // in-flight frames finish
#ifndef FLOORWATCH_SERVER_SERVICE_H_
#define FLOORWATCH_SERVER_SERVICE_H_

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "absl/status/statusor.h"
#include "core/detect/detection.h"
#include "floorwatch/v1/detector.grpc.pb.h"
#include "server/alert_log.h"
#include "server/config.pb.h"
#include "server/site.h"
#include "server/worker_pool.h"

namespace floorwatch::server {

// Makes one detector; called once per worker thread at start.
using DetectorFactory = std::function<absl::StatusOr<std::unique_ptr<DetectorInterface>>()>;

// What the service is built from besides its config.
struct ServiceDeps {
  DetectorFactory detector_factory;
  std::vector<v1::ModelInfo> models;      // reported by GetServerInfo
  std::unique_ptr<AlertLogInterface> alert_log;  // null: opened from config.alert_db
};

// Alert subscribers: a WatchAlerts stream registers a callback that is run
// (under the hub's lock, so it must only schedule work) after each append.
class AlertHub {
 public:
  explicit AlertHub(AlertLogInterface* log) : log_(log) {}
  // Appends the events (durably) then notifies every subscriber. Returns the
  // stored events (sequence set); on error nothing more is appended, the
  // subscribers are still told of the events stored before it, and
  // `appended` (when given) counts those.
  absl::StatusOr<std::vector<v1::AlertEvent>> Publish(const std::vector<v1::AlertEvent>& events,
                                                      size_t* appended = nullptr);
  uint64_t Subscribe(std::function<void()> notify);
  void Unsubscribe(uint64_t id);
  // Calls every subscriber (used on drain so streams notice).
  void NotifyAll();
  int subscribers() const;
  AlertLogInterface* log() const { return log_; }

 private:
  AlertLogInterface* log_;
  mutable std::mutex mu_;
  uint64_t next_id_ = 1;
  std::map<uint64_t, std::function<void()>> subscribers_;
};

struct Counters {
  std::atomic<uint64_t> sessions_created{0};
  std::atomic<uint64_t> sessions_idle_expired{0};
  std::atomic<uint64_t> sessions_destroyed{0};
  std::atomic<uint64_t> frames_processed{0};
  std::atomic<uint64_t> frames_rejected{0};
  std::atomic<uint64_t> detect_frame_calls{0};
  std::atomic<uint64_t> alerts_logged{0};
};

// A stream the idle watchdog or the drain may end (the Patrol reactor).
// Both are called under ServiceState::streams_mu; the stream unregisters
// itself (which takes that lock) before it is deleted.
class IdleStream {
 public:
  virtual ~IdleStream() = default;
  virtual void ExpireIfIdle(std::chrono::steady_clock::time_point now,
                            std::chrono::steady_clock::duration timeout) = 0;
  // On drain: a stream waiting for its client's next message ends now with
  // UNAVAILABLE (one with a frame in flight ends after answering it).
  virtual void EndIfWaiting() = 0;
};

// Everything the handlers share. Thread-safe as documented per member.
struct ServiceState {
  ServerConfig config;
  std::string detector_name;
  std::vector<v1::ModelInfo> models;
  std::vector<std::unique_ptr<DetectorInterface>> detectors;  // one per worker, used by it only
  std::map<std::string, std::unique_ptr<Site>> sites;         // fixed after start
  std::unique_ptr<AlertLogInterface> alert_log;
  std::unique_ptr<AlertHub> hub;
  std::unique_ptr<WorkerPool> pool;
  std::set<std::string> tokens;                               // empty = no auth
  std::string run_id;          // distinguishes alert ids of server runs
  int64_t started_unix_ms = 0;
  Counters counters;
  std::atomic<int> active_sessions{0};
  std::atomic<uint64_t> next_session{1};
  std::atomic<bool> loaded{false};
  std::atomic<bool> draining{false};
  std::atomic<int> in_flight{0};  // frames being processed (Patrol and DetectFrame)
  std::mutex event_counts_mu;
  // alert id -> n of its latest event id (`<alert_id>/<n>/<TYPE>`): events
  // published this run, after those of an earlier run for an adopted alert.
  std::map<std::string, int> event_counts;
  // Alerts of earlier runs still ACTIVE in the log at start, taken over by
  // the sites' fusion (AdoptActiveAlerts); written by Load only, then read.
  std::map<std::pair<std::string, uint64_t>, std::string> adopted_alert_ids;  // (site, person) -> alert
  std::map<std::string, uint64_t> adopted_person_ids;  // alert id -> the fusion's person id
  uint64_t adopted_alerts = 0;
  // Per site: events the fusion made that the alert log refused (a disk
  // error), oldest first, appended before the site's next events.
  std::mutex unlogged_mu;
  std::map<std::string, std::vector<v1::AlertEvent>> unlogged;
  size_t UnloggedCount();
  std::mutex idle_mu;
  std::condition_variable idle_cv;
  // Open Patrol streams, for the idle watchdog (session_idle_timeout_s).
  std::mutex streams_mu;
  std::set<IdleStream*> streams;
  void RegisterStream(IdleStream* s) {
    std::lock_guard<std::mutex> lock(streams_mu);
    streams.insert(s);
  }
  void UnregisterStream(IdleStream* s) {
    std::lock_guard<std::mutex> lock(streams_mu);
    streams.erase(s);
  }

  // UNAUTHENTICATED unless tokens is empty or the call carries
  // `authorization: Bearer <token>` with a known token.
  grpc::Status CheckAuth(const grpc::CallbackServerContext* ctx) const;
  // The alert id of a site's person: `<site>/<run>/<person>` for a person
  // this run validated, the alert's own id for an adopted one.
  std::string AlertId(const std::string& site_id, uint64_t person_id) const;
  // The fusion's person id of an alert of this run or an adopted one, 0 for
  // any other (an alert of an earlier run already cleared, or of a site no
  // longer configured).
  uint64_t PersonOf(const std::string& site_id, const std::string& alert_id) const;
  // At start: every alert of every configured site the log still holds
  // ACTIVE becomes a person of that site's fusion, oldest first, so that a
  // person still lying there is UPDATED under the same alert and a place
  // seen empty CLEARs it (instead of a second alert, and one left active
  // for ever). An alert whose latest event id cannot be read is left as it
  // is, with a warning, and so is every alert of a site when the log cannot
  // list them (the server still starts: a fall detector that refuses to run
  // over an unreadable old alert helps no one). Returns how many were
  // adopted.
  uint64_t AdoptActiveAlerts();
  // At start, before any alert id is made: moves run_id past any run id of
  // the configured sites' alerts in the log (a wall clock stepped back
  // could repeat one, and with it alert and event ids already logged).
  void ChooseRunId();
  // Converts the fusion's events to API events (a merge's CLEARED gets
  // merged_into = the surviving person's alert id) and publishes them
  // durably. Called under the site's lock (Site::AddFrame's sink), so the
  // log has each site's events in the fusion's order. The fusion's state has
  // advanced when this runs, so events the log refuses are not dropped: they
  // are kept (`unlogged`) and appended first by the site's next call (empty
  // `events` only retries them); the error is returned, and the Patrol
  // handler answers the frame anyway, with it as a diagnostic. Returns the
  // stored events of `events` only (earlier ones reach the subscribers).
  absl::StatusOr<std::vector<v1::AlertEvent>> PublishEvents(const std::string& site_id,
                                                            const std::vector<AlertEvent>& events);
  // UNAVAILABLE while loading or draining, else OK.
  grpc::Status CheckServing() const;
  void FrameStarted() { in_flight.fetch_add(1); }
  void FrameDone();
};

// The callback service with Patrol as a raw method (serialised messages):
// the Patrol reactor parses each request itself, so that a malformed one is
// INVALID_ARGUMENT instead of looking like the end of the stream
// (server/handlers/patrol_handler.cc). Reflection and clients see the same
// service and types.
using FallDetectorServiceBase = v1::FallDetector::WithRawCallbackMethod_Patrol<
    v1::FallDetector::WithCallbackMethod_DetectFrame<v1::FallDetector::WithCallbackMethod_WatchAlerts<
        v1::FallDetector::WithCallbackMethod_ListAlerts<v1::FallDetector::WithCallbackMethod_ResolveAlert<
            v1::FallDetector::WithCallbackMethod_GetServerInfo<v1::FallDetector::Service>>>>>>;

class FallDetectorService final : public FallDetectorServiceBase {
 public:
  // An empty service: every RPC answers UNAVAILABLE until Load() succeeds
  // (so the port and the health service can be up while models load).
  explicit FallDetectorService(const ServerConfig& config);
  // Loads the sites' maps, makes config.workers() detectors, opens the alert
  // log and the tokens file. Errors name the file or field. Call once.
  absl::Status Load(ServiceDeps deps);
  ~FallDetectorService() override;

  grpc::ServerBidiReactor<grpc::ByteBuffer, grpc::ByteBuffer>* Patrol(
      grpc::CallbackServerContext* ctx) override;
  grpc::ServerUnaryReactor* DetectFrame(grpc::CallbackServerContext* ctx,
                                        const v1::DetectFrameRequest* request,
                                        v1::DetectFrameResponse* response) override;
  grpc::ServerWriteReactor<v1::AlertEvent>* WatchAlerts(
      grpc::CallbackServerContext* ctx, const v1::WatchAlertsRequest* request) override;
  grpc::ServerUnaryReactor* ListAlerts(grpc::CallbackServerContext* ctx,
                                       const v1::ListAlertsRequest* request,
                                       v1::ListAlertsResponse* response) override;
  grpc::ServerUnaryReactor* ResolveAlert(grpc::CallbackServerContext* ctx,
                                         const v1::ResolveAlertRequest* request,
                                         v1::ResolveAlertResponse* response) override;
  grpc::ServerUnaryReactor* GetServerInfo(grpc::CallbackServerContext* ctx,
                                          const v1::GetServerInfoRequest* request,
                                          v1::ServerInfo* response) override;

  // New Patrol/DetectFrame calls get UNAVAILABLE; Patrol streams waiting
  // for their client end now with UNAVAILABLE, busy ones after answering
  // their in-flight frame; alert streams end.
  void BeginDrain();
  // Waits until no frame is in flight or the deadline passes; true if idle.
  bool WaitIdle(std::chrono::steady_clock::time_point deadline);
  // Stops the worker pool (after the gRPC server has shut down).
  void StopWorkers();
  ServiceState& state() { return *state_; }

 private:
  void StartIdleWatchdog();
  void StopIdleWatchdog();

  std::unique_ptr<ServiceState> state_;
  std::thread idle_thread_;
  std::mutex watchdog_mu_;
  std::condition_variable watchdog_cv_;
  bool watchdog_stop_ = false;
};

// Resident memory of this process, bytes (0 when unknown).
uint64_t ResidentBytes();

}  // namespace floorwatch::server

#endif  // FLOORWATCH_SERVER_SERVICE_H_
