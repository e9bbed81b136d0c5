// The spatial reasoning between the two SVMs (§III-A): the neighbour filter
// of positive patches and Euclidean clustering, plus a Euclidean clustering
// of arbitrary points the baseline uses.
//
//   std::vector<bool> kept = NeighbourFilter(centroids, positive, 0.5, 5);
//   std::vector<std::vector<int>> clusters = EuclideanClusters(centroids, kept, 1.0);
//
// Distances are 3-D, metres, in whatever frame the points are given.
#ifndef FLOORWATCH_CORE_CLASSIFY_SPATIAL_H_
#define FLOORWATCH_CORE_CLASSIFY_SPATIAL_H_

#include <vector>

#include <Eigen/Core>

namespace floorwatch {

// kept[i] = positive[i] and at least `min_neighbours` other positive points
// lie within `radius` (inclusive) of point i. The count uses all positive
// points (not only the kept ones): one pass, as the paper describes.
std::vector<bool> NeighbourFilter(const std::vector<Eigen::Vector3f>& points,
                                  const std::vector<bool>& positive, double radius,
                                  int min_neighbours);

// Connected components of the points with use[i] (all when `use` is empty)
// under "distance <= tolerance" (single linkage, PCL's EuclideanClusterExtraction
// semantics). Each cluster lists point indices in increasing order; clusters
// are ordered by their smallest index. Uses a hash grid of cell = tolerance,
// so it is fast for many points.
std::vector<std::vector<int>> EuclideanClusters(const std::vector<Eigen::Vector3f>& points,
                                                const std::vector<bool>& use, double tolerance);

// The largest distance between two of the cluster's points, metres.
double ClusterLength(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& cluster);

// Splits clusters longer than any one person (ClusterLength > max_length):
// such a cluster is clustered again with half the tolerance, and so on
// while a part is still too long and the tolerance stays >= min_tolerance.
// At 1.0 m, positive patches on a bag or a cushion between two people link
// them into one 4 m cluster whose centroid is near neither; at 0.5 m or
// 0.25 m the bodies come apart (their own patches are 0.12 m apart).
// Parts still too long at min_tolerance (at least 0.05 m) are kept whole.
// max_length <= 0
// returns the clusters unchanged (the paper). Output order: by each
// cluster's smallest index, as EuclideanClusters.
std::vector<std::vector<int>> SplitLongClusters(const std::vector<Eigen::Vector3f>& points,
                                                std::vector<std::vector<int>> clusters,
                                                double tolerance, double max_length,
                                                double min_tolerance);

// Greedy non-maximum suppression of detections on the floor: visits them by
// decreasing score (ties: lower index first) and keeps one unless its xy
// lies within `radius` (inclusive) of one already kept. Returns the kept
// indices in increasing order; radius <= 0 keeps all. Beyond the paper
// (ClassifierOptions::detection_merge_radius_m).
std::vector<int> SuppressNearDetections(const std::vector<Eigen::Vector2d>& xy,
                                        const std::vector<double>& scores, double radius);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_CLASSIFY_SPATIAL_H_
