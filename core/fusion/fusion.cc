#include "core/fusion/fusion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/common/status_macros.h"
#include "absl/strings/str_format.h"

namespace floorwatch {
namespace {

double PlanarDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

absl::Status RequirePositive(double value, const char* field) {
  if (!(value > 0) || !std::isfinite(value)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("FusionOptions.%s = %g, must be positive and finite", field, value));
  }
  return absl::OkStatus();
}

absl::Status RequireNonNegative(double value, const char* field) {
  if (!(value >= 0) || !std::isfinite(value)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("FusionOptions.%s = %g, must be >= 0 and finite", field, value));
  }
  return absl::OkStatus();
}

double Confidence(int detection_count, int min_detections) {
  return 1.0 - std::exp2(-static_cast<double>(detection_count) / std::max(1, min_detections));
}

void MergeSorted(std::vector<std::string>* into, const std::vector<std::string>& more) {
  into->insert(into->end(), more.begin(), more.end());
  std::sort(into->begin(), into->end());
  into->erase(std::unique(into->begin(), into->end()), into->end());
}

}  // namespace


absl::Status ValidateFusionOptions(const v1::FusionOptions& o) {
  FW_RETURN_IF_ERROR(RequirePositive(o.linkage_distance_m(), "linkage_distance_m"));
  FW_RETURN_IF_ERROR(RequirePositive(o.max_age_s(), "max_age_s"));
  FW_RETURN_IF_ERROR(RequireNonNegative(o.min_frequency_hz(), "min_frequency_hz"));
  FW_RETURN_IF_ERROR(RequirePositive(o.validation_period_s(), "validation_period_s"));
  if (o.validation_period_s() < 1e-3) {
    return absl::InvalidArgumentError(
        absl::StrCat("fusion: validation_period_s must be >= 0.001 s, got ", o.validation_period_s()));
  }
  FW_RETURN_IF_ERROR(RequirePositive(o.clear_after_s(), "clear_after_s"));
  FW_RETURN_IF_ERROR(RequirePositive(o.same_person_distance_m(), "same_person_distance_m"));
  FW_RETURN_IF_ERROR(RequireNonNegative(o.moved_distance_m(), "moved_distance_m"));
  FW_RETURN_IF_ERROR(RequireNonNegative(o.view_min_range_m(), "view_min_range_m"));
  FW_RETURN_IF_ERROR(RequirePositive(o.view_max_range_m(), "view_max_range_m"));
  FW_RETURN_IF_ERROR(RequireNonNegative(o.occlusion_tolerance_m(), "occlusion_tolerance_m"));
  FW_RETURN_IF_ERROR(RequirePositive(o.max_view_gap_s(), "max_view_gap_s"));
  if (!(o.min_detection_ratio() >= 0 && o.min_detection_ratio() <= 1)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "FusionOptions.min_detection_ratio = %g, must be in 0..1", o.min_detection_ratio()));
  }
  if (!std::isfinite(o.min_mean_score())) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "FusionOptions.min_mean_score = %g, must be finite", o.min_mean_score()));
  }
  if (o.min_detections() < 1) {
    return absl::InvalidArgumentError(
        absl::StrFormat("FusionOptions.min_detections = %d, must be >= 1", o.min_detections()));
  }
  if (o.max_detections() < 1) {
    return absl::InvalidArgumentError(
        absl::StrFormat("FusionOptions.max_detections = %d, must be >= 1", o.max_detections()));
  }
  // The site keeps at most max_detections, so a cluster never reaches more:
  // with min_detections above it no one was ever validated, silently.
  if (o.min_detections() > o.max_detections()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "FusionOptions.min_detections = %d must be at most max_detections = %d (the detections a "
        "site keeps; a cluster could never reach min_detections)",
        o.min_detections(), o.max_detections()));
  }
  if (!(o.view_min_range_m() < o.view_max_range_m())) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "FusionOptions.view_min_range_m = %g must be below view_max_range_m = %g",
        o.view_min_range_m(), o.view_max_range_m()));
  }
  if (o.view_window_px() < 0 || o.view_window_px() > 50) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "FusionOptions.view_window_px = %d, must be in 0..50", o.view_window_px()));
  }
  return absl::OkStatus();
}

const char* AlertEventTypeName(AlertEventType type) {
  switch (type) {
    case AlertEventType::kConfirmed: return "CONFIRMED";
    case AlertEventType::kUpdated: return "UPDATED";
    case AlertEventType::kCleared: return "CLEARED";
  }
  return "?";
}

absl::StatusOr<std::unique_ptr<SiteFusion>> SiteFusion::Create(
    const v1::FusionOptions& fusion_options, const v1::MapVerificationOptions& map_options,
    std::optional<OccupancyMap> map) {
  absl::Status s = ValidateFusionOptions(fusion_options);
  if (!s.ok()) return s;
  std::optional<MapVerifier> verifier;
  if (map.has_value()) {
    absl::StatusOr<MapVerifier> v = MapVerifier::Create(std::move(*map), map_options);
    if (!v.ok()) return v.status();
    verifier.emplace(std::move(*v));
  }
  return std::unique_ptr<SiteFusion>(new SiteFusion(fusion_options, std::move(verifier)));
}

SiteFusion::SiteFusion(const v1::FusionOptions& options, std::optional<MapVerifier> verifier)
    : options_(options), verifier_(std::move(verifier)), analyser_(options) {}

void SiteFusion::RunValidation(double t, const std::string& robot_id,
                               std::vector<AlertEvent>* events) {
  ++validations_;
  PruneFrameTimes(t);
  const size_t first_event = events->size();
  std::map<uint64_t, Eigen::Vector3d> before;
  for (const auto& [id, state] : people_) before[id] = state.person.location;
  // Several clusters of one validation that map to the same person (a person
  // whose detections spread over more than th) make one event: its location
  // is the detection-weighted mean of those clusters.
  struct InThisValidation {
    size_t event_index = 0;
    Eigen::Vector3d location_before = Eigen::Vector3d::Zero();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
  };
  std::map<uint64_t, InThisValidation> touched;
  for (const ValidatedCluster& v : analyser_.Validate(t)) {
    PersonState* match = nullptr;
    double best = options_.same_person_distance_m();
    for (auto& [id, state] : people_) {  // id order: ties go to the lower id
      // People that existed before this validation are matched where they
      // were, not where an earlier cluster of this validation moved them.
      auto was = before.find(id);
      const double d =
          PlanarDistance(was != before.end() ? was->second : state.person.location, v.location);
      if (d < best) {
        best = d;
        match = &state;
      }
    }
    if (match == nullptr) {
      PersonState state;
      Person& p = state.person;
      p.id = next_person_id_++;
      p.location = v.location;
      p.first_seen = v.first_time;
      p.last_seen = v.last_time;
      p.confirmed_at = t;
      p.updated_at = t;
      p.detection_count = v.num_detections;
      p.validations = 1;
      p.confidence = Confidence(p.detection_count, options_.min_detections());
      p.robot_ids = v.robot_ids;
      AlertEvent e;
      e.type = AlertEventType::kConfirmed;
      e.timestamp = t;
      e.robot_id = robot_id;
      e.person = p;
      touched[p.id] = {events->size(), v.location, v.location * v.num_detections,
                       v.num_detections};
      events->push_back(std::move(e));
      people_.emplace(p.id, std::move(state));
      continue;
    }
    Person& p = match->person;
    auto it = touched.find(p.id);
    if (it == touched.end()) {
      AlertEvent e;
      e.type = AlertEventType::kUpdated;
      e.timestamp = t;
      e.robot_id = robot_id;
      it = touched.emplace(p.id, InThisValidation{events->size(), p.location}).first;
      events->push_back(std::move(e));
      ++p.validations;
    }
    InThisValidation& in = it->second;
    in.sum += v.location * v.num_detections;
    in.count += v.num_detections;
    p.location = in.sum / in.count;
    p.updated_at = t;
    p.first_seen = std::min(p.first_seen, v.first_time);
    p.last_seen = std::max(p.last_seen, v.last_time);
    p.detection_count += v.num_detections;
    p.confidence = Confidence(p.detection_count, options_.min_detections());
    MergeSorted(&p.robot_ids, v.robot_ids);
    AlertEvent& e = (*events)[in.event_index];
    if (e.type == AlertEventType::kUpdated) {
      e.moved_m = PlanarDistance(in.location_before, p.location);
      e.moved = e.moved_m > options_.moved_distance_m();
    }
    e.person = p;
  }
  MergeClosePeople(t, robot_id, first_event, before, events);
}

void SiteFusion::MergeClosePeople(double t, const std::string& robot_id, size_t first_event,
                                  const std::map<uint64_t, Eigen::Vector3d>& before,
                                  std::vector<AlertEvent>* events) {
  const double limit = options_.same_person_distance_m();
  std::vector<bool> drop(events->size(), false);
  auto event_of = [&](uint64_t id) -> AlertEvent* {
    for (size_t i = first_event; i < events->size(); ++i) {
      if (!drop[i] && (*events)[i].person.id == id &&
          (*events)[i].type != AlertEventType::kCleared) {
        return &(*events)[i];
      }
    }
    return nullptr;
  };
  bool merged = true;
  while (merged) {
    merged = false;
    for (auto a = people_.begin(); a != people_.end() && !merged; ++a) {
      for (auto b = std::next(a); b != people_.end(); ++b) {
        Person& keep = a->second.person;
        Person& gone = b->second.person;
        if (!(PlanarDistance(keep.location, gone.location) < limit)) continue;
        const int total = keep.detection_count + gone.detection_count;
        keep.location = (keep.location * keep.detection_count +
                         gone.location * gone.detection_count) /
                        std::max(1, total);
        keep.detection_count = total;
        keep.carried_detections += gone.carried_detections;
        keep.validations += gone.validations;
        keep.first_seen = std::min(keep.first_seen, gone.first_seen);
        keep.last_seen = std::max(keep.last_seen, gone.last_seen);
        keep.updated_at = t;
        keep.confidence = Confidence(keep.detection_count, options_.min_detections());
        MergeSorted(&keep.robot_ids, gone.robot_ids);
        if (gone.looked_empty_s < keep.looked_empty_s) {
          keep.looked_empty_s = gone.looked_empty_s;
          a->second.last_empty_look = b->second.last_empty_look;
        }
        // The newer one: withdrawn if this validation confirmed it, else cleared.
        AlertEvent* gone_event = event_of(gone.id);
        if (gone_event != nullptr) {
          // Its CONFIRMED or UPDATED of this validation is not reported.
          drop[static_cast<size_t>(gone_event - events->data())] = true;
        }
        if (gone_event == nullptr || gone_event->type != AlertEventType::kConfirmed) {
          AlertEvent e;
          e.type = AlertEventType::kCleared;
          e.timestamp = t;
          e.robot_id = robot_id;
          e.person = gone;
          e.merged_into = keep.id;
          events->push_back(std::move(e));
          drop.push_back(false);
        }
        AlertEvent* keep_event = event_of(keep.id);
        if (keep_event == nullptr) {
          AlertEvent e;
          e.type = AlertEventType::kUpdated;
          e.timestamp = t;
          e.robot_id = robot_id;
          events->push_back(std::move(e));
          drop.push_back(false);
          keep_event = &events->back();
        }
        if (keep_event->type == AlertEventType::kUpdated) {
          // Measured from where the person was before this validation (the
          // older person always existed before it: it has the lower id).
          auto it = before.find(keep.id);
          keep_event->moved_m =
              it == before.end() ? 0.0 : PlanarDistance(it->second, keep.location);
          keep_event->moved = keep_event->moved_m > options_.moved_distance_m();
        }
        keep_event->person = keep;
        people_.erase(b);
        merged = true;
        break;
      }
    }
  }
  size_t out = first_event;
  for (size_t i = first_event; i < events->size(); ++i) {
    if (drop[i]) continue;
    if (out != i) (*events)[out] = std::move((*events)[i]);
    ++out;
  }
  events->resize(out);
}

void SiteFusion::RunDueValidations(double t, const std::string& robot_id,
                                   std::vector<AlertEvent>* events) {
  const double period = options_.validation_period_s();
  if (!started_ || next_validation_ > t) return;
  RunValidation(next_validation_, robot_id, events);
  ++validation_index_;
  // No detection arrives between the due validations, so the ones in between
  // change nothing; only the last one (which drops stale clusters) is run.
  const double steps = std::floor((t - next_validation_) / period);
  if (steps >= 1) {
    validation_index_ += static_cast<uint64_t>(steps) - 1;
    RunValidation(t0_ + static_cast<double>(validation_index_) * period, robot_id, events);
    ++validation_index_;
  }
  next_validation_ = t0_ + static_cast<double>(validation_index_) * period;
  // Rounding: never leave a due validation behind (a bounded number of
  // steps: timestamps are at most kMaxTimestampS and the period at least
  // 1 ms, so t0_ + index * period moves on at every step).
  for (int guard = 0; next_validation_ <= t && guard < 4; ++guard) {
    RunValidation(next_validation_, robot_id, events);
    ++validation_index_;
    next_validation_ = t0_ + static_cast<double>(validation_index_) * period;
  }
  if (next_validation_ <= t) next_validation_ = t + period;
}

namespace {

void SortEvents(std::vector<AlertEvent>* events) {
  std::stable_sort(events->begin(), events->end(), [](const AlertEvent& a, const AlertEvent& b) {
    if (a.timestamp != b.timestamp) return a.timestamp < b.timestamp;
    if (a.robot_id != b.robot_id) return a.robot_id < b.robot_id;
    return a.person.id < b.person.id;
  });
}

}  // namespace

absl::StatusOr<std::vector<AlertEvent>> SiteFusion::AddFrame(const std::string& robot_id,
                                                             const FrameObservation& frame,
                                                             std::vector<Detection>* verified) {
  if (robot_id.empty()) return absl::InvalidArgumentError("fusion: empty robot id");
  const double t = frame.timestamp;
  if (!std::isfinite(t)) {
    return absl::InvalidArgumentError(
        absl::StrCat("fusion: robot ", robot_id, ": frame timestamp is not finite"));
  }
  if (std::abs(t) > kMaxTimestampS) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "fusion: robot %s: frame timestamp %g is beyond +-%g s (timestamps are seconds)", robot_id,
        t, kMaxTimestampS));
  }
  auto last = robot_last_time_.find(robot_id);
  if (last != robot_last_time_.end() && t < last->second) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "fusion: robot %s: frame timestamp %.6f is earlier than its previous frame %.6f",
        robot_id, t, last->second));
  }
  if (frame.view.has_value()) {
    absl::Status s = ValidateCameraView(*frame.view);
    if (!s.ok()) return absl::InvalidArgumentError(absl::StrCat("fusion: robot ", robot_id, ": ", s.message()));
  }

  // Map verification.
  std::vector<Detection> detections = frame.detections;
  for (Detection& d : detections) {
    if (!d.map_ok) continue;
    if (!frame.in_map_frame) {
      d.map_ok = false;
      d.map_reason = "no pose (camera frame)";
    } else if (!d.centroid.allFinite()) {
      d.map_ok = false;
      d.map_reason = "non-finite centroid";
    } else if (verifier_.has_value()) {
      verifier_->Verify(&d);
    }
  }

  if (AlreadyFused(robot_id, t)) {
    ++duplicate_frames_;
    if (verified != nullptr) *verified = std::move(detections);
    auto& last_time = robot_last_time_[robot_id];
    last_time = std::max(last_time, t);
    return std::vector<AlertEvent>{};
  }

  std::vector<AlertEvent> events;
  if (!started_) {
    started_ = true;
    t0_ = t;
    validation_index_ = 1;
    next_validation_ = t0_ + options_.validation_period_s();
    now_ = t;
  }
  RunDueValidations(t, robot_id, &events);
  now_ = std::max(now_, t);
  robot_last_time_[robot_id] = t;
  ++frames_;

  const bool too_old = t < now_ - options_.max_age_s();
  if (!too_old) robot_frame_times_[robot_id].insert(t);
  std::vector<bool> detected_near(people_.size(), false);
  std::vector<uint64_t> joined;  // clusters this frame's detections joined
  for (const Detection& d : detections) {
    ++detections_;
    if (!d.map_ok) ++rejected_;
    // A map-rejected detection (in the map frame) is not clustered, but near a
    // confirmed person it still holds the alert: something person-like is
    // still there, and clearing a real fall is the costly mistake (a person
    // lying against furniture is often detected on its footprint).
    const bool holds = d.map_ok || (frame.in_map_frame && d.centroid.allFinite());
    if (too_old || !holds) continue;
    if (d.map_ok) joined.push_back(analyser_.Add({d.centroid, t, robot_id, d.score}));
    size_t i = 0;
    for (auto& [id, state] : people_) {
      if (PlanarDistance(state.person.location, d.centroid) < options_.same_person_distance_m()) {
        detected_near[i] = true;
        if (d.map_ok) {
          state.person.first_seen = std::min(state.person.first_seen, t);  // +inf: adopted, unseen
          state.person.last_seen = std::max(state.person.last_seen, t);
        }
        state.person.looked_empty_s = 0.0;
        state.last_empty_look.reset();
      }
      ++i;
    }
  }

  // Which pending clusters this frame looked at (the min_detection_ratio gate).
  if (frame.view.has_value() && !too_old) {
    analyser_.CountLooks(t, joined, [&](const Eigen::Vector3d& p) {
      return ObservePoint(*frame.view, p, options_) == Visibility::kObserved;
    });
  }

  // Clearing rule.
  if (frame.view.has_value()) {
    size_t i = 0;
    for (auto it = people_.begin(); it != people_.end(); ++i) {
      PersonState& state = it->second;
      if (detected_near[i] ||
          ObservePoint(*frame.view, state.person.location, options_) != Visibility::kObserved) {
        ++it;
        continue;
      }
      if (state.last_empty_look.has_value()) {
        state.person.looked_empty_s +=
            std::clamp(t - *state.last_empty_look, 0.0, options_.max_view_gap_s());
        state.last_empty_look = std::max(*state.last_empty_look, t);
      } else {
        state.last_empty_look = t;
      }
      if (state.person.looked_empty_s >= options_.clear_after_s()) {
        AlertEvent e;
        e.type = AlertEventType::kCleared;
        e.timestamp = t;
        e.robot_id = robot_id;
        e.person = state.person;
        events.push_back(std::move(e));
        it = people_.erase(it);
      } else {
        ++it;
      }
    }
  }

  if (verified != nullptr) *verified = std::move(detections);
  SortEvents(&events);
  return events;
}

absl::StatusOr<std::vector<AlertEvent>> SiteFusion::AdvanceTo(double timestamp,
                                                              const std::string& robot_id) {
  if (!std::isfinite(timestamp) || std::abs(timestamp) > kMaxTimestampS) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "fusion: AdvanceTo timestamp %g is not finite or beyond +-%g s", timestamp, kMaxTimestampS));
  }
  std::vector<AlertEvent> events;
  if (!started_ || timestamp <= now_) return events;
  RunDueValidations(timestamp, robot_id, &events);
  now_ = timestamp;
  SortEvents(&events);
  return events;
}

std::optional<Person> SiteFusion::Resolve(uint64_t id) {
  auto it = people_.find(id);
  if (it == people_.end()) return std::nullopt;
  Person p = it->second.person;
  // The pending clusters the next validation would give to this person (the
  // nearest active person within same_person_distance_m on the floor, ties
  // to the lower id, as RunValidation matches): a cluster nearer to another
  // person stays that person's support.
  analyser_.RemoveClustersIf([&](const DetectionCluster& c) {
    const Eigen::Vector3d mean = c.Mean();
    uint64_t match = 0;
    double best = options_.same_person_distance_m();
    for (const auto& [pid, state] : people_) {
      const double d = PlanarDistance(state.person.location, mean);
      if (d < best) {
        best = d;
        match = pid;
      }
    }
    return match == id;
  });
  people_.erase(it);
  return p;
}

absl::StatusOr<uint64_t> SiteFusion::Adopt(const Eigen::Vector3d& location, int detection_count) {
  if (!location.allFinite() || location.cwiseAbs().maxCoeff() > kMaxPoseTranslationM) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "fusion: adopted person at (%g, %g, %g): not finite or beyond +-%g m", location.x(),
        location.y(), location.z(), kMaxPoseTranslationM));
  }
  if (detection_count < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("fusion: adopted person with ", detection_count, " detections"));
  }
  PersonState state;
  Person& p = state.person;
  p.id = next_person_id_++;
  p.location = location;
  // Unseen in this run's clock: the first detection attributed sets both.
  p.first_seen = std::numeric_limits<double>::infinity();
  p.last_seen = -std::numeric_limits<double>::infinity();
  p.confirmed_at = p.updated_at = now_;
  p.detection_count = detection_count;
  p.carried_detections = detection_count;
  p.validations = 1;
  p.confidence = Confidence(p.detection_count, options_.min_detections());
  const uint64_t id = p.id;
  people_.emplace(id, std::move(state));
  return id;
}

std::vector<Person> SiteFusion::People() const {
  std::vector<Person> people;
  people.reserve(people_.size());
  for (const auto& [id, state] : people_) people.push_back(state.person);
  return people;
}

FusionSnapshot SiteFusion::Snapshot() const {
  FusionSnapshot s;
  s.now = now_;
  s.next_validation = started_ ? next_validation_ : 0.0;
  s.people = People();
  for (const DetectionCluster& c : analyser_.clusters()) {
    ClusterSummary cs;
    cs.id = c.id;
    cs.location = c.Mean();
    cs.num_detections = static_cast<int>(c.detections.size());
    cs.num_looks = static_cast<int>(c.looks.size());
    cs.first_time = c.FirstTime();
    cs.last_time = c.LastTime();
    s.clusters.push_back(cs);
  }
  s.frames = frames_;
  s.detections = detections_;
  s.rejected_detections = rejected_;
  s.evicted_detections = analyser_.num_evicted();
  s.validations = validations_;
  s.duplicate_frames = duplicate_frames_;
  return s;
}

bool SiteFusion::AlreadyFused(const std::string& robot_id, double timestamp) const {
  auto it = robot_frame_times_.find(robot_id);
  return it != robot_frame_times_.end() && it->second.count(timestamp) > 0;
}

void SiteFusion::PruneFrameTimes(double t) {
  const double oldest = t - options_.max_age_s();
  for (auto it = robot_frame_times_.begin(); it != robot_frame_times_.end();) {
    std::set<double>& times = it->second;
    times.erase(times.begin(), times.lower_bound(oldest));
    it = times.empty() ? robot_frame_times_.erase(it) : std::next(it);
  }
}

}  // namespace floorwatch
