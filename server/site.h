// A site of the service: one static map and the multi-view fusion of every
// robot patrolling it (core/fusion/fusion.h), behind a mutex so sessions on
// several worker threads can feed it.
//
//   FW_ASSIGN_OR_RETURN(std::unique_ptr<Site> site,
//                       Site::Create("home-1", "maps/home-1.yaml", fusion_opts, map_opts));
//   FW_ASSIGN_OR_RETURN(SiteFrameOutput out,
//                       site->AddFrame("robot-1", frame, intrinsics, result.detections,
//                                      [&](const std::vector<AlertEvent>& events) {
//                                        return LogAndSend(events);  // under the site's lock
//                                      }));
//   for (const AlertEvent& e : out.events) ...    // CONFIRMED / UPDATED / CLEARED
#ifndef FLOORWATCH_SERVER_SITE_H_
#define FLOORWATCH_SERVER_SITE_H_

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/detect/detection.h"
#include "core/fusion/fusion.h"
#include "core/geometry/types.h"
#include "core/io/map_io.h"
#include "floorwatch/v1/options.pb.h"

namespace floorwatch::server {

struct SiteFrameOutput {
  std::vector<Detection> verified;   // the frame's detections with map_ok / map_reason set
  std::vector<AlertEvent> events;    // events this frame caused, in order
  std::vector<Person> people;        // the site's validated people after the frame
  std::vector<std::string> diagnostics;  // e.g. the frame was too old to be fused
};

// Receives the events of one frame while the site is still locked, so that
// what it does with them (the service appends them to the alert log) happens
// in the fusion's order even when several sessions feed the site at once.
using SiteEventSink = std::function<absl::Status(const std::vector<AlertEvent>& events)>;

class Site {
 public:
  // Loads the map (NOT_FOUND / INVALID_ARGUMENT / DATA_LOSS as LoadMapYaml)
  // and creates the site's fusion (INVALID_ARGUMENT for bad options).
  static absl::StatusOr<std::unique_ptr<Site>> Create(const std::string& id,
                                                      const std::string& map_yaml,
                                                      const v1::FusionOptions& fusion_options,
                                                      const v1::MapVerificationOptions& map_options);

  // Feeds one frame of `robot_id` (map-frame detections of `frame`, which
  // has a pose) to the fusion, then, still under the site's lock, passes
  // the frame's events (possibly none) to `sink` when given. Thread-safe;
  // frames of different robots interleave in call order, and the sink sees
  // the events of successive calls in that same order. INVALID_ARGUMENT as
  // SiteFusion::AddFrame (state unchanged); an error of the sink is
  // returned as is (the fusion state has then already advanced).
  absl::StatusOr<SiteFrameOutput> AddFrame(const std::string& robot_id, const Frame& frame,
                                           const CameraIntrinsics& intrinsics,
                                           std::vector<Detection> detections,
                                           const SiteEventSink& sink = nullptr);
  // The end of `robot_id`'s patrol (its stream closed cleanly): when no
  // other session is patrolling the site (`other_sessions` == 0), the
  // validation the fusion would run next (Algorithm 1 at the end of the
  // patrol, as the paper's multi-view results and `floorwatch fuse`) runs
  // now, on every detection received, and its events go to `sink` under
  // the site's lock. With other robots still patrolling nothing happens:
  // their frames keep the site's clock and its validations. Returns the
  // events (possibly none).
  absl::StatusOr<std::vector<AlertEvent>> EndPatrol(const std::string& robot_id,
                                                    int other_sessions,
                                                    const SiteEventSink& sink = nullptr);
  // A Patrol session of `robot_id` begins: ALREADY_EXISTS when the robot
  // already has an open session on this site (two streams of one robot
  // would interleave one clock). Otherwise the robot is marked patrolling
  // and its last timestamp is forgotten, so a robot whose clock was reset
  // can patrol again (SiteFusion::ResetRobotClock). Every OK call must be
  // matched by EndSession.
  absl::Status BeginSession(const std::string& robot_id);
  void EndSession(const std::string& robot_id);
  // An operator resolves one of this site's alerts (the service's
  // ResolveAlert). Under the site's lock, so that it is ordered with the
  // fusion's own events: `log` runs first (it checks the alert's state in
  // the alert log and appends the CLEARED event); when it fails, its error
  // is returned and nothing else changes. Then, when `person_id` is not 0
  // (a person of this run's fusion, its own or adopted), the fusion forgets that person and the
  // detections pending at its place (SiteFusion::Resolve). Returns whether
  // the fusion held the person.
  absl::StatusOr<bool> Resolve(uint64_t person_id, const std::function<absl::Status()>& log);
  // An alert of an earlier server run, still ACTIVE in the log, taken over
  // by this run's fusion (SiteFusion::Adopt); returns the fusion's person id.
  absl::StatusOr<uint64_t> Adopt(const Eigen::Vector3d& location, int detection_count);
  // Map check only (for DetectFrame): sets map_ok / map_reason.
  void Verify(std::vector<Detection>* detections) const;
  std::vector<Person> People() const;

  const std::string& id() const { return id_; }
  const std::string& map_path() const { return map_path_; }
  const OccupancyMap& map() const { return map_; }
  std::atomic<int>& active_sessions() { return active_sessions_; }

 private:
  Site() = default;
  std::string id_;
  std::string map_path_;
  OccupancyMap map_;
  mutable std::mutex mu_;
  std::unique_ptr<SiteFusion> fusion_;
  std::set<std::string> patrolling_;  // robots with an open session, under mu_
  std::atomic<int> active_sessions_{0};
};

}  // namespace floorwatch::server

#endif  // FLOORWATCH_SERVER_SITE_H_
