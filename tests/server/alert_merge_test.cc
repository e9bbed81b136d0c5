// A merge of two validated people reaches the durable alert log and every
// subscriber: a real server (fake detector, real SiteFusion), a patrol that
// validates one person as two alerts and then brings them together, a live
// WatchAlerts subscriber, the SQLite log read directly, and a second server
// run on the same log that replays the merge to a resuming subscriber.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "server/alert_log.h"
#include "server/convert.h"
#include "tests/server/server_test_util.h"
#include "tests/testing/temp_dir.h"

namespace floorwatch::testing {
namespace {

using server::FloorwatchServer;

// A Patrol frame at time t whose fake detection is at map x = centre_mm / 1000.
// No other pixel has a return, so the frame never looks at anyone's place
// (nobody is cleared by looking; only a merge can clear here).
v1::PatrolRequest FrameAt(double t, uint16_t centre_mm) {
  Frame f;
  f.timestamp = t;
  f.T_map_camera = TestPose();
  f.depth = TestDepth(centre_mm, /*background_mm=*/0);
  v1::PatrolRequest r;
  server::FrameToProto(f, r.mutable_frame());
  return r;
}

// The patrol (TestConfig: validation every 1 s of sensor time from the first
// frame, 3 detections, same person within 1 m):
//   t = 1.0 .. 1.9  detections alternate between x = 2.0 and x = 3.2 m (1.2 m
//                   apart: two clusters) -> the validation at t = 2 confirms two people;
//   t = 2.0 .. 3.2  detections at x = 2.5 m -> the validation at t = 3 moves the
//                   person at 2.0 to 2.5, now 0.7 m from the other: merged.
std::vector<v1::PatrolRequest> MergingPatrol() {
  std::vector<v1::PatrolRequest> frames;
  for (int i = 0; i < 10; ++i) frames.push_back(FrameAt(1.0 + 0.1 * i, i % 2 == 0 ? 2000 : 3200));
  for (int i = 0; i < 13; ++i) frames.push_back(FrameAt(2.0 + 0.1 * i, 2500));
  return frames;
}

class AlertMergeTest : public ::testing::Test {
 protected:
  void SetUp() override { config_ = TestConfig(dir_.path()); }

  void StartServer() {
    auto s = FloorwatchServer::Start(config_, FakeDeps());
    ASSERT_TRUE(s.ok()) << s.status();
    server_ = std::move(*s);
    stub_ = Connect(server_->port());
  }

  // Streams `frames` as one session of `robot`; every response's alert
  // events, in order, and the last frame's validated people.
  void Patrol(const std::string& robot, const std::vector<v1::PatrolRequest>& frames,
              std::vector<v1::AlertEvent>* alerts, std::vector<v1::ValidatedPerson>* people,
              const std::function<void(const v1::FrameResult&)>& on_result = nullptr) {
    grpc::ClientContext ctx;
    auto stream = stub_->Patrol(&ctx);
    v1::PatrolRequest start;
    *start.mutable_start() = TestStart(robot);
    v1::PatrolResponse resp;
    ASSERT_TRUE(stream->Write(start) && stream->Read(&resp));
    for (const v1::PatrolRequest& f : frames) {
      ASSERT_TRUE(stream->Write(f) && stream->Read(&resp));
      if (on_result) on_result(resp.frame());
      for (const v1::AlertEvent& e : resp.frame().alerts()) alerts->push_back(e);
      if (people) people->assign(resp.frame().people().begin(), resp.frame().people().end());
    }
    stream->WritesDone();
    grpc::Status s = stream->Finish();
    ASSERT_TRUE(s.ok()) << s.error_message();
  }

  TempDir dir_;
  server::ServerConfig config_;
  std::unique_ptr<FloorwatchServer> server_;
  std::unique_ptr<v1::FallDetector::Stub> stub_;
};

// What a subscriber that applies the events ends up believing.
std::set<std::string> ActiveAfter(const std::vector<v1::AlertEvent>& events) {
  std::set<std::string> active;
  for (const v1::AlertEvent& e : events) {
    if (e.type() == v1::AlertEvent::CLEARED) {
      active.erase(e.alert_id());
    } else {
      active.insert(e.alert_id());
    }
  }
  return active;
}

TEST_F(AlertMergeTest, MergeIsClearedWithMergedIntoLoggedBeforeSentWatchedAndReplayed) {
  StartServer();
  // A live subscriber from the start of the log.
  grpc::ClientContext watch_ctx;
  auto reader = stub_->WatchAlerts(&watch_ctx, v1::WatchAlertsRequest());
  std::vector<v1::AlertEvent> watched;
  std::thread watcher([&] {
    v1::AlertEvent e;
    while (reader->Read(&e)) {
      watched.push_back(e);
      if (e.type() == v1::AlertEvent::CLEARED) break;
    }
  });

  // Every event a FrameResult carries must already be in the SQLite log.
  auto log = server::OpenSqliteAlertLog(config_.alert_db());
  ASSERT_TRUE(log.ok()) << log.status();
  int checked_in_log = 0;
  auto check_logged = [&](const v1::FrameResult& r) {
    for (const v1::AlertEvent& e : r.alerts()) {
      auto stored = (*log)->ReadAfter(e.sequence() - 1, "", 1);
      ASSERT_TRUE(stored.ok()) << stored.status();
      ASSERT_EQ(stored->size(), 1u) << e.event_id();
      EXPECT_EQ((*stored)[0].event_id(), e.event_id());
      EXPECT_EQ((*stored)[0].merged_into(), e.merged_into());
      ++checked_in_log;
    }
  };
  std::vector<v1::AlertEvent> alerts;
  std::vector<v1::ValidatedPerson> people;
  Patrol("robot-1", MergingPatrol(), &alerts, &people, check_logged);
  watcher.join();
  watch_ctx.TryCancel();
  reader->Finish();

  // CONFIRMED A, CONFIRMED B (t = 2), then UPDATED A and CLEARED B merged into A (t = 3).
  ASSERT_EQ(alerts.size(), 4u);
  EXPECT_EQ(checked_in_log, 4);
  EXPECT_EQ(alerts[0].type(), v1::AlertEvent::CONFIRMED);
  EXPECT_EQ(alerts[1].type(), v1::AlertEvent::CONFIRMED);
  const std::string a = alerts[0].alert_id(), b = alerts[1].alert_id();
  EXPECT_NE(a, b);
  EXPECT_NEAR(alerts[0].position().x(), 2.0, 1e-6);
  EXPECT_NEAR(alerts[1].position().x(), 3.2, 1e-6);
  EXPECT_EQ(alerts[2].type(), v1::AlertEvent::UPDATED);
  EXPECT_EQ(alerts[2].alert_id(), a);
  EXPECT_TRUE(alerts[2].merged_into().empty());
  EXPECT_EQ(alerts[2].num_detections(), alerts[0].num_detections() + alerts[1].num_detections() +
                                            10);  // the 10 detections at x = 2.5 before t = 3
  const v1::AlertEvent& merge = alerts[3];
  EXPECT_EQ(merge.type(), v1::AlertEvent::CLEARED);
  EXPECT_EQ(merge.alert_id(), b);
  EXPECT_EQ(merge.merged_into(), a);
  EXPECT_DOUBLE_EQ(merge.sensor_time_s(), 3.0);
  EXPECT_EQ(merge.robot_id(), "robot-1");
  for (size_t i = 1; i < alerts.size(); ++i) {
    EXPECT_GT(alerts[i].sequence(), alerts[i - 1].sequence());
  }
  for (const v1::AlertEvent& e : {alerts[0], alerts[1], alerts[3]}) {
    EXPECT_TRUE(e.type() == v1::AlertEvent::CLEARED || e.merged_into().empty());
  }
  // The site now has one person, the surviving alert.
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0].alert_id(), a);

  // The live subscriber got the same four events and is left with A only.
  ASSERT_EQ(watched.size(), 4u);
  for (size_t i = 0; i < watched.size(); ++i) {
    EXPECT_EQ(watched[i].event_id(), alerts[i].event_id());
    EXPECT_EQ(watched[i].sequence(), alerts[i].sequence());
    EXPECT_EQ(watched[i].merged_into(), alerts[i].merged_into());
  }
  EXPECT_EQ(ActiveAfter(watched), std::set<std::string>{a});

  // ListAlerts: A active, B cleared and merged into A.
  {
    grpc::ClientContext ctx;
    v1::ListAlertsRequest req;
    req.set_recent_s(600);
    v1::ListAlertsResponse list;
    ASSERT_TRUE(stub_->ListAlerts(&ctx, req, &list).ok());
    std::map<std::string, v1::Alert> by_id;
    for (const v1::Alert& x : list.alerts()) by_id[x.alert_id()] = x;
    ASSERT_EQ(by_id.size(), 2u);
    EXPECT_TRUE(by_id[a].active());
    EXPECT_TRUE(by_id[a].merged_into().empty());
    EXPECT_FALSE(by_id[b].active());
    EXPECT_EQ(by_id[b].merged_into(), a);
    EXPECT_EQ(by_id[b].last_sequence(), merge.sequence());
  }

  // A new server run on the same log: a subscriber resuming after the
  // second CONFIRMED gets the UPDATED and the merge, merged_into included.
  server_->Shutdown();
  server_.reset();
  StartServer();
  grpc::ClientContext resume_ctx;
  v1::WatchAlertsRequest resume;
  resume.set_after_sequence(alerts[1].sequence());
  auto replay = stub_->WatchAlerts(&resume_ctx, resume);
  v1::AlertEvent e;
  // On a failed read the stream's status says why (seen once, under
  // ThreadSanitizer on a loaded machine, without it).
  auto read = [&] {
    if (replay->Read(&e)) return true;
    const grpc::Status s = replay->Finish();
    ADD_FAILURE() << "the replay ended: " << s.error_code() << " " << s.error_message();
    return false;
  };
  ASSERT_TRUE(read());
  EXPECT_EQ(e.event_id(), alerts[2].event_id());
  ASSERT_TRUE(read());
  EXPECT_EQ(e.event_id(), merge.event_id());
  EXPECT_EQ(e.type(), v1::AlertEvent::CLEARED);
  EXPECT_EQ(e.merged_into(), a);
  EXPECT_EQ(e.sequence(), merge.sequence());
  resume_ctx.TryCancel();
  replay->Finish();
}

// Event ids are <alert_id>/<n>/<TYPE>, n = the n-th event of that alert.
int EventNumber(const v1::AlertEvent& e) {
  std::vector<std::string> parts = absl::StrSplit(e.event_id(), '/');
  int n = -1;
  if (parts.size() < 2 || !absl::SimpleAtoi(parts[parts.size() - 2], &n)) return -1;
  return n;
}

TEST_F(AlertMergeTest, ConcurrentRobotsOnOneSiteLogEveryAlertsEventsInOrder) {
  StartServer();
  // Two robots on the same site at the same time (two workers): each sees
  // the person at x = 2 m, then its place empty (background 2 m, no return
  // at the centre), again and again, so alerts are confirmed and cleared
  // by frames of both robots.
  auto robot = [&](const std::string& id, double t0, std::vector<v1::AlertEvent>* out) {
    std::vector<v1::PatrolRequest> frames;
    double t = t0;
    for (int round = 0; round < 3; ++round) {
      for (int i = 0; i < 25; ++i, t += 0.1) frames.push_back(TestFrame(t, 2000));
      for (int i = 0; i < 30; ++i, t += 0.1) frames.push_back(TestFrame(t, 0));
    }
    Patrol(id, frames, out, nullptr);
  };
  std::vector<v1::AlertEvent> from1, from2;
  std::thread r1(robot, "robot-1", 10.0, &from1);
  std::thread r2(robot, "robot-2", 10.05, &from2);
  r1.join();
  r2.join();
  EXPECT_GT(from1.size() + from2.size(), 0u);

  auto log = server::OpenSqliteAlertLog(config_.alert_db());
  ASSERT_TRUE(log.ok()) << log.status();
  auto events = (*log)->ReadAfter(0, "", 100000);
  ASSERT_TRUE(events.ok());
  // Every event a robot was sent is in the log, under the same sequence.
  // The log may hold more: when the last robot closes its stream, the
  // site's pending validation runs (docs/service.md, "The end of a
  // patrol") and its events go to the log and the subscribers, not to the
  // closing stream. Whether that validation has anything to say depends on
  // which robot's frames came last, so such events are allowed, but only
  // after every streamed one.
  std::map<std::string, uint64_t> logged;
  for (const v1::AlertEvent& e : *events) logged[e.event_id()] = e.sequence();
  uint64_t last_streamed = 0;
  for (const auto* from : {&from1, &from2}) {
    for (const v1::AlertEvent& e : *from) {
      auto it = logged.find(e.event_id());
      ASSERT_NE(it, logged.end()) << e.event_id() << " was sent but not logged";
      EXPECT_EQ(it->second, e.sequence()) << e.event_id();
      last_streamed = std::max(last_streamed, e.sequence());
    }
  }
  ASSERT_GE(events->size(), from1.size() + from2.size());
  for (const v1::AlertEvent& e : *events) {
    const bool streamed =
        std::any_of(from1.begin(), from1.end(),
                    [&](const v1::AlertEvent& x) { return x.event_id() == e.event_id(); }) ||
        std::any_of(from2.begin(), from2.end(),
                    [&](const v1::AlertEvent& x) { return x.event_id() == e.event_id(); });
    if (!streamed) {
      EXPECT_GT(e.sequence(), last_streamed)
          << e.event_id() << ": logged, never streamed, and not from the end of the patrol";
    }
  }
  // Per alert, in log order: CONFIRMED first, event numbers 1, 2, 3, ...,
  // nothing after CLEARED.
  std::map<std::string, std::vector<v1::AlertEvent>> by_alert;
  int cleared = 0;
  for (const v1::AlertEvent& e : *events) {
    by_alert[e.alert_id()].push_back(e);
    if (e.type() == v1::AlertEvent::CLEARED) ++cleared;
  }
  EXPECT_GE(cleared, 1);
  for (const auto& [id, list] : by_alert) {
    EXPECT_EQ(list.front().type(), v1::AlertEvent::CONFIRMED) << id;
    for (size_t i = 0; i < list.size(); ++i) {
      EXPECT_EQ(EventNumber(list[i]), static_cast<int>(i) + 1) << list[i].event_id();
      if (list[i].type() == v1::AlertEvent::CLEARED) {
        EXPECT_EQ(i + 1, list.size()) << id << ": events after its CLEARED";
      }
    }
  }
}

}  // namespace
}  // namespace floorwatch::testing
