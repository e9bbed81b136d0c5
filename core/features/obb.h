// Gravity-aligned oriented bounding boxes and scatter-matrix eigenvalues,
// the geometric primitives of the patch (Table I) and cluster (Table II)
// features.
//
//   OrientedBox box = GravityAlignedObb(points, Eigen::Vector3d::UnitZ());
//   box.extents.x()  // "width": the longer horizontal side, m
//   box.extents.y()  // "depth": the shorter horizontal side, m
//   box.extents.z()  // "height": the side along `up`, m
//
// The paper does not say how its OBB is oriented. Here one axis is the floor
// normal (`up`) and the other two are the principal axes of the points
// projected on the floor, so "height" always means vertical extent — the
// property that separates a lying body (low, long) from furniture and
// standing legs (tall, narrow) — and the box does not flip its meaning with
// a patch's shape, as a full 3-D PCA box would. Axes columns: width axis,
// depth axis, up; a right-handed frame. Empty input gives a zero box.
#ifndef FLOORWATCH_CORE_FEATURES_OBB_H_
#define FLOORWATCH_CORE_FEATURES_OBB_H_

#include <vector>

#include <Eigen/Core>

#include "core/detect/detection.h"

namespace floorwatch {

OrientedBox GravityAlignedObb(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& up);
// The same over a subset (indices into `points`).
OrientedBox GravityAlignedObb(const std::vector<Eigen::Vector3f>& points,
                              const std::vector<int>& indices, const Eigen::Vector3d& up);

// Whether `p` lies inside the box grown by `margin` metres on every side.
bool ObbContains(const OrientedBox& box, const Eigen::Vector3d& p, double margin = 0.0);

// Eigenvalues l0 <= l1 <= l2 of the covariance (scatter matrix / N) of the
// indexed points, m^2, and the eigenvector of l0 (the surface normal of a
// planar patch). Fewer than 3 points give zeros and normal = up.
struct Eigenvalues {
  double l0 = 0, l1 = 0, l2 = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};
Eigenvalues ScatterEigenvalues(const std::vector<Eigen::Vector3f>& points,
                               const std::vector<int>& indices);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_FEATURES_OBB_H_
