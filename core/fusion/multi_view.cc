#include "core/fusion/multi_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <cassert>

namespace floorwatch {
namespace {

double PlanarDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

}  // namespace

Eigen::Vector3d DetectionCluster::Mean() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const TimedDetection& d : detections) sum += d.location;
  return detections.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(detections.size()));
}

double DetectionCluster::FirstTime() const {
  double t = std::numeric_limits<double>::infinity();
  for (const TimedDetection& d : detections) t = std::min(t, d.timestamp);
  return t;
}

double DetectionCluster::LastTime() const {
  double t = -std::numeric_limits<double>::infinity();
  for (const TimedDetection& d : detections) t = std::max(t, d.timestamp);
  return t;
}

MultiViewAnalyser::MultiViewAnalyser(const v1::FusionOptions& options) : options_(options) {}

uint64_t MultiViewAnalyser::Add(const TimedDetection& d) {
  const double th = options_.linkage_distance_m();
  DetectionCluster* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  for (DetectionCluster& c : clusters_) {
    // Complete linkage: the largest distance to a member must be < th.
    double farthest = 0.0;
    bool fits = true;
    for (const TimedDetection& m : c.detections) {
      const double dist = PlanarDistance(m.location, d.location);
      if (!(dist < th)) {
        fits = false;
        break;
      }
      farthest = std::max(farthest, dist);
    }
    if (fits && farthest < best_distance) {  // strict: ties keep the older cluster
      best = &c;
      best_distance = farthest;
    }
  }
  uint64_t id = 0;
  if (best != nullptr) {
    best->detections.push_back(d);
    id = best->id;
  } else {
    DetectionCluster c;
    c.id = next_cluster_id_++;
    c.detections.push_back(d);
    id = c.id;
    clusters_.push_back(std::move(c));
  }
  ++num_detections_;
  const size_t limit = static_cast<size_t>(std::max(1, options_.max_detections()));
  while (num_detections_ > limit) EvictOldest();
  return id;
}

void MultiViewAnalyser::CountLooks(double t, const std::vector<uint64_t>& joined,
                                   const std::function<bool(const Eigen::Vector3d&)>& observed) {
  for (DetectionCluster& c : clusters_) {
    if (c.detections.empty()) continue;
    const bool detected = std::find(joined.begin(), joined.end(), c.id) != joined.end();
    if (!detected && !observed(c.Mean())) continue;
    // Looks are kept in time order; a frame of a robot that lags behind the
    // others is inserted at its place.
    c.looks.insert(std::upper_bound(c.looks.begin(), c.looks.end(), t), t);
    // Memory bound: at most kMaxLooksPerDetection looks per detection held
    // (the oldest are forgotten), so all looks together stay within
    // kMaxLooksPerDetection * max_detections.
    const size_t cap = kMaxLooksPerDetection * c.detections.size();
    if (c.looks.size() > cap) {
      c.looks.erase(c.looks.begin(),
                    c.looks.begin() + static_cast<std::ptrdiff_t>(c.looks.size() - cap));
    }
  }
}

void MultiViewAnalyser::EvictOldest() {
  // The globally oldest detection; ties: the older cluster, then the earlier
  // insertion.
  size_t best_c = 0, best_i = 0;
  double best_t = std::numeric_limits<double>::infinity();
  bool found = false;
  for (size_t c = 0; c < clusters_.size(); ++c) {
    const auto& ds = clusters_[c].detections;
    for (size_t i = 0; i < ds.size(); ++i) {
      if (ds[i].timestamp < best_t) {
        best_t = ds[i].timestamp;
        best_c = c;
        best_i = i;
        found = true;
      }
    }
  }
  assert(found && "EvictOldest with no detections");
  if (!found) return;
  auto& ds = clusters_[best_c].detections;
  ds.erase(ds.begin() + static_cast<std::ptrdiff_t>(best_i));
  if (ds.empty()) clusters_.erase(clusters_.begin() + static_cast<std::ptrdiff_t>(best_c));
  --num_detections_;
  ++num_evicted_;
}

size_t MultiViewAnalyser::RemoveClustersIf(const std::function<bool(const DetectionCluster&)>& drop) {
  size_t removed = 0;
  clusters_.erase(std::remove_if(clusters_.begin(), clusters_.end(),
                                 [&](const DetectionCluster& c) {
                                   if (!drop(c)) return false;
                                   num_detections_ -= c.detections.size();
                                   ++removed;
                                   return true;
                                 }),
                  clusters_.end());
  return removed;
}

std::vector<ValidatedCluster> MultiViewAnalyser::Validate(double now) {
  const double max_age = options_.max_age_s();
  std::vector<ValidatedCluster> validated;
  std::vector<DetectionCluster> kept;
  kept.reserve(clusters_.size());
  size_t remaining = 0;
  for (DetectionCluster& c : clusters_) {
    // Lines 3-7 (the listing's numbering): for every pair more than t^ apart the older is removed;
    // equivalently, keep what is within t^ of the newest (the newest is never
    // the older of a pair, and anything more than t^ older than it is the
    // older of that pair).
    const double newest = c.LastTime();
    if (newest < now - max_age) continue;  // stale: dropped (bounded memory)
    c.detections.erase(std::remove_if(c.detections.begin(), c.detections.end(),
                                      [&](const TimedDetection& d) {
                                        return newest - d.timestamp > max_age;
                                      }),
                       c.detections.end());
    c.looks.erase(c.looks.begin(),
                  std::lower_bound(c.looks.begin(), c.looks.end(), newest - max_age));
    // Lines 8-14.
    const double t_m = c.FirstTime();
    const double t_M = c.LastTime();
    const double count = static_cast<double>(c.detections.size());
    const double span = t_M - t_m;
    const double frequency =
        span > 0 ? count / span : std::numeric_limits<double>::infinity();
    // Gate 4 (beyond the paper): detections per frame that looked at the place.
    const bool ratio_ok = options_.min_detection_ratio() <= 0 || c.looks.empty() ||
                          count >= options_.min_detection_ratio() * static_cast<double>(c.looks.size());
    // Gate 5 (beyond the paper): the mean decision value of its detections.
    bool score_ok = true;
    if (options_.min_mean_score() > 0) {
      double sum = 0.0;
      for (const TimedDetection& d : c.detections) sum += d.score;
      score_ok = count > 0 && sum / count >= options_.min_mean_score();
    }
    if (frequency >= options_.min_frequency_hz() &&
        static_cast<int>(c.detections.size()) >= options_.min_detections() && ratio_ok && score_ok) {
      ValidatedCluster v;
      v.cluster_id = c.id;
      v.location = c.Mean();
      v.num_detections = static_cast<int>(c.detections.size());
      v.first_time = t_m;
      v.last_time = t_M;
      v.frequency_hz = frequency;
      double score = 0.0;
      for (const TimedDetection& d : c.detections) {
        score += d.score;
        v.robot_ids.push_back(d.robot_id);
      }
      v.mean_score = score / count;
      v.num_looks = static_cast<int>(c.looks.size());
      std::sort(v.robot_ids.begin(), v.robot_ids.end());
      v.robot_ids.erase(std::unique(v.robot_ids.begin(), v.robot_ids.end()), v.robot_ids.end());
      validated.push_back(std::move(v));
      continue;  // line 17: removed from the cluster set
    }
    remaining += c.detections.size();
    kept.push_back(std::move(c));
  }
  clusters_ = std::move(kept);
  num_detections_ = remaining;
  return validated;
}

}  // namespace floorwatch
