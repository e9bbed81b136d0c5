// The 16 patch features of Table I (§III-A), computed per supervoxel patch.
//
//   std::vector<float> f = PatchFeatures(roi.points, roi.height, patch, up);
//   // f.size() == kPatchFeatureCount
//
// Inputs: points in the work frame (metres), each point's height above its
// floor plane (metres, from the pre-processing), the patch (point indices
// and VCCS voxel normals) and the floor normal `up` in the work frame.
//
// The features, in order (index: name = formula, unit). l0 <= l1 <= l2 are
// the eigenvalues of the covariance of the patch's points (scatter matrix
// divided by the number of points, m^2); W >= D are the horizontal and H the
// vertical side of the patch's gravity-aligned OBB (core/features/obb.h), m.
//    0: compactness  = l0                                     m^2
//    1: planarity    = l1 - l0                                m^2
//    2: linearity    = l2 - l1                                m^2
//    3: angle mean   = mean over voxel normals n of acos(|n . up|)   degrees, 0..90
//    4: angle std    = standard deviation of the same angles  degrees
//       (the angle between the patch's surface and the floor plane; the
//        sign of a normal is arbitrary, hence |n . up|; without voxel
//        normals the l0 eigenvector is the single normal, std 0)
//    5: top height   = max point height above the floor       m
//    6: bottom height = min point height above the floor      m
//       (Table I lists top, centroid and bottom but counts 2. Top and bottom
//        are kept: the centroid height lies between them and adds little,
//        while top (how high the patch reaches) and bottom (whether it rests
//        on the floor or floats, e.g. a table top) carry independent
//        information. H, feature 8, is then top - bottom up to the OBB.)
//    7: OBB width  W                                          m
//    8: OBB height H                                          m
//    9: OBB depth  D                                          m
//   10: frontal area = W * H                                  m^2
//   11: lateral area = D * H                                  m^2
//   12: upper area   = W * D                                  m^2
//   13: elongation H / W                                      1
//   14: elongation D / W                                      1
//   15: elongation H / D                                      1
//       (ratios use max(side, 1 mm) as the denominator so a flat or
//        single-voxel patch gives a finite value.)
// All outputs are finite for any non-empty patch.
#ifndef FLOORWATCH_CORE_FEATURES_PATCH_FEATURES_H_
#define FLOORWATCH_CORE_FEATURES_PATCH_FEATURES_H_

#include <vector>

#include <Eigen/Core>

#include "core/detect/detection.h"
#include "core/features/feature_defs.h"
#include "core/segmentation/supervoxels.h"

namespace floorwatch {

// Names of the patch features, in order (for reports and tests).
extern const char* const kPatchFeatureNames[kPatchFeatureCount];

// shape_from_voxels: features 0-2 from the covariance of the patch's voxel
// centroids (ClassifierOptions::patch_shape_from_voxels), when it has 3 or
// more; otherwise from its points (Table I).
std::vector<float> PatchFeatures(const std::vector<Eigen::Vector3f>& points,
                                 const std::vector<float>& heights, const Patch& patch,
                                 const Eigen::Vector3d& up, bool shape_from_voxels = false);

// Beyond the paper (ClassifierOptions::patch_context_features): appends to
// each patch's Table I features 5 of the patches around it, those whose
// centroids lie within `radius` metres of its own along the floor (the work
// frame's x-y plane; the patch itself included), from their Table I
// features (`features[j]`, at least 16 each). Each neighbour j weighs its
// number of points n_j:
//   16: context count     = (sum n_j)^2 / sum n_j^2, how many patches of
//                           equal size they are worth              1
//   17: context top max   = the highest top height (feature 5)  m
//   18: context top mean  = the n-weighted mean top height      m
//   19: context top std   = the n-weighted standard deviation of the tops  m
//   20: context angle     = the n-weighted mean of their angle means (3)   degrees
// A patch of a body lying in the open has body around it, low and level; a
// cushion has a backrest or an armrest beside it, a bag little around it.
// The weights keep the sparse fragments of floor a noisy sensor leaves
// around a body (a few points each, 2.7 times the patches with the
// held-out noise model) from swamping the plain counts and means.
void AppendPatchContextFeatures(const std::vector<Patch>& patches, double radius,
                                std::vector<std::vector<float>>* features);

// The patch's gravity-aligned OBB (the one features 7..15 use).
OrientedBox PatchObb(const std::vector<Eigen::Vector3f>& points, const Patch& patch,
                     const Eigen::Vector3d& up);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_FEATURES_PATCH_FEATURES_H_
