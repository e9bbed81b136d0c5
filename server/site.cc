#include "server/site.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace floorwatch::server {

absl::StatusOr<std::unique_ptr<Site>> Site::Create(const std::string& id,
                                                   const std::string& map_yaml,
                                                   const v1::FusionOptions& fusion_options,
                                                   const v1::MapVerificationOptions& map_options) {
  auto map = LoadMapYaml(map_yaml);
  if (!map.ok()) {
    return absl::Status(map.status().code(),
                        absl::StrCat("site '", id, "': ", map.status().message()));
  }
  std::unique_ptr<Site> site(new Site());
  site->id_ = id;
  site->map_path_ = map_yaml;
  site->map_ = *map;
  auto fusion = SiteFusion::Create(fusion_options, map_options, *map);
  if (!fusion.ok()) {
    return absl::Status(fusion.status().code(),
                        absl::StrCat("site '", id, "': ", fusion.status().message()));
  }
  site->fusion_ = std::move(*fusion);
  return site;
}

absl::StatusOr<SiteFrameOutput> Site::AddFrame(const std::string& robot_id, const Frame& frame,
                                               const CameraIntrinsics& intrinsics,
                                               std::vector<Detection> detections,
                                               const SiteEventSink& sink) {
  FrameObservation obs;
  obs.timestamp = frame.timestamp;
  obs.in_map_frame = frame.T_map_camera.has_value();
  obs.detections = std::move(detections);
  auto view = MakeCameraView(frame, intrinsics);
  if (view.ok()) obs.view = *view;
  SiteFrameOutput out;
  std::lock_guard<std::mutex> lock(mu_);
  const bool duplicate = fusion_->AlreadyFused(robot_id, obs.timestamp);
  const bool too_old = !duplicate && fusion_->FrameTooOld(obs.timestamp);
  const double site_now = fusion_->now();
  auto events = fusion_->AddFrame(robot_id, obs, &out.verified);
  if (!events.ok()) return events.status();
  if (duplicate) {
    out.diagnostics.push_back(absl::StrFormat(
        "robot %s already sent a frame at %.6f s (a frame resent after a reconnect?): its "
        "detections are not fused again",
        robot_id, obs.timestamp));
  }
  if (too_old) {
    out.diagnostics.push_back(absl::StrFormat(
        "frame at %.3f s is more than max_age_s = %g s behind the site's clock (%.3f s): its "
        "detections are not fused (the robots of a site must share one clock)",
        obs.timestamp, fusion_->options().max_age_s(), site_now));
  }
  out.events = std::move(*events);
  out.people = fusion_->People();
  if (sink) {
    absl::Status s = sink(out.events);
    if (!s.ok()) return s;
  }
  return out;
}

absl::StatusOr<std::vector<AlertEvent>> Site::EndPatrol(const std::string& robot_id,
                                                        int other_sessions,
                                                        const SiteEventSink& sink) {
  std::lock_guard<std::mutex> lock(mu_);
  if (other_sessions > 0) return std::vector<AlertEvent>{};
  const FusionSnapshot snap = fusion_->Snapshot();
  if (!(snap.next_validation > 0)) return std::vector<AlertEvent>{};  // no frame yet
  auto events = fusion_->AdvanceTo(snap.next_validation, robot_id);
  if (!events.ok()) return events.status();
  if (sink) {
    absl::Status s = sink(*events);
    if (!s.ok()) return s;
  }
  return events;
}

absl::Status Site::BeginSession(const std::string& robot_id) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!patrolling_.insert(robot_id).second) {
    return absl::AlreadyExistsError(absl::StrCat("robot '", robot_id,
                                                 "' already has an open Patrol stream on site '",
                                                 id_, "'"));
  }
  fusion_->ResetRobotClock(robot_id);
  return absl::OkStatus();
}

void Site::EndSession(const std::string& robot_id) {
  std::lock_guard<std::mutex> lock(mu_);
  patrolling_.erase(robot_id);
}

absl::StatusOr<uint64_t> Site::Adopt(const Eigen::Vector3d& location, int detection_count) {
  std::lock_guard<std::mutex> lock(mu_);
  return fusion_->Adopt(location, detection_count);
}

absl::StatusOr<bool> Site::Resolve(uint64_t person_id, const std::function<absl::Status()>& log) {
  std::lock_guard<std::mutex> lock(mu_);
  if (log) {
    absl::Status s = log();
    if (!s.ok()) return s;
  }
  if (person_id == 0) return false;
  return fusion_->Resolve(person_id).has_value();
}

void Site::Verify(std::vector<Detection>* detections) const {
  std::lock_guard<std::mutex> lock(mu_);
  if (const MapVerifier* v = fusion_->map_verifier()) v->VerifyAll(detections);
}

std::vector<Person> Site::People() const {
  std::lock_guard<std::mutex> lock(mu_);
  return fusion_->People();
}

}  // namespace floorwatch::server
