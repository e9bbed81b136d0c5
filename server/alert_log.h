// The durable alert log: every AlertEvent the service sends is appended
// here first (SQLite in WAL mode with synchronous=FULL, so an appended event
// survives a crash of the process or the machine), then delivered.
//
//   FW_ASSIGN_OR_RETURN(std::unique_ptr<AlertLogInterface> log,
//                       OpenSqliteAlertLog("/var/lib/floorwatch/alerts.db"));
//   v1::AlertEvent e;  e.set_event_id("home/1765756800000/7/1/CONFIRMED"); ...
//   FW_ASSIGN_OR_RETURN(v1::AlertEvent logged, log->Append(e));   // sequence set
//   FW_ASSIGN_OR_RETURN(auto events, log->ReadAfter(0, "", 100));
//
// Sequences start at 1 and strictly increase across restarts. Append is
// idempotent on event_id: appending an id already in the log returns the
// stored event (same sequence) and changes nothing. Every AlertEvent field
// is stored and read back, `merged_into` and `resolved_by` included (a log
// written before those columns existed gets them, empty for the old rows,
// when it is opened).
#ifndef FLOORWATCH_SERVER_ALERT_LOG_H_
#define FLOORWATCH_SERVER_ALERT_LOG_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "floorwatch/v1/detector.pb.h"

namespace floorwatch::server {

class AlertLogInterface {
 public:
  virtual ~AlertLogInterface() = default;
  // Stores the event (sequence and created_unix_ms are assigned here, other
  // fields kept) and updates the alert's state; returns the stored event.
  // INVALID_ARGUMENT for an empty event_id/alert_id, TYPE_UNSPECIFIED,
  // merged_into or resolved_by on an event that is not CLEARED, or both on
  // one event; INTERNAL for a database error. A CLEARED event sets the
  // alert inactive and stores its merged_into and resolved_by on the alert
  // (v1::Alert).
  virtual absl::StatusOr<v1::AlertEvent> Append(const v1::AlertEvent& event) = 0;
  // Events with sequence > after, oldest first, at most `limit`; site_id
  // empty = every site.
  virtual absl::StatusOr<std::vector<v1::AlertEvent>> ReadAfter(uint64_t after,
                                                                const std::string& site_id,
                                                                int limit) const = 0;
  // Active alerts, plus those cleared at or after `cleared_since_unix_ms`.
  virtual absl::StatusOr<std::vector<v1::Alert>> ListAlerts(
      const std::string& site_id, int64_t cleared_since_unix_ms) const = 0;
  // The alert's current state; nullopt when no event of it is in the log.
  virtual absl::StatusOr<std::optional<v1::Alert>> GetAlert(const std::string& alert_id) const = 0;
  // The event with this event_id; nullopt when there is none.
  virtual absl::StatusOr<std::optional<v1::AlertEvent>> FindEvent(
      const std::string& event_id) const = 0;
  virtual uint64_t LastSequence() const = 0;
};

// Opens (creating when missing) the SQLite log at `path`. NOT_FOUND when its
// folder does not exist, FAILED_PRECONDITION when `path` is a folder,
// DATA_LOSS when the file is not an SQLite database or is corrupt,
// PERMISSION_DENIED when it is read-only, UNAVAILABLE when another process
// holds its lock, INTERNAL otherwise. Appends and reads later give the
// same codes (RESOURCE_EXHAUSTED for a full disk).
absl::StatusOr<std::unique_ptr<AlertLogInterface>> OpenSqliteAlertLog(const std::string& path);

// Server wall clock, milliseconds since the Unix epoch.
int64_t NowUnixMs();

}  // namespace floorwatch::server

#endif  // FLOORWATCH_SERVER_ALERT_LOG_H_
