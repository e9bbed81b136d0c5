// A real floorwatch server on a free loopback port (with the fake
// detector) and a real gRPC client, for every RPC.
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"

#include "server/auth.h"
#include "server/config.h"
#include "server/convert.h"
#include "server/detector_factory.h"
#include "server/health_check.h"
#include "tests/server/server_test_util.h"
#include "tests/testing/temp_dir.h"

namespace floorwatch::testing {
namespace {

using server::FloorwatchServer;

class ServiceTest : public ::testing::Test {
 protected:
  void StartServer(server::ServerConfig config, int delay_ms = 0) {
    auto s = FloorwatchServer::Start(config, FakeDeps(delay_ms));
    ASSERT_TRUE(s.ok()) << s.status();
    server_ = std::move(*s);
    stub_ = Connect(server_->port());
  }
  void SetUp() override { config_ = TestConfig(dir_.path()); }

  v1::ServerInfo Info() {
    grpc::ClientContext ctx;
    v1::ServerInfo info;
    EXPECT_TRUE(stub_->GetServerInfo(&ctx, v1::GetServerInfoRequest(), &info).ok());
    return info;
  }

  // Opens a Patrol, sends `start` and each request in order, reading one
  // response after each; returns the final status and collects responses.
  grpc::Status RunPatrol(const v1::SessionStart* start,
                         const std::vector<v1::PatrolRequest>& frames,
                         std::vector<v1::PatrolResponse>* responses = nullptr) {
    grpc::ClientContext ctx;
    auto stream = stub_->Patrol(&ctx);
    auto exchange = [&](const v1::PatrolRequest& req) {
      if (!stream->Write(req)) return false;
      v1::PatrolResponse resp;
      if (!stream->Read(&resp)) return false;
      if (responses) responses->push_back(resp);
      return true;
    };
    bool ok = true;
    if (start) {
      v1::PatrolRequest r;
      *r.mutable_start() = *start;
      ok = exchange(r);
    }
    for (size_t i = 0; ok && i < frames.size(); ++i) ok = exchange(frames[i]);
    stream->WritesDone();
    return stream->Finish();
  }

  // Checks the server still serves a good session after a bad one.
  void ExpectStillServing() {
    const v1::SessionStart start = TestStart("robot-check");
    std::vector<v1::PatrolResponse> responses;
    grpc::Status s = RunPatrol(&start, {TestFrame(1000.0, 2000)}, &responses);
    EXPECT_TRUE(s.ok()) << s.error_message();
    ASSERT_EQ(responses.size(), 2u);
    EXPECT_EQ(responses[1].frame().kept_size(), 1);
  }

  TempDir dir_;
  server::ServerConfig config_;
  std::unique_ptr<FloorwatchServer> server_;
  std::unique_ptr<v1::FallDetector::Stub> stub_;
};

TEST_F(ServiceTest, GetServerInfoReportsSitesDetectorAndLimits) {
  StartServer(config_);
  const v1::ServerInfo info = Info();
  EXPECT_EQ(info.detector(), "fake");
  EXPECT_TRUE(info.serving());
  ASSERT_EQ(info.sites_size(), 1);
  EXPECT_EQ(info.sites(0).site_id(), "home");
  EXPECT_EQ(info.sites(0).width(), 100);
  EXPECT_EQ(info.workers(), 2);
  EXPECT_GT(info.resident_bytes(), 0u);
}

TEST_F(ServiceTest, DetectFrameReturnsKeptAndMapRejectedDetections) {
  StartServer(config_);
  for (uint16_t centre : {2000, 4500}) {
    v1::DetectFrameRequest req;
    server::IntrinsicsToProto(TestIntrinsics(), req.mutable_intrinsics());
    *req.mutable_frame() = TestFrame(1.0, centre).frame();
    req.set_site_id("home");
    grpc::ClientContext ctx;
    v1::DetectFrameResponse resp;
    grpc::Status s = stub_->DetectFrame(&ctx, req, &resp);
    ASSERT_TRUE(s.ok()) << s.error_message();
    EXPECT_EQ(resp.detector(), "fake");
    if (centre == 2000) {
      ASSERT_EQ(resp.result().kept_size(), 1);
      EXPECT_NEAR(resp.result().kept(0).centroid().x(), 2.0, 1e-6);
      EXPECT_EQ(resp.result().map_rejected_size(), 0);
    } else {  // x = 4.5 m is inside the wall
      EXPECT_EQ(resp.result().kept_size(), 0);
      ASSERT_EQ(resp.result().map_rejected_size(), 1);
      EXPECT_FALSE(resp.result().map_rejected(0).map_reason().empty());
    }
    EXPECT_GE(resp.result().timings().total_ms(), 0.0);
  }
}

TEST_F(ServiceTest, DetectFrameWithoutPoseAnswersInCameraFrame) {
  StartServer(config_);
  v1::DetectFrameRequest req;
  server::IntrinsicsToProto(TestIntrinsics(), req.mutable_intrinsics());
  *req.mutable_frame() = TestFrame(1.0, 2500).frame();
  req.mutable_frame()->clear_pose();
  grpc::ClientContext ctx;
  v1::DetectFrameResponse resp;
  ASSERT_TRUE(stub_->DetectFrame(&ctx, req, &resp).ok());
  ASSERT_EQ(resp.result().kept_size(), 1);
  EXPECT_NEAR(resp.result().kept(0).centroid().z(), 2.5, 1e-6);
}

TEST_F(ServiceTest, PatrolValidatesPersonAndAlertsAreListedAndWatched) {
  StartServer(config_);
  const v1::SessionStart start = TestStart();
  std::vector<v1::PatrolRequest> frames;
  for (int i = 0; i < 25; ++i) frames.push_back(TestFrame(100.0 + 0.1 * i, 2000));
  std::vector<v1::PatrolResponse> responses;
  grpc::Status s = RunPatrol(&start, frames, &responses);
  ASSERT_TRUE(s.ok()) << s.error_message();
  ASSERT_EQ(responses.size(), frames.size() + 1);
  ASSERT_TRUE(responses[0].has_started());
  EXPECT_EQ(responses[0].started().site_id(), "home");
  EXPECT_EQ(responses[0].started().detector(), "fake");
  int confirmed = 0;
  uint64_t events = 0;
  for (size_t i = 1; i < responses.size(); ++i) {
    const v1::FrameResult& f = responses[i].frame();
    EXPECT_EQ(f.frame_index(), i - 1);
    EXPECT_EQ(f.kept_size(), 1);
    for (const v1::AlertEvent& e : f.alerts()) {
      ++events;
      EXPECT_NE(e.type(), v1::AlertEvent::CLEARED);
      if (e.type() == v1::AlertEvent::CONFIRMED) ++confirmed;
      EXPECT_GT(e.sequence(), 0u);
    }
  }
  EXPECT_EQ(confirmed, 1);
  const v1::FrameResult& last = responses.back().frame();
  ASSERT_EQ(last.people_size(), 1);
  EXPECT_NEAR(last.people(0).position().x(), 2.0, 1e-6);
  EXPECT_NEAR(last.people(0).position().y(), 1.0, 1e-6);

  grpc::ClientContext list_ctx;
  v1::ListAlertsResponse list;
  ASSERT_TRUE(stub_->ListAlerts(&list_ctx, v1::ListAlertsRequest(), &list).ok());
  ASSERT_EQ(list.alerts_size(), 1);
  EXPECT_TRUE(list.alerts(0).active());
  EXPECT_EQ(list.alerts(0).alert_id(), last.people(0).alert_id());

  grpc::ClientContext watch_ctx;
  v1::WatchAlertsRequest wreq;
  auto reader = stub_->WatchAlerts(&watch_ctx, wreq);
  v1::AlertEvent event;
  ASSERT_TRUE(reader->Read(&event));
  EXPECT_EQ(event.type(), v1::AlertEvent::CONFIRMED);
  EXPECT_EQ(event.sequence(), 1u);
  EXPECT_EQ(event.site_id(), "home");
  EXPECT_EQ(event.robot_id(), "robot-1");
  // The end of the patrol ran the pending validation: one more event, the
  // same person UPDATED, logged and watched after the stream's last
  // response.
  const std::string alert_id = event.alert_id();
  ASSERT_TRUE(reader->Read(&event));
  EXPECT_EQ(event.type(), v1::AlertEvent::UPDATED);
  EXPECT_EQ(event.sequence(), 2u);
  EXPECT_EQ(event.alert_id(), alert_id);
  watch_ctx.TryCancel();
  reader->Finish();

  const v1::ServerInfo info = Info();
  EXPECT_EQ(info.counters().frames_processed(), frames.size());
  EXPECT_EQ(info.counters().alerts_logged(), events + 1);
}

TEST_F(ServiceTest, TheEndOfAPatrolValidatesWhatWasSeenSinceTheLastValidation) {
  StartServer(config_);  // validation every 1 s of sensor time
  const v1::SessionStart start = TestStart();
  std::vector<v1::PatrolRequest> frames;
  for (int i = 0; i < 9; ++i) frames.push_back(TestFrame(100.0 + 0.1 * i, 2000));  // < 1 s
  std::vector<v1::PatrolResponse> responses;
  ASSERT_TRUE(RunPatrol(&start, frames, &responses).ok());
  for (const auto& r : responses) {
    if (r.has_frame()) {
      EXPECT_EQ(r.frame().alerts_size(), 0);  // no validation was due
    }
  }
  grpc::ClientContext ctx;
  v1::ListAlertsResponse list;
  ASSERT_TRUE(stub_->ListAlerts(&ctx, v1::ListAlertsRequest(), &list).ok());
  ASSERT_EQ(list.alerts_size(), 1);  // validated when the stream ended
  EXPECT_TRUE(list.alerts(0).active());
  EXPECT_NEAR(list.alerts(0).position().x(), 2.0, 1e-6);
}

TEST_F(ServiceTest, TheEndOfAPatrolDoesNotValidateWhileAnotherRobotPatrols) {
  StartServer(config_);
  // Robot 2 opens a session on the same site and stays.
  grpc::ClientContext other_ctx;
  auto other = stub_->Patrol(&other_ctx);
  v1::PatrolRequest other_start;
  *other_start.mutable_start() = TestStart("robot-2");
  v1::PatrolResponse resp;
  ASSERT_TRUE(other->Write(other_start) && other->Read(&resp));
  const v1::SessionStart start = TestStart("robot-1");
  std::vector<v1::PatrolRequest> frames;
  for (int i = 0; i < 9; ++i) frames.push_back(TestFrame(100.0 + 0.1 * i, 2000));
  ASSERT_TRUE(RunPatrol(&start, frames).ok());
  {
    grpc::ClientContext ctx;
    v1::ListAlertsResponse list;
    ASSERT_TRUE(stub_->ListAlerts(&ctx, v1::ListAlertsRequest(), &list).ok());
    EXPECT_EQ(list.alerts_size(), 0);  // robot 2's frames keep the site's clock
  }
  // Robot 2 ends its patrol, the last on the site: the validation runs.
  other->WritesDone();
  ASSERT_TRUE(other->Finish().ok());
  grpc::ClientContext ctx;
  v1::ListAlertsResponse list;
  ASSERT_TRUE(stub_->ListAlerts(&ctx, v1::ListAlertsRequest(), &list).ok());
  EXPECT_EQ(list.alerts_size(), 1);
}

TEST_F(ServiceTest, WatchAlertsDeliversLiveEventsThenClearedWithIncreasingSequence) {
  StartServer(config_);
  grpc::ClientContext watch_ctx;
  auto reader = stub_->WatchAlerts(&watch_ctx, v1::WatchAlertsRequest());
  std::thread patrol([&] {
    const v1::SessionStart start = TestStart();
    std::vector<v1::PatrolRequest> frames;
    double t = 10.0;
    for (int i = 0; i < 25; ++i, t += 0.1) frames.push_back(TestFrame(t, 2000));
    // The place is then seen empty (no return at the centre pixel only).
    for (int i = 0; i < 40; ++i, t += 0.1) frames.push_back(TestFrame(t, 0));
    EXPECT_TRUE(RunPatrol(&start, frames).ok());
  });
  std::vector<v1::AlertEvent> events;
  v1::AlertEvent e;
  while (reader->Read(&e)) {
    events.push_back(e);
    if (e.type() == v1::AlertEvent::CLEARED) break;
  }
  patrol.join();
  watch_ctx.TryCancel();
  reader->Finish();
  ASSERT_GE(events.size(), 2u);
  EXPECT_EQ(events.front().type(), v1::AlertEvent::CONFIRMED);
  EXPECT_EQ(events.back().type(), v1::AlertEvent::CLEARED);
  EXPECT_EQ(events.front().alert_id(), events.back().alert_id());
  for (size_t i = 1; i < events.size(); ++i) {
    EXPECT_GT(events[i].sequence(), events[i - 1].sequence());
  }
  grpc::ClientContext list_ctx;
  v1::ListAlertsRequest lreq;
  lreq.set_recent_s(600);
  v1::ListAlertsResponse list;
  ASSERT_TRUE(stub_->ListAlerts(&list_ctx, lreq, &list).ok());
  ASSERT_EQ(list.alerts_size(), 1);
  EXPECT_FALSE(list.alerts(0).active());
  EXPECT_GT(list.alerts(0).cleared_unix_ms(), 0);
  // Without recent_s the server's recent_alerts_s (1 h) applies;
  // only_active lists only active alerts.
  {
    grpc::ClientContext c;
    v1::ListAlertsResponse r;
    ASSERT_TRUE(stub_->ListAlerts(&c, v1::ListAlertsRequest(), &r).ok());
    EXPECT_EQ(r.alerts_size(), 1);
  }
  {
    grpc::ClientContext c;
    v1::ListAlertsRequest only_active;
    only_active.set_only_active(true);
    v1::ListAlertsResponse r;
    ASSERT_TRUE(stub_->ListAlerts(&c, only_active, &r).ok());
    EXPECT_EQ(r.alerts_size(), 0);
  }
  // A subscriber resuming beyond this log's last event (a log that was
  // reset, another server) is told so, rather than waiting in silence.
  for (uint64_t after : {list.last_sequence() + 1, std::numeric_limits<uint64_t>::max()}) {
    grpc::ClientContext c;
    v1::WatchAlertsRequest w;
    w.set_after_sequence(after);
    auto beyond = stub_->WatchAlerts(&c, w);
    v1::AlertEvent none;
    EXPECT_FALSE(beyond->Read(&none));
    grpc::Status s = beyond->Finish();
    EXPECT_EQ(s.error_code(), grpc::StatusCode::OUT_OF_RANGE) << after << ": " << s.error_message();
    EXPECT_NE(s.error_message().find("resume from 0"), std::string::npos) << s.error_message();
  }
  // At the last event it waits for new ones (nothing to replay).
  {
    grpc::ClientContext c;
    c.set_deadline(std::chrono::system_clock::now() + std::chrono::milliseconds(300));
    v1::WatchAlertsRequest w;
    w.set_after_sequence(list.last_sequence());
    auto at_end = stub_->WatchAlerts(&c, w);
    v1::AlertEvent none;
    EXPECT_FALSE(at_end->Read(&none));
    EXPECT_EQ(at_end->Finish().error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  }
}

// ------------------------------------------------------------ ResolveAlert

class ResolveAlertTest : public ServiceTest {
 protected:
  grpc::Status Resolve(const std::string& alert_id, const std::string& by,
                       v1::ResolveAlertResponse* out = nullptr) {
    grpc::ClientContext ctx;
    v1::ResolveAlertRequest req;
    req.set_alert_id(alert_id);
    req.set_resolved_by(by);
    v1::ResolveAlertResponse resp;
    grpc::Status s = stub_->ResolveAlert(&ctx, req, &resp);
    if (out) *out = resp;
    return s;
  }
  // A patrol of `n` frames from t0 with the fake person in view; returns
  // the responses.
  std::vector<v1::PatrolResponse> PatrolPerson(double t0, int n, uint16_t centre_mm = 2000) {
    const v1::SessionStart start = TestStart();
    std::vector<v1::PatrolRequest> frames;
    for (int i = 0; i < n; ++i) frames.push_back(TestFrame(t0 + 0.1 * i, centre_mm));
    std::vector<v1::PatrolResponse> responses;
    grpc::Status s = RunPatrol(&start, frames, &responses);
    EXPECT_TRUE(s.ok()) << s.error_message();
    return responses;
  }
  std::vector<v1::Alert> List(bool only_active) {
    grpc::ClientContext ctx;
    v1::ListAlertsRequest req;
    req.set_only_active(only_active);
    v1::ListAlertsResponse resp;
    EXPECT_TRUE(stub_->ListAlerts(&ctx, req, &resp).ok());
    return {resp.alerts().begin(), resp.alerts().end()};
  }
  uint64_t LastSequence() {
    grpc::ClientContext ctx;
    v1::ListAlertsResponse resp;
    EXPECT_TRUE(stub_->ListAlerts(&ctx, v1::ListAlertsRequest(), &resp).ok());
    return resp.last_sequence();
  }
  // Every event in the log, oldest first.
  std::vector<v1::AlertEvent> LoggedEvents() {
    const uint64_t last = LastSequence();
    grpc::ClientContext ctx;
    auto reader = stub_->WatchAlerts(&ctx, v1::WatchAlertsRequest());
    std::vector<v1::AlertEvent> events;
    v1::AlertEvent e;
    while (events.size() < last && reader->Read(&e)) events.push_back(e);
    ctx.TryCancel();
    reader->Finish();
    return events;
  }
};

// The alert log refuses appends while `fail` is set (a full disk, an I/O
// error); otherwise the real SQLite log.
class FlakyAlertLog final : public server::AlertLogInterface {
 public:
  FlakyAlertLog(std::unique_ptr<server::AlertLogInterface> real, std::atomic<bool>* fail)
      : real_(std::move(real)), fail_(fail) {}
  absl::StatusOr<v1::AlertEvent> Append(const v1::AlertEvent& e) override {
    if (fail_->load()) return absl::InternalError("alert log: disk I/O error (test)");
    return real_->Append(e);
  }
  absl::StatusOr<std::vector<v1::AlertEvent>> ReadAfter(uint64_t after, const std::string& site,
                                                        int limit) const override {
    return real_->ReadAfter(after, site, limit);
  }
  absl::StatusOr<std::vector<v1::Alert>> ListAlerts(const std::string& site,
                                                    int64_t since) const override {
    return real_->ListAlerts(site, since);
  }
  absl::StatusOr<std::optional<v1::Alert>> GetAlert(const std::string& id) const override {
    return real_->GetAlert(id);
  }
  absl::StatusOr<std::optional<v1::AlertEvent>> FindEvent(const std::string& id) const override {
    return real_->FindEvent(id);
  }
  uint64_t LastSequence() const override { return real_->LastSequence(); }

 private:
  std::unique_ptr<server::AlertLogInterface> real_;
  std::atomic<bool>* fail_;
};

class FlakyLogTest : public ResolveAlertTest {
 protected:
  void StartWithFlakyLog() {
    auto real = server::OpenSqliteAlertLog(dir_.file("flaky.db"));
    ASSERT_TRUE(real.ok()) << real.status();
    server::ServiceDeps deps = FakeDeps(0);
    deps.alert_log = std::make_unique<FlakyAlertLog>(std::move(*real), &fail_);
    auto started = FloorwatchServer::Start(config_, std::move(deps));
    ASSERT_TRUE(started.ok()) << started.status();
    server_ = std::move(*started);
    stub_ = Connect(server_->port());
  }
  std::atomic<bool> fail_{false};
};

TEST_F(FlakyLogTest, FramesAreAnsweredAndRefusedEventsAreLoggedBeforeTheSitesNextOnes) {
  StartWithFlakyLog();
  fail_ = true;
  // The validations that confirm and update the person cannot be logged:
  // every frame is still answered, without alert events, with the log's
  // error as a diagnostic; the events are kept.
  std::vector<v1::PatrolResponse> during = PatrolPerson(100.0, 25);
  ASSERT_EQ(during.size(), 26u);
  int with_diagnostic = 0;
  for (const v1::PatrolResponse& r : during) {
    if (!r.has_frame()) continue;
    EXPECT_EQ(r.frame().kept_size(), 1);
    EXPECT_EQ(r.frame().alerts_size(), 0);
    for (const std::string& d : r.frame().diagnostics()) {
      if (absl::StrContains(d, "kept in memory, logged before its next ones")) ++with_diagnostic;
    }
  }
  EXPECT_GT(with_diagnostic, 0);
  EXPECT_EQ(LastSequence(), 0u);
  const uint64_t held = Info().counters().alerts_unlogged();
  EXPECT_GE(held, 2u);  // the CONFIRMED and at least one UPDATED

  // The log is back: the site's next frame logs the kept events first.
  fail_ = false;
  std::vector<v1::PatrolResponse> next = PatrolPerson(103.0, 5);
  EXPECT_EQ(Info().counters().alerts_unlogged(), 0u);
  EXPECT_EQ(Info().counters().alerts_logged(), LastSequence());
  std::vector<v1::AlertEvent> log = LoggedEvents();
  ASSERT_GE(log.size(), held);
  EXPECT_EQ(log[0].type(), v1::AlertEvent::CONFIRMED);
  EXPECT_EQ(log[0].sequence(), 1u);
  EXPECT_NEAR(log[0].sensor_time_s(), 101.0, 0.051);  // the refused validation
  const std::string alert_id = log[0].alert_id();
  EXPECT_EQ(log[0].event_id(), alert_id + "/1/CONFIRMED");
  std::set<std::string> ids;
  int n = 0;
  for (const v1::AlertEvent& e : log) {
    EXPECT_TRUE(ids.insert(e.event_id()).second) << "logged twice: " << e.event_id();
    if (e.alert_id() == alert_id) {
      EXPECT_TRUE(absl::StartsWith(e.event_id(), absl::StrCat(alert_id, "/", ++n, "/")))
          << e.event_id();
    }
  }
  // The held events reach subscribers, not a later FrameResult.
  for (const v1::PatrolResponse& r : next) {
    for (const v1::AlertEvent& a : r.frame().alerts()) {
      EXPECT_GT(a.sequence(), held) << a.event_id();
    }
  }
}

TEST_F(FlakyLogTest, AResolutionWaitsForTheHeldEventsOfItsAlert) {
  StartWithFlakyLog();
  PatrolPerson(100.0, 25);  // logged: CONFIRMED, UPDATED...
  const std::string alert_id = List(true).at(0).alert_id();
  fail_ = true;
  PatrolPerson(103.0, 25);  // more UPDATEDs of the same alert, held
  ASSERT_GE(Info().counters().alerts_unlogged(), 1u);
  // While they cannot be logged, neither can the resolution.
  grpc::Status s = Resolve(alert_id, "carer");
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INTERNAL) << s.error_message();
  fail_ = false;
  v1::ResolveAlertResponse resolved;
  s = Resolve(alert_id, "carer", &resolved);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(Info().counters().alerts_unlogged(), 0u);
  // In the log, the alert's RESOLVED is its last event: the held UPDATEDs
  // came first.
  std::vector<v1::AlertEvent> mine;
  for (const v1::AlertEvent& e : LoggedEvents()) {
    if (e.alert_id() == alert_id) mine.push_back(e);
  }
  ASSERT_GE(mine.size(), 3u);
  EXPECT_EQ(mine.back().event_id(), alert_id + "/RESOLVED");
  EXPECT_EQ(mine.back().sequence(), resolved.event().sequence());
  for (size_t k = 0; k + 1 < mine.size(); ++k) {
    EXPECT_NE(mine[k].type(), v1::AlertEvent::CLEARED) << mine[k].event_id();
  }
}

TEST_F(ResolveAlertTest, AResolvedAlertIsClearedForEveryoneAndTheFusionForgetsIt) {
  StartServer(config_);
  PatrolPerson(100.0, 25);
  std::vector<v1::Alert> active = List(true);
  ASSERT_EQ(active.size(), 1u);
  const std::string alert_id = active[0].alert_id();
  const uint64_t before = active[0].last_sequence();

  v1::ResolveAlertResponse resolved;
  grpc::Status s = Resolve(alert_id, "carer:anna", &resolved);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(resolved.alert().alert_id(), alert_id);
  EXPECT_FALSE(resolved.alert().active());
  EXPECT_EQ(resolved.alert().resolved_by(), "carer:anna");
  EXPECT_GT(resolved.alert().cleared_unix_ms(), 0);
  EXPECT_TRUE(resolved.alert().merged_into().empty());
  const v1::AlertEvent& e = resolved.event();
  EXPECT_EQ(e.type(), v1::AlertEvent::CLEARED);
  EXPECT_EQ(e.alert_id(), alert_id);
  EXPECT_EQ(e.site_id(), "home");
  EXPECT_EQ(e.resolved_by(), "carer:anna");
  EXPECT_TRUE(e.robot_id().empty());
  EXPECT_GT(e.sequence(), before);
  EXPECT_NEAR(e.position().x(), active[0].position().x(), 1e-9);
  EXPECT_EQ(e.num_detections(), active[0].num_detections());
  EXPECT_TRUE(List(true).empty());
  // Subscribers get it from the log like every event.
  std::vector<v1::AlertEvent> log = LoggedEvents();
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log.back().event_id(), e.event_id());
  EXPECT_EQ(log.back().resolved_by(), "carer:anna");

  // A retry, or a second operator: the first resolution stands, nothing
  // more is logged.
  v1::ResolveAlertResponse again;
  ASSERT_TRUE(Resolve(alert_id, "backend", &again).ok());
  EXPECT_EQ(again.event().sequence(), e.sequence());
  EXPECT_EQ(again.alert().resolved_by(), "carer:anna");
  EXPECT_EQ(LastSequence(), e.sequence());

  // The person is no longer in the fusion: the next patrol's people do not
  // hold it and none of its events is about it; the same place, still
  // detected, becomes a new alert from new detections.
  std::vector<v1::PatrolResponse> next = PatrolPerson(103.0, 25);
  int confirmed = 0;
  for (const v1::PatrolResponse& r : next) {
    if (!r.has_frame()) continue;
    for (const v1::ValidatedPerson& p : r.frame().people()) EXPECT_NE(p.alert_id(), alert_id);
    for (const v1::AlertEvent& a : r.frame().alerts()) {
      EXPECT_NE(a.alert_id(), alert_id) << v1::AlertEvent::Type_Name(a.type());
      if (a.type() == v1::AlertEvent::CONFIRMED) ++confirmed;
    }
  }
  EXPECT_EQ(confirmed, 1);
  active = List(true);
  ASSERT_EQ(active.size(), 1u);
  EXPECT_NE(active[0].alert_id(), alert_id);
}

TEST_F(ResolveAlertTest, BadRequestsGetTheirStatusAndChangeNothing) {
  StartServer(config_);
  PatrolPerson(100.0, 25);
  const std::string alert_id = List(true).at(0).alert_id();
  const uint64_t last = LastSequence();
  struct Case {
    std::string alert_id, by;
    grpc::StatusCode code;
  };
  for (const Case& c : std::vector<Case>{
           {"", "carer", grpc::StatusCode::INVALID_ARGUMENT},
           {alert_id, "", grpc::StatusCode::INVALID_ARGUMENT},
           {alert_id, std::string(129, 'x'), grpc::StatusCode::INVALID_ARGUMENT},
           {alert_id, "carer\nCLEARED home/1/1", grpc::StatusCode::INVALID_ARGUMENT},
           {alert_id + std::string(1, '\0') + "junk", "carer", grpc::StatusCode::INVALID_ARGUMENT},
           {alert_id, std::string("ca\0rer", 6), grpc::StatusCode::INVALID_ARGUMENT},
           {"home/0/1", "carer", grpc::StatusCode::NOT_FOUND},
           {alert_id + "0", "carer", grpc::StatusCode::NOT_FOUND},
       }) {
    grpc::Status s = Resolve(c.alert_id, c.by);
    EXPECT_EQ(s.error_code(), c.code) << "'" << c.alert_id << "' by '" << c.by << "': " << s.error_message();
    EXPECT_FALSE(s.error_message().empty());
  }
  EXPECT_EQ(LastSequence(), last);
  EXPECT_EQ(List(true).size(), 1u);
  EXPECT_TRUE(Resolve(alert_id, std::string(128, 'x')).ok());  // 128 bytes is the limit
}

TEST_F(ResolveAlertTest, AnAlertTheFusionClearedIsFailedPrecondition) {
  StartServer(config_);
  const v1::SessionStart start = TestStart();
  std::vector<v1::PatrolRequest> frames;
  double t = 10.0;
  for (int i = 0; i < 25; ++i, t += 0.1) frames.push_back(TestFrame(t, 2000));
  for (int i = 0; i < 40; ++i, t += 0.1) frames.push_back(TestFrame(t, 0));  // seen empty
  ASSERT_TRUE(RunPatrol(&start, frames).ok());
  grpc::ClientContext ctx;
  v1::ListAlertsResponse list;
  ASSERT_TRUE(stub_->ListAlerts(&ctx, v1::ListAlertsRequest(), &list).ok());
  ASSERT_EQ(list.alerts_size(), 1);
  ASSERT_FALSE(list.alerts(0).active());
  grpc::Status s = Resolve(list.alerts(0).alert_id(), "carer");
  EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << s.error_message();
  EXPECT_NE(s.error_message().find("seen empty"), std::string::npos) << s.error_message();
  EXPECT_EQ(LastSequence(), list.last_sequence());
}

TEST_F(ResolveAlertTest, AnAlertOfAnEarlierServerRunCanBeResolved) {
  StartServer(config_);
  PatrolPerson(100.0, 25);
  const std::string alert_id = List(true).at(0).alert_id();
  server_.reset();
  std::this_thread::sleep_for(std::chrono::milliseconds(5));  // another run id (ms clock)
  StartServer(config_);  // the same alert log: the alert is still active
  ASSERT_EQ(List(true).size(), 1u);
  EXPECT_EQ(Info().counters().alerts_adopted(), 1u);
  v1::ResolveAlertResponse resolved;
  grpc::Status s = Resolve(alert_id, "carer", &resolved);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_FALSE(resolved.alert().active());
  EXPECT_TRUE(List(true).empty());
  // The new run had taken the alert over; resolving it made its fusion
  // forget the person: the same place, still detected, is a new alert.
  std::vector<v1::PatrolResponse> next = PatrolPerson(103.0, 25);
  int confirmed = 0;
  for (const v1::PatrolResponse& r : next) {
    for (const v1::AlertEvent& a : r.frame().alerts()) {
      EXPECT_NE(a.alert_id(), alert_id) << a.event_id();
      if (a.type() == v1::AlertEvent::CONFIRMED) ++confirmed;
    }
  }
  EXPECT_EQ(confirmed, 1);
}

TEST_F(ResolveAlertTest, AnAlertTakenOverFromAnEarlierRunIsUpdatedUnderItsId) {
  StartServer(config_);
  PatrolPerson(100.0, 25);
  const v1::Alert before = List(true).at(0);
  server_.reset();
  std::this_thread::sleep_for(std::chrono::milliseconds(5));  // another run id (ms clock)
  StartServer(config_);
  // Before any frame of the new run the person is there, its times unknown.
  std::vector<v1::PatrolResponse> next = PatrolPerson(500.0, 25);
  ASSERT_GE(next.size(), 2u);
  ASSERT_EQ(next[1].frame().people_size(), 1);
  const v1::ValidatedPerson& first = next[1].frame().people(0);
  EXPECT_EQ(first.alert_id(), before.alert_id());
  EXPECT_EQ(first.num_detections(), before.num_detections());
  EXPECT_DOUBLE_EQ(first.first_seen_s(), 500.0);  // its first detection in this run
  EXPECT_DOUBLE_EQ(first.frequency_hz(), 0.0);  // no detection of this run yet
  int updated = 0;
  for (const v1::PatrolResponse& r : next) {
    for (const v1::AlertEvent& a : r.frame().alerts()) {
      EXPECT_EQ(a.alert_id(), before.alert_id()) << a.event_id();
      EXPECT_EQ(a.type(), v1::AlertEvent::UPDATED) << a.event_id();
      ++updated;
    }
    for (const v1::ValidatedPerson& p : r.frame().people()) EXPECT_EQ(p.alert_id(), before.alert_id());
  }
  EXPECT_GE(updated, 1);
  // After this run's validations the rate counts only this run's
  // detections (not the carried ones) over this run's sensor time.
  const v1::ValidatedPerson& last = next.back().frame().people(0);
  const int this_run = last.num_detections() - before.num_detections();
  ASSERT_GT(this_run, 0);
  ASSERT_GT(last.last_seen_s(), last.first_seen_s());
  EXPECT_NEAR(last.frequency_hz(), this_run / (last.last_seen_s() - last.first_seen_s()), 1e-9);
  const std::vector<v1::Alert> after = List(true);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0].alert_id(), before.alert_id());
  EXPECT_GT(after[0].num_detections(), before.num_detections());
  EXPECT_EQ(after[0].confirmed_unix_ms(), before.confirmed_unix_ms());
}

TEST_F(ResolveAlertTest, AnActiveAlertWhoseEventIdsCannotBeContinuedIsNotTakenOver) {
  // An alert written by another tool, its event id not `<alert_id>/<n>/<TYPE>`:
  // this run could not number its events without colliding with the log's
  // (an append of an id already there is a no-op), so it is left active as
  // it is, for an operator to resolve.
  {
    auto log = server::OpenSqliteAlertLog(config_.alert_db());
    ASSERT_TRUE(log.ok()) << log.status();
    v1::AlertEvent e;
    e.set_event_id("imported-42");
    e.set_type(v1::AlertEvent::CONFIRMED);
    e.set_alert_id("home/imported/42");
    e.set_site_id("home");
    e.mutable_position()->set_x(2.0);
    e.mutable_position()->set_y(1.0);
    e.set_num_detections(9);
    ASSERT_TRUE((*log)->Append(e).ok());
  }
  StartServer(config_);
  EXPECT_EQ(Info().counters().alerts_adopted(), 0u);
  PatrolPerson(100.0, 25);
  std::vector<v1::Alert> active = List(true);
  ASSERT_EQ(active.size(), 2u);  // the imported one and this run's own
  EXPECT_TRUE(Resolve("home/imported/42", "carer").ok());
}

TEST(ServiceStateTest, ARunIdAnEarlierRunOfTheLogUsedIsMovedOn) {
  // A wall clock stepped back can start a run at an earlier run's
  // millisecond; its alert and event ids would then be ids already logged.
  TempDir dir;
  server::ServiceState state;
  auto site = server::Site::Create("home", WriteTestMap(dir.path()), v1::FusionOptions(),
                                   v1::MapVerificationOptions());
  ASSERT_TRUE(site.ok()) << site.status();
  state.sites["home"] = std::move(*site);
  auto log = server::OpenSqliteAlertLog(dir.path() + "/alerts.db");
  ASSERT_TRUE(log.ok()) << log.status();
  state.alert_log = std::move(*log);
  for (const char* id : {"home/1000/1", "home/1001/4", "other/1002/1"}) {
    v1::AlertEvent e;
    e.set_event_id(absl::StrCat(id, "/1/CONFIRMED"));
    e.set_type(v1::AlertEvent::CONFIRMED);
    e.set_alert_id(id);
    e.set_site_id(absl::StartsWith(id, "home") ? "home" : "other");
    ASSERT_TRUE(state.alert_log->Append(e).ok());
  }
  state.started_unix_ms = 1000;
  state.run_id = "1000";
  state.ChooseRunId();
  EXPECT_EQ(state.run_id, "1002");  // past 1000 and 1001; "other" is not a site of this server
  state.started_unix_ms = 5000;
  state.run_id = "5000";
  state.ChooseRunId();
  EXPECT_EQ(state.run_id, "5000");  // unused: kept
}

// ---------------------------------------------------------------- bad input
// Each stream below gets one status; the server keeps serving the others.

TEST_F(ServiceTest, ARobotIdEmptyTooLongOrWithControlCharactersIsInvalidArgument) {
  StartServer(config_);
  std::string smileys;
  for (int i = 0; i < 50; ++i) smileys += "\xF0\x9F\x98\x80";  // 50 characters, 200 bytes
  for (const std::string& id : {std::string(), std::string(129, 'r'), smileys, std::string("ro\nbot"),
                                std::string("ro\0bot", 6)}) {
    const v1::SessionStart start = TestStart(id);
    grpc::Status s = RunPatrol(&start, {});
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << id.size() << ": " << s.error_message();
  }
  const v1::SessionStart longest = TestStart(std::string(128, 'r'));
  std::vector<v1::PatrolResponse> responses;
  EXPECT_TRUE(RunPatrol(&longest, {TestFrame(1.0, 2000)}, &responses).ok());
  EXPECT_EQ(responses.size(), 2u);
}

TEST_F(ServiceTest, FrameBeforeSessionStartIsFailedPrecondition) {
  StartServer(config_);
  grpc::Status s = RunPatrol(nullptr, {TestFrame(1.0, 2000)});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << s.error_message();
  ExpectStillServing();
}

TEST_F(ServiceTest, IntrinsicsNotMatchingTheImageIsInvalidArgument) {
  StartServer(config_);
  v1::SessionStart start = TestStart();
  start.mutable_intrinsics()->set_width(64);  // the frames are 32 pixels wide
  grpc::Status s = RunPatrol(&start, {TestFrame(1.0, 2000)});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_NE(s.error_message().find("intrinsics"), std::string::npos) << s.error_message();
  ExpectStillServing();
}

TEST_F(ServiceTest, NanPoseIsInvalidArgument) {
  StartServer(config_);
  const v1::SessionStart start = TestStart();
  v1::PatrolRequest frame = TestFrame(1.0, 2000);
  frame.mutable_frame()->mutable_pose()->mutable_translation()->set_x(
      std::numeric_limits<double>::quiet_NaN());
  grpc::Status s = RunPatrol(&start, {frame});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  ExpectStillServing();
}

TEST_F(ServiceTest, NonUnitQuaternionIsInvalidArgument) {
  StartServer(config_);
  const v1::SessionStart start = TestStart();
  v1::PatrolRequest frame = TestFrame(1.0, 2000);
  frame.mutable_frame()->mutable_pose()->mutable_rotation()->set_w(2.0);
  grpc::Status s = RunPatrol(&start, {frame});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_NE(s.error_message().find("quaternion"), std::string::npos);
  ExpectStillServing();
}

TEST_F(ServiceTest, TimestampGoingBackIsInvalidArgument) {
  StartServer(config_);
  const v1::SessionStart start = TestStart();
  std::vector<v1::PatrolResponse> responses;
  grpc::Status s = RunPatrol(&start, {TestFrame(5.0, 2000), TestFrame(4.0, 2000)}, &responses);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_EQ(responses.size(), 2u);  // started + the first frame
  ExpectStillServing();
}

TEST_F(ServiceTest, PoseTranslationBeyondTheLimitIsInvalidArgument) {
  StartServer(config_);
  const v1::SessionStart start = TestStart();
  v1::PatrolRequest frame = TestFrame(1.0, 2000);
  // Finite as a double, inf as the detector's float: once crashed the server.
  frame.mutable_frame()->mutable_pose()->mutable_translation()->set_x(4e38);
  grpc::Status s = RunPatrol(&start, {frame});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_NE(s.error_message().find("translation"), std::string::npos) << s.error_message();
  ExpectStillServing();
}

TEST_F(ServiceTest, TimestampBeyondTheLimitIsInvalidArgument) {
  StartServer(config_);
  const v1::SessionStart start = TestStart();
  // 1e30 once hung the site's fusion (and with it the server) in a loop.
  for (double t : {1e30, 1.7e12}) {
    grpc::Status s = RunPatrol(&start, {TestFrame(t, 2000)});
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << t << " " << s.error_message();
    EXPECT_NE(s.error_message().find("seconds"), std::string::npos) << s.error_message();
  }
  ExpectStillServing();
}

TEST_F(ServiceTest, ARobotWhoseClockWasResetCanPatrolAgain) {
  StartServer(config_);
  const v1::SessionStart start = TestStart("rb");
  ASSERT_TRUE(RunPatrol(&start, {TestFrame(100.0, 2000), TestFrame(100.1, 2000)}).ok());
  // The robot restarted: its clock begins at 0 again. Accepted, with a note
  // that the frame is too far behind the site's clock to be fused.
  std::vector<v1::PatrolResponse> responses;
  grpc::Status s = RunPatrol(&start, {TestFrame(0.0, 2000)}, &responses);
  EXPECT_TRUE(s.ok()) << s.error_message();
  ASSERT_EQ(responses.size(), 2u);
  bool noted = false;
  for (const std::string& d : responses[1].frame().diagnostics()) {
    noted |= d.find("behind the site's clock") != std::string::npos;
  }
  EXPECT_TRUE(noted);
}

TEST_F(ServiceTest, FramesResentAfterAReconnectAreNotFusedTwice) {
  StartServer(config_);  // validation every 1 s, min_detections 3
  const v1::SessionStart start = TestStart("rs");
  // Two frames with a detection, then the link drops; the robot reconnects
  // and resends both. Fused again they would make 4 detections, and the
  // validation at the end of the patrol would confirm a person on 2.
  ASSERT_TRUE(RunPatrol(&start, {TestFrame(100.0, 2000), TestFrame(100.1, 2000)}).ok());
  std::vector<v1::PatrolResponse> responses;
  grpc::Status s =
      RunPatrol(&start, {TestFrame(100.0, 2000), TestFrame(100.1, 2000)}, &responses);
  ASSERT_TRUE(s.ok()) << s.error_message();
  ASSERT_EQ(responses.size(), 3u);
  for (size_t i = 1; i < responses.size(); ++i) {
    const v1::FrameResult& f = responses[i].frame();
    EXPECT_EQ(f.kept_size(), 1);  // still detected and answered
    EXPECT_EQ(f.alerts_size(), 0);
    bool noted = false;
    for (const std::string& d : f.diagnostics()) noted |= d.find("already sent") != std::string::npos;
    EXPECT_TRUE(noted);
  }
  grpc::ClientContext list_ctx;
  v1::ListAlertsResponse list;
  ASSERT_TRUE(stub_->ListAlerts(&list_ctx, v1::ListAlertsRequest(), &list).ok());
  EXPECT_EQ(list.alerts_size(), 0);
  // A third frame, new, is fused: 3 detections, confirmed at the patrol's end.
  ASSERT_TRUE(RunPatrol(&start, {TestFrame(100.2, 2000)}).ok());
  grpc::ClientContext list_ctx2;
  ASSERT_TRUE(stub_->ListAlerts(&list_ctx2, v1::ListAlertsRequest(), &list).ok());
  EXPECT_EQ(list.alerts_size(), 1);
}

TEST_F(ServiceTest, SecondStreamOfTheSameRobotIsAlreadyExists) {
  StartServer(config_);
  grpc::ClientContext ctx;
  auto first = stub_->Patrol(&ctx);
  v1::PatrolRequest start;
  *start.mutable_start() = TestStart("dup");
  ASSERT_TRUE(first->Write(start));
  v1::PatrolResponse resp;
  ASSERT_TRUE(first->Read(&resp));
  const v1::SessionStart same = TestStart("dup");
  grpc::Status s = RunPatrol(&same, {});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::ALREADY_EXISTS) << s.error_message();
  // The first stream is unaffected and, once closed, frees the robot id.
  ASSERT_TRUE(first->Write(TestFrame(1.0, 2000)));
  ASSERT_TRUE(first->Read(&resp));
  first->WritesDone();
  EXPECT_TRUE(first->Finish().ok());
  EXPECT_TRUE(RunPatrol(&same, {TestFrame(2.0, 2000)}).ok());
  v1::ServerInfo info = Info();
  EXPECT_EQ(info.counters().sessions_destroyed(), info.counters().sessions_created());
}

TEST_F(ServiceTest, AStreamThatSendsNothingIsEndedAfterTheIdleTimeout) {
  config_.set_session_idle_timeout_s(0.6);
  StartServer(config_);
  // A robot that keeps sending (every 0.2 s for 1.4 s) is never idle.
  grpc::ClientContext busy_ctx;
  auto busy = stub_->Patrol(&busy_ctx);
  v1::PatrolRequest start;
  *start.mutable_start() = TestStart("busy");
  ASSERT_TRUE(busy->Write(start));
  v1::PatrolResponse resp;
  ASSERT_TRUE(busy->Read(&resp));
  // One that opens its session and then sends nothing.
  grpc::ClientContext idle_ctx;
  auto idle = stub_->Patrol(&idle_ctx);
  *start.mutable_start() = TestStart("stuck");
  ASSERT_TRUE(idle->Write(start));
  ASSERT_TRUE(idle->Read(&resp));
  EXPECT_EQ(Info().active_sessions(), 2);
  for (int i = 0; i < 7; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ASSERT_TRUE(busy->Write(TestFrame(1.0 + 0.2 * i, 2000)));
    ASSERT_TRUE(busy->Read(&resp)) << i;
  }
  // The stuck one was ended with DEADLINE_EXCEEDED and its slot freed.
  EXPECT_FALSE(idle->Read(&resp));
  grpc::Status s = idle->Finish();
  EXPECT_EQ(s.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << s.error_message();
  EXPECT_NE(s.error_message().find("session_idle_timeout_s"), std::string::npos) << s.error_message();
  v1::ServerInfo info = Info();
  EXPECT_EQ(info.active_sessions(), 1);
  EXPECT_EQ(info.counters().sessions_idle_expired(), 1u);
  // Its robot id is free again.
  const v1::SessionStart again = TestStart("stuck");
  EXPECT_TRUE(RunPatrol(&again, {TestFrame(5.0, 2000)}).ok());
  busy->WritesDone();
  EXPECT_TRUE(busy->Finish().ok());
  info = Info();
  EXPECT_EQ(info.counters().sessions_destroyed(), info.counters().sessions_created());
}

TEST_F(ServiceTest, AClientThatStopsReadingIsEndedAfterTheIdleTimeout) {
  // Alive and sending, but never reading its answers: once flow control
  // holds the server's write, the session would keep one of max_sessions
  // for ever. The watchdog cancels the call after the idle timeout.
  config_.set_session_idle_timeout_s(0.6);
  config_.set_max_sessions(1);
  StartServer(config_);
  auto deaf_stub = ConnectWithSmallWindows(server_->port());
  grpc::ClientContext ctx;
  auto deaf = deaf_stub->Patrol(&ctx);
  v1::PatrolRequest start;
  *start.mutable_start() = TestStart("deaf");
  ASSERT_TRUE(deaf->Write(start));
  std::atomic<int> written{0};
  std::thread writer([&] {
    for (int i = 0; i < 100000; ++i) {
      v1::PatrolRequest f = TestFrame(1.0 + 0.01 * i, 2000);
      f.mutable_frame()->set_want_patches(true);
      if (!deaf->Write(f)) break;  // blocks once the server stops reading; false once cancelled
      ++written;
    }
  });
  // Expired within a few timeouts (the watchdog ticks every 0.15 s here).
  uint64_t expired = 0;
  for (int i = 0; i < 100 && expired == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    expired = Info().counters().sessions_idle_expired();
  }
  EXPECT_EQ(expired, 1u);
  if (expired == 0) ctx.TryCancel();  // so that a failing run ends rather than hangs
  writer.join();
  EXPECT_GT(written.load(), 0);
  // What the server had sent is still there to read, then the call is over.
  v1::PatrolResponse resp;
  while (deaf->Read(&resp)) {
  }
  grpc::Status cancelled = deaf->Finish();
  EXPECT_EQ(cancelled.error_code(), grpc::StatusCode::CANCELLED) << cancelled.error_message();
  // The slot is free: another robot patrols.
  const v1::SessionStart next = TestStart("next");
  std::vector<v1::PatrolResponse> responses;
  grpc::Status s = RunPatrol(&next, {TestFrame(1.0, 2000)}, &responses);
  EXPECT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(responses.size(), 2u);
  v1::ServerInfo info = Info();
  EXPECT_EQ(info.active_sessions(), 0);
  EXPECT_EQ(info.counters().sessions_destroyed(), info.counters().sessions_created());
}

TEST_F(ServiceTest, IdleTimeoutOutOfRangeIsAConfigError) {
  config_.set_session_idle_timeout_s(-1);
  EXPECT_EQ(server::ValidateServerConfig(config_).code(), absl::StatusCode::kInvalidArgument);
  // Below 10 ms the watchdog's tick would round to nothing and spin.
  config_.set_session_idle_timeout_s(1e-9);
  EXPECT_EQ(server::ValidateServerConfig(config_).code(), absl::StatusCode::kInvalidArgument);
  config_.set_session_idle_timeout_s(0);  // no timeout
  EXPECT_TRUE(server::ValidateServerConfig(config_).ok());
}

#if defined(FLOORWATCH_HAVE_DETECT)
TEST(DetectorFactoryTest, BadDetectorOptionsStopTheServerAtStartup) {
  server::ServerConfig c;
  c.set_models_dir(std::string(FLOORWATCH_SOURCE_DIR) + "/models/default");
  ASSERT_TRUE(server::MakeDefaultDeps(c).ok());
  // Once accepted: the server said SERVING and failed every robot's frame
  // with INVALID_ARGUMENT, as if the frame were at fault.
  c.mutable_detector()->mutable_preprocess()->set_outlier_mean_k(-1);
  auto deps = server::MakeDefaultDeps(c);
  ASSERT_FALSE(deps.ok());
  EXPECT_EQ(deps.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(deps.status().message().find("config: detector option preprocess.outlier_mean_k"),
            std::string::npos)
      << deps.status();
}
#endif

// Fusion and map options of the config reach every site: bad ones stop the
// server at startup (INVALID_ARGUMENT naming the site and the field), a good
// beyond-the-paper one starts it.
TEST_F(ServiceTest, BadFusionOptionsStopTheServerAtStartup) {
  server::ServerConfig bad = config_;
  bad.mutable_fusion()->set_min_detection_ratio(3);
  auto s = FloorwatchServer::Start(bad, FakeDeps());
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.status().message().find("min_detection_ratio"), std::string::npos) << s.status();
  EXPECT_NE(s.status().message().find("config: fusion: "), std::string::npos) << s.status();
  // With no site to make from them too (they had started such a server).
  server::ServerConfig no_site = bad;
  no_site.clear_sites();
  auto n = FloorwatchServer::Start(no_site, FakeDeps());
  ASSERT_FALSE(n.ok());
  EXPECT_EQ(n.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(n.status().message().find("min_detection_ratio"), std::string::npos) << n.status();
  server::ServerConfig bad_map = config_;
  bad_map.mutable_map_verification()->set_occupied_threshold(0);
  auto m = FloorwatchServer::Start(bad_map, FakeDeps());
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(m.status().message().find("occupied_threshold"), std::string::npos) << m.status();
  EXPECT_NE(m.status().message().find("config: map_verification: "), std::string::npos) << m.status();
  config_.mutable_fusion()->set_min_detection_ratio(0.25);
  StartServer(config_);
  ExpectStillServing();
}

TEST_F(ServiceTest, DrainAndRecentAlertsOutOfRangeAreConfigErrors) {
  for (double bad : {-1.0, std::numeric_limits<double>::infinity(), 1e17}) {
    server::ServerConfig c = config_;
    c.set_drain_timeout_s(bad);  // once an int64 overflow when converted to ms
    absl::Status s = server::ValidateServerConfig(c);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << bad;
    EXPECT_NE(s.message().find("drain_timeout_s"), std::string::npos) << s.message();
  }
  for (double bad : {-1.0, std::numeric_limits<double>::quiet_NaN()}) {
    server::ServerConfig c = config_;
    c.set_recent_alerts_s(bad);
    absl::Status s = server::ValidateServerConfig(c);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << bad;
    EXPECT_NE(s.message().find("recent_alerts_s"), std::string::npos) << s.message();
  }
}

TEST_F(ServiceTest, LimitsHaveTheFlagsRangesInTheConfigToo) {
  // The flags refused these; from a config file they were taken: max_fps
  // 1e300 was no limit, max_frame_bytes 1e11 was cut to 2^31-1 for gRPC
  // while SessionStarted told the robots 1e11.
  const auto refused = [](server::ServerConfig c, const std::string& field) {
    absl::Status s = server::ValidateServerConfig(c);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << field;
    EXPECT_NE(s.message().find(field), std::string::npos) << s.message();
  };
  server::ServerConfig c = config_;
  c.set_max_fps(1e300);
  refused(c, "max_fps");
  c = config_;
  c.set_max_fps(std::numeric_limits<double>::infinity());
  refused(c, "max_fps");
  c = config_;
  c.set_max_frame_bytes(100000000000ull);
  refused(c, "max_frame_bytes");
  c = config_;
  c.set_max_sessions(1000001);
  refused(c, "max_sessions");
  c = config_;
  c.set_max_queue(std::numeric_limits<int>::max());
  refused(c, "max_queue");
  c = config_;
  c.set_max_fps(10000);
  c.set_max_frame_bytes(std::numeric_limits<int32_t>::max());
  EXPECT_TRUE(server::ValidateServerConfig(c).ok());
}

TEST_F(ServiceTest, SiteIdsHaveTheRobotIdsBounds) {
  for (const std::string& bad : {std::string("ho\nme"), std::string("a\0b", 3), std::string(129, 'x')}) {
    server::ServerConfig c = config_;
    c.add_sites()->set_id(bad);
    c.mutable_sites(c.sites_size() - 1)->set_map("map.yaml");
    absl::Status s = server::ValidateServerConfig(c);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << bad.size();
    EXPECT_NE(s.message().find("site id"), std::string::npos) << s.message();
  }
}

// A depth scale is checked at `start` against the range every frame is
// checked against: a session that could take no frame is refused before the
// robot sends one (it once started and failed at the first frame).
TEST_F(ServiceTest, DepthScaleOutsideItsRangeIsInvalidArgumentAtStart) {
  StartServer(config_);
  for (double bad : {5.0, 1e-7, -0.001, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    v1::SessionStart start = TestStart();
    start.set_depth_scale(bad);
    std::vector<v1::PatrolResponse> responses;
    grpc::Status s = RunPatrol(&start, {}, &responses);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << bad << ": " << s.error_message();
    EXPECT_NE(s.error_message().find("start.depth_scale"), std::string::npos) << s.error_message();
    EXPECT_TRUE(responses.empty()) << bad << ": the session was started";
  }
  // The range's ends and 0 (= 0.001) start.
  for (double good : {1.0, 1e-6, 0.0}) {
    v1::SessionStart start = TestStart();
    start.set_depth_scale(good);
    std::vector<v1::PatrolResponse> responses;
    grpc::Status s = RunPatrol(&start, {}, &responses);
    EXPECT_TRUE(s.ok()) << good << ": " << s.error_message();
    ASSERT_EQ(responses.size(), 1u) << good;
    EXPECT_TRUE(responses[0].has_started()) << good;
  }
  ExpectStillServing();
}

TEST_F(ServiceTest, IntrinsicsWhoseFrameCannotFitIsResourceExhausted) {
  config_.set_max_frame_bytes(4096);
  StartServer(config_);
  v1::SessionStart start = TestStart();
  start.mutable_intrinsics()->set_width(1000);
  start.mutable_intrinsics()->set_height(1000);  // 2 MB a frame
  grpc::Status s = RunPatrol(&start, {});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  EXPECT_NE(s.error_message().find("max_frame_bytes"), std::string::npos) << s.error_message();
  ExpectStillServing();
}

TEST_F(ServiceTest, ListAlertsWithANegativeOrNonFiniteWindowIsInvalidArgument) {
  StartServer(config_);
  for (double bad : {-1.0, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    grpc::ClientContext ctx;
    v1::ListAlertsRequest req;
    req.set_recent_s(bad);
    v1::ListAlertsResponse resp;
    grpc::Status s = stub_->ListAlerts(&ctx, req, &resp);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << bad << ": " << s.error_message();
    EXPECT_NE(s.error_message().find("recent_s"), std::string::npos) << s.error_message();
  }
  grpc::ClientContext ctx;
  v1::ListAlertsRequest req;
  req.set_recent_s(60);
  v1::ListAlertsResponse resp;
  EXPECT_TRUE(stub_->ListAlerts(&ctx, req, &resp).ok());
}

TEST_F(ServiceTest, ListAlertsOfAnUnknownSiteIsNotFound) {
  StartServer(config_);
  grpc::ClientContext ctx;
  v1::ListAlertsRequest req;
  req.set_site_id("no-such-site");
  v1::ListAlertsResponse resp;
  EXPECT_EQ(stub_->ListAlerts(&ctx, req, &resp).error_code(), grpc::StatusCode::NOT_FOUND);
  // An unknown id of 20 kB: still NOT_FOUND (the message quotes 64 bytes of
  // it; the whole id would exceed the client's 8 kB metadata limit and
  // arrive as RESOURCE_EXHAUSTED), on every RPC that names a site or alert.
  const std::string huge(20000, 'x');
  {
    grpc::ClientContext c;
    v1::ListAlertsRequest r;
    r.set_site_id(huge);
    grpc::Status s = stub_->ListAlerts(&c, r, &resp);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::NOT_FOUND) << s.error_message().substr(0, 200);
    EXPECT_LT(s.error_message().size(), 200u);
    EXPECT_NE(s.error_message().find("(20000 bytes)"), std::string::npos) << s.error_message();
  }
  {
    grpc::ClientContext c;
    v1::ResolveAlertRequest r;
    r.set_alert_id(huge);
    r.set_resolved_by("carer");
    v1::ResolveAlertResponse out;
    EXPECT_EQ(stub_->ResolveAlert(&c, r, &out).error_code(), grpc::StatusCode::NOT_FOUND);
  }
  {
    grpc::ClientContext c;
    v1::DetectFrameRequest r;
    server::IntrinsicsToProto(TestIntrinsics(), r.mutable_intrinsics());
    *r.mutable_frame() = TestFrame(1.0, 2000).frame();
    r.set_site_id(huge);
    v1::DetectFrameResponse out;
    EXPECT_EQ(stub_->DetectFrame(&c, r, &out).error_code(), grpc::StatusCode::NOT_FOUND);
  }
  {
    const v1::SessionStart start = TestStart("robot-1", huge);
    EXPECT_EQ(RunPatrol(&start, {}).error_code(), grpc::StatusCode::NOT_FOUND);
  }
  grpc::ClientContext all;
  v1::ListAlertsRequest every;
  every.set_recent_s(1e300);  // everything ever cleared, no overflow
  EXPECT_TRUE(stub_->ListAlerts(&all, every, &resp).ok());
}

TEST_F(ServiceTest, UnknownMapIdIsNotFound) {
  StartServer(config_);
  const v1::SessionStart start = TestStart("robot-1", "no-such-site");
  grpc::Status s = RunPatrol(&start, {});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::NOT_FOUND) << s.error_message();
  ExpectStillServing();
}

TEST_F(ServiceTest, TruncatedImageDataIsInvalidArgument) {
  StartServer(config_);
  const v1::SessionStart start = TestStart();
  v1::PatrolRequest frame = TestFrame(1.0, 2000);
  std::string* data = frame.mutable_frame()->mutable_depth()->mutable_data();
  data->resize(data->size() - 7);
  grpc::Status s = RunPatrol(&start, {frame});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_NE(s.error_message().find("truncated"), std::string::npos) << s.error_message();
  ExpectStillServing();
}

TEST_F(ServiceTest, OversizedFrameIsResourceExhausted) {
  config_.set_max_frame_bytes(4096);  // a test frame is ~1.6 kB
  StartServer(config_);
  const v1::SessionStart start = TestStart();
  v1::PatrolRequest frame = TestFrame(1.0, 2000);
  frame.mutable_frame()->mutable_depth()->mutable_data()->append(8192, '\0');
  grpc::Status s = RunPatrol(&start, {frame});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  ExpectStillServing();
}

TEST_F(ServiceTest, TooManySessionsIsResourceExhausted) {
  config_.set_max_sessions(1);
  StartServer(config_);
  grpc::ClientContext ctx;
  auto first = stub_->Patrol(&ctx);
  v1::PatrolRequest start;
  *start.mutable_start() = TestStart("robot-a");
  ASSERT_TRUE(first->Write(start));
  v1::PatrolResponse resp;
  ASSERT_TRUE(first->Read(&resp));
  const v1::SessionStart second = TestStart("robot-b");
  grpc::Status s = RunPatrol(&second, {});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  first->WritesDone();
  EXPECT_TRUE(first->Finish().ok());
}

TEST_F(ServiceTest, FrameRateAboveLimitIsResourceExhausted) {
  config_.set_max_fps(2);  // bursts of 2 frames, then 2 per second
  StartServer(config_);
  const v1::SessionStart start = TestStart();
  std::vector<v1::PatrolRequest> frames;
  for (int i = 0; i < 10; ++i) frames.push_back(TestFrame(1.0 + 0.01 * i, 2000));
  std::vector<v1::PatrolResponse> responses;
  grpc::Status s = RunPatrol(&start, frames, &responses);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  EXPECT_GE(responses.size(), 3u);  // started + the burst
  EXPECT_LT(responses.size(), 11u);
}

TEST_F(ServiceTest, SecondSessionStartIsFailedPrecondition) {
  StartServer(config_);
  const v1::SessionStart start = TestStart();
  v1::PatrolRequest again;
  *again.mutable_start() = start;
  grpc::Status s = RunPatrol(&start, {again});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << s.error_message();
}

// ---------------------------------------------------------------- lifecycle

TEST_F(ServiceTest, CancelledStreamCleansUpItsSession) {
  StartServer(config_, /*delay_ms=*/50);
  {
    grpc::ClientContext ctx;
    auto stream = stub_->Patrol(&ctx);
    v1::PatrolRequest start;
    *start.mutable_start() = TestStart();
    ASSERT_TRUE(stream->Write(start));
    v1::PatrolResponse resp;
    ASSERT_TRUE(stream->Read(&resp));
    ASSERT_TRUE(stream->Write(TestFrame(1.0, 2000)));
    ASSERT_TRUE(stream->Read(&resp));
    ASSERT_TRUE(stream->Write(TestFrame(1.1, 2000)));  // in flight when cancelled
    ctx.TryCancel();
    EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::CANCELLED);
  }
  v1::ServerInfo info;
  for (int i = 0; i < 100; ++i) {
    info = Info();
    if (info.active_sessions() == 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(info.active_sessions(), 0);
  EXPECT_EQ(info.counters().sessions_created(), 1u);
  EXPECT_EQ(info.counters().sessions_destroyed(), info.counters().sessions_created());
}

TEST_F(ServiceTest, ShutdownEndsAStreamWaitingForItsClientWithUnavailable) {
  StartServer(config_);
  grpc::ClientContext ctx;
  auto stream = stub_->Patrol(&ctx);
  v1::PatrolRequest start;
  *start.mutable_start() = TestStart();
  ASSERT_TRUE(stream->Write(start));
  v1::PatrolResponse resp;
  ASSERT_TRUE(stream->Read(&resp));
  // The robot sends nothing more; the drain ends its stream at once, with
  // the drain's status (not a cancellation when the server stops).
  server_->Shutdown();
  EXPECT_FALSE(stream->Read(&resp));
  grpc::Status s = stream->Finish();
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAVAILABLE) << s.error_message();
  EXPECT_NE(s.error_message().find("shutting down"), std::string::npos) << s.error_message();
}

// A subscription opened while the server drains is refused at once, even
// with events in the log after its sequence: it resumes from that sequence
// on the next server (the log is durable), as Patrol and DetectFrame callers
// retry. ListAlerts still answers during the drain.
TEST_F(ServiceTest, WatchAlertsOpenedDuringADrainIsUnavailable) {
  StartServer(config_);
  const v1::SessionStart start = TestStart();
  std::vector<v1::PatrolRequest> frames;
  for (int i = 0; i < 25; ++i) frames.push_back(TestFrame(100.0 + 0.1 * i, 2000));
  ASSERT_TRUE(RunPatrol(&start, frames).ok());
  ASSERT_GE(Info().counters().alerts_logged(), 1u);  // events to replay

  server_->service()->BeginDrain();
  grpc::ClientContext watch_ctx;  // a deadline, so that a stream left open fails the test
  watch_ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  auto reader = stub_->WatchAlerts(&watch_ctx, v1::WatchAlertsRequest());
  v1::AlertEvent event;
  EXPECT_FALSE(reader->Read(&event)) << "an event was sent during the drain";
  grpc::Status s = reader->Finish();
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAVAILABLE) << s.error_message();
  EXPECT_NE(s.error_message().find("shutting down"), std::string::npos) << s.error_message();

  grpc::ClientContext list_ctx;
  v1::ListAlertsResponse list;
  EXPECT_TRUE(stub_->ListAlerts(&list_ctx, v1::ListAlertsRequest(), &list).ok());
  EXPECT_EQ(list.alerts_size(), 1);
}

TEST_F(ServiceTest, ShutdownLetsTheInFlightFrameFinish) {
  StartServer(config_, /*delay_ms=*/300);
  grpc::ClientContext ctx;
  auto stream = stub_->Patrol(&ctx);
  v1::PatrolRequest start;
  *start.mutable_start() = TestStart();
  ASSERT_TRUE(stream->Write(start));
  v1::PatrolResponse resp;
  ASSERT_TRUE(stream->Read(&resp));
  ASSERT_TRUE(stream->Write(TestFrame(1.0, 2000)));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the frame is on a worker
  std::thread stopper([&] { server_->Shutdown(); });
  ASSERT_TRUE(stream->Read(&resp));  // answered despite the shutdown
  EXPECT_EQ(resp.frame().kept_size(), 1);
  grpc::Status s = stream->Finish();
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAVAILABLE) << s.error_message();
  stopper.join();
}

TEST(TokensFileTest, CommentsAndBlankLinesSkippedAndBadFilesNamed) {
  TempDir dir;
  WriteTextFile(dir.file("tokens"), "# robots\n  secret-1  \n\nsecret-2\n");
  auto tokens = server::LoadTokensFile(dir.file("tokens"));
  ASSERT_TRUE(tokens.ok()) << tokens.status();
  EXPECT_EQ(*tokens, (std::set<std::string>{"secret-1", "secret-2"}));
  WriteTextFile(dir.file("empty"), "# nothing but a comment\n");
  EXPECT_EQ(server::LoadTokensFile(dir.file("empty")).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(server::LoadTokensFile(dir.file("none")).status().code(), absl::StatusCode::kNotFound);
  // A folder was "no token".
  auto folder = server::LoadTokensFile(dir.path());
  EXPECT_EQ(folder.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(folder.status().message().find("not a regular file"), std::string::npos) << folder.status();
}

TEST_F(ServiceTest, BearerTokenIsRequiredWhenConfigured) {
  WriteTextFile(dir_.file("tokens"), "# robots\nsecret-1\n\nsecret-2\n");
  config_.set_tokens_file(dir_.file("tokens"));
  StartServer(config_);
  {
    grpc::ClientContext ctx;
    v1::ServerInfo info;
    EXPECT_EQ(stub_->GetServerInfo(&ctx, {}, &info).error_code(),
              grpc::StatusCode::UNAUTHENTICATED);
  }
  {
    grpc::ClientContext ctx;
    ctx.AddMetadata("authorization", "Bearer wrong");
    v1::ServerInfo info;
    EXPECT_EQ(stub_->GetServerInfo(&ctx, {}, &info).error_code(),
              grpc::StatusCode::UNAUTHENTICATED);
  }
  {
    grpc::ClientContext ctx;
    ctx.AddMetadata("authorization", "Bearer secret-2");
    v1::ServerInfo info;
    EXPECT_TRUE(stub_->GetServerInfo(&ctx, {}, &info).ok());
  }
  {
    grpc::ClientContext ctx;
    v1::ResolveAlertRequest req;
    req.set_alert_id("home/1/1");
    req.set_resolved_by("carer");
    v1::ResolveAlertResponse resp;
    EXPECT_EQ(stub_->ResolveAlert(&ctx, req, &resp).error_code(),
              grpc::StatusCode::UNAUTHENTICATED);
  }
  grpc::ClientContext ctx;
  auto stream = stub_->Patrol(&ctx);
  stream->WritesDone();
  EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::UNAUTHENTICATED);
}

TEST_F(ServiceTest, NonLoopbackWithoutTlsIsRefused) {
  config_.set_listen_address("0.0.0.0:0");
  auto s = FloorwatchServer::Start(config_, FakeDeps());
  EXPECT_EQ(s.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(ServiceTest, HealthServiceReportsServing) {
  StartServer(config_);
  auto channel = grpc::CreateChannel("127.0.0.1:" + std::to_string(server_->port()),
                                     grpc::InsecureChannelCredentials());
  auto whole = server::CheckHealth(channel, 10);
  ASSERT_TRUE(whole.ok()) << whole.status();
  EXPECT_EQ(*whole, server::HealthStatus::kServing);
  auto detector = server::CheckHealth(channel, 10, "floorwatch.v1.FallDetector");
  ASSERT_TRUE(detector.ok()) << detector.status();
  EXPECT_EQ(*detector, server::HealthStatus::kServing);
  EXPECT_EQ(server::CheckHealth(channel, 10, "no.such.Service").status().code(),
            absl::StatusCode::kNotFound);
  server_->Shutdown();  // draining: NOT_SERVING or no longer answering
  auto after = server::CheckHealth(channel, 2);
  EXPECT_TRUE(!after.ok() || *after == server::HealthStatus::kNotServing);
}

}  // namespace
}  // namespace floorwatch::testing
