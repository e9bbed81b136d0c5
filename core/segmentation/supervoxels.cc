// PCL_NO_PRECOMPILE: this file compiles PCL's SupervoxelClustering, its
// k-d tree and FLANN's search from their headers instead of calling the
// instances in libpcl_segmentation. The code and its results are the same
// (every patch of a whole test patrol compared, docs/performance.md); the
// difference is that this build has no OpenMP, so FLANN's per-query
// `omp parallel num_threads(1)` regions are plain code here. In the library
// each of them is a libgomp team start and barrier with a futex wake, 1.2 us,
// and seed selection makes two per seed, ~1,300 a frame: supervoxels took
// 9.1 ms a frame, now 6.9.
//
// The executable's instances are the ones every caller in the process gets:
// FLANN's index templates depend on the distance only, not the point type,
// so libpcl's own k-d trees (the stock outlier removal of the reference
// path, PreprocessReference) now run this build's FLANN search as well, the
// same source without OpenMP. This relies on the PCL and FLANN headers
// being those of the installed libraries (the same Debian packages; rebuild
// after upgrading either) and on this project's compiler flags being
// Debian PCL's (no -march: Eigen's alignment must agree, now across all of
// libpcl's k-d trees, not only here). Must come before any PCL header.
#define PCL_NO_PRECOMPILE
#include "core/segmentation/supervoxels.h"

#include <map>
#include <unordered_map>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include "absl/strings/str_cat.h"

namespace floorwatch {

absl::StatusOr<std::vector<Patch>> Supervoxelize(const std::vector<Eigen::Vector3f>& points,
                                                 const v1::SupervoxelOptions& o) {
  std::vector<Patch> patches;
  if (points.empty()) return patches;
  if (!(o.voxel_resolution_m() > 0) || !(o.seed_resolution_m() > 0)) {
    return absl::InvalidArgumentError("supervoxels: voxel_resolution_m and seed_resolution_m must be > 0");
  }
  try {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    cloud->resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) (*cloud)[i].getVector3fMap() = points[i];
    cloud->width = static_cast<uint32_t>(points.size());
    cloud->height = 1;
    cloud->is_dense = true;

    pcl::SupervoxelClustering<pcl::PointXYZ> svc(static_cast<float>(o.voxel_resolution_m()),
                                                 static_cast<float>(o.seed_resolution_m()));
    svc.setUseSingleCameraTransform(o.use_single_camera_transform());
    svc.setInputCloud(cloud);
    svc.setColorImportance(static_cast<float>(o.color_importance()));
    svc.setSpatialImportance(static_cast<float>(o.spatial_importance()));
    svc.setNormalImportance(static_cast<float>(o.normal_importance()));
    std::map<std::uint32_t, pcl::Supervoxel<pcl::PointXYZ>::Ptr> clusters;
    svc.extract(clusters);
    if (clusters.empty()) return patches;
    const auto labeled = svc.getLabeledCloud();

    std::unordered_map<uint32_t, int> slot;
    patches.reserve(clusters.size());
    for (const auto& [label, sv] : clusters) {
      if (!sv || static_cast<int>(sv->voxels_->size()) < o.min_voxels()) continue;
      Patch p;
      p.id = label;
      p.voxel_centroids.reserve(sv->voxels_->size());
      for (const auto& v : *sv->voxels_) p.voxel_centroids.push_back(v.getVector3fMap());
      for (const auto& n : *sv->normals_) {
        const Eigen::Vector3f nv(n.normal_x, n.normal_y, n.normal_z);
        if (nv.allFinite() && nv.norm() > 0.5f) p.voxel_normals.push_back(nv.normalized());
      }
      slot[label] = static_cast<int>(patches.size());
      patches.push_back(std::move(p));
    }
    if (labeled && labeled->size() == points.size()) {
      for (size_t i = 0; i < labeled->size(); ++i) {
        const auto it = slot.find((*labeled)[i].label);
        if (it != slot.end()) patches[it->second].points.push_back(static_cast<int>(i));
      }
    }
    std::vector<Patch> kept;
    kept.reserve(patches.size());
    for (auto& p : patches) {
      if (p.points.empty()) continue;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (int i : p.points) c += points[i].cast<double>();
      p.centroid = (c / static_cast<double>(p.points.size())).cast<float>();
      kept.push_back(std::move(p));
    }
    return kept;
  } catch (const std::exception& e) {
    return absl::InternalError(absl::StrCat("supervoxels: PCL threw: ", e.what()));
  }
}

}  // namespace floorwatch
