#include "core/features/cluster_features.h"

#include "core/features/obb.h"

namespace floorwatch {

const char* const kClusterFeatureNames[kClusterFeatureCount] = {
    "obb_width", "obb_height", "obb_depth", "num_positive", "share_positive",
    "hist_0_025", "hist_025_05", "hist_05_1", "hist_1_inf"};

int DecisionBin(double d) {
  if (d < 0.25) return 0;
  if (d < 0.5) return 1;
  if (d < 1.0) return 2;
  return 3;
}

ClusterDescription DescribeCluster(const ClusterFeatureInput& in, const std::vector<int>& members) {
  ClusterDescription c;
  c.features.assign(kClusterFeatureCount, 0.0f);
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
  for (const auto& p : patches) {
    c.num_patches += ObbContains(c.obb, p.centroid.cast<double>(), 1e-6);
  }
  c.num_patches = std::max(c.num_patches, c.num_positive);
  c.features[0] = static_cast<float>(c.obb.extents.x());
  c.features[1] = static_cast<float>(c.obb.extents.z());
  c.features[2] = static_cast<float>(c.obb.extents.y());
  c.features[3] = static_cast<float>(c.num_positive);
  c.features[4] = c.num_patches > 0 ? static_cast<float>(c.num_positive) / c.num_patches : 0.0f;
  for (int m : members) c.features[5 + DecisionBin((*in.decisions)[m])] += 1.0f;
  return c;
}

}  // namespace floorwatch
