#include "server/alert_log.h"

#include <sqlite3.h>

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

TEST(SqliteAlertLogTest, MergedIntoIsStoredOnTheEventAndTheAlertAndReadBack) {
  testing::TempDir dir;
  const std::string path = dir.file("alerts.db");
  {
    auto log = OpenSqliteAlertLog(path);
    ASSERT_TRUE(log.ok());
    ASSERT_TRUE((*log)->Append(Event("c", v1::AlertEvent::CONFIRMED)).ok());
    v1::AlertEvent merge = Event("m", v1::AlertEvent::CLEARED);
    merge.set_merged_into("home/run/0");
    auto stored = (*log)->Append(merge);
    ASSERT_TRUE(stored.ok()) << stored.status();
    EXPECT_EQ(stored->merged_into(), "home/run/0");
  }
  auto log = OpenSqliteAlertLog(path);  // read back by a new connection
  ASSERT_TRUE(log.ok());
  auto events = (*log)->ReadAfter(0, "", 10);
  ASSERT_TRUE(events.ok());
  ASSERT_EQ(events->size(), 2u);
  EXPECT_EQ((*events)[0].merged_into(), "");
  EXPECT_EQ((*events)[1].merged_into(), "home/run/0");
  auto alerts = (*log)->ListAlerts("", 0);
  ASSERT_TRUE(alerts.ok());
  ASSERT_EQ(alerts->size(), 1u);
  EXPECT_FALSE((*alerts)[0].active());
  EXPECT_EQ((*alerts)[0].merged_into(), "home/run/0");
}

TEST(SqliteAlertLogTest, MergedIntoOnlyOnClearedEvents) {
  testing::TempDir dir;
  auto log = OpenSqliteAlertLog(dir.file("alerts.db"));
  ASSERT_TRUE(log.ok());
  v1::AlertEvent e = Event("u", v1::AlertEvent::UPDATED);
  e.set_merged_into("home/run/0");
  auto s = (*log)->Append(e);
  EXPECT_EQ(s.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.status().message().find("merged_into"), std::string::npos);
  EXPECT_EQ((*log)->LastSequence(), 0u);
}

TEST(SqliteAlertLogTest, ResolvedByIsStoredAndTheAlertAndEventCanBeLookedUp) {
  testing::TempDir dir;
  const std::string path = dir.file("alerts.db");
  {
    auto log = OpenSqliteAlertLog(path);
    ASSERT_TRUE(log.ok());
    ASSERT_TRUE((*log)->Append(Event("c", v1::AlertEvent::CONFIRMED, 2.5)).ok());
    auto active = (*log)->GetAlert("home/run/1");
    ASSERT_TRUE(active.ok()) << active.status();
    ASSERT_TRUE(active->has_value());
    EXPECT_TRUE((*active)->active());
    EXPECT_NEAR((*active)->position().x(), 2.5, 1e-12);
    EXPECT_EQ((*active)->resolved_by(), "");
    v1::AlertEvent r = Event("home/run/1/RESOLVED", v1::AlertEvent::CLEARED, 2.5);
    r.set_robot_id("");
    r.set_resolved_by("carer:anna");
    ASSERT_TRUE((*log)->Append(r).ok());
  }
  auto log = OpenSqliteAlertLog(path);  // read back by a new connection
  ASSERT_TRUE(log.ok());
  auto alert = (*log)->GetAlert("home/run/1");
  ASSERT_TRUE(alert.ok() && alert->has_value());
  EXPECT_FALSE((*alert)->active());
  EXPECT_EQ((*alert)->resolved_by(), "carer:anna");
  EXPECT_GT((*alert)->cleared_unix_ms(), 0);
  auto event = (*log)->FindEvent("home/run/1/RESOLVED");
  ASSERT_TRUE(event.ok() && event->has_value());
  EXPECT_EQ((*event)->sequence(), 2u);
  EXPECT_EQ((*event)->resolved_by(), "carer:anna");
  auto listed = (*log)->ListAlerts("", 0);
  ASSERT_TRUE(listed.ok());
  ASSERT_EQ(listed->size(), 1u);
  EXPECT_EQ((*listed)[0].resolved_by(), "carer:anna");
  // Unknown ids: no value, not an error.
  auto none = (*log)->GetAlert("home/run/2");
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());
  auto no_event = (*log)->FindEvent("nope");
  ASSERT_TRUE(no_event.ok());
  EXPECT_FALSE(no_event->has_value());
}

TEST(SqliteAlertLogTest, TextWithANulByteIsStoredWhole) {
  testing::TempDir dir;
  auto log = OpenSqliteAlertLog(dir.file("alerts.db"));
  ASSERT_TRUE(log.ok());
  const std::string id("home/run/1\0tail", 15);
  v1::AlertEvent e = Event(id + "/1/CONFIRMED", v1::AlertEvent::CONFIRMED);
  e.set_alert_id(id);
  ASSERT_TRUE((*log)->Append(e).ok());
  auto alert = (*log)->GetAlert(id);
  ASSERT_TRUE(alert.ok() && alert->has_value());
  EXPECT_EQ((*alert)->alert_id(), id);
  auto cut = (*log)->GetAlert("home/run/1");  // not the same alert
  ASSERT_TRUE(cut.ok());
  EXPECT_FALSE(cut->has_value());
  auto events = (*log)->ReadAfter(0, "", 10);
  ASSERT_TRUE(events.ok());
  ASSERT_EQ(events->size(), 1u);
  EXPECT_EQ((*events)[0].event_id(), id + "/1/CONFIRMED");
}

TEST(SqliteAlertLogTest, ResolvedByOnlyOnClearedEventsAndNotWithMergedInto) {
  testing::TempDir dir;
  auto log = OpenSqliteAlertLog(dir.file("alerts.db"));
  ASSERT_TRUE(log.ok());
  v1::AlertEvent u = Event("u", v1::AlertEvent::UPDATED);
  u.set_resolved_by("carer");
  auto s = (*log)->Append(u);
  EXPECT_EQ(s.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.status().message().find("resolved_by"), std::string::npos);
  v1::AlertEvent both = Event("b", v1::AlertEvent::CLEARED);
  both.set_resolved_by("carer");
  both.set_merged_into("home/run/0");
  s = (*log)->Append(both);
  EXPECT_EQ(s.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ((*log)->LastSequence(), 0u);
}

TEST(SqliteAlertLogTest, LogWrittenBeforeMergedIntoGetsTheColumnOnOpen) {
  testing::TempDir dir;
  const std::string path = dir.file("old.db");
  {  // The first schema, with one event and its alert.
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    const char* sql = R"sql(
      CREATE TABLE events (sequence INTEGER PRIMARY KEY AUTOINCREMENT,
        event_id TEXT NOT NULL UNIQUE, type INTEGER NOT NULL, alert_id TEXT NOT NULL,
        site_id TEXT NOT NULL, robot_id TEXT NOT NULL, x REAL NOT NULL, y REAL NOT NULL,
        z REAL NOT NULL, num_detections INTEGER NOT NULL, sensor_time_s REAL NOT NULL,
        created_unix_ms INTEGER NOT NULL);
      CREATE TABLE alerts (alert_id TEXT PRIMARY KEY, site_id TEXT NOT NULL,
        active INTEGER NOT NULL, x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
        num_detections INTEGER NOT NULL, confirmed_unix_ms INTEGER NOT NULL,
        updated_unix_ms INTEGER NOT NULL, cleared_unix_ms INTEGER NOT NULL,
        last_sequence INTEGER NOT NULL);
      INSERT INTO events (event_id, type, alert_id, site_id, robot_id, x, y, z,
        num_detections, sensor_time_s, created_unix_ms)
        VALUES ('old/1/CONFIRMED', 1, 'old', 'home', 'r', 1, 2, 0, 5, 10.0, 1000);
      INSERT INTO alerts VALUES ('old', 'home', 1, 1, 2, 0, 5, 1000, 1000, 0, 1);
    )sql";
    ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
  }
  auto log = OpenSqliteAlertLog(path);
  ASSERT_TRUE(log.ok()) << log.status();
  EXPECT_EQ((*log)->LastSequence(), 1u);
  auto old = (*log)->ReadAfter(0, "", 10);
  ASSERT_TRUE(old.ok()) << old.status();
  ASSERT_EQ(old->size(), 1u);
  EXPECT_EQ((*old)[0].event_id(), "old/1/CONFIRMED");
  EXPECT_EQ((*old)[0].merged_into(), "");
  v1::AlertEvent merge = Event("old/2/CLEARED", v1::AlertEvent::CLEARED);
  merge.set_alert_id("old");
  merge.set_merged_into("home/run/0");
  auto stored = (*log)->Append(merge);
  ASSERT_TRUE(stored.ok()) << stored.status();
  EXPECT_EQ(stored->sequence(), 2u);
  auto alerts = (*log)->ListAlerts("", 0);
  ASSERT_TRUE(alerts.ok());
  ASSERT_EQ(alerts->size(), 1u);
  EXPECT_EQ((*alerts)[0].merged_into(), "home/run/0");
  EXPECT_FALSE((*alerts)[0].active());
  // The later column too (resolved_by): empty for the old rows, stored for new ones.
  EXPECT_EQ((*alerts)[0].resolved_by(), "");
  v1::AlertEvent c = Event("new/1/CONFIRMED", v1::AlertEvent::CONFIRMED);
  c.set_alert_id("new");
  ASSERT_TRUE((*log)->Append(c).ok());
  v1::AlertEvent r = Event("new/RESOLVED", v1::AlertEvent::CLEARED);
  r.set_alert_id("new");
  r.set_resolved_by("carer");
  ASSERT_TRUE((*log)->Append(r).ok());
  auto resolved = (*log)->GetAlert("new");
  ASSERT_TRUE(resolved.ok() && resolved->has_value());
  EXPECT_EQ((*resolved)->resolved_by(), "carer");
}

TEST(SqliteAlertLogTest, UnopenablePathsAndFilesThatAreNotALogGetTheirOwnCodes) {
  // Each was INTERNAL, the path named three times.
  auto missing = OpenSqliteAlertLog("/nonexistent-dir/x/alerts.db");
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kNotFound) << missing.status();
  floorwatch::testing::TempDir dir;
  EXPECT_EQ(OpenSqliteAlertLog(dir.path()).status().code(), absl::StatusCode::kFailedPrecondition);
  for (const std::string& junk : {std::string(5000, 'x'), std::string("SQLite format 3") + '\0' + "garbage"}) {
    floorwatch::testing::WriteTextFile(dir.file("junk.db"), junk);
    auto log = OpenSqliteAlertLog(dir.file("junk.db"));
    EXPECT_EQ(log.status().code(), absl::StatusCode::kDataLoss) << log.status();
    const std::string message(log.status().message());
    EXPECT_EQ(message.find(dir.file("junk.db")), message.rfind(dir.file("junk.db"))) << message;
  }
}

}  // namespace
}  // namespace floorwatch::server
