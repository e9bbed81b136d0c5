#include "core/features/cluster_features.h"

#include <algorithm>
#include <cmath>

#include "core/features/obb.h"

namespace floorwatch {

const char* const kClusterFeatureNames[kClusterFeatureCountWithHeights] = {
    "obb_width",      "obb_height",     "obb_depth",       "num_positive",   "share_positive",
    "hist_0_025",     "hist_025_05",    "hist_05_1",       "hist_1_inf",     "height_mean",
    "height_p90",     "share_below_01", "share_01_02",     "share_02_035",   "share_above_035"};

int DecisionBin(double d) {
  if (d < 0.25) return 0;
  if (d < 0.5) return 1;
  if (d < 1.0) return 2;
  return 3;
}

ClusterDescription DescribeCluster(const ClusterFeatureInput& in, const std::vector<int>& members) {
  ClusterDescription c;
  const bool heights = in.height_features && in.heights != nullptr;
  c.features.assign(heights ? kClusterFeatureCountWithHeights : kClusterFeatureCount, 0.0f);
  const auto& patches = *in.patches;
  std::vector<int> point_idx;
  for (int m : members) {
    point_idx.insert(point_idx.end(), patches[m].points.begin(), patches[m].points.end());
  }
  c.obb = GravityAlignedObb(*in.points, point_idx, in.up);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i : point_idx) sum += (*in.points)[i].cast<double>();
  if (!point_idx.empty()) c.centroid = sum / static_cast<double>(point_idx.size());
  c.num_positive = static_cast<int>(members.size());
  size_t box_points = 0;  // points of the patches in the box, members or not
  for (const auto& p : patches) {
    const bool inside = ObbContains(c.obb, p.centroid.cast<double>(), 1e-6);
    c.num_patches += inside;
    if (inside) box_points += p.points.size();
  }
  c.num_patches = std::max(c.num_patches, c.num_positive);
  c.features[0] = static_cast<float>(c.obb.extents.x());
  c.features[1] = static_cast<float>(c.obb.extents.z());
  c.features[2] = static_cast<float>(c.obb.extents.y());
  c.features[3] = static_cast<float>(c.num_positive);
  if (in.share_by_points) {
    // Members whose centroid falls outside the box still count in whole.
    size_t members_outside = 0;
    for (int m : members) {
      if (!ObbContains(c.obb, patches[m].centroid.cast<double>(), 1e-6)) {
        members_outside += patches[m].points.size();
      }
    }
    const size_t total = box_points + members_outside;
    c.features[4] = total > 0 ? static_cast<float>(point_idx.size()) / static_cast<float>(total) : 0.0f;
  } else {
    c.features[4] = c.num_patches > 0 ? static_cast<float>(c.num_positive) / c.num_patches : 0.0f;
  }
  for (int m : members) c.features[5 + DecisionBin((*in.decisions)[m])] += 1.0f;
  if (heights && !point_idx.empty()) {
    std::vector<float> h;
    h.reserve(point_idx.size());
    double sum_h = 0.0;
    float* bands = &c.features[kClusterFeatureCount + 2];
    for (int i : point_idx) {
      const float v = (*in.heights)[i];
      h.push_back(v);
      sum_h += v;
      bands[v < 0.1f ? 0 : v < 0.2f ? 1 : v < 0.35f ? 2 : 3] += 1.0f;
    }
    const size_t n = h.size();
    // Nearest rank: the smallest value with at least 90 % of the points at
    // or below it.
    const size_t rank = static_cast<size_t>(std::ceil(0.9 * static_cast<double>(n)));
    const size_t k = std::min(n - 1, rank > 0 ? rank - 1 : 0);
    std::nth_element(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(k), h.end());
    c.features[kClusterFeatureCount] = static_cast<float>(sum_h / static_cast<double>(n));
    c.features[kClusterFeatureCount + 1] = h[k];
    for (int b = 0; b < 4; ++b) bands[b] /= static_cast<float>(n);
  }
  return c;
}

std::vector<float> ClusterSpread(const std::vector<std::vector<float>>& patch_features,
                                 const std::vector<int>& members) {
  std::vector<float> out(kClusterSpreadFeatureCount, 0.0f);
  if (members.empty()) return out;
  const double n = static_cast<double>(members.size());
  for (int k = 0; k < kClusterSpreadFeatureCount; ++k) {
    const int f = kClusterSpreadSources[k];
    double sum = 0.0;
    for (int m : members) sum += patch_features[m][f];
    const double mean = sum / n;
    double ss = 0.0;
    for (int m : members) {
      const double d = patch_features[m][f] - mean;
      ss += d * d;
    }
    out[k] = static_cast<float>(std::sqrt(ss / n));
  }
  return out;
}

}  // namespace floorwatch
