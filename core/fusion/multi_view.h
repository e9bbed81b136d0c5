// The multi-view analyser of §III-C (Algorithm 1 of the paper): map-frame
// detections are gathered into complete-linkage clusters, and a periodic
// validation turns clusters that are frequent and numerous enough into
// fallen-person locations.
//
//   MultiViewAnalyser analyser(v1::FusionOptions());
//   analyser.Add({{x, y, z}, t, "robot-1", score});        // every accepted detection
//   for (const ValidatedCluster& c : analyser.Validate(now)) { ... c.location ... }
//
// Clustering (the paper's equation for C_i): a cluster is a set of
// detections every PAIR of which is closer than th (linkage_distance_m,
// 1 m), measured in the map's horizontal plane (x, y; z is ignored). A new
// detection joins the nearest cluster all of whose members are closer than
// th to it — "nearest" by the complete-linkage distance, the largest
// distance from the detection to a member; ties go to the older cluster —
// and otherwise starts a new cluster. Clusters are never merged or split.
//
// Validation (Algorithm 1, run by the caller every validation_period_s of
// sensor time; SiteFusion does that):
//   1. age pruning: within each cluster, of every pair of detections whose
//      timestamps differ by more than t^ (max_age_s, 60 s) the older one is
//      removed. This is exactly "keep the detections within t^ of the newest
//      one of the cluster", which is how it is computed (O(k)).
//   2. f_i = ||C_i|| / (t_M - t_m) with ||C_i|| the number of detections of
//      the cluster (the paper prints ||C||, the number of clusters: a
//      misprint); a cluster whose detections all share one timestamp has an
//      infinite frequency.
//   3. f_i >= f^ (1 Hz) and ||C_i|| >= n^ (5): the cluster is validated, its
//      location is the mean of its detections, and — as in the paper — it is
//      removed from the cluster set (later detections at the same place form
//      a new cluster; SiteFusion maps it back to the same person).
//   4. beyond the paper, off by default (min_detection_ratio = 0): when the
//      cluster's place was looked at by frames with a view (CountLooks), the
//      detections per look must reach min_detection_ratio. Both paper gates
//      count detections per second, so they depend on the frame rate; this
//      one counts them per frame that could have seen the place, so clutter
//      that fires on a few frames in ten fails it at any frame rate while a
//      person glimpsed briefly but detected in most of those frames passes.
//      A cluster no frame with a view looked at is not held by it.
//   5. beyond the paper, off by default (min_mean_score <= 0): the mean
//      cluster-SVM score of the cluster's detections (after the age pruning)
//      must reach min_mean_score.
// Clusters are visited in creation order, so the output is deterministic.
//
// Beyond the paper, for bounded memory: at validation, clusters whose newest
// detection is older than now - t^ are dropped (every future detection would
// age all their members out anyway), and Add() drops the globally oldest
// detection when more than max_detections are held.
//
// Timestamps are seconds of the sensor clock; nothing here reads a wall clock.
// Not thread-safe.
#ifndef FLOORWATCH_CORE_FUSION_MULTI_VIEW_H_
#define FLOORWATCH_CORE_FUSION_MULTI_VIEW_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "floorwatch/v1/options.pb.h"

namespace floorwatch {

// One accepted detection as the analyser sees it: d = (loc, t).
struct TimedDetection {
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  // map frame, metres
  double timestamp = 0.0;                              // sensor clock, seconds
  std::string robot_id;                                // who saw it
  double score = 0.0;                                  // cluster-SVM decision value
};

struct DetectionCluster {
  uint64_t id = 0;                        // creation order, unique per analyser
  std::vector<TimedDetection> detections;  // in insertion order
  // Sensor times of the frames that looked at the cluster's place (see
  // CountLooks), non-decreasing; pruned with the detections.
  std::vector<double> looks;
  Eigen::Vector3d Mean() const;
  double FirstTime() const;  // t_m
  double LastTime() const;   // t_M
};

// A cluster that passed Algorithm 1's gates.
struct ValidatedCluster {
  uint64_t cluster_id = 0;
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  // loc_i, mean of the detections
  int num_detections = 0;                              // ||C_i|| after age pruning
  double first_time = 0.0;                             // t_m
  double last_time = 0.0;                              // t_M
  double frequency_hz = 0.0;                           // f_i (infinity when t_M == t_m)
  double mean_score = 0.0;
  int num_looks = 0;                                   // frames that looked at it (CountLooks)
  std::vector<std::string> robot_ids;                  // sorted, unique
};

class MultiViewAnalyser {
 public:
  // `options` must be valid (see ValidateFusionOptions in fusion.h).
  explicit MultiViewAnalyser(const v1::FusionOptions& options);

  // Assigns d to a cluster by complete linkage (see above). Returns the id of
  // the cluster it joined or created.
  uint64_t Add(const TimedDetection& d);

  // Beyond the paper: records that the frame at sensor time `t` looked at
  // every cluster that a detection of this frame joined (`joined`, ids
  // returned by Add) and at every cluster whose mean `observed` says the
  // frame saw (view.h's ObservePoint). One look per cluster per call; call it
  // once per frame that carries a view, after its Add calls. Used by the
  // min_detection_ratio gate.
  // A cluster holds at most kMaxLooksPerDetection looks per detection (the
  // oldest are forgotten), which bounds memory with max_detections; a
  // min_detection_ratio below 1 / kMaxLooksPerDetection acts as that.
  void CountLooks(double t, const std::vector<uint64_t>& joined,
                  const std::function<bool(const Eigen::Vector3d&)>& observed);
  static constexpr size_t kMaxLooksPerDetection = 64;

  // One run of Algorithm 1 at sensor time `now`: prunes, validates, removes
  // validated clusters from the set and returns them in cluster-creation order.
  std::vector<ValidatedCluster> Validate(double now);

  // Drops every pending cluster for which `drop` is true, with its
  // detections and looks; returns how many were dropped. Used when an
  // operator resolves an alert (SiteFusion::Resolve).
  size_t RemoveClustersIf(const std::function<bool(const DetectionCluster&)>& drop);

  const std::vector<DetectionCluster>& clusters() const { return clusters_; }
  size_t num_detections() const { return num_detections_; }
  // Detections dropped so far by the max_detections bound.
  uint64_t num_evicted() const { return num_evicted_; }

 private:
  void EvictOldest();

  v1::FusionOptions options_;
  std::vector<DetectionCluster> clusters_;
  size_t num_detections_ = 0;
  uint64_t next_cluster_id_ = 1;
  uint64_t num_evicted_ = 0;
};

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_FUSION_MULTI_VIEW_H_
