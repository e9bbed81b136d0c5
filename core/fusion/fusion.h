// The fusion state of one site (one home, one static map): map verification
// (§III-B), the multi-view analyser (§III-C, Algorithm 1) and the alert
// lifecycle of the validated people, fed by the frames of one or several
// robots.
//
//   FW_ASSIGN_OR_RETURN(std::unique_ptr<SiteFusion> site,
//                       SiteFusion::Create(fusion_options, map_options, seq.map()));
//   for each frame:                                    // from any robot of the site
//     FrameObservation obs;
//     obs.timestamp = frame.timestamp;
//     obs.in_map_frame = result.in_map_frame;
//     obs.detections = result.detections;              // map frame
//     obs.view = MakeCameraView(frame, camera).value(); // optional: lets it clear alerts
//     FW_ASSIGN_OR_RETURN(std::vector<AlertEvent> events, site->AddFrame("robot-1", obs));
//     for (const AlertEvent& e : events) publish(e);
//
// Time: everything runs on the frames' timestamps (the sensor clock,
// seconds); no wall clock is read, so replaying the same frames in the same
// order gives the same events. The site's clock `now` is the largest frame
// timestamp seen. Validation (Algorithm 1) runs at sensor times t0 + k *
// validation_period_s (t0 = the first frame's timestamp): when a frame with
// timestamp t >= the next validation time arrives, the due validations run
// first, on the detections received before that frame (so a validation at T
// uses every earlier frame of the interleaving), and then the frame's
// detections are added. AdvanceTo() runs due validations without a frame
// (e.g. at the end of a replay).
//
// Per frame: each detection is map-verified (when the site has a map) and
// flagged; accepted ones go to the analyser; accepted ones and map-rejected
// ones (in the map frame) reset the clearing timer of any person within
// same_person_distance_m (a rejected detection is not clustered, but it is
// evidence that the person is still there); then, if the frame has a view,
// every person the view observes (view.h) without an accepted detection
// near it accumulates "looked-at-empty" time. The time between two such
// looks counts, capped at max_view_gap_s (glimpses far apart do not add up
// to a long look). A person whose look time reaches clear_after_s is CLEARED
// and removed.
//
// People: a validated cluster within same_person_distance_m of an active
// person (the nearest, measured from where the person was before this
// validation; ties to the lower id) is that person again: UPDATED
// (moved = farther than moved_distance_m from its previous location; the
// location becomes the new cluster's mean). Otherwise a new person with the
// next id (1, 2, ... per site) is CONFIRMED. Several clusters of one
// validation that map to one person make one event (location: their
// detection-weighted mean). When, after a validation, two active people are
// within same_person_distance_m of each other (partial views can place a
// person's first clusters more than that apart), the newer is merged into the
// older (lower id): UPDATED for the older, and CLEARED with merged_into for
// the newer (or, when the newer was confirmed by this very validation, its
// CONFIRMED is withdrawn and never reported, so ids may skip a number). A
// cleared person's id is never reused: a person found again after a clear is
// a new alert.
//
// Ordering and determinism: the events one call returns are sorted by
// (timestamp, robot_id, person id), and calls happen in the caller's order;
// for a given interleaving of frames the whole event sequence is identical.
// Validation events carry the validation time and the id of the robot whose
// frame triggered it; CLEARED events carry the time and robot of the frame
// that completed the clearing.
//
// Thread-safety: none inside. A server holds one SiteFusion per site behind
// a mutex and calls it from its session threads (const methods may run
// concurrently with each other only).
#ifndef FLOORWATCH_CORE_FUSION_FUSION_H_
#define FLOORWATCH_CORE_FUSION_FUSION_H_

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/detect/detection.h"
#include "core/fusion/multi_view.h"
#include "core/fusion/view.h"
#include "core/io/map_io.h"
#include "core/map/map_verification.h"
#include "floorwatch/v1/options.pb.h"

namespace floorwatch {

// INVALID_ARGUMENT naming the field when an option is out of range
// (distances and times must be positive and finite, min_detections >= 1,
// max_detections >= 1, view_min_range_m < view_max_range_m, ...).
absl::Status ValidateFusionOptions(const v1::FusionOptions& options);

// What one frame of one robot contributes.
struct FrameObservation {
  double timestamp = 0.0;             // sensor clock, seconds (finite)
  bool in_map_frame = true;           // false: detections are in the camera frame (no pose)
                                      // and are all rejected ("no pose")
  std::vector<Detection> detections;  // the single-view detections, map frame
  std::optional<CameraView> view;     // absent: the frame cannot clear anyone
};

// A validated fallen person.
struct Person {
  uint64_t id = 0;                                     // stable, 1, 2, ... per site
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  // map frame, metres (last validated mean)
  // Timestamps of the earliest detection attributed and of the latest
  // accepted detection near it (+inf / -inf for an adopted person this run
  // has not detected yet, Adopt).
  double first_seen = 0.0;
  double last_seen = 0.0;
  double confirmed_at = 0.0;  // time of the validation that confirmed it
  double updated_at = 0.0;    // time of the last validation (== confirmed_at at first)
  int detection_count = 0;    // detections of all its validated clusters
  int validations = 0;        // how many validated clusters it is made of
  // 1 - 2^(-detection_count / min_detections): 0.5 at n^ detections, -> 1.
  double confidence = 0.0;
  double looked_empty_s = 0.0;          // clearing progress, seconds of sensor time
  std::vector<std::string> robot_ids;   // robots that contributed, sorted
  // Of detection_count, the detections of an earlier server run (Adopt):
  // their times are not in this run's clock, so rates leave them out.
  int carried_detections = 0;
};

enum class AlertEventType { kConfirmed, kUpdated, kCleared };
const char* AlertEventTypeName(AlertEventType type);  // "CONFIRMED", "UPDATED", "CLEARED"

struct AlertEvent {
  AlertEventType type = AlertEventType::kConfirmed;
  double timestamp = 0.0;  // sensor time that caused it
  std::string robot_id;    // robot whose frame caused it
  Person person;           // the person after the event
  bool moved = false;      // UPDATED: moved farther than moved_distance_m
  double moved_m = 0.0;    // UPDATED: distance from the previous location
  // CLEARED: the person this one was merged into (it came within
  // same_person_distance_m of an older alert), 0 when cleared by looking.
  uint64_t merged_into = 0;
};

// A pending (not yet validated) cluster, for status pages and debugging.
struct ClusterSummary {
  uint64_t id = 0;
  Eigen::Vector3d location = Eigen::Vector3d::Zero();
  int num_detections = 0;
  int num_looks = 0;  // frames that looked at its place (FusionOptions.min_detection_ratio)
  double first_time = 0.0;
  double last_time = 0.0;
};

struct FusionSnapshot {
  double now = 0.0;              // largest frame timestamp seen (0 before any)
  double next_validation = 0.0;  // sensor time of the next validation (0 before any frame)
  std::vector<Person> people;    // active, by id
  std::vector<ClusterSummary> clusters;  // pending, creation order
  uint64_t frames = 0;
  uint64_t detections = 0;           // received
  uint64_t rejected_detections = 0;  // by map verification (or no pose)
  uint64_t evicted_detections = 0;   // by the max_detections bound
  uint64_t validations = 0;          // Algorithm 1 runs
  uint64_t duplicate_frames = 0;     // resent frames not fused again (AlreadyFused)
};

class SiteFusion {
 public:
  // INVALID_ARGUMENT for bad options (ValidateFusionOptions, MapVerifier::Create)
  // or a malformed map. Without a map, detections are not map-verified.
  static absl::StatusOr<std::unique_ptr<SiteFusion>> Create(
      const v1::FusionOptions& fusion_options,
      const v1::MapVerificationOptions& map_options = {},
      std::optional<OccupancyMap> map = std::nullopt);

  // Processes one frame of `robot_id` (non-empty) and returns the events it
  // caused, sorted as described above. When `verified` is given it receives
  // the frame's detections with map_ok / map_reason set.
  // INVALID_ARGUMENT (and no change of state) for an empty robot id, a
  // non-finite timestamp or one beyond +-kMaxTimestampS, a timestamp
  // earlier than that robot's previous frame, or an invalid view. A frame older than now - max_age_s is
  // accepted but its detections are too old to matter and are only counted.
  absl::StatusOr<std::vector<AlertEvent>> AddFrame(const std::string& robot_id,
                                                   const FrameObservation& frame,
                                                   std::vector<Detection>* verified = nullptr);

  // Forgets `robot_id`'s last timestamp: its next frame may be earlier than
  // its previous one (a new session of a robot whose clock was reset). The
  // site's clock is not moved back: frames older than now - max_age_s are
  // accepted, but their detections are not fused (FrameTooOld).
  void ResetRobotClock(const std::string& robot_id) { robot_last_time_.erase(robot_id); }
  // True when a frame at `timestamp` is too old for its detections to be
  // fused (older than the site's clock - max_age_s).
  bool FrameTooOld(double timestamp) const {
    return started_ && timestamp < now_ - options_.max_age_s();
  }
  double now() const { return now_; }
  // True when a frame of `robot_id` at exactly `timestamp` has already been
  // fused (within the last max_age_s of the site's clock), in this session
  // or an earlier one: a frame resent after a reconnect. AddFrame then
  // map-verifies its detections for the caller but fuses nothing (no
  // detection, no clearing look, no frame counted) and returns no events;
  // counted in FusionSnapshot::duplicate_frames.
  bool AlreadyFused(const std::string& robot_id, double timestamp) const;

  // Runs the validations due at or before sensor time `timestamp` (no
  // detections added, nothing cleared); their events carry `robot_id`.
  // INVALID_ARGUMENT for a non-finite timestamp or one beyond
  // +-kMaxTimestampS. A time <= now does nothing.
  absl::StatusOr<std::vector<AlertEvent>> AdvanceTo(double timestamp,
                                                    const std::string& robot_id = "");

  // An operator resolved person `id`'s alert (the service's ResolveAlert):
  // the person is removed without an event (the caller records the
  // resolution), and so are the pending clusters the next validation would
  // have matched to it (within same_person_distance_m on the floor and
  // nearer to it than to any other active person), so that the detections
  // already received there do not confirm it again at once. A person still
  // lying there is confirmed again, as a new person with a new id, once
  // enough new detections pass Algorithm 1 (as the first time). Returns the
  // person as it was, or nullopt when `id` is not an active person.
  std::optional<Person> Resolve(uint64_t id);

  // Takes over a validated person from an earlier run of the service (an
  // alert its log still holds ACTIVE when it starts): an active person with
  // the next id, at `location` (map frame) with `detection_count`
  // detections (carried_detections), handled from then on as any other: a
  // cluster validated within same_person_distance_m of it UPDATEs it (the
  // same alert, not a second one), views that see its place empty for
  // clear_after_s CLEAR it, a newer person coming within that distance is
  // merged into it. Its times in this run's sensor clock are unknown until
  // this run detects it: first_seen is +inf and last_seen -inf until then
  // (so the first detection attributed to it sets both); confirmed_at and
  // updated_at are the site's clock when adopted (0 before any frame). No
  // event is made (the alert is already in the log). Returns the
  // id. INVALID_ARGUMENT for a location that is not finite or beyond
  // +-kMaxPoseTranslationM, or a negative count.
  absl::StatusOr<uint64_t> Adopt(const Eigen::Vector3d& location, int detection_count);

  // Active people, by id.
  std::vector<Person> People() const;
  FusionSnapshot Snapshot() const;

  const v1::FusionOptions& options() const { return options_; }
  const MapVerifier* map_verifier() const { return verifier_ ? &*verifier_ : nullptr; }

 private:
  SiteFusion(const v1::FusionOptions& options, std::optional<MapVerifier> verifier);
  void RunDueValidations(double t, const std::string& robot_id, std::vector<AlertEvent>* events);
  void RunValidation(double t, const std::string& robot_id, std::vector<AlertEvent>* events);
  // Merges people that came within same_person_distance_m; `first_event` is
  // the index of this validation's first event in `events`.
  void MergeClosePeople(double t, const std::string& robot_id, size_t first_event,
                        const std::map<uint64_t, Eigen::Vector3d>& before,
                        std::vector<AlertEvent>* events);

  struct PersonState {
    Person person;
    std::optional<double> last_empty_look;  // time of the last looked-at-empty view
  };

  v1::FusionOptions options_;
  std::optional<MapVerifier> verifier_;
  MultiViewAnalyser analyser_;
  std::map<uint64_t, PersonState> people_;
  std::map<std::string, double> robot_last_time_;
  // Timestamps of each robot's fused frames not older than now_ - max_age_s
  // (kept across ResetRobotClock, so a resent frame is recognised).
  std::map<std::string, std::set<double>> robot_frame_times_;
  void PruneFrameTimes(double t);  // drops times older than t - max_age_s
  uint64_t duplicate_frames_ = 0;
  bool started_ = false;
  double now_ = 0.0;
  double t0_ = 0.0;                 // first frame's timestamp
  uint64_t validation_index_ = 0;   // next validation is at t0_ + index * period
  double next_validation_ = 0.0;
  uint64_t next_person_id_ = 1;
  uint64_t frames_ = 0;
  uint64_t detections_ = 0;
  uint64_t rejected_ = 0;
  uint64_t validations_ = 0;
};

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_FUSION_FUSION_H_
