#include "core/detect/detector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/classify/spatial.h"
#include "core/common/status_macros.h"
#include "core/common/timer.h"
#include "core/features/cluster_context.h"
#include "core/features/cluster_features.h"
#include "core/features/obb.h"
#include "core/features/patch_features.h"
#include "core/preprocess/preprocess.h"
#include "core/segmentation/supervoxels.h"

namespace floorwatch {
namespace {

OrientedBox ToOutput(const OrientedBox& b, const Eigen::Isometry3d& T) {
  OrientedBox o = b;
  o.center = T * b.center;
  o.axes = T.linear() * b.axes;
  return o;
}

// Where a cluster is placed (ClassifierOptions::detection_centre), work
// frame. `point_mean` is the mean of all its points.
Eigen::Vector3d ClusterCentre(v1::ClassifierOptions::DetectionCentre how, const std::vector<int>& members,
                              const std::vector<Patch>& patches, const std::vector<float>& decision,
                              const Eigen::Vector3d& point_mean) {
  if (how == v1::ClassifierOptions::POINT_MEAN || members.empty()) return point_mean;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), weighted = Eigen::Vector3d::Zero();
  double wsum = 0.0;
  for (int m : members) {
    const Eigen::Vector3d c = patches[m].centroid.cast<double>();
    sum += c;
    const double v = std::max(0.0, static_cast<double>(decision[m]));
    weighted += v * v * c;
    wsum += v * v;
  }
  if (how == v1::ClassifierOptions::DECISION_WEIGHTED && wsum > 0.0) return weighted / wsum;
  return sum / static_cast<double>(members.size());
}

// Common start of every detector: the frame's cloud and the ROI.
// `cloud_out`, when given, gets the frame's input cloud (optical frame).
absl::StatusOr<Roi> RunPreprocess(const Frame& frame, const v1::PreprocessOptions& o,
                                  bool reference, DetectionResult* r,
                                  PointCloud* cloud_out = nullptr) {
  if (frame.depth && frame.depth->data.size() != static_cast<size_t>(frame.depth->width()) *
                                                   static_cast<size_t>(std::max(0, frame.depth->height()))) {
    return absl::InvalidArgumentError(absl::StrCat(frame.source, ": depth image ",
                                                   frame.depth->width(), "x", frame.depth->height(),
                                                   " has ", frame.depth->data.size(), " values"));
  }
  if (frame.depth && frame.labels &&
      (frame.labels->width != frame.depth->width() || frame.labels->height != frame.depth->height() ||
       frame.labels->data.size() != frame.depth->data.size())) {
    return absl::InvalidArgumentError(absl::StrCat(frame.source, ": label image size differs from the depth image"));
  }
  PointCloud local;
  PointCloud& cloud = cloud_out != nullptr ? *cloud_out : local;
  cloud = FrameCloud(frame);
  auto roi = reference ? PreprocessReference(cloud, frame.T_map_camera, o)
                       : Preprocess(cloud, frame.T_map_camera, o);
  if (!roi.ok()) return Annotate(roi.status(), frame.source.empty() ? "detect" : frame.source);
  r->timestamp = frame.timestamp;
  r->in_map_frame = roi->has_pose;
  r->input_points = roi->input_points;
  r->roi_points = roi->points.size();
  r->floor = roi->near_floor.plane.Transformed(roi->T_out_work);
  r->diagnostics.insert(r->diagnostics.end(), roi->diagnostics.begin(), roi->diagnostics.end());
  return roi;
}

class SupervoxelDetector final : public DetectorInterface {
 public:
  SupervoxelDetector(const v1::DetectorOptions& options, const ModelSet& models, bool reference)
      : options_(EffectiveDetectorOptions(options, models)), models_(models), reference_(reference) {
    // A threshold set explicitly in the options (the caller's or the models'
    // `detector`) wins; else the models' own top-level one (metadata.yaml,
    // already applied by EffectiveDetectorOptions); else the options' default.
    const auto& c = options_.classifier();
    patch_threshold_ = c.has_patch_threshold() ? c.patch_threshold()
                                               : models.patch_threshold.value_or(c.patch_threshold());
    cluster_threshold_ = c.has_cluster_threshold() ? c.cluster_threshold()
                                                   : models.cluster_threshold.value_or(c.cluster_threshold());
    // The cluster SVM's input decides the cluster feature set; without one
    // (training collects cluster samples) the options do.
    // (LoadModelSet has checked the sizes against the metadata; models made
    // in memory of another size compute Table I's and Table II's sets and
    // the SVM refuses them.)
    PatchFeatureSet patch_set{c.patch_context_features(), c.patch_range_feature()};
    if (models.has_patch()) PatchFeatureSetOf(models.patch->dimensions(), &patch_set);
    patch_context_ = patch_set.context;
    patch_range_ = patch_set.range;
    // The cut features are the one set the size cannot tell (options.proto):
    // a loaded cluster SVM's own metadata says, not the caller.
    const bool cut = models.has_cluster() ? models.detector_options.classifier().cluster_cut_features()
                                          : c.cluster_cut_features();
    // So is the spread.
    const bool spread = models.has_cluster()
                            ? models.detector_options.classifier().cluster_spread_features()
                            : c.cluster_spread_features();
    ClusterFeatureSet cluster_set{c.cluster_height_features(), c.cluster_context_features(),
                                  c.cluster_range_feature(), cut, spread};
    if (models.has_cluster()) {
      ClusterFeatureSetOf(models.cluster->dimensions(), cut, spread, &cluster_set);
    }
    cluster_heights_ = cluster_set.heights;
    cluster_context_ = cluster_set.context;
    cluster_range_ = cluster_set.range;
    cluster_cut_ = cluster_set.cut;
    cluster_spread_ = cluster_set.spread;
  }

  std::string name() const override { return reference_ ? "reference" : "supervoxel"; }

  absl::StatusOr<DetectionResult> Detect(const Frame& frame, const DetectRequest& request) override {
    FW_RETURN_IF_ERROR(ValidateDetectorOptions(options_));
    Stopwatch total, lap;
    DetectionResult r;
    PointCloud cloud;
    auto roi_or = RunPreprocess(frame, options_.preprocess(), reference_, &r, &cloud);
    if (!roi_or.ok()) return roi_or.status();
    const Roi& roi = *roi_or;
    r.timings.preprocess_ms = lap.Lap();
    if (roi.points.empty()) {
      r.timings.total_ms = total.ElapsedMs();
      return r;
    }

    // Supervoxels.
    auto patches_or = Supervoxelize(roi.points, options_.supervoxels());
    if (!patches_or.ok()) return Annotate(patches_or.status(), frame.source);
    const std::vector<Patch>& patches = *patches_or;
    r.timings.supervoxels_ms = lap.Lap();
    const Eigen::Vector3d up = roi.near_floor.plane.normal;

    // Patch features.
    std::vector<std::vector<float>> features(patches.size());
    for (size_t i = 0; i < patches.size(); ++i) {
      features[i] = PatchFeatures(roi.points, roi.height, patches[i], up,
                                  options_.classifier().patch_shape_from_voxels());
    }
    if (patch_context_) {
      AppendPatchContextFeatures(patches, options_.classifier().patch_context_radius_m(), &features);
    }
    const Eigen::Vector3d camera = roi.T_work_camera.translation();
    if (patch_range_) {
      for (size_t i = 0; i < patches.size(); ++i) {
        features[i].push_back(static_cast<float>((patches[i].centroid.cast<double>() - camera).norm()));
      }
    }
    r.timings.patch_features_ms = lap.Lap();

    // Patch SVM.
    std::vector<float> decision(patches.size(), 0.0f);
    std::vector<bool> positive(patches.size(), false);
    const bool have_patch = models_.has_patch();
    if (have_patch) {
      const std::vector<double> values = models_.patch->DecisionValues(features);
      const double offset = options_.classifier().patch_decision_offset();
      for (size_t i = 0; i < patches.size(); ++i) {
        decision[i] = static_cast<float>(values[i] + offset);
        positive[i] = decision[i] >= patch_threshold_;
      }
    } else {
      r.diagnostics.push_back("no patch SVM in the models: patches are not classified");
    }
    r.timings.patch_svm_ms = lap.Lap();

    // Neighbour filter and Euclidean clustering of positive centroids.
    std::vector<Eigen::Vector3f> centroids(patches.size());
    for (size_t i = 0; i < patches.size(); ++i) centroids[i] = patches[i].centroid;
    const auto& co = options_.classifier();
    std::vector<bool> kept = NeighbourFilter(centroids, positive, co.neighbour_radius_m(),
                                             co.min_positive_neighbours());
    std::vector<std::vector<int>> clusters =
        have_patch ? EuclideanClusters(centroids, kept, co.cluster_tolerance_m())
                   : std::vector<std::vector<int>>{};
    clusters = SplitLongClusters(centroids, std::move(clusters), co.cluster_tolerance_m(),
                                 co.max_cluster_length_m(), co.min_split_tolerance_m());
    clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                  [&](const std::vector<int>& c) {
                                    return static_cast<int>(c.size()) < co.min_cluster_patches();
                                  }),
                   clusters.end());
    r.timings.clustering_ms = lap.Lap();

    // Cluster features.
    ClusterFeatureInput in{&roi.points, &patches, &decision, up, &roi.height, cluster_heights_,
                           co.cluster_share_by_points()};
    ClusterContextInput ctx;
    ClusterContextScratch scratch;
    if (cluster_context_ && !clusters.empty()) {
      ctx.cloud = &cloud;
      ctx.pixel = &roi.pixel;
      ctx.patches = &patches;
      ctx.focal_px = cloud.organised() ? EstimateFocalLength(cloud) : 0.0;
      if (ctx.focal_px <= 0.0) {
        r.diagnostics.push_back(
            "cluster context features need an organised cloud (a depth image); they are 0");
      }
    }
    // The cut features: 0 unless the cloud is the depth image the ROI's
    // pixel indices point into.
    ClusterCutInput cut_in;
    ClusterCutScratch cut_scratch;
    if (cluster_cut_ && cloud.organised() && roi.pixel.size() == roi.points.size()) {
      cut_in = {static_cast<int>(cloud.width), static_cast<int>(cloud.height), &roi.pixel, &patches,
                co.cut_cluster_edge_px()};
    } else if (cluster_cut_ && !clusters.empty()) {
      r.diagnostics.push_back("cluster cut features need an organised cloud (a depth image); they are 0");
    }
    auto describe = [&](const std::vector<int>& members) {
      ClusterDescription d = DescribeCluster(in, members);
      if (cluster_context_) {
        const auto f = ClusterContext(ctx, members, &scratch);
        d.features.insert(d.features.end(), f.begin(), f.end());
      }
      if (cluster_range_) d.features.push_back(static_cast<float>((d.centroid - camera).norm()));
      if (cluster_cut_) {
        const auto f = ClusterCut(cut_in, members, &cut_scratch);
        d.features.insert(d.features.end(), f.begin(), f.end());
      }
      if (cluster_spread_) {
        const auto f = ClusterSpread(features, members);
        d.features.insert(d.features.end(), f.begin(), f.end());
      }
      return d;
    };
    std::vector<ClusterDescription> desc;
    desc.reserve(clusters.size());
    for (const auto& c : clusters) desc.push_back(describe(c));
    r.timings.cluster_features_ms = lap.Lap();

    // Cluster SVM.
    const bool classify = models_.has_cluster() && !request.skip_cluster_svm;
    if (!clusters.empty() && !models_.has_cluster() && !request.skip_cluster_svm) {
      r.diagnostics.push_back("no cluster SVM in the models: clusters are not classified");
    }
    std::vector<double> scores(clusters.size(), 0.0);
    // The threshold of a cluster: lower by cut_cluster_threshold_offset when
    // the image's bottom edge cuts it (options.proto).
    const bool cut_rule = co.cut_cluster_threshold_offset() != 0 && cloud.organised() &&
                          roi.pixel.size() == roi.points.size();
    auto threshold_of = [&](const std::vector<int>& members) {
      if (!cut_rule) return cluster_threshold_;
      const int k = co.cut_cluster_edge_px();
      for (int m : members) {
        for (int p : patches[m].points) {
          if (roi.pixel[p] / cloud.width >= cloud.height - k) {
            return cluster_threshold_ - co.cut_cluster_threshold_offset();
          }
        }
      }
      return cluster_threshold_;
    };
    std::vector<double> thresholds(clusters.size(), cluster_threshold_);
    for (size_t c = 0; c < clusters.size() && cut_rule; ++c) thresholds[c] = threshold_of(clusters[c]);
    if (classify) {
      for (size_t c = 0; c < clusters.size(); ++c) scores[c] = models_.cluster->DecisionValue(desc[c].features);
    }
    // Beyond the paper (on by default, 0 = off): a rejected cluster split
    // again (rejected_split_tolerance_m); its parts replace it when one
    // passes. Its cost counts in cluster_svm_ms.
    // A cluster's members clustered again at `tolerance`; parts smaller
    // than min_cluster_patches dropped.
    std::vector<bool> use(patches.size(), false);
    auto split = [&](const std::vector<int>& members, double tolerance) {
      for (int m : members) use[m] = true;
      std::vector<std::vector<int>> parts = EuclideanClusters(centroids, use, tolerance);
      for (int m : members) use[m] = false;
      parts.erase(std::remove_if(parts.begin(), parts.end(),
                                 [&](const std::vector<int>& p) {
                                   return static_cast<int>(p.size()) < co.min_cluster_patches();
                                 }),
                  parts.end());
      return parts;
    };
    if (classify && co.rejected_split_tolerance_m() > 0) {
      const size_t n = clusters.size();
      for (size_t c = 0; c < n; ++c) {
        if (scores[c] >= thresholds[c] ||
            static_cast<int>(clusters[c].size()) < 2 * co.min_cluster_patches()) {
          continue;
        }
        std::vector<std::vector<int>> parts = split(clusters[c], co.rejected_split_tolerance_m());
        if (parts.size() < 2) continue;
        std::vector<ClusterDescription> part_desc;
        std::vector<double> part_scores, part_thresholds;
        bool any = false;
        for (const auto& p : parts) {
          part_desc.push_back(describe(p));
          part_scores.push_back(models_.cluster->DecisionValue(part_desc.back().features));
          part_thresholds.push_back(threshold_of(p));
          any = any || part_scores.back() >= part_thresholds.back();
        }
        if (!any) continue;
        clusters[c] = std::move(parts[0]);
        desc[c] = std::move(part_desc[0]);
        scores[c] = part_scores[0];
        thresholds[c] = part_thresholds[0];
        for (size_t k = 1; k < parts.size(); ++k) {
          clusters.push_back(std::move(parts[k]));
          desc.push_back(std::move(part_desc[k]));
          scores.push_back(part_scores[k]);
          thresholds.push_back(part_thresholds[k]);
        }
      }
    }
    // Training only: the parts the split would try, as extra clusters.
    std::vector<int> parent(clusters.size(), -1);
    const bool report_parts = !classify && request.part_clusters_tolerance_m > 0;
    if (report_parts) {
      const size_t n = clusters.size();
      for (size_t c = 0; c < n; ++c) {
        if (static_cast<int>(clusters[c].size()) < 2 * co.min_cluster_patches()) continue;
        std::vector<std::vector<int>> parts = split(clusters[c], request.part_clusters_tolerance_m);
        if (parts.size() < 2) continue;
        for (auto& p : parts) {
          desc.push_back(describe(p));
          clusters.push_back(std::move(p));
          scores.push_back(0.0);
          thresholds.push_back(cluster_threshold_);
          parent.push_back(static_cast<int>(c));
        }
      }
    }
    std::vector<int> patch_cluster(patches.size(), -1);
    std::vector<Eigen::Vector2d> positive_xy;  // work frame: z along the floor normal
    std::vector<double> positive_score;
    for (size_t c = 0; c < clusters.size(); ++c) {
      if (parent[c] < 0) {
        for (int m : clusters[c]) patch_cluster[m] = static_cast<int>(c);
      }
      Detection d;
      const Eigen::Vector3d centre = ClusterCentre(co.detection_centre(), clusters[c], patches,
                                                   decision, desc[c].centroid);
      d.centroid = roi.T_out_work * centre;
      d.obb = ToOutput(desc[c].obb, roi.T_out_work);
      d.num_patches = desc[c].num_patches;
      d.num_positive = desc[c].num_positive;
      d.score = scores[c];
      d.positive = classify && d.score >= thresholds[c];
      r.clusters.push_back(d);
      if (d.positive) {
        r.detections.push_back(d);
        positive_xy.push_back(centre.head<2>());
        positive_score.push_back(d.score);
      }
      if (request.keep_features) r.cluster_features.push_back(desc[c].features);
    }
    if (report_parts) {
      r.cluster_parent = parent;
      r.cluster_members = clusters;
    }
    // Beyond the paper: one detection per body (detection_merge_radius_m).
    const std::vector<int> distinct =
        SuppressNearDetections(positive_xy, positive_score, co.detection_merge_radius_m());
    if (distinct.size() < r.detections.size()) {
      std::vector<Detection> kept_detections;
      for (int i : distinct) kept_detections.push_back(r.detections[i]);
      r.detections = std::move(kept_detections);
    }
    r.timings.cluster_svm_ms = lap.Lap();

    if (request.keep_patches || request.keep_features) {
      const Eigen::Isometry3f T = roi.T_out_work.cast<float>();
      r.patches.reserve(patches.size());
      for (size_t i = 0; i < patches.size(); ++i) {
        PatchResult p;
        p.centroid = T * patches[i].centroid;
        p.decision = decision[i];
        p.positive = positive[i];
        p.kept = kept[i];
        p.cluster = patch_cluster[i];
        p.num_points = static_cast<int>(patches[i].points.size());
        if (roi.has_labels()) {
          std::unordered_map<uint32_t, int> votes;
          for (int k : patches[i].points) ++votes[roi.labels[k]];
          auto best = std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) {
            return a.second < b.second || (a.second == b.second && a.first > b.first);
          });
          p.label = best->first;
          p.label_fraction = static_cast<float>(best->second) / p.num_points;
        }
        r.patches.push_back(p);
      }
    }
    if (request.keep_features) r.patch_features = std::move(features);
    r.timings.total_ms = total.ElapsedMs();
    return r;
  }

 private:
  v1::DetectorOptions options_;
  ModelSet models_;
  bool reference_;
  double patch_threshold_ = 0;
  bool patch_context_ = false;  // the patch SVM takes Table I's 16 + 5 context features
  double cluster_threshold_ = 0;
  bool cluster_heights_ = false;
  bool cluster_context_ = false;
  bool patch_range_ = false;    // ... and the patch's range, last
  bool cluster_range_ = false;  // the cluster SVM takes the cluster's range, last
  bool cluster_cut_ = false;    // and the 2 cut features after everything (ClusterCut)
  bool cluster_spread_ = false; // and the 7 spread features after those (ClusterSpread)
};

class BaselineDetector final : public DetectorInterface {
 public:
  explicit BaselineDetector(const v1::DetectorOptions& options) : options_(options) {}
  std::string name() const override { return "baseline"; }

  absl::StatusOr<DetectionResult> Detect(const Frame& frame, const DetectRequest& request) override {
    FW_RETURN_IF_ERROR(ValidateDetectorOptions(options_));
    Stopwatch total, lap;
    DetectionResult r;
    auto roi_or = RunPreprocess(frame, options_.preprocess(), false, &r);
    if (!roi_or.ok()) return roi_or.status();
    const Roi& roi = *roi_or;
    r.timings.preprocess_ms = lap.Lap();
    if (roi.points.empty()) {
      r.timings.total_ms = total.ElapsedMs();
      return r;
    }
    const auto& b = options_.baseline();
    // Voxel centroids (with their point lists).
    const double inv = 1.0 / std::max(1e-3, b.voxel_m());
    std::unordered_map<uint64_t, int> voxel_of;
    std::vector<Eigen::Vector3d> sums;
    std::vector<std::vector<int>> members;
    for (size_t i = 0; i < roi.points.size(); ++i) {
      const Eigen::Vector3f& p = roi.points[i];
      const uint64_t key = PackVoxelKey(p, inv);
      auto [it, inserted] = voxel_of.emplace(key, static_cast<int>(sums.size()));
      if (inserted) {
        sums.emplace_back(Eigen::Vector3d::Zero());
        members.emplace_back();
      }
      sums[it->second] += p.cast<double>();
      members[it->second].push_back(static_cast<int>(i));
    }
    std::vector<Eigen::Vector3f> centroids(sums.size());
    for (size_t v = 0; v < sums.size(); ++v) centroids[v] = (sums[v] / members[v].size()).cast<float>();
    r.timings.supervoxels_ms = lap.Lap();
    const auto clusters = EuclideanClusters(centroids, {}, b.cluster_tolerance_m());
    r.timings.clustering_ms = lap.Lap();
    const Eigen::Vector3d up = roi.near_floor.plane.normal;
    for (const auto& c : clusters) {
      std::vector<int> pts;
      for (int v : c) pts.insert(pts.end(), members[v].begin(), members[v].end());
      if (static_cast<int>(pts.size()) < b.min_cluster_points()) continue;
      const OrientedBox box = GravityAlignedObb(roi.points, pts, up);
      float top = -1e9f, bottom = 1e9f;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int i : pts) {
        top = std::max(top, roi.height[i]);
        bottom = std::min(bottom, roi.height[i]);
        sum += roi.points[i].cast<double>();
      }
      const double L = box.extents.x(), W = box.extents.y();
      const double slack = std::min({L - b.min_length_m(), b.max_length_m() - L, W - b.min_width_m(),
                                     b.max_width_m() - W, top - b.min_top_height_m(),
                                     b.max_top_height_m() - top, b.max_bottom_height_m() - bottom});
      Detection d;
      d.centroid = roi.T_out_work * (sum / static_cast<double>(pts.size()));
      d.obb = ToOutput(box, roi.T_out_work);
      d.score = slack;
      d.num_patches = static_cast<int>(c.size());
      d.num_positive = static_cast<int>(c.size());
      d.positive = slack > 0;
      r.clusters.push_back(d);
      if (d.positive) r.detections.push_back(d);
      if (request.keep_features) {
        r.cluster_features.push_back({static_cast<float>(L), static_cast<float>(box.extents.z()),
                                      static_cast<float>(W), top, bottom,
                                      static_cast<float>(pts.size())});
      }
    }
    r.timings.cluster_svm_ms = lap.Lap();
    r.timings.total_ms = total.ElapsedMs();
    return r;
  }

 private:
  v1::DetectorOptions options_;
};

}  // namespace

// proto2 MergeFrom overwrites exactly the fields the caller set, recursively.
v1::DetectorOptions EffectiveDetectorOptions(const v1::DetectorOptions& options,
                                             const ModelSet& models) {
  v1::DetectorOptions merged = models.detector_options;
  merged.MergeFrom(options);
  // The models' own top-level thresholds (metadata.yaml) where neither sets
  // one, so that the result is what the detector runs with (printed by
  // `floorwatch detect --print-config`).
  v1::ClassifierOptions* c = merged.mutable_classifier();
  if (!c->has_patch_threshold() && models.patch_threshold) c->set_patch_threshold(*models.patch_threshold);
  if (!c->has_cluster_threshold() && models.cluster_threshold) c->set_cluster_threshold(*models.cluster_threshold);
  return merged;
}

std::unique_ptr<DetectorInterface> CreateSupervoxelDetector(const v1::DetectorOptions& options,
                                                            const ModelSet& models) {
  return std::make_unique<SupervoxelDetector>(options, models, false);
}

std::unique_ptr<DetectorInterface> CreateReferenceDetector(const v1::DetectorOptions& options,
                                                           const ModelSet& models) {
  return std::make_unique<SupervoxelDetector>(options, models, true);
}

std::unique_ptr<DetectorInterface> CreateBaselineDetector(const v1::DetectorOptions& options) {
  return std::make_unique<BaselineDetector>(options);
}

namespace {

// One range check: `ok` or INVALID_ARGUMENT "detector option NAME = VALUE: WHAT".
absl::Status Check(bool ok, const char* name, double value, const char* what) {
  if (ok) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat("detector option ", name, " = ", value, ": ", what));
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

absl::Status ValidateDetectorOptions(const v1::DetectorOptions& options) {
  const v1::PreprocessOptions& p = options.preprocess();
  FW_RETURN_IF_ERROR(Check(Finite(p.max_height_m()) && p.max_height_m() > p.min_height_m(),
                           "preprocess.max_height_m", p.max_height_m(), "must be above min_height_m"));
  FW_RETURN_IF_ERROR(Check(Finite(p.min_height_m()), "preprocess.min_height_m", p.min_height_m(), "must be finite"));
  FW_RETURN_IF_ERROR(Check(p.floor_split_m() > 0 && Finite(p.floor_split_m()), "preprocess.floor_split_m",
                           p.floor_split_m(), "must be > 0"));
  FW_RETURN_IF_ERROR(Check(p.floor_ransac_threshold_m() > 0 && p.floor_ransac_threshold_m() <= 1,
                           "preprocess.floor_ransac_threshold_m", p.floor_ransac_threshold_m(), "must be in (0, 1]"));
  FW_RETURN_IF_ERROR(Check(p.floor_ransac_iterations() >= 1 && p.floor_ransac_iterations() <= 100000,
                           "preprocess.floor_ransac_iterations", p.floor_ransac_iterations(), "must be in [1, 100000]"));
  FW_RETURN_IF_ERROR(Check(p.floor_max_tilt_deg() > 0 && p.floor_max_tilt_deg() < 90,
                           "preprocess.floor_max_tilt_deg", p.floor_max_tilt_deg(), "must be in (0, 90)"));
  FW_RETURN_IF_ERROR(Check(p.floor_removal_distance_m() >= 0 && p.floor_removal_distance_m() < p.max_height_m(),
                           "preprocess.floor_removal_distance_m", p.floor_removal_distance_m(),
                           "must be in [0, max_height_m)"));
  FW_RETURN_IF_ERROR(Check(p.floor_min_inliers() >= 3, "preprocess.floor_min_inliers", p.floor_min_inliers(), "must be >= 3"));
  FW_RETURN_IF_ERROR(Check(p.outlier_mean_k() >= 1 && p.outlier_mean_k() <= 1000, "preprocess.outlier_mean_k",
                           p.outlier_mean_k(), "must be in [1, 1000]"));
  // The approximation's error grows with the slack (k_smallest.h); at k or
  // more it could count every distance at the trial threshold.
  FW_RETURN_IF_ERROR(Check(p.outlier_window_k_slack() >= 0 && p.outlier_window_k_slack() <= 10,
                           "preprocess.outlier_window_k_slack", p.outlier_window_k_slack(), "must be in [0, 10]"));
  FW_RETURN_IF_ERROR(Check(Finite(p.outlier_stddev_mul()), "preprocess.outlier_stddev_mul", p.outlier_stddev_mul(), "must be finite"));
  FW_RETURN_IF_ERROR(Check(Finite(p.outlier_window_stddev_mul()), "preprocess.outlier_window_stddev_mul",
                           p.outlier_window_stddev_mul(), "must be finite"));
  FW_RETURN_IF_ERROR(Check(p.min_range_m() >= 0 && Finite(p.min_range_m()), "preprocess.min_range_m",
                           p.min_range_m(), "must be >= 0"));
  FW_RETURN_IF_ERROR(Check(p.max_range_m() > p.min_range_m() && p.max_range_m() <= 100, "preprocess.max_range_m",
                           p.max_range_m(), "must be above min_range_m and at most 100 m"));
  FW_RETURN_IF_ERROR(Check(p.prior_min_height_m() >= 0 && p.prior_max_height_m() > p.prior_min_height_m(),
                           "preprocess.prior_max_height_m", p.prior_max_height_m(),
                           "must be above prior_min_height_m (>= 0)"));
  FW_RETURN_IF_ERROR(Check(p.prior_max_tilt_deg() >= 0 && p.prior_max_tilt_deg() < 90, "preprocess.prior_max_tilt_deg",
                           p.prior_max_tilt_deg(), "must be in [0, 90)"));
  FW_RETURN_IF_ERROR(Check(p.outlier_voxel_m() >= 0.001 && p.outlier_voxel_m() <= 1, "preprocess.outlier_voxel_m",
                           p.outlier_voxel_m(), "must be in [0.001, 1]"));
  FW_RETURN_IF_ERROR(Check(p.pose_tilt_tolerance_deg() >= 0 && p.pose_tilt_tolerance_deg() <= 45,
                           "preprocess.pose_tilt_tolerance_deg", p.pose_tilt_tolerance_deg(), "must be in [0, 45]"));
  FW_RETURN_IF_ERROR(Check(p.outlier_window_radius_px() >= 1 && p.outlier_window_radius_px() <= 32,
                           "preprocess.outlier_window_radius_px", p.outlier_window_radius_px(), "must be in [1, 32]"));
  FW_RETURN_IF_ERROR(Check(p.floor_ransac_max_samples() >= 3, "preprocess.floor_ransac_max_samples",
                           p.floor_ransac_max_samples(), "must be >= 3"));
  FW_RETURN_IF_ERROR(Check(p.floor_max_offset_m() > 0, "preprocess.floor_max_offset_m", p.floor_max_offset_m(), "must be > 0"));
  FW_RETURN_IF_ERROR(Check(p.outlier_window_step_px() >= 1, "preprocess.outlier_window_step_px",
                           p.outlier_window_step_px(), "must be >= 1"));
  FW_RETURN_IF_ERROR(Check(p.depth_smoothing_radius_px() >= 0 && p.depth_smoothing_radius_px() <= 16,
                           "preprocess.depth_smoothing_radius_px", p.depth_smoothing_radius_px(),
                           "must be in [0, 16] (0 = off)"));
  FW_RETURN_IF_ERROR(Check(p.depth_smoothing_sigma_at_1m_m() > 0 && p.depth_smoothing_sigma_at_1m_m() <= 1,
                           "preprocess.depth_smoothing_sigma_at_1m_m", p.depth_smoothing_sigma_at_1m_m(),
                           "must be in (0, 1] m"));
  const v1::SupervoxelOptions& v = options.supervoxels();
  FW_RETURN_IF_ERROR(Check(v.voxel_resolution_m() >= 0.005 && v.voxel_resolution_m() <= 1,
                           "supervoxels.voxel_resolution_m", v.voxel_resolution_m(), "must be in [0.005, 1] m"));
  FW_RETURN_IF_ERROR(Check(v.seed_resolution_m() >= v.voxel_resolution_m() && v.seed_resolution_m() <= 10,
                           "supervoxels.seed_resolution_m", v.seed_resolution_m(),
                           "must be in [voxel_resolution_m, 10] m"));
  for (const auto& [name, value] : {std::pair{"supervoxels.color_importance", v.color_importance()},
                                    std::pair{"supervoxels.spatial_importance", v.spatial_importance()},
                                    std::pair{"supervoxels.normal_importance", v.normal_importance()}}) {
    FW_RETURN_IF_ERROR(Check(value >= 0 && Finite(value), name, value, "must be >= 0"));
  }
  FW_RETURN_IF_ERROR(Check(v.min_voxels() >= 1, "supervoxels.min_voxels", v.min_voxels(), "must be >= 1"));
  const v1::ClassifierOptions& c = options.classifier();
  // SVM decision values are a few units: a threshold of 1e300 would find nothing, silently.
  FW_RETURN_IF_ERROR(Check(std::abs(c.patch_threshold()) <= 100, "classifier.patch_threshold", c.patch_threshold(),
                           "must be in [-100, 100]"));
  FW_RETURN_IF_ERROR(Check(std::abs(c.cluster_threshold()) <= 100, "classifier.cluster_threshold",
                           c.cluster_threshold(), "must be in [-100, 100]"));
  FW_RETURN_IF_ERROR(Check(std::abs(c.patch_decision_offset()) <= 100, "classifier.patch_decision_offset",
                           c.patch_decision_offset(), "must be in [-100, 100] (SVM decision values are a few units)"));
  // A frame holds a few hundred patches (about a thousand at most): a count
  // beyond these bounds finds nothing, silently.
  FW_RETURN_IF_ERROR(Check(c.min_positive_neighbours() >= 0 && c.min_positive_neighbours() <= 1000,
                           "classifier.min_positive_neighbours", c.min_positive_neighbours(),
                           "must be in [0, 1000]"));
  FW_RETURN_IF_ERROR(Check(c.neighbour_radius_m() > 0 && c.neighbour_radius_m() <= 10, "classifier.neighbour_radius_m",
                           c.neighbour_radius_m(), "must be in (0, 10] m"));
  FW_RETURN_IF_ERROR(Check(c.patch_context_radius_m() > 0 && c.patch_context_radius_m() <= 10,
                           "classifier.patch_context_radius_m", c.patch_context_radius_m(),
                           "must be in (0, 10] m"));
  FW_RETURN_IF_ERROR(Check(c.cluster_tolerance_m() > 0 && c.cluster_tolerance_m() <= 10, "classifier.cluster_tolerance_m",
                           c.cluster_tolerance_m(), "must be in (0, 10] m"));
  FW_RETURN_IF_ERROR(Check(c.min_cluster_patches() >= 1 && c.min_cluster_patches() <= 1000,
                           "classifier.min_cluster_patches", c.min_cluster_patches(), "must be in [1, 1000]"));
  FW_RETURN_IF_ERROR(Check(c.max_cluster_length_m() >= 0 && Finite(c.max_cluster_length_m()),
                           "classifier.max_cluster_length_m", c.max_cluster_length_m(), "must be >= 0 (0 = off)"));
  FW_RETURN_IF_ERROR(Check(c.min_split_tolerance_m() > 0 && Finite(c.min_split_tolerance_m()),
                           "classifier.min_split_tolerance_m", c.min_split_tolerance_m(), "must be > 0"));
  FW_RETURN_IF_ERROR(Check(c.rejected_split_tolerance_m() >= 0 && c.rejected_split_tolerance_m() <= 10,
                           "classifier.rejected_split_tolerance_m", c.rejected_split_tolerance_m(),
                           "must be in [0, 10] m (0 = off)"));
  FW_RETURN_IF_ERROR(Check(std::abs(c.cut_cluster_threshold_offset()) <= 100,
                           "classifier.cut_cluster_threshold_offset", c.cut_cluster_threshold_offset(),
                           "must be in [-100, 100]"));
  FW_RETURN_IF_ERROR(Check(c.cut_cluster_edge_px() >= 1 && c.cut_cluster_edge_px() <= 100,
                           "classifier.cut_cluster_edge_px", c.cut_cluster_edge_px(), "must be in [1, 100] px"));
  FW_RETURN_IF_ERROR(Check(c.detection_merge_radius_m() >= 0 && Finite(c.detection_merge_radius_m()),
                           "classifier.detection_merge_radius_m", c.detection_merge_radius_m(), "must be >= 0 (0 = off)"));
  const v1::BaselineOptions& b = options.baseline();
  FW_RETURN_IF_ERROR(Check(b.cluster_tolerance_m() > 0 && b.cluster_tolerance_m() <= 10, "baseline.cluster_tolerance_m",
                           b.cluster_tolerance_m(), "must be in (0, 10] m"));
  FW_RETURN_IF_ERROR(Check(b.min_cluster_points() >= 1, "baseline.min_cluster_points", b.min_cluster_points(), "must be >= 1"));
  FW_RETURN_IF_ERROR(Check(b.voxel_m() >= 0 && b.voxel_m() <= 1, "baseline.voxel_m", b.voxel_m(), "must be in [0, 1] m"));
  // The OBB rules: each a finite size of at most 10 m, each minimum at most its maximum.
  for (const auto& [name, value] : {std::pair{"baseline.min_length_m", b.min_length_m()},
                                    std::pair{"baseline.max_length_m", b.max_length_m()},
                                    std::pair{"baseline.min_width_m", b.min_width_m()},
                                    std::pair{"baseline.max_width_m", b.max_width_m()},
                                    std::pair{"baseline.min_top_height_m", b.min_top_height_m()},
                                    std::pair{"baseline.max_top_height_m", b.max_top_height_m()},
                                    std::pair{"baseline.max_bottom_height_m", b.max_bottom_height_m()}}) {
    FW_RETURN_IF_ERROR(Check(value >= 0 && value <= 10, name, value, "must be in [0, 10] m"));
  }
  FW_RETURN_IF_ERROR(Check(b.min_length_m() <= b.max_length_m(), "baseline.min_length_m", b.min_length_m(),
                           "must be at most baseline.max_length_m"));
  FW_RETURN_IF_ERROR(Check(b.min_width_m() <= b.max_width_m(), "baseline.min_width_m", b.min_width_m(),
                           "must be at most baseline.max_width_m"));
  FW_RETURN_IF_ERROR(Check(b.min_top_height_m() <= b.max_top_height_m(), "baseline.min_top_height_m",
                           b.min_top_height_m(), "must be at most baseline.max_top_height_m"));
  return absl::OkStatus();
}

}  // namespace floorwatch
