// §III-A VCCS over-segmentation of the region of interest into patches
// (PCL's pcl::SupervoxelClustering: voxel 0.06 m, seed 0.12 m, importances
// colour 0 / spatial 1 / normal 4).
//
//   FW_ASSIGN_OR_RETURN(std::vector<Patch> patches, Supervoxelize(roi.points, opts));
//   for (const Patch& p : patches) { p.points; p.voxel_normals; }
//
// Input and output are in the work frame (see core/preprocess/preprocess.h),
// metres. A fresh pcl::SupervoxelClustering object is made per call (the
// class keeps state between extract() calls), and an empty input returns no
// patches without calling PCL (PCL misbehaves on empty clouds). PCL
// exceptions become INTERNAL. Patches with fewer than min_voxels voxels are
// dropped; the points of the input that fall in no kept patch belong to no
// patch.
#ifndef FLOORWATCH_CORE_SEGMENTATION_SUPERVOXELS_H_
#define FLOORWATCH_CORE_SEGMENTATION_SUPERVOXELS_H_

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "floorwatch/v1/options.pb.h"

namespace floorwatch {

struct Patch {
  uint32_t id = 0;                             // PCL's supervoxel label
  std::vector<int> points;                     // indices into the input points
  std::vector<Eigen::Vector3f> voxel_centroids;
  std::vector<Eigen::Vector3f> voxel_normals;  // unit, per voxel (VCCS's), may be fewer if NaN
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  // mean of the patch's points
};

absl::StatusOr<std::vector<Patch>> Supervoxelize(const std::vector<Eigen::Vector3f>& points,
                                                 const v1::SupervoxelOptions& options);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_SEGMENTATION_SUPERVOXELS_H_
