#include "core/eval/matching.h"

#include <algorithm>
#include <functional>
#include <numeric>

namespace floorwatch {

int MatchOneToOne(const std::vector<Eigen::Vector2d>& detections,
                  const std::vector<Eigen::Vector2d>& truths, double max_distance,
                  std::vector<int>* det_to_truth) {
  const int nd = static_cast<int>(detections.size());
  const int nt = static_cast<int>(truths.size());
  // Candidate truths of each detection, nearest first.
  std::vector<std::vector<int>> candidates(nd);
  for (int d = 0; d < nd; ++d) {
    for (int t = 0; t < nt; ++t) {
      if ((detections[d] - truths[t]).norm() <= max_distance) candidates[d].push_back(t);
    }
    std::sort(candidates[d].begin(), candidates[d].end(), [&](int a, int b) {
      return (detections[d] - truths[a]).squaredNorm() < (detections[d] - truths[b]).squaredNorm();
    });
  }
  // Kuhn's augmenting paths: exact maximum cardinality.
  std::vector<int> truth_owner(nt, -1), det_match(nd, -1);
  std::vector<char> seen;
  std::function<bool(int)> augment = [&](int d) -> bool {
    for (int t : candidates[d]) {
      if (seen[t]) continue;
      seen[t] = 1;
      if (truth_owner[t] < 0 || augment(truth_owner[t])) {
        truth_owner[t] = d;
        det_match[d] = t;
        return true;
      }
    }
    return false;
  };
  // Detections with the nearest candidate first, so ties favour close pairs.
  std::vector<int> order(nd);
  std::iota(order.begin(), order.end(), 0);
  auto nearest = [&](int d) {
    return candidates[d].empty() ? 1e300 : (detections[d] - truths[candidates[d][0]]).squaredNorm();
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return nearest(a) < nearest(b); });
  int matched = 0;
  for (int d : order) {
    seen.assign(nt, 0);
    if (augment(d)) ++matched;
  }
  // det_match can be stale after re-routing: rebuild it from truth_owner.
  std::fill(det_match.begin(), det_match.end(), -1);
  for (int t = 0; t < nt; ++t) {
    if (truth_owner[t] >= 0) det_match[truth_owner[t]] = t;
  }
  if (det_to_truth) *det_to_truth = det_match;
  return matched;
}

std::vector<int> VisiblePeople(const PointCloud& cloud, const VisibilityOptions& options) {
  std::vector<int> ids;
  for (const auto& [id, n] : VisiblePeopleWithPixels(cloud, options)) ids.push_back(id);
  return ids;
}

std::vector<std::pair<int, int>> VisiblePeopleWithPixels(const PointCloud& cloud,
                                                         const VisibilityOptions& options) {
  std::vector<std::pair<int, int>> ids;
  if (!cloud.has_labels()) return ids;
  std::map<uint32_t, int> counts;
  const double min2 = options.min_range_m * options.min_range_m;
  const double max2 = options.max_range_m * options.max_range_m;
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    const uint32_t id = cloud.labels[i];
    if (id == 0) continue;
    const Eigen::Vector3f& p = cloud.points[i];
    if (!IsFinite(p)) continue;
    const double r2 = p.squaredNorm();
    if (r2 < min2 || r2 > max2) continue;
    ++counts[id];
  }
  for (const auto& [id, n] : counts) {
    if (n >= options.min_pixels) ids.emplace_back(static_cast<int>(id), n);
  }
  return ids;
}

ImageBox PersonImageBox(const PointCloud& cloud, int id, const VisibilityOptions& options, int margin) {
  ImageBox b;
  if (!cloud.has_labels() || !cloud.organised() || cloud.width <= 0 ||
      static_cast<size_t>(cloud.width) * static_cast<size_t>(cloud.height) != cloud.points.size() ||
      cloud.labels.size() != cloud.points.size() || id <= 0) {
    return b;
  }
  const double min2 = options.min_range_m * options.min_range_m;
  const double max2 = options.max_range_m * options.max_range_m;
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    if (cloud.labels[i] != static_cast<uint32_t>(id)) continue;
    const Eigen::Vector3f& p = cloud.points[i];
    if (!IsFinite(p)) continue;
    const double r2 = p.squaredNorm();
    if (r2 < min2 || r2 > max2) continue;
    const int u = static_cast<int>(i % cloud.width), v = static_cast<int>(i / cloud.width);
    if (b.u0 < 0) {
      b.u0 = b.u1 = u;
      b.v0 = b.v1 = v;
    }
    b.u0 = std::min(b.u0, u);
    b.u1 = std::max(b.u1, u);
    b.v0 = std::min(b.v0, v);
    b.v1 = std::max(b.v1, v);
  }
  if (b.u0 >= 0) {
    b.left = b.u0 < margin;
    b.right = b.u1 >= cloud.width - margin;
    b.top = b.v0 < margin;
    b.bottom = b.v1 >= cloud.height - margin;
  }
  return b;
}

void ScoreFrame(const std::vector<Eigen::Vector2d>& detections,
                const std::vector<Eigen::Vector2d>& visible_people, double max_distance,
                DetectionMetrics* metrics) {
  const int matched = MatchOneToOne(detections, visible_people, max_distance);
  metrics->tp += matched;
  metrics->fp += static_cast<int>(detections.size()) - matched;
  metrics->fn += static_cast<int>(visible_people.size()) - matched;
  if (detections.empty() && visible_people.empty()) ++metrics->tn;
  metrics->Finish();
}

MultiViewScore ScorePatrol(const std::vector<Eigen::Vector2d>& validated,
                           const std::vector<PersonLocation>& people, double max_distance,
                           const std::vector<int>* frames_visible, int min_frames) {
  std::vector<Eigen::Vector2d> truth;
  for (const PersonLocation& p : people) truth.emplace_back(p.x, p.y);
  MultiViewScore s;
  s.p = static_cast<int>(truth.size());
  std::vector<int> match;
  s.tp = MatchOneToOne(validated, truth, max_distance, &match);
  s.fp = static_cast<int>(validated.size()) - s.tp;
  if (frames_visible != nullptr) {
    std::vector<bool> found(truth.size(), false);
    for (int m : match) {
      if (m >= 0) found[static_cast<size_t>(m)] = true;
    }
    for (size_t i = 0; i < truth.size() && i < frames_visible->size(); ++i) {
      if ((*frames_visible)[i] < min_frames) continue;
      ++s.p_seen;
      if (found[i]) ++s.tp_seen;
    }
  }
  return s;
}

}  // namespace floorwatch
