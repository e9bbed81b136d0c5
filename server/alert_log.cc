#include "server/alert_log.h"

#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cstdint>
#include <mutex>
#include <optional>

#include "absl/strings/str_cat.h"

namespace floorwatch::server {

int64_t NowUnixMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

namespace {

constexpr char kSchema[] = R"sql(
CREATE TABLE IF NOT EXISTS events (
  sequence INTEGER PRIMARY KEY AUTOINCREMENT,
  event_id TEXT NOT NULL UNIQUE,
  type INTEGER NOT NULL,
  alert_id TEXT NOT NULL,
  site_id TEXT NOT NULL,
  robot_id TEXT NOT NULL,
  x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
  num_detections INTEGER NOT NULL,
  sensor_time_s REAL NOT NULL,
  created_unix_ms INTEGER NOT NULL,
  merged_into TEXT NOT NULL DEFAULT '',
  resolved_by TEXT NOT NULL DEFAULT '');
CREATE INDEX IF NOT EXISTS events_site ON events(site_id, sequence);
CREATE TABLE IF NOT EXISTS alerts (
  alert_id TEXT PRIMARY KEY,
  site_id TEXT NOT NULL,
  active INTEGER NOT NULL,
  x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
  num_detections INTEGER NOT NULL,
  confirmed_unix_ms INTEGER NOT NULL,
  updated_unix_ms INTEGER NOT NULL,
  cleared_unix_ms INTEGER NOT NULL,
  last_sequence INTEGER NOT NULL,
  merged_into TEXT NOT NULL DEFAULT '',
  resolved_by TEXT NOT NULL DEFAULT '');
)sql";

// Columns added after the first schema: (table, column, definition). A log
// written before them gets them with ALTER TABLE on open (old rows: '').
constexpr const char* kAddedColumns[][3] = {
    {"events", "merged_into", "TEXT NOT NULL DEFAULT ''"},
    {"alerts", "merged_into", "TEXT NOT NULL DEFAULT ''"},
    {"events", "resolved_by", "TEXT NOT NULL DEFAULT ''"},
    {"alerts", "resolved_by", "TEXT NOT NULL DEFAULT ''"},
};

constexpr char kEventColumns[] =
    "sequence, event_id, type, alert_id, site_id, robot_id, x, y, z, num_detections, "
    "sensor_time_s, created_unix_ms, merged_into, resolved_by";

constexpr char kAlertColumns[] =
    "alert_id, site_id, active, x, y, z, num_detections, confirmed_unix_ms, updated_unix_ms, "
    "cleared_unix_ms, last_sequence, merged_into, resolved_by";

// A prepared statement, finalised on scope exit.
class Stmt {
 public:
  Stmt(sqlite3* db, const std::string& sql) { rc_ = sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr); }
  ~Stmt() { sqlite3_finalize(s_); }
  bool ok() const { return rc_ == SQLITE_OK; }
  sqlite3_stmt* get() { return s_; }
  // With the length: a string holding a NUL byte is stored whole.
  void Bind(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  }
  void Bind(int i, int64_t v) { sqlite3_bind_int64(s_, i, v); }
  void Bind(int i, double v) { sqlite3_bind_double(s_, i, v); }
  int Step() { return sqlite3_step(s_); }

 private:
  sqlite3_stmt* s_ = nullptr;
  int rc_ = SQLITE_ERROR;
};

std::string Text(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  if (!t) return "";
  return std::string(reinterpret_cast<const char*>(t), static_cast<size_t>(sqlite3_column_bytes(s, i)));
}

v1::AlertEvent EventFromRow(sqlite3_stmt* s) {
  v1::AlertEvent e;
  e.set_sequence(static_cast<uint64_t>(sqlite3_column_int64(s, 0)));
  e.set_event_id(Text(s, 1));
  e.set_type(static_cast<v1::AlertEvent::Type>(sqlite3_column_int(s, 2)));
  e.set_alert_id(Text(s, 3));
  e.set_site_id(Text(s, 4));
  e.set_robot_id(Text(s, 5));
  e.mutable_position()->set_x(sqlite3_column_double(s, 6));
  e.mutable_position()->set_y(sqlite3_column_double(s, 7));
  e.mutable_position()->set_z(sqlite3_column_double(s, 8));
  e.set_num_detections(sqlite3_column_int(s, 9));
  e.set_sensor_time_s(sqlite3_column_double(s, 10));
  e.set_created_unix_ms(sqlite3_column_int64(s, 11));
  e.set_merged_into(Text(s, 12));
  e.set_resolved_by(Text(s, 13));
  return e;
}

v1::Alert AlertFromRow(sqlite3_stmt* s) {
  v1::Alert a;
  a.set_alert_id(Text(s, 0));
  a.set_site_id(Text(s, 1));
  a.set_active(sqlite3_column_int(s, 2) != 0);
  a.mutable_position()->set_x(sqlite3_column_double(s, 3));
  a.mutable_position()->set_y(sqlite3_column_double(s, 4));
  a.mutable_position()->set_z(sqlite3_column_double(s, 5));
  a.set_num_detections(sqlite3_column_int(s, 6));
  a.set_confirmed_unix_ms(sqlite3_column_int64(s, 7));
  a.set_updated_unix_ms(sqlite3_column_int64(s, 8));
  a.set_cleared_unix_ms(sqlite3_column_int64(s, 9));
  a.set_last_sequence(static_cast<uint64_t>(sqlite3_column_int64(s, 10)));
  a.set_merged_into(Text(s, 11));
  a.set_resolved_by(Text(s, 12));
  return a;
}

// The most specific status for an SQLite result code: a file that is not
// a database or is corrupt is DATA_LOSS, a full disk RESOURCE_EXHAUSTED, a
// read-only file PERMISSION_DENIED, a lock held too long UNAVAILABLE.
absl::Status SqliteStatus(int rc, const std::string& message) {
  switch (rc & 0xff) {
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB: return absl::DataLossError(message);
    case SQLITE_FULL: return absl::ResourceExhaustedError(message);
    case SQLITE_READONLY:
    case SQLITE_PERM:
    case SQLITE_AUTH: return absl::PermissionDeniedError(message);
    case SQLITE_BUSY:
    case SQLITE_LOCKED: return absl::UnavailableError(message);
    default: return absl::InternalError(message);
  }
}

#define FW_TRY(expr)                    \
  do {                                  \
    absl::Status _s = (expr);           \
    if (!_s.ok()) return _s;            \
  } while (0)

class SqliteAlertLog final : public AlertLogInterface {
 public:
  explicit SqliteAlertLog(sqlite3* db) : db_(db) {}
  ~SqliteAlertLog() override { sqlite3_close(db_); }

  absl::Status Init() {
    for (const char* pragma : {"PRAGMA journal_mode=WAL;", "PRAGMA synchronous=FULL;",
                               "PRAGMA busy_timeout=5000;"}) {
      FW_TRY(Exec(pragma));
    }
    FW_TRY(Exec(kSchema));
    for (const auto& added : kAddedColumns) FW_TRY(AddColumnIfMissing(added));
    return absl::OkStatus();
  }

  absl::StatusOr<v1::AlertEvent> Append(const v1::AlertEvent& event) override {
    if (event.event_id().empty() || event.alert_id().empty()) {
      return absl::InvalidArgumentError("alert event: event_id and alert_id are required");
    }
    if (event.type() == v1::AlertEvent::TYPE_UNSPECIFIED) {
      return absl::InvalidArgumentError("alert event: type is TYPE_UNSPECIFIED");
    }
    if (!event.merged_into().empty() && event.type() != v1::AlertEvent::CLEARED) {
      return absl::InvalidArgumentError(
          absl::StrCat("alert event ", event.event_id(), ": merged_into is set on a ",
                       v1::AlertEvent::Type_Name(event.type()), " event (CLEARED only)"));
    }
    if (!event.resolved_by().empty() && event.type() != v1::AlertEvent::CLEARED) {
      return absl::InvalidArgumentError(
          absl::StrCat("alert event ", event.event_id(), ": resolved_by is set on a ",
                       v1::AlertEvent::Type_Name(event.type()), " event (CLEARED only)"));
    }
    if (!event.resolved_by().empty() && !event.merged_into().empty()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "alert event ", event.event_id(), ": both merged_into and resolved_by are set"));
    }
    std::lock_guard<std::mutex> lock(mu_);
    {
      auto existing = FindLocked(event.event_id());
      if (!existing.ok()) return existing.status();
      if (existing->has_value()) return **existing;
    }
    v1::AlertEvent e = event;
    e.set_created_unix_ms(NowUnixMs());
    absl::Status s = Exec("BEGIN IMMEDIATE;");
    if (!s.ok()) return s;
    s = InsertLocked(&e);
    if (s.ok()) s = UpdateAlertLocked(e);
    if (!s.ok()) {
      Exec("ROLLBACK;").IgnoreError();
      return s;
    }
    s = Exec("COMMIT;");
    if (!s.ok()) {
      Exec("ROLLBACK;").IgnoreError();
      return s;
    }
    last_sequence_ = e.sequence();
    return e;
  }

  absl::StatusOr<std::vector<v1::AlertEvent>> ReadAfter(uint64_t after, const std::string& site_id,
                                                        int limit) const override {
    std::lock_guard<std::mutex> lock(mu_);
    std::string sql = absl::StrCat("SELECT ", kEventColumns, " FROM events WHERE sequence > ?1",
                                   site_id.empty() ? "" : " AND site_id = ?3",
                                   " ORDER BY sequence LIMIT ?2;");
    Stmt st(db_, sql);
    if (!st.ok()) return Error("read events");
    // SQLite integers are signed: a sequence beyond INT64_MAX is after every event.
    st.Bind(1, static_cast<int64_t>(std::min<uint64_t>(after, INT64_MAX)));
    st.Bind(2, static_cast<int64_t>(limit));
    if (!site_id.empty()) st.Bind(3, site_id);
    std::vector<v1::AlertEvent> out;
    int rc;
    while ((rc = st.Step()) == SQLITE_ROW) out.push_back(EventFromRow(st.get()));
    if (rc != SQLITE_DONE) return Error("read events");
    return out;
  }

  absl::StatusOr<std::vector<v1::Alert>> ListAlerts(const std::string& site_id,
                                                    int64_t cleared_since) const override {
    std::lock_guard<std::mutex> lock(mu_);
    std::string sql = absl::StrCat("SELECT ", kAlertColumns,
                                   " FROM alerts WHERE (active = 1 OR cleared_unix_ms >= ?1)");
    if (!site_id.empty()) sql += " AND site_id = ?2";
    sql += " ORDER BY last_sequence;";
    Stmt st(db_, sql);
    if (!st.ok()) return Error("list alerts");
    st.Bind(1, cleared_since);
    if (!site_id.empty()) st.Bind(2, site_id);
    std::vector<v1::Alert> out;
    int rc;
    while ((rc = st.Step()) == SQLITE_ROW) out.push_back(AlertFromRow(st.get()));
    if (rc != SQLITE_DONE) return Error("list alerts");
    return out;
  }

  absl::StatusOr<std::optional<v1::Alert>> GetAlert(const std::string& alert_id) const override {
    std::lock_guard<std::mutex> lock(mu_);
    Stmt st(db_, absl::StrCat("SELECT ", kAlertColumns, " FROM alerts WHERE alert_id = ?1;"));
    if (!st.ok()) return Error("find alert");
    st.Bind(1, alert_id);
    const int rc = st.Step();
    if (rc == SQLITE_ROW) return std::optional<v1::Alert>(AlertFromRow(st.get()));
    if (rc != SQLITE_DONE) return Error("find alert");
    return std::optional<v1::Alert>();
  }

  absl::StatusOr<std::optional<v1::AlertEvent>> FindEvent(const std::string& event_id) const override {
    std::lock_guard<std::mutex> lock(mu_);
    return FindLocked(event_id);
  }

  uint64_t LastSequence() const override {
    std::lock_guard<std::mutex> lock(mu_);
    return last_sequence_;
  }

  absl::Status LoadLastSequence() {
    Stmt st(db_, "SELECT COALESCE(MAX(sequence), 0) FROM events;");
    if (!st.ok() || st.Step() != SQLITE_ROW) return Error("read last sequence");
    last_sequence_ = static_cast<uint64_t>(sqlite3_column_int64(st.get(), 0));
    return absl::OkStatus();
  }

 private:
  absl::Status Error(const std::string& what) const {
    return SqliteStatus(sqlite3_extended_errcode(db_), absl::StrCat(what, ": ", sqlite3_errmsg(db_)));
  }
  absl::Status Exec(const char* sql) const {
    char* err = nullptr;
    if (const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, &err); rc != SQLITE_OK) {
      std::string msg = err ? err : "unknown error";
      sqlite3_free(err);
      return SqliteStatus(rc, msg);
    }
    return absl::OkStatus();
  }

  // ALTER TABLE <table> ADD COLUMN <column> <definition> unless it exists.
  absl::Status AddColumnIfMissing(const char* const (&added)[3]) {
    Stmt st(db_, absl::StrCat("PRAGMA table_info(", added[0], ");"));
    if (!st.ok()) return Error(absl::StrCat("read the columns of ", added[0]));
    int rc;
    while ((rc = st.Step()) == SQLITE_ROW) {
      if (Text(st.get(), 1) == added[1]) return absl::OkStatus();
    }
    if (rc != SQLITE_DONE) return Error(absl::StrCat("read the columns of ", added[0]));
    return Exec(absl::StrCat("ALTER TABLE ", added[0], " ADD COLUMN ", added[1], " ", added[2], ";")
                    .c_str());
  }

  absl::StatusOr<std::optional<v1::AlertEvent>> FindLocked(const std::string& event_id) const {
    Stmt st(db_, absl::StrCat("SELECT ", kEventColumns, " FROM events WHERE event_id = ?1;"));
    if (!st.ok()) return Error("find event");
    st.Bind(1, event_id);
    const int rc = st.Step();
    if (rc == SQLITE_ROW) return std::optional<v1::AlertEvent>(EventFromRow(st.get()));
    if (rc != SQLITE_DONE) return Error("find event");
    return std::optional<v1::AlertEvent>();
  }

  absl::Status InsertLocked(v1::AlertEvent* e) {
    Stmt st(db_,
            "INSERT INTO events (event_id, type, alert_id, site_id, robot_id, x, y, z, "
            "num_detections, sensor_time_s, created_unix_ms, merged_into, resolved_by) VALUES "
            "(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13);");
    if (!st.ok()) return Error("insert event");
    st.Bind(1, e->event_id());
    st.Bind(2, static_cast<int64_t>(e->type()));
    st.Bind(3, e->alert_id());
    st.Bind(4, e->site_id());
    st.Bind(5, e->robot_id());
    st.Bind(6, e->position().x());
    st.Bind(7, e->position().y());
    st.Bind(8, e->position().z());
    st.Bind(9, static_cast<int64_t>(e->num_detections()));
    st.Bind(10, e->sensor_time_s());
    st.Bind(11, e->created_unix_ms());
    st.Bind(12, e->merged_into());
    st.Bind(13, e->resolved_by());
    if (st.Step() != SQLITE_DONE) return Error("insert event");
    e->set_sequence(static_cast<uint64_t>(sqlite3_last_insert_rowid(db_)));
    return absl::OkStatus();
  }

  absl::Status UpdateAlertLocked(const v1::AlertEvent& e) {
    const bool cleared = e.type() == v1::AlertEvent::CLEARED;
    Stmt st(db_,
            "INSERT INTO alerts (alert_id, site_id, active, x, y, z, num_detections, "
            "confirmed_unix_ms, updated_unix_ms, cleared_unix_ms, last_sequence, merged_into, "
            "resolved_by) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?8, ?9, ?10, ?11, ?12) ON "
            "CONFLICT(alert_id) DO UPDATE SET active = ?3, x = ?4, y = ?5, z = ?6, "
            "num_detections = ?7, updated_unix_ms = ?8, cleared_unix_ms = ?9, last_sequence = ?10, "
            "merged_into = ?11, resolved_by = ?12;");
    if (!st.ok()) return Error("update alert");
    st.Bind(1, e.alert_id());
    st.Bind(2, e.site_id());
    st.Bind(3, static_cast<int64_t>(cleared ? 0 : 1));
    st.Bind(4, e.position().x());
    st.Bind(5, e.position().y());
    st.Bind(6, e.position().z());
    st.Bind(7, static_cast<int64_t>(e.num_detections()));
    st.Bind(8, e.created_unix_ms());
    st.Bind(9, static_cast<int64_t>(cleared ? e.created_unix_ms() : 0));
    st.Bind(10, static_cast<int64_t>(e.sequence()));
    st.Bind(11, e.merged_into());
    st.Bind(12, e.resolved_by());
    if (st.Step() != SQLITE_DONE) return Error("update alert");
    return absl::OkStatus();
  }

  sqlite3* db_;
  mutable std::mutex mu_;
  uint64_t last_sequence_ = 0;
};

}  // namespace

absl::StatusOr<std::unique_ptr<AlertLogInterface>> OpenSqliteAlertLog(const std::string& path) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &db,
                                 SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                                 nullptr);
  if (rc != SQLITE_OK) {
    std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    std::error_code ec;
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if ((rc & 0xff) == SQLITE_CANTOPEN && !parent.empty() && !std::filesystem::is_directory(parent, ec)) {
      return absl::NotFoundError(absl::StrCat("alert log ", path, ": ", msg, " (no folder ", parent.string(), ")"));
    }
    if ((rc & 0xff) == SQLITE_CANTOPEN && std::filesystem::is_directory(path, ec)) {
      return absl::FailedPreconditionError(absl::StrCat("alert log ", path, ": a folder, not a file"));
    }
    return SqliteStatus(rc, absl::StrCat("alert log ", path, ": ", msg));
  }
  auto log = std::make_unique<SqliteAlertLog>(db);
  absl::Status s = log->Init();
  if (s.ok()) s = log->LoadLastSequence();
  if (!s.ok()) return absl::Status(s.code(), absl::StrCat("alert log ", path, ": ", s.message()));
  return std::unique_ptr<AlertLogInterface>(std::move(log));
}

}  // namespace floorwatch::server
