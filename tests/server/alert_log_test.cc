#include "server/alert_log.h"

#include <gtest/gtest.h>

#include "tests/testing/temp_dir.h"

namespace floorwatch::server {
namespace {

v1::AlertEvent Event(const std::string& id, v1::AlertEvent::Type type, double x = 1.0) {
  v1::AlertEvent e;
  e.set_event_id(id);
  e.set_alert_id("home/run/1");
  e.set_site_id("home");
  e.set_robot_id("robot-1");
  e.set_type(type);
  e.mutable_position()->set_x(x);
  e.set_num_detections(5);
  return e;
}

TEST(SqliteAlertLogTest, SequencesIncreaseAndSurviveReopen) {
  testing::TempDir dir;
  const std::string path = dir.file("alerts.db");
  {
    auto log = OpenSqliteAlertLog(path);
    ASSERT_TRUE(log.ok()) << log.status();
    auto a = (*log)->Append(Event("e1", v1::AlertEvent::CONFIRMED));
    auto b = (*log)->Append(Event("e2", v1::AlertEvent::UPDATED, 1.5));
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->sequence(), 1u);
    EXPECT_EQ(b->sequence(), 2u);
    EXPECT_GT(a->created_unix_ms(), 0);
  }
  auto log = OpenSqliteAlertLog(path);
  ASSERT_TRUE(log.ok());
  EXPECT_EQ((*log)->LastSequence(), 2u);
  auto c = (*log)->Append(Event("e3", v1::AlertEvent::CLEARED));
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->sequence(), 3u);
  auto events = (*log)->ReadAfter(1, "", 10);
  ASSERT_TRUE(events.ok());
  ASSERT_EQ(events->size(), 2u);
  EXPECT_EQ((*events)[0].event_id(), "e2");
  EXPECT_DOUBLE_EQ((*events)[0].position().x(), 1.5);
  EXPECT_EQ((*events)[1].type(), v1::AlertEvent::CLEARED);
}

TEST(SqliteAlertLogTest, AppendIsIdempotentOnEventId) {
  testing::TempDir dir;
  auto log = OpenSqliteAlertLog(dir.file("alerts.db"));
  ASSERT_TRUE(log.ok());
  auto first = (*log)->Append(Event("same", v1::AlertEvent::CONFIRMED));
  auto again = (*log)->Append(Event("same", v1::AlertEvent::CONFIRMED, 9.0));
  ASSERT_TRUE(first.ok() && again.ok());
  EXPECT_EQ(first->sequence(), again->sequence());
  EXPECT_DOUBLE_EQ(again->position().x(), 1.0);  // the stored event, unchanged
  EXPECT_EQ((*log)->LastSequence(), 1u);
}

TEST(SqliteAlertLogTest, ListAlertsTracksActiveAndRecentlyCleared) {
  testing::TempDir dir;
  auto log = OpenSqliteAlertLog(dir.file("alerts.db"));
  ASSERT_TRUE(log.ok());
  ASSERT_TRUE((*log)->Append(Event("c", v1::AlertEvent::CONFIRMED)).ok());
  auto active = (*log)->ListAlerts("", INT64_MAX);
  ASSERT_TRUE(active.ok());
  ASSERT_EQ(active->size(), 1u);
  EXPECT_TRUE((*active)[0].active());
  ASSERT_TRUE((*log)->Append(Event("x", v1::AlertEvent::CLEARED)).ok());
  auto only_active = (*log)->ListAlerts("", INT64_MAX);
  EXPECT_TRUE(only_active->empty());
  auto recent = (*log)->ListAlerts("", 0);
  ASSERT_EQ(recent->size(), 1u);
  EXPECT_FALSE((*recent)[0].active());
  EXPECT_GT((*recent)[0].cleared_unix_ms(), 0);
  EXPECT_TRUE((*log)->ListAlerts("other-site", 0)->empty());
}

TEST(SqliteAlertLogTest, RejectsEventsWithoutIdsOrType) {
  testing::TempDir dir;
  auto log = OpenSqliteAlertLog(dir.file("alerts.db"));
  ASSERT_TRUE(log.ok());
  EXPECT_EQ((*log)->Append(Event("", v1::AlertEvent::CONFIRMED)).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ((*log)->Append(Event("e", v1::AlertEvent::TYPE_UNSPECIFIED)).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(SqliteAlertLogTest, UnopenablePathIsInternal) {
  EXPECT_EQ(OpenSqliteAlertLog("/nonexistent-dir/x/alerts.db").status().code(),
            absl::StatusCode::kInternal);
}

}  // namespace
}  // namespace floorwatch::server
