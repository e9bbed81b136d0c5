// The 9 cluster features of Table II (§III-A), for a cluster of positive
// patches.
//
//   ClusterFeatureInput in{&roi.points, &patches, &decisions, &positive, up};
//   ClusterDescription c = DescribeCluster(in, member_patch_indices);
//   c.features.size() == kClusterFeatureCount
//
// Features, in order:
//   0..2: OBB width W, height H, depth D of the cluster, m: the gravity-
//         aligned OBB (core/features/obb.h) of all points of its member
//         (positive) patches.
//      3: number of positive patches = the member patches.
//      4: share of positive patches = members / patches whose centroid lies
//         inside the cluster's OBB (members included; negative and filtered
//         patches in the box count against it), 0..1. The paper's "number
//         of positive and negative patches in it". With share_by_points
//         (beyond the paper) the members' points over the points of all
//         the patches in the box, so that the floor fragments a noisy
//         sensor leaves inside a body's box (a few points each) hardly
//         count against it.
//   5..8: histogram of the members' patch-SVM decision values, counts, bins
//         [0, 0.25) [0.25, 0.5) [0.5, 1) [1, inf). A member whose value is
//         below 0 (possible only when the patch threshold is negative) goes
//         to the first bin.
// With ClusterFeatureInput::height_features (beyond the paper; 15 features,
// kClusterFeatureCountWithHeights), over the heights above the floor of all
// points of the member patches (the pre-processing's per-point height, m):
//      9: mean height, m
//     10: 90th percentile height (nearest rank), m
//  11..14: share of the points in the height bands [0, 0.1) [0.1, 0.2)
//         [0.2, 0.35) [0.35, inf) m, 0..1 (a point below 0, possible on a
//         tilted floor fit, goes to the first band).
//   A body on the floor has most of its points below 0.35 m and some below
//   0.1 m (where it touches the floor); a chair seat or a table's lower
//   shelf floats at 0.4-0.5 m; stairs stack treads 0.15-0.2 m apart.
#ifndef FLOORWATCH_CORE_FEATURES_CLUSTER_FEATURES_H_
#define FLOORWATCH_CORE_FEATURES_CLUSTER_FEATURES_H_

#include <vector>

#include <Eigen/Core>

#include "core/detect/detection.h"
#include "core/features/feature_defs.h"
#include "core/segmentation/supervoxels.h"

namespace floorwatch {

// Names of the features, in order: the paper's 9 and then the height ones.
extern const char* const kClusterFeatureNames[kClusterFeatureCountWithHeights];

// Histogram bin (0..3) of a decision value.
int DecisionBin(double decision);

struct ClusterFeatureInput {
  const std::vector<Eigen::Vector3f>* points = nullptr;  // work frame
  const std::vector<Patch>* patches = nullptr;
  const std::vector<float>* decisions = nullptr;         // per patch
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  // Per point (as `points`), m above the floor; needed only with
  // height_features.
  const std::vector<float>* heights = nullptr;
  bool height_features = false;  // 15 features instead of 9
  // Feature 4 as a share of points, not of patches (ClassifierOptions::
  // cluster_share_by_points): the members' points over the points of all
  // patches in the box.
  bool share_by_points = false;
};

struct ClusterDescription {
  std::vector<float> features;      // kClusterFeatureCount (or ...WithHeights) values
  OrientedBox obb;                  // work frame
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // mean of the members' points
  int num_positive = 0;
  int num_patches = 0;              // patches with their centroid in the OBB
};

ClusterDescription DescribeCluster(const ClusterFeatureInput& in, const std::vector<int>& members);

// The spread features (beyond the paper, ClassifierOptions::
// cluster_spread_features): for each Table I feature in
// kClusterSpreadSources, in that order, the standard deviation (over n, not
// n - 1) of its values over the member patches; kClusterSpreadFeatureCount
// values, 0 for a single member. `patch_features` holds each patch's
// features with Table I's 16 first (the patch SVM's input).
//
//   std::vector<float> s = ClusterSpread(features, members);  // s.size() == 7
std::vector<float> ClusterSpread(const std::vector<std::vector<float>>& patch_features,
                                 const std::vector<int>& members);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_FEATURES_CLUSTER_FEATURES_H_
