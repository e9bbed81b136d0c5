#include "server/service.h"

#include <unistd.h>

#include <fstream>
#include <iostream>
#include <algorithm>
#include <iterator>
#include <limits>
#include <set>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "server/auth.h"
#include "server/handlers/handlers.h"

namespace floorwatch::server {

// ---------------------------------------------------------------- AlertHub

absl::StatusOr<std::vector<v1::AlertEvent>> AlertHub::Publish(
    const std::vector<v1::AlertEvent>& events, size_t* appended) {
  std::vector<v1::AlertEvent> stored;
  absl::Status failed;
  for (const v1::AlertEvent& e : events) {
    auto s = log_->Append(e);
    if (!s.ok()) {
      failed = s.status();
      break;
    }
    stored.push_back(std::move(*s));
  }
  if (appended != nullptr) *appended = stored.size();
  // What was stored is durable: its subscribers hear of it now, not at
  // some later append.
  if (!stored.empty()) NotifyAll();
  if (!failed.ok()) return failed;
  return stored;
}

uint64_t AlertHub::Subscribe(std::function<void()> notify) {
  std::lock_guard<std::mutex> lock(mu_);
  const uint64_t id = next_id_++;
  subscribers_[id] = std::move(notify);
  return id;
}

void AlertHub::Unsubscribe(uint64_t id) {
  std::lock_guard<std::mutex> lock(mu_);
  subscribers_.erase(id);
}

void AlertHub::NotifyAll() {
  std::lock_guard<std::mutex> lock(mu_);
  for (auto& [id, notify] : subscribers_) notify();
}

int AlertHub::subscribers() const {
  std::lock_guard<std::mutex> lock(mu_);
  return static_cast<int>(subscribers_.size());
}

// ---------------------------------------------------------------- ServiceState

grpc::Status ServiceState::CheckServing() const {
  if (!loaded.load()) {
    return grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is loading models and maps");
  }
  if (draining.load()) return grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down");
  return grpc::Status::OK;
}

grpc::Status ServiceState::CheckAuth(const grpc::CallbackServerContext* ctx) const {
  return CheckBearerToken(tokens, ctx->client_metadata());
}

std::string ServiceState::AlertId(const std::string& site_id, uint64_t person_id) const {
  auto adopted = adopted_alert_ids.find({site_id, person_id});
  if (adopted != adopted_alert_ids.end()) return adopted->second;
  return absl::StrCat(site_id, "/", run_id, "/", person_id);
}

uint64_t ServiceState::PersonOf(const std::string& site_id, const std::string& alert_id) const {
  auto adopted = adopted_person_ids.find(alert_id);
  if (adopted != adopted_person_ids.end()) return adopted->second;
  const size_t slash = alert_id.rfind('/');
  if (slash == std::string::npos) return 0;
  uint64_t person = 0;
  if (!absl::SimpleAtoi(alert_id.substr(slash + 1), &person) || person == 0) return 0;
  // An id of this run whose number an adopted alert took is not this run's.
  if (adopted_alert_ids.count({site_id, person}) != 0) return 0;
  return AlertId(site_id, person) == alert_id ? person : 0;
}

namespace {

// n of an event id `<alert_id>/<n>/<TYPE>` of `alert_id`, 0 when it is not one.
int EventNumber(const std::string& alert_id, const std::string& event_id) {
  const std::string prefix = absl::StrCat(alert_id, "/");
  if (!absl::StartsWith(event_id, prefix)) return 0;
  const std::string rest = event_id.substr(prefix.size());
  const size_t slash = rest.find('/');
  int n = 0;
  if (slash == std::string::npos || !absl::SimpleAtoi(rest.substr(0, slash), &n) || n <= 0) return 0;
  return n;
}

}  // namespace

void ServiceState::ChooseRunId() {
  // Every alert of the log (active, or cleared at or after the epoch).
  auto all = alert_log->ListAlerts("", 0);
  if (!all.ok()) {
    std::cerr << "floorwatch-server: alert log unreadable at start (" << all.status().message()
              << "): run id " << run_id << " not checked against earlier runs\n";
    return;
  }
  std::set<std::string> used;
  for (const v1::Alert& a : *all) {
    if (sites.count(a.site_id()) == 0) continue;
    const std::string prefix = absl::StrCat(a.site_id(), "/");
    if (!absl::StartsWith(a.alert_id(), prefix)) continue;
    const std::string rest = a.alert_id().substr(prefix.size());
    used.insert(rest.substr(0, rest.find('/')));
  }
  // A clock stepped back could give an earlier run's id, and with it alert
  // and event ids already logged (whose appends would be no-ops).
  int64_t run = started_unix_ms;
  while (used.count(absl::StrCat(run)) != 0) ++run;
  run_id = absl::StrCat(run);
}

uint64_t ServiceState::AdoptActiveAlerts() {
  uint64_t adopted = 0;
  for (auto& [site_id, site] : sites) {
    // Active only: nothing was cleared at or after the end of time.
    auto alerts = alert_log->ListAlerts(site_id, std::numeric_limits<int64_t>::max());
    if (!alerts.ok()) {
      std::cerr << "floorwatch-server: site '" << site_id << "': active alerts not taken over, the alert log "
                << "cannot list them (" << alerts.status().message()
                << "); they stay active until resolved (ResolveAlert)\n";
      continue;
    }
    std::vector<v1::Alert> active;
    for (v1::Alert& a : *alerts) {
      if (a.active()) active.push_back(std::move(a));
    }
    // Oldest first: the fusion merges a newer person into an older one.
    std::sort(active.begin(), active.end(), [](const v1::Alert& a, const v1::Alert& b) {
      if (a.confirmed_unix_ms() != b.confirmed_unix_ms()) return a.confirmed_unix_ms() < b.confirmed_unix_ms();
      return a.last_sequence() < b.last_sequence();
    });
    for (const v1::Alert& a : active) {
      auto skip = [&](const std::string& why) {
        std::cerr << "floorwatch-server: active alert '" << a.alert_id() << "' not taken over: " << why
                  << "; it stays active until resolved (ResolveAlert)\n";
      };
      // This run continues the numbering of the alert's event ids from its
      // latest event (the server numbers an alert's events 1, 2, ... in log
      // order, so the latest has the highest n).
      int n = 0;
      if (a.last_sequence() > 0) {
        auto last = alert_log->ReadAfter(a.last_sequence() - 1, site_id, 1);
        if (!last.ok()) {
          skip(absl::StrCat("its latest event cannot be read (", last.status().message(), ")"));
          continue;
        }
        if (!last->empty() && last->front().alert_id() == a.alert_id()) {
          n = EventNumber(a.alert_id(), last->front().event_id());
        }
      }
      if (n == 0) {
        skip("its latest event id is not <alert_id>/<n>/<TYPE>");
        continue;
      }
      const Eigen::Vector3d at(a.position().x(), a.position().y(), a.position().z());
      auto person = site->Adopt(at, a.num_detections());
      if (!person.ok()) {
        skip(std::string(person.status().message()));
        continue;
      }
      adopted_alert_ids[{site_id, *person}] = a.alert_id();
      adopted_person_ids[a.alert_id()] = *person;
      {
        std::lock_guard<std::mutex> lock(event_counts_mu);
        event_counts[a.alert_id()] = n;
      }
      ++adopted;
    }
  }
  adopted_alerts = adopted;
  return adopted;
}

absl::StatusOr<std::vector<v1::AlertEvent>> ServiceState::PublishEvents(
    const std::string& site_id, const std::vector<AlertEvent>& events) {
  std::vector<v1::AlertEvent> out;
  for (const AlertEvent& e : events) {
    v1::AlertEvent a;
    const std::string alert_id = AlertId(site_id, e.person.id);
    a.set_alert_id(alert_id);
    // The n-th event of this alert in this run: unique within the run.
    int n = 0;
    {
      std::lock_guard<std::mutex> lock(event_counts_mu);
      n = ++event_counts[alert_id];
    }
    const char* type = "CONFIRMED";
    switch (e.type) {
      case AlertEventType::kConfirmed:
        a.set_type(v1::AlertEvent::CONFIRMED);
        break;
      case AlertEventType::kUpdated:
        a.set_type(v1::AlertEvent::UPDATED);
        type = "UPDATED";
        break;
      case AlertEventType::kCleared:
        a.set_type(v1::AlertEvent::CLEARED);
        type = "CLEARED";
        if (e.merged_into != 0) a.set_merged_into(AlertId(site_id, e.merged_into));
        break;
    }
    a.set_event_id(absl::StrCat(alert_id, "/", n, "/", type));
    a.set_site_id(site_id);
    a.set_robot_id(e.robot_id);
    a.mutable_position()->set_x(e.person.location.x());
    a.mutable_position()->set_y(e.person.location.y());
    a.mutable_position()->set_z(e.person.location.z());
    a.set_num_detections(e.person.detection_count);
    a.set_sensor_time_s(e.timestamp);
    out.push_back(std::move(a));
  }
  std::vector<v1::AlertEvent> batch;
  {
    std::lock_guard<std::mutex> lock(unlogged_mu);
    auto it = unlogged.find(site_id);
    if (it != unlogged.end()) batch = std::move(it->second);
  }
  const size_t earlier = batch.size();
  if (earlier == 0 && out.empty()) return out;
  batch.insert(batch.end(), std::make_move_iterator(out.begin()), std::make_move_iterator(out.end()));
  size_t appended = 0;
  auto stored = hub->Publish(batch, &appended);
  counters.alerts_logged.fetch_add(appended);
  if (!stored.ok()) {
    std::lock_guard<std::mutex> lock(unlogged_mu);
    unlogged[site_id].assign(std::make_move_iterator(batch.begin() + appended),
                             std::make_move_iterator(batch.end()));
    return absl::Status(stored.status().code(),
                        absl::StrCat(stored.status().message(), " (", batch.size() - appended,
                                     " alert event(s) of site '", site_id,
                                     "' kept in memory, logged before its next ones)"));
  }
  {
    std::lock_guard<std::mutex> lock(unlogged_mu);
    unlogged.erase(site_id);
  }
  return std::vector<v1::AlertEvent>(std::make_move_iterator(stored->begin() + earlier),
                                     std::make_move_iterator(stored->end()));
}

size_t ServiceState::UnloggedCount() {
  std::lock_guard<std::mutex> lock(unlogged_mu);
  size_t n = 0;
  for (const auto& [site, events] : unlogged) n += events.size();
  return n;
}

void ServiceState::FrameDone() {
  if (in_flight.fetch_sub(1) == 1) {
    std::lock_guard<std::mutex> lock(idle_mu);
    idle_cv.notify_all();
  }
}

// ---------------------------------------------------------------- service

namespace {
grpc::ServerUnaryReactor* Refuse(grpc::CallbackServerContext* ctx, const grpc::Status& status) {
  grpc::ServerUnaryReactor* reactor = ctx->DefaultReactor();
  reactor->Finish(status);
  return reactor;
}
}  // namespace

FallDetectorService::FallDetectorService(const ServerConfig& config)
    : state_(std::make_unique<ServiceState>()) {
  state_->config = config;
  state_->started_unix_ms = NowUnixMs();
  state_->run_id = absl::StrCat(state_->started_unix_ms);
}

absl::Status FallDetectorService::Load(ServiceDeps deps) {
  ServiceState* state = state_.get();
  const ServerConfig& config = state->config;
  if (!deps.detector_factory) return absl::InvalidArgumentError("service: no detector factory");
  state->models = std::move(deps.models);
  for (int i = 0; i < config.workers(); ++i) {
    auto d = deps.detector_factory();
    if (!d.ok()) return d.status();
    if (i == 0) state->detector_name = (*d)->name();
    state->detectors.push_back(std::move(*d));
  }
  for (const SiteConfig& sc : config.sites()) {
    auto site = Site::Create(sc.id(), sc.map(), config.fusion(), config.map_verification());
    if (!site.ok()) return site.status();
    state->sites[sc.id()] = std::move(*site);
  }
  if (deps.alert_log) {
    state->alert_log = std::move(deps.alert_log);
  } else {
    auto log = OpenSqliteAlertLog(config.alert_db());
    if (!log.ok()) return log.status();
    state->alert_log = std::move(*log);
  }
  state->hub = std::make_unique<AlertHub>(state->alert_log.get());
  state->ChooseRunId();
  if (const uint64_t adopted = state->AdoptActiveAlerts(); adopted > 0) {
    std::cerr << "floorwatch-server: " << adopted
              << " alert(s) still active from an earlier run taken over by the fusion\n";
  }
  if (!config.tokens_file().empty()) {
    auto tokens = LoadTokensFile(config.tokens_file());
    if (!tokens.ok()) return tokens.status();
    state->tokens = std::move(*tokens);
  }
  state->pool = std::make_unique<WorkerPool>(config.workers(), config.max_queue());
  state->loaded.store(true);
  StartIdleWatchdog();
  return absl::OkStatus();
}

FallDetectorService::~FallDetectorService() {
  StopIdleWatchdog();
  StopWorkers();
  // Events the log refused until the end are lost with the process: say so.
  if (const size_t n = state_->UnloggedCount(); n > 0) {
    std::cerr << "floorwatch-server: " << n
              << " alert event(s) could not be written to the alert log and are lost\n";
  }
}

// Every tick (a quarter of the timeout, at most 1 s) each open Patrol
// stream that has waited longer than the timeout for its client is ended.
void FallDetectorService::StartIdleWatchdog() {
  const double timeout_s = state_->config.session_idle_timeout_s();
  if (!(timeout_s > 0) || idle_thread_.joinable()) return;
  const auto timeout = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(timeout_s));
  const auto tick = std::min<std::chrono::steady_clock::duration>(timeout / 4, std::chrono::seconds(1));
  idle_thread_ = std::thread([this, timeout, tick] {
    std::unique_lock<std::mutex> lock(watchdog_mu_);
    while (!watchdog_cv_.wait_for(lock, tick, [this] { return watchdog_stop_; })) {
      const auto now = std::chrono::steady_clock::now();
      std::lock_guard<std::mutex> streams(state_->streams_mu);
      for (IdleStream* s : state_->streams) s->ExpireIfIdle(now, timeout);
    }
  });
}

void FallDetectorService::StopIdleWatchdog() {
  {
    std::lock_guard<std::mutex> lock(watchdog_mu_);
    watchdog_stop_ = true;
  }
  watchdog_cv_.notify_all();
  if (idle_thread_.joinable()) idle_thread_.join();
}

grpc::ServerBidiReactor<grpc::ByteBuffer, grpc::ByteBuffer>* FallDetectorService::Patrol(
    grpc::CallbackServerContext* ctx) {
  if (!state_->loaded.load()) {
    return new RefusedBidiReactor<grpc::ByteBuffer, grpc::ByteBuffer>(state_->CheckServing());
  }
  return NewPatrolHandler(state_.get(), ctx);
}

grpc::ServerUnaryReactor* FallDetectorService::DetectFrame(grpc::CallbackServerContext* ctx,
                                                           const v1::DetectFrameRequest* request,
                                                           v1::DetectFrameResponse* response) {
  if (!state_->loaded.load()) return Refuse(ctx, state_->CheckServing());
  return HandleDetectFrame(state_.get(), ctx, request, response);
}

grpc::ServerWriteReactor<v1::AlertEvent>* FallDetectorService::WatchAlerts(
    grpc::CallbackServerContext* ctx, const v1::WatchAlertsRequest* request) {
  if (!state_->loaded.load()) {
    class Refused final : public grpc::ServerWriteReactor<v1::AlertEvent> {
     public:
      explicit Refused(const grpc::Status& s) { Finish(s); }
      void OnDone() override { delete this; }
    };
    return new Refused(state_->CheckServing());
  }
  return NewWatchAlertsHandler(state_.get(), ctx, request);
}

grpc::ServerUnaryReactor* FallDetectorService::ListAlerts(grpc::CallbackServerContext* ctx,
                                                          const v1::ListAlertsRequest* request,
                                                          v1::ListAlertsResponse* response) {
  if (!state_->loaded.load()) return Refuse(ctx, state_->CheckServing());
  return HandleListAlerts(state_.get(), ctx, request, response);
}

grpc::ServerUnaryReactor* FallDetectorService::ResolveAlert(grpc::CallbackServerContext* ctx,
                                                            const v1::ResolveAlertRequest* request,
                                                            v1::ResolveAlertResponse* response) {
  if (!state_->loaded.load()) return Refuse(ctx, state_->CheckServing());
  return HandleResolveAlert(state_.get(), ctx, request, response);
}

grpc::ServerUnaryReactor* FallDetectorService::GetServerInfo(
    grpc::CallbackServerContext* ctx, const v1::GetServerInfoRequest* request,
    v1::ServerInfo* response) {
  if (!state_->loaded.load()) return Refuse(ctx, state_->CheckServing());
  return HandleGetServerInfo(state_.get(), ctx, request, response);
}

void FallDetectorService::BeginDrain() {
  state_->draining.store(true);
  if (state_->hub) state_->hub->NotifyAll();
  std::lock_guard<std::mutex> lock(state_->streams_mu);
  for (IdleStream* s : state_->streams) s->EndIfWaiting();
}

bool FallDetectorService::WaitIdle(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock<std::mutex> lock(state_->idle_mu);
  return state_->idle_cv.wait_until(lock, deadline, [this] { return state_->in_flight.load() == 0; });
}

void FallDetectorService::StopWorkers() {
  if (state_ && state_->pool) state_->pool->Stop();
}

uint64_t ResidentBytes() {
  std::ifstream statm("/proc/self/statm");
  uint64_t size = 0, resident = 0;
  if (!(statm >> size >> resident)) return 0;
  return resident * static_cast<uint64_t>(sysconf(_SC_PAGESIZE));
}

}  // namespace floorwatch::server
