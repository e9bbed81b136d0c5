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

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_CLASSIFY_SPATIAL_H_
