// Alerts survive a server crash: a server process is killed with SIGKILL
// after logging alerts, a new one is started on the same alert log, takes
// the active alert over (the person still lying there is UPDATED under the
// same alert), and a subscriber that saw some events resumes after its last
// sequence and gets every later event exactly in order, old and new.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "absl/strings/str_cat.h"

#include "tests/server/server_test_util.h"
#include "tests/testing/temp_dir.h"

namespace floorwatch::testing {
namespace {

class ServerProcess {
 public:
  explicit ServerProcess(const std::string& dir) : dir_(dir) {
    std::remove((dir + "/port").c_str());
    pid_ = fork();
    if (pid_ == 0) {
      execl(FLOORWATCH_TEST_SERVER, FLOORWATCH_TEST_SERVER, dir.c_str(), nullptr);
      _exit(127);
    }
  }
  ~ServerProcess() { Kill(SIGKILL); }
  // The port once the server has written it (0 after 10 s without).
  int WaitPort() {
    for (int i = 0; i < 500; ++i) {
      std::ifstream in(dir_ + "/port");
      int port = 0;
      if (in >> port && port > 0) return port;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return 0;
  }
  void Kill(int sig) {
    if (pid_ <= 0) return;
    kill(pid_, sig);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
  }

 private:
  std::string dir_;
  pid_t pid_ = -1;
};

// Streams frames of a person at x = `x_mm` until the server has logged
// at least one alert event in the stream's answers.
std::vector<v1::AlertEvent> PatrolUntilAlert(v1::FallDetector::Stub* stub, uint16_t x_mm,
                                             double t0) {
  grpc::ClientContext ctx;
  auto stream = stub->Patrol(&ctx);
  v1::PatrolRequest start;
  *start.mutable_start() = TestStart();
  std::vector<v1::AlertEvent> events;
  v1::PatrolResponse resp;
  if (!stream->Write(start) || !stream->Read(&resp)) return events;
  for (int i = 0; i < 25; ++i) {
    if (!stream->Write(TestFrame(t0 + 0.1 * i, x_mm)) || !stream->Read(&resp)) break;
    for (const v1::AlertEvent& e : resp.frame().alerts()) events.push_back(e);
  }
  stream->WritesDone();
  stream->Finish();
  // The end of the patrol runs the site's pending validation: its events
  // are logged after the stream's last response. Collect them from the log
  // so `events` is everything this patrol logged.
  grpc::ClientContext list_ctx;
  v1::ListAlertsResponse list;
  if (!events.empty() && stub->ListAlerts(&list_ctx, v1::ListAlertsRequest(), &list).ok() &&
      list.last_sequence() > events.back().sequence()) {
    grpc::ClientContext watch_ctx;
    v1::WatchAlertsRequest req;
    req.set_after_sequence(events.back().sequence());
    auto reader = stub->WatchAlerts(&watch_ctx, req);
    v1::AlertEvent e;
    while (events.back().sequence() < list.last_sequence() && reader->Read(&e)) events.push_back(e);
    watch_ctx.TryCancel();
    reader->Finish();
  }
  return events;
}

TEST(RestartTest, AlertsSurviveKillAndSubscriberResumesWithoutLoss) {
  TempDir dir;
  std::vector<v1::AlertEvent> logged_before;
  uint64_t seen_up_to = 0;
  {
    ServerProcess server(dir.path());
    const int port = server.WaitPort();
    ASSERT_GT(port, 0);
    auto stub = Connect(port);
    logged_before = PatrolUntilAlert(stub.get(), 2000, 10.0);
    ASSERT_GE(logged_before.size(), 2u);  // CONFIRMED and at least one UPDATED
    // A subscriber reads only the first event, then the server dies.
    grpc::ClientContext ctx;
    auto reader = stub->WatchAlerts(&ctx, v1::WatchAlertsRequest());
    v1::AlertEvent e;
    ASSERT_TRUE(reader->Read(&e));
    EXPECT_EQ(e.event_id(), logged_before[0].event_id());
    seen_up_to = e.sequence();
    server.Kill(SIGKILL);
    v1::AlertEvent more;
    while (reader->Read(&more)) {
    }
    EXPECT_FALSE(reader->Finish().ok());
  }
  ServerProcess server(dir.path());
  const int port = server.WaitPort();
  ASSERT_GT(port, 0);
  auto stub = Connect(port);
  // The log is intact after the kill.
  {
    grpc::ClientContext ctx;
    v1::ListAlertsResponse list;
    ASSERT_TRUE(stub->ListAlerts(&ctx, v1::ListAlertsRequest(), &list).ok());
    EXPECT_EQ(list.last_sequence(), logged_before.back().sequence());
    ASSERT_EQ(list.alerts_size(), 1);
    EXPECT_TRUE(list.alerts(0).active());
  }
  // The new run took the active alert over.
  {
    grpc::ClientContext ctx;
    v1::ServerInfo info;
    ASSERT_TRUE(stub->GetServerInfo(&ctx, v1::GetServerInfoRequest(), &info).ok());
    EXPECT_EQ(info.counters().alerts_adopted(), 1u);
  }
  // The person still lying there: UPDATED under the same alert, its event
  // ids counting on from the earlier run's, no second alert.
  const std::string alert_id = logged_before[0].alert_id();
  std::vector<v1::AlertEvent> logged_after = PatrolUntilAlert(stub.get(), 2000, 50.0);
  ASSERT_FALSE(logged_after.empty());
  std::set<std::string> ids_before;
  for (const v1::AlertEvent& e : logged_before) ids_before.insert(e.event_id());
  for (const v1::AlertEvent& e : logged_after) {
    EXPECT_EQ(e.alert_id(), alert_id);
    EXPECT_EQ(e.type(), v1::AlertEvent::UPDATED) << e.event_id();
    EXPECT_EQ(ids_before.count(e.event_id()), 0u) << e.event_id();
  }
  EXPECT_EQ(logged_after[0].event_id(),
            absl::StrCat(alert_id, "/", logged_before.size() + 1, "/UPDATED"));
  // Then the first place is seen empty (the test camera looks past it at
  // a person 1.5 m farther): the adopted alert is CLEARED by this run's
  // fusion, and the second person is a new alert of the new run.
  const std::vector<v1::AlertEvent> second = PatrolUntilAlert(stub.get(), 3500, 60.0);
  int cleared = 0, confirmed = 0;
  std::string new_alert;
  for (const v1::AlertEvent& e : second) {
    if (e.alert_id() == alert_id) {
      EXPECT_EQ(e.type(), v1::AlertEvent::CLEARED) << e.event_id();
      EXPECT_TRUE(e.merged_into().empty());
      ++cleared;
    } else if (e.type() == v1::AlertEvent::CONFIRMED) {
      new_alert = e.alert_id();
      ++confirmed;
    }
  }
  EXPECT_EQ(cleared, 1);
  EXPECT_EQ(confirmed, 1);
  logged_after.insert(logged_after.end(), second.begin(), second.end());
  {
    grpc::ClientContext ctx;
    v1::ListAlertsResponse list;
    ASSERT_TRUE(stub->ListAlerts(&ctx, v1::ListAlertsRequest(), &list).ok());
    ASSERT_EQ(list.alerts_size(), 2);  // the cleared one is recent
    for (const v1::Alert& a : list.alerts()) {
      EXPECT_EQ(a.active(), a.alert_id() == new_alert) << a.alert_id();
    }
  }
  // The subscriber resumes after what it saw and gets the rest, in order.
  std::vector<v1::AlertEvent> expected(logged_before.begin() + 1, logged_before.end());
  expected.insert(expected.end(), logged_after.begin(), logged_after.end());
  grpc::ClientContext ctx;
  v1::WatchAlertsRequest req;
  req.set_after_sequence(seen_up_to);
  auto reader = stub->WatchAlerts(&ctx, req);
  std::vector<v1::AlertEvent> resumed;
  v1::AlertEvent e;
  while (resumed.size() < expected.size() && reader->Read(&e)) resumed.push_back(e);
  ctx.TryCancel();
  reader->Finish();
  ASSERT_EQ(resumed.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(resumed[i].event_id(), expected[i].event_id()) << i;
    EXPECT_EQ(resumed[i].sequence(), expected[i].sequence()) << i;
    if (i > 0) {
      EXPECT_GT(resumed[i].sequence(), resumed[i - 1].sequence());
    }
  }
  server.Kill(SIGTERM);
}

}  // namespace
}  // namespace floorwatch::testing
