#include "core/preprocess/preprocess.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <unordered_map>

#include <Eigen/Eigenvalues>
#include <pcl/ModelCoefficients.h>
#include <pcl/console/print.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/passthrough.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/preprocess/k_smallest.h"

namespace floorwatch {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// Plane through three points, normal towards `up`; false when degenerate.
bool PlaneFrom3(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                const Eigen::Vector3d& up, Plane* plane) {
  Eigen::Vector3d n = (b - a).cast<double>().cross((c - a).cast<double>());
  const double norm = n.norm();
  if (norm < 1e-9) return false;
  n /= norm;
  if (n.dot(up) < 0) n = -n;
  plane->normal = n;
  plane->d = -n.dot(a.cast<double>());
  return true;
}

// Least-squares plane through the points (normal towards up).
bool FitLeastSquares(const std::vector<Eigen::Vector3f>& pts, const Eigen::Vector3d& up,
                     Plane* plane) {
  if (pts.size() < 3) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p.cast<double>();
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) {
    const Eigen::Vector3d q = p.cast<double>() - mean;
    cov += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(cov);
  Eigen::Vector3d n = es.eigenvectors().col(0);
  if (!n.allFinite() || n.norm() < 0.5) return false;
  n.normalize();
  if (n.dot(up) < 0) n = -n;
  plane->normal = n;
  plane->d = -n.dot(mean);
  return true;
}

template <typename Accept>
FloorFit Ransac(const std::vector<Eigen::Vector3f>& pts, const Eigen::Vector3d& up,
                double threshold, int iterations, uint32_t seed, Accept accept) {
  FloorFit best;
  if (pts.size() < 3) return best;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, pts.size() - 1);
  for (int it = 0; it < iterations; ++it) {
    Plane plane;
    if (!PlaneFrom3(pts[pick(rng)], pts[pick(rng)], pts[pick(rng)], up, &plane)) continue;
    if (!accept(plane)) continue;
    const Eigen::Vector3f n = plane.normal.cast<float>();
    const float d = static_cast<float>(plane.d);
    const float th = static_cast<float>(threshold);
    int inliers = 0;
    for (const auto& p : pts) inliers += std::abs(n.dot(p) + d) <= th;
    if (inliers > best.inliers) {
      best.inliers = inliers;
      best.plane = plane;
      best.fitted = true;
    }
  }
  if (best.fitted) {
    std::vector<Eigen::Vector3f> in;
    in.reserve(best.inliers);
    const Eigen::Vector3f n = best.plane.normal.cast<float>();
    const float d = static_cast<float>(best.plane.d);
    for (const auto& p : pts) {
      if (std::abs(n.dot(p) + d) <= threshold) in.push_back(p);
    }
    Plane refined;
    if (FitLeastSquares(in, up, &refined) && accept(refined)) best.plane = refined;
  }
  return best;
}

// Up to `max_n` points of `pts`, evenly strided (deterministic).
std::vector<Eigen::Vector3f> Subsample(const std::vector<Eigen::Vector3f>& pts, size_t max_n) {
  if (pts.size() <= max_n || max_n == 0) return pts;
  std::vector<Eigen::Vector3f> out;
  out.reserve(max_n);
  const double step = static_cast<double>(pts.size()) / static_cast<double>(max_n);
  for (size_t i = 0; i < max_n; ++i) out.push_back(pts[static_cast<size_t>(i * step)]);
  return out;
}

double TiltDeg(const Plane& p, const Eigen::Vector3d& up) {
  return std::acos(std::clamp(std::abs(p.normal.dot(up)), 0.0, 1.0)) / kDegToRad;
}

absl::Status ValidateInput(const PointCloud& cloud, const std::optional<Pose>& pose) {
  if (cloud.has_labels() && cloud.labels.size() != cloud.points.size()) {
    return absl::InvalidArgumentError(absl::StrCat("preprocess: cloud has ", cloud.points.size(),
                                                   " points but ", cloud.labels.size(), " labels"));
  }
  if (cloud.organised() &&
      static_cast<size_t>(cloud.width) * static_cast<size_t>(cloud.height) != cloud.points.size()) {
    return absl::InvalidArgumentError(absl::StrCat("preprocess: organised cloud ", cloud.width, "x",
                                                   cloud.height, " has ", cloud.points.size(),
                                                   " points"));
  }
  if (pose && !pose->matrix().allFinite()) {
    return absl::InvalidArgumentError("preprocess: the pose T_map_camera is not finite");
  }
  // The work frame is single precision: a translation beyond float's range
  // would turn every point into inf / NaN.
  if (pose && pose->translation().cwiseAbs().maxCoeff() > kMaxPoseTranslationM) {
    return absl::InvalidArgumentError(absl::StrCat(
        "preprocess: the pose T_map_camera's translation is beyond ", kMaxPoseTranslationM, " m"));
  }
  return absl::OkStatus();
}

// The crop candidates of a frame, before floor removal.
struct Candidates {
  std::vector<Eigen::Vector3f> points;  // work frame
  std::vector<float> range_h;           // horizontal range from the camera
  std::vector<int> pixel;
  std::vector<Eigen::Vector3f> near_floor, far_floor;  // floor candidates
};

// Sets the work frame (pose or prior floor). False (with a diagnostic) when
// there is none.
bool SetWorkFrame(const PointCloud& cloud, const std::optional<Pose>& pose,
                  const v1::PreprocessOptions& o, Roi* roi) {
  if (pose) {
    roi->T_work_camera = *pose;
    roi->T_out_work = Eigen::Isometry3d::Identity();
    roi->has_pose = true;
    return true;
  }
  auto prior = FindFloorFromPrior(cloud, o);
  if (!prior.ok()) {
    roi->diagnostics.push_back(
        "no floor in view: no pose given and no floor plane found with the level-sensor prior");
    return false;
  }
  roi->T_work_camera = *prior;
  roi->T_out_work = prior->inverse();
  roi->diagnostics.push_back("no pose: floor found with the level-sensor prior; output in the camera frame");
  return true;
}

Candidates Crop(const PointCloud& cloud, const v1::PreprocessOptions& o, Roi* roi) {
  Candidates c;
  const Eigen::Matrix3f R = roi->T_work_camera.linear().cast<float>();
  const Eigen::Vector3f t = roi->T_work_camera.translation().cast<float>();
  const float tol = static_cast<float>(std::tan(o.pose_tilt_tolerance_deg() * kDegToRad));
  const float base = static_cast<float>(o.floor_ransac_threshold_m());
  const float min_r2 = static_cast<float>(o.min_range_m() * o.min_range_m());
  const float max_r2 = static_cast<float>(o.max_range_m() * o.max_range_m());
  const float min_h = static_cast<float>(o.min_height_m());
  const float max_h = static_cast<float>(o.max_height_m());
  const float split = static_cast<float>(o.floor_split_m());
  c.points.reserve(cloud.size() / 2);
  c.range_h.reserve(cloud.size() / 2);
  c.pixel.reserve(cloud.size() / 2);
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3f& q = cloud.points[i];
    if (!IsFinite(q)) continue;
    ++roi->input_points;
    const float r2 = q.squaredNorm();
    if (r2 < min_r2 || r2 > max_r2) continue;
    const Eigen::Vector3f p = R * q + t;
    // sqrt, not std::hypot: no overflow to guard against at these ranges,
    // and hypot's care cost ~1 ms a frame (perf).
    const float dx = p.x() - t.x(), dy = p.y() - t.y();
    const float rh = std::sqrt(dx * dx + dy * dy);
    const float band = base + tol * rh;
    if (p.z() < min_h - band || p.z() > max_h + band) continue;
    c.points.push_back(p);
    c.range_h.push_back(rh);
    c.pixel.push_back(static_cast<int>(i));
    if (std::abs(p.z()) <= band + base) (rh < split ? c.near_floor : c.far_floor).push_back(p);
  }
  roi->cropped_points = c.points.size();
  return c;
}

// Fits the near and far floors (falls back to the near plane, then to the
// work frame's z = 0).
void FitFloors(const Candidates& c, const v1::PreprocessOptions& o, Roi* roi) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  // The floor under the camera, from the pose (or the prior): a refitted
  // plane must pass within floor_max_offset_m of it, so low furniture or a
  // ramp of clutter at long range is never taken for the floor.
  const Eigen::Vector3d t = roi->T_work_camera.translation();
  const Eigen::Vector3d foot(t.x(), t.y(), 0.0);
  auto fit = [&](const std::vector<Eigen::Vector3f>& pts, uint32_t seed) {
    auto f = FitFloorPlane(Subsample(pts, o.floor_ransac_max_samples()), up,
                           o.floor_ransac_threshold_m(), o.floor_ransac_iterations(),
                           o.floor_max_tilt_deg(), o.floor_min_inliers(), seed, &foot,
                           o.floor_max_offset_m());
    return f.ok() ? *f : FloorFit{};
  };
  roi->near_floor = fit(c.near_floor, o.random_seed());
  roi->far_floor = fit(c.far_floor, o.random_seed() + 1);
  if (!roi->near_floor.fitted && !roi->far_floor.fitted) {
    roi->diagnostics.push_back(roi->has_pose ? "floor not fitted (not in view?): using the pose's floor z = 0"
                                             : "floor not refitted: using the prior floor");
  } else if (!roi->far_floor.fitted) {
    roi->far_floor.plane = roi->near_floor.plane;
  } else if (!roi->near_floor.fitted) {
    roi->near_floor.plane = roi->far_floor.plane;
  }
  roi->floor_found = true;
}

// Keeps the candidates above the floor (removal distance) and below the
// maximum height, with their heights.
void RemoveFloor(const Candidates& c, const PointCloud& cloud, const v1::PreprocessOptions& o,
                 Roi* roi) {
  const float split = static_cast<float>(o.floor_split_m());
  const float remove = static_cast<float>(o.floor_removal_distance_m());
  const float max_h = static_cast<float>(o.max_height_m());
  const Eigen::Vector3f nn = roi->near_floor.plane.normal.cast<float>();
  const Eigen::Vector3f nf = roi->far_floor.plane.normal.cast<float>();
  const float dn = static_cast<float>(roi->near_floor.plane.d);
  const float df = static_cast<float>(roi->far_floor.plane.d);
  roi->points.reserve(c.points.size());
  for (size_t i = 0; i < c.points.size(); ++i) {
    const Eigen::Vector3f& p = c.points[i];
    const float h = c.range_h[i] < split ? nn.dot(p) + dn : nf.dot(p) + df;
    if (h <= remove) {
      if (h >= -remove) ++roi->floor_points;
      continue;
    }
    if (h > max_h) continue;
    roi->points.push_back(p);
    roi->height.push_back(h);
    roi->pixel.push_back(c.pixel[i]);
    if (cloud.has_labels()) roi->labels.push_back(cloud.labels[c.pixel[i]]);
  }
}

pcl::PointCloud<pcl::PointXYZ>::Ptr ToPcl(const std::vector<Eigen::Vector3f>& pts) {
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  out->resize(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) (*out)[i].getVector3fMap() = pts[i];
  out->width = static_cast<uint32_t>(pts.size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

void KeepOnly(const std::vector<bool>& keep, Roi* roi) {
  size_t w = 0;
  for (size_t i = 0; i < roi->points.size(); ++i) {
    if (!keep[i]) continue;
    roi->points[w] = roi->points[i];
    roi->height[w] = roi->height[i];
    roi->pixel[w] = roi->pixel[i];
    if (roi->has_labels()) roi->labels[w] = roi->labels[i];
    ++w;
  }
  roi->outlier_points += roi->points.size() - w;
  roi->points.resize(w);
  roi->height.resize(w);
  roi->pixel.resize(w);
  if (roi->has_labels()) roi->labels.resize(w);
}

// Each point's depth along the camera's optical axis, metres (the pixel
// pitch there is this / the focal length): the divisor of the range-
// normalised outlier test (PreprocessOptions::outlier_range_normalised).
std::vector<float> OpticalDepths(const std::vector<Eigen::Vector3f>& pts,
                                 const Eigen::Isometry3d& T_work_camera) {
  const Eigen::Isometry3f T_camera_work = T_work_camera.inverse().cast<float>();
  std::vector<float> depth(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) depth[i] = std::max(1e-3f, (T_camera_work * pts[i]).z());
  return depth;
}

// The statistical outlier test. Without `scale`, pcl::StatisticalOutlierRemoval
// itself. With it (one divisor per point), the same test on each point's
// mean k-NN distance divided by its scale: the k nearest from
// pcl::KdTreeFLANN, the mean and the (n - 1) standard deviation as
// StatisticalOutlierRemoval computes them.
std::vector<bool> StockOutlierFilter(const std::vector<Eigen::Vector3f>& pts, int k,
                                     double stddev_mul,
                                     const std::vector<float>* scale = nullptr) {
  std::vector<bool> keep(pts.size(), false);
  if (pts.size() <= static_cast<size_t>(k)) {
    std::fill(keep.begin(), keep.end(), true);
    return keep;
  }
  if (scale == nullptr) {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setInputCloud(ToPcl(pts));
    sor.setMeanK(k);
    sor.setStddevMulThresh(stddev_mul);
    pcl::Indices kept;
    sor.filter(kept);
    for (auto i : kept) keep[i] = true;
    return keep;
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(ToPcl(pts));
  std::vector<double> mean(pts.size(), 0.0);
  pcl::Indices nn(k + 1);
  std::vector<float> d2(k + 1);
  double sum = 0, sum2 = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    pcl::PointXYZ q;
    q.getVector3fMap() = pts[i];
    const int found = tree.nearestKSearch(q, k + 1, nn, d2);
    double s = 0;
    for (int j = 1; j < found; ++j) s += std::sqrt(d2[j]);  // [0] is the point itself
    mean[i] = found > 1 ? s / (found - 1) / std::max(1e-3f, (*scale)[i]) : 0.0;
    sum += mean[i];
    sum2 += mean[i] * mean[i];
  }
  const double n = static_cast<double>(pts.size());
  const double mu = sum / n;
  const double sd = std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1)));
  const double limit = mu + stddev_mul * sd;
  for (size_t i = 0; i < pts.size(); ++i) keep[i] = mean[i] <= limit;
  return keep;
}

void RunOutlierFilter(const PointCloud& cloud, const v1::PreprocessOptions& o, OutlierFilter filter,
                      Roi* roi) {
  if (filter == OutlierFilter::kNone || roi->points.empty()) return;
  if (filter == OutlierFilter::kFast && cloud.organised()) {
    std::vector<int> index_image(static_cast<size_t>(cloud.width) * cloud.height, -1);
    for (size_t i = 0; i < roi->pixel.size(); ++i) index_image[roi->pixel[i]] = static_cast<int>(i);
    // Metres per pixel at each ROI point, for the neighbours outside the
    // window (see WindowOutlierFilter).
    std::vector<float> pitch;
    const double f = EstimateFocalLength(cloud);
    if (f > 0) {
      pitch.resize(roi->pixel.size());
      for (size_t i = 0; i < pitch.size(); ++i) {
        pitch[i] = static_cast<float>(std::abs(cloud.points[roi->pixel[i]].z()) / f);
      }
    }
    std::vector<float> depth;
    if (o.outlier_range_normalised()) depth = OpticalDepths(roi->points, roi->T_work_camera);
    KeepOnly(WindowOutlierFilter(roi->points, index_image, cloud.width, cloud.height,
                                 o.outlier_mean_k(), o.outlier_window_stddev_mul(),
                                 o.outlier_window_radius_px(), o.outlier_window_step_px(),
                                 pitch.empty() ? nullptr : &pitch,
                                 depth.empty() ? nullptr : &depth, o.outlier_window_k_slack()),
             roi);
    return;
  }
  if (filter == OutlierFilter::kStock) {
    std::vector<float> depth;
    if (o.outlier_range_normalised()) depth = OpticalDepths(roi->points, roi->T_work_camera);
    KeepOnly(StockOutlierFilter(roi->points, o.outlier_mean_k(), o.outlier_stddev_mul(),
                                depth.empty() ? nullptr : &depth),
             roi);
    return;
  }
  // Unorganised cloud, fast path: the stock test on the centroids of
  // outlier_voxel_m voxels, each voxel's verdict applied to its points.
  const double inv = 1.0 / std::max(1e-3, o.outlier_voxel_m());
  std::unordered_map<uint64_t, int> voxel_of;
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> counts, voxel(roi->points.size());
  for (size_t i = 0; i < roi->points.size(); ++i) {
    const Eigen::Vector3f& p = roi->points[i];
    const uint64_t key = PackVoxelKey(p, inv);
    auto [it, inserted] = voxel_of.emplace(key, static_cast<int>(sums.size()));
    if (inserted) {
      sums.emplace_back(Eigen::Vector3d::Zero());
      counts.push_back(0);
    }
    sums[it->second] += p.cast<double>();
    ++counts[it->second];
    voxel[i] = it->second;
  }
  std::vector<Eigen::Vector3f> centroids(sums.size());
  for (size_t v = 0; v < sums.size(); ++v) centroids[v] = (sums[v] / counts[v]).cast<float>();
  // outlier_range_normalised does not apply: the centroids are
  // outlier_voxel_m apart at every range up to where the pixel pitch
  // outgrows the voxel (7 m for a Kinect v2 and 2 cm voxels), so the test
  // does not single out far surfaces (PreprocessTest.RangeNormalised...).
  const std::vector<bool> voxel_keep =
      StockOutlierFilter(centroids, o.outlier_mean_k(), o.outlier_stddev_mul());
  std::vector<bool> keep(roi->points.size());
  for (size_t i = 0; i < keep.size(); ++i) keep[i] = voxel_keep[voxel[i]];
  KeepOnly(keep, roi);
}

// PreprocessOptions::depth_smoothing_radius_px: each ROI point moved along
// its ray to the bilateral average depth of its pixel window, its height
// taken again from the floor plane of its range band.
void SmoothAlongRays(const PointCloud& cloud, const v1::PreprocessOptions& o, Roi* roi) {
  if (o.depth_smoothing_radius_px() <= 0 || !cloud.organised() || roi->points.empty()) return;
  const std::vector<float> z = SmoothedDepths(cloud, roi->pixel, o.depth_smoothing_radius_px(),
                                              o.depth_smoothing_sigma_at_1m_m());
  const Eigen::Isometry3f T = roi->T_work_camera.cast<float>();
  const Eigen::Vector3f cam = T.translation();
  const float split = static_cast<float>(o.floor_split_m());
  for (size_t i = 0; i < roi->points.size(); ++i) {
    const Eigen::Vector3f& q = cloud.points[roi->pixel[i]];
    if (!(q.z() > 0.0f)) continue;
    const Eigen::Vector3f p = T * (q * (z[i] / q.z()));
    const float rh = std::hypot(p.x() - cam.x(), p.y() - cam.y());
    const Plane& pl = rh < split ? roi->near_floor.plane : roi->far_floor.plane;
    roi->points[i] = p;
    roi->height[i] = static_cast<float>(pl.SignedDistance(p));
  }
}

}  // namespace

double EstimateFocalLength(const PointCloud& cloud) {
  if (!cloud.organised() || cloud.width < 8) return 0.0;
  std::vector<double> f;
  const int rows = 16;
  for (int k = 1; k <= rows; ++k) {
    const int v = k * cloud.height / (rows + 1);
    const Eigen::Vector3f* row = &cloud.points[static_cast<size_t>(v) * cloud.width];
    int first = -1, last = -1;
    for (int u = 0; u < cloud.width; ++u) {
      if (IsFinite(row[u]) && row[u].z() > 0) {
        if (first < 0) first = u;
        last = u;
      }
    }
    if (first < 0 || last - first < cloud.width / 8) continue;
    const double a = row[first].x() / row[first].z(), b = row[last].x() / row[last].z();
    if (std::abs(b - a) > 1e-6) f.push_back((last - first) / (b - a));
  }
  if (f.empty()) return 0.0;
  std::nth_element(f.begin(), f.begin() + f.size() / 2, f.end());
  const double med = f[f.size() / 2];
  return std::isfinite(med) && med > 0 ? med : 0.0;
}

absl::StatusOr<FloorFit> FitFloorPlane(const std::vector<Eigen::Vector3f>& points,
                                       const Eigen::Vector3d& up, double threshold,
                                       int iterations, double max_tilt_deg, int min_inliers,
                                       uint32_t seed, const Eigen::Vector3d* anchor,
                                       double max_anchor_distance) {
  const Eigen::Vector3d u = up.normalized();
  FloorFit fit = Ransac(points, u, threshold, iterations, seed, [&](const Plane& p) {
    if (TiltDeg(p, u) > max_tilt_deg) return false;
    return anchor == nullptr || std::abs(p.SignedDistance(*anchor)) <= max_anchor_distance;
  });
  if (!fit.fitted || fit.inliers < min_inliers) {
    return absl::NotFoundError(absl::StrCat("floor plane: ", fit.inliers, " inliers among ",
                                            points.size(), " candidates, need ", min_inliers));
  }
  return fit;
}

absl::StatusOr<Eigen::Isometry3d> FindFloorFromPrior(const PointCloud& cloud,
                                                     const v1::PreprocessOptions& o) {
  std::vector<Eigen::Vector3f> pts;
  pts.reserve(cloud.size());
  const double max_r = o.max_range_m();
  for (const auto& p : cloud.points) {
    if (IsFinite(p) && p.y() > 0 && p.norm() <= max_r && p.norm() >= o.min_range_m()) {
      pts.push_back(p);  // below the optical axis
    }
  }
  pts = Subsample(pts, o.floor_ransac_max_samples());
  const Eigen::Vector3d up(0, -1, 0);  // optical frame: y down
  const double max_tilt = o.prior_max_tilt_deg();
  const double hmin = o.prior_min_height_m(), hmax = o.prior_max_height_m();
  const float th = static_cast<float>(o.floor_ransac_threshold_m());
  // A floor has (almost) nothing below it: at most 3% of the samples more
  // than 0.1 m under the plane.
  auto accept = [&](const Plane& p) {
    if (TiltDeg(p, up) > max_tilt) return false;
    if (p.d < hmin || p.d > hmax) return false;  // camera height = signed distance of origin
    const Eigen::Vector3f n = p.normal.cast<float>();
    const float d = static_cast<float>(p.d);
    size_t below = 0;
    for (size_t i = 0; i < pts.size(); i += 4) below += n.dot(pts[i]) + d < -0.1f;
    return below * 4 <= pts.size() * 3 / 100 + 4;
  };
  (void)th;
  FloorFit fit = Ransac(pts, up, o.floor_ransac_threshold_m(), 2 * o.floor_ransac_iterations(),
                        o.random_seed(), accept);
  // The sampled subset may be much smaller than the cloud: scale the
  // inlier requirement to it.
  const int need = std::min<int>(o.floor_min_inliers(), static_cast<int>(pts.size() / 10) + 1);
  if (!fit.fitted || fit.inliers < need) {
    return absl::NotFoundError(absl::StrCat("no floor plane from the level-sensor prior (",
                                            fit.inliers, " inliers)"));
  }
  const Eigen::Vector3d z = fit.plane.normal;
  Eigen::Vector3d x = Eigen::Vector3d::UnitZ() - z * z.z();  // optical axis, levelled
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX() - z * z.x();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R.row(0) = x.transpose();
  R.row(1) = y.transpose();
  R.row(2) = z.transpose();
  const Eigen::Vector3d origin = -fit.plane.d * z;  // camera projected on the floor
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = -R * origin;
  return T;
}

// The band of SumOfKSmallestWithin with a slack: values within 2 % of the
// trial threshold count at it. On a surface the window's distances near the
// k-th (k = 50 of 120) lie about 1 % of it apart, so with a slack of 2 the
// band usually holds the missing ones; the error is then at most 4 % of one
// distance in a sum of 50.
constexpr float kKSlackBand = 0.02f;

std::vector<bool> WindowOutlierFilter(const std::vector<Eigen::Vector3f>& points,
                                      const std::vector<int>& index_image, int width, int height,
                                      int k, double stddev_mul, int radius_px, int step_px,
                                      const std::vector<float>* pixel_pitch,
                                      const std::vector<float>* normalise, int k_slack) {
  const size_t n = points.size();
  std::vector<bool> keep(n, true);
  if (n == 0 || k <= 0) return keep;
  const int r = std::max(1, radius_px);
  // Padded dense planar images of the points' x, y and z (NaN where there
  // is none), so the window loop reads contiguous memory without bounds
  // checks; 4 more columns on the right for whole SSE vectors per row.
  const int side = 2 * r + 1;
  const int lanes = (side + 3) / 4 * 4;
  const int pw = width + 2 * r + (lanes - side), ph = height + 2 * r;
  const size_t plane = static_cast<size_t>(pw) * ph;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  thread_local std::vector<float> img;  // reused between frames (no page faults)
  img.assign(plane * 3, nan);
  float* X = img.data();
  float* Y = X + plane;
  float* Z = Y + plane;
  std::vector<int> pixel_of(n, -1);
  for (size_t px = 0; px < index_image.size(); ++px) {
    const int i = index_image[px];
    if (i < 0) continue;
    pixel_of[i] = static_cast<int>(px);
    const int u = static_cast<int>(px % width) + r, v = static_cast<int>(px / width) + r;
    const size_t at = static_cast<size_t>(v) * pw + u;
    X[at] = points[i].x();
    Y[at] = points[i].y();
    Z[at] = points[i].z();
  }
  const int step = std::clamp(step_px, 1, r);
  // The sampled window offsets (row-major), and the share of them the k
  // nearest stand for: k of the full window's (2r+1)^2 - 1 neighbours.
  std::vector<std::ptrdiff_t> offsets;
  for (int dv = -r; dv <= r; dv += step) {
    for (int du = -r; du <= r; du += step) {
      if (du != 0 || dv != 0) offsets.push_back(static_cast<std::ptrdiff_t>(dv) * pw + du);
    }
  }
  const int full = side * side - 1;
  const int k_eff = std::max(1, static_cast<int>(std::lround(static_cast<double>(k) *
                                                              offsets.size() / full)));
  // Every pixel (step 1): whole window rows at a time (WindowDistances), the
  // columns past the window and the centre masked out. Sampled: the offsets.
  const bool rows_at_once = step == 1;
  std::vector<uint32_t> lane_ok;
  if (rows_at_once) {
    lane_ok.assign(static_cast<size_t>(side) * lanes, 0u);
    for (int j = 0; j < side; ++j) {
      for (int c = 0; c < side; ++c) {
        if (j != r || c != r) lane_ok[static_cast<size_t>(j) * lanes + c] = ~0u;
      }
    }
  }
  // Distances in a buffer padded to whole SSE vectors; the pad and missing
  // pixels read as "no value" (core/preprocess/k_smallest.h).
  const int padded = rows_at_once ? side * lanes : static_cast<int>((offsets.size() + 3) / 4 * 4);
  std::vector<float> d2(padded, nan), dist(padded);
  std::vector<float> mean_dist(n, std::numeric_limits<float>::infinity());
  double sum = 0, sum2 = 0;
  size_t valid = 0;
  float kth_guess = 0.0f;  // the previous point's k-th distance
  for (size_t i = 0; i < n; ++i) {
    const int px = pixel_of[i];
    if (px < 0) continue;
    const int u = px % width + r, v = px / width + r;
    const float x = points[i].x(), y = points[i].y(), z = points[i].z();
    // Every distance in the window ("no value" where there is no point),
    // then the sum of the k_eff smallest (SumOfKSmallest: a threshold
    // search, as std::nth_element here took most of the detector's time).
    const size_t centre = static_cast<size_t>(v) * pw + u;
    int found = 0;
    float s = 0;
    if (rows_at_once) {
      const size_t first = centre - static_cast<size_t>(r) * pw - r;
      WindowDistances(X + first, Y + first, Z + first, pw, side, lanes, lane_ok.data(), x, y, z,
                      dist.data(), &found, &s);
    } else {
      for (size_t j = 0; j < offsets.size(); ++j) {
        const size_t q = centre + offsets[j];
        const float dx = X[q] - x, dy = Y[q] - y, dz = Z[q] - z;
        d2[j] = dx * dx + dy * dy + dz * dz;
      }
      SqrtOrNoValue(d2.data(), padded, dist.data());
      CountAndSumBelow(dist.data(), padded, kNoValue, &found, &s);
    }
    size_t m = static_cast<size_t>(found);
    const size_t kk_max = static_cast<size_t>(k_eff);
    if (m > kk_max) {
      s = SumOfKSmallestWithin(dist.data(), padded, found, k_eff, k_slack, kKSlackBand, kth_guess,
                               &kth_guess);
      m = kk_max;
    }
    const bool pad = pixel_pitch != nullptr && i < pixel_pitch->size();
    if (m == 0 && !pad) continue;
    size_t kk = m;
    if (pad && m < kk_max) {
      s += static_cast<float>(kk_max - m) * static_cast<float>(r + 1) * (*pixel_pitch)[i];
      kk = kk_max;
    }
    double mean = s / static_cast<double>(kk);
    if (normalise != nullptr && i < normalise->size()) {
      mean /= std::max(1e-3f, (*normalise)[i]);
    }
    mean_dist[i] = static_cast<float>(mean);
    sum += mean;
    sum2 += mean * mean;
    ++valid;
  }
  if (valid == 0) {
    std::fill(keep.begin(), keep.end(), false);
    return keep;
  }
  const double mu = sum / valid;
  const double var = std::max(0.0, sum2 / valid - mu * mu);
  const double limit = mu + stddev_mul * std::sqrt(var);
  for (size_t i = 0; i < n; ++i) keep[i] = mean_dist[i] <= limit;
  return keep;
}

std::vector<float> SmoothedDepths(const PointCloud& cloud, const std::vector<int>& pixels,
                                  int radius_px, double sigma_at_1m_m) {
  std::vector<float> out(pixels.size(), std::numeric_limits<float>::quiet_NaN());
  if (!cloud.organised()) return out;
  const int w = static_cast<int>(cloud.width);
  const int h = static_cast<int>(cloud.height);
  const int r = std::max(0, radius_px);
  const int side = 2 * r + 1;
  // Spatial Gaussian of r/2 pixels (at least half a pixel), tabulated.
  const float ss = std::max(0.5f, 0.5f * static_cast<float>(r));
  std::vector<float> ws(static_cast<size_t>(side) * side);
  for (int dv = -r; dv <= r; ++dv) {
    for (int du = -r; du <= r; ++du) {
      ws[(dv + r) * side + du + r] = std::exp(-static_cast<float>(du * du + dv * dv) / (2.0f * ss * ss));
    }
  }
  const float s1 = static_cast<float>(sigma_at_1m_m);
  for (size_t i = 0; i < pixels.size(); ++i) {
    const int px = pixels[i];
    if (px < 0 || px >= w * h) continue;
    const float z0 = cloud.points[px].z();
    if (!IsFinite(cloud.points[px])) continue;
    const float sr = s1 * std::max(1.0f, z0 * z0);
    const float inv = 1.0f / (2.0f * sr * sr);
    const float cut = 9.0f * sr * sr;  // beyond 3 sigma: another surface
    const int u0 = px % w;
    const int v0 = px / w;
    float sum = 0.0f;
    float wsum = 0.0f;
    for (int dv = -r; dv <= r; ++dv) {
      const int v = v0 + dv;
      if (v < 0 || v >= h) continue;
      for (int du = -r; du <= r; ++du) {
        const int u = u0 + du;
        if (u < 0 || u >= w) continue;
        const Eigen::Vector3f& q = cloud.points[v * w + u];
        if (!IsFinite(q)) continue;
        const float d = q.z() - z0;
        const float d2 = d * d;
        if (d2 > cut) continue;
        const float wt = ws[(dv + r) * side + du + r] * std::exp(-d2 * inv);
        sum += wt * q.z();
        wsum += wt;
      }
    }
    out[i] = sum / wsum;  // wsum >= 1: the point itself
  }
  return out;
}

absl::StatusOr<Roi> Preprocess(const PointCloud& cloud, const std::optional<Pose>& T_map_camera,
                               const v1::PreprocessOptions& options, OutlierFilter filter) {
  if (absl::Status s = ValidateInput(cloud, T_map_camera); !s.ok()) return s;
  Roi roi;
  if (cloud.empty()) {
    roi.diagnostics.push_back("empty frame: no points");
    return roi;
  }
  if (!SetWorkFrame(cloud, T_map_camera, options, &roi)) {
    for (const auto& p : cloud.points) roi.input_points += IsFinite(p);
    if (roi.input_points == 0) roi.diagnostics.push_back("no valid points (all NaN or no return)");
    return roi;
  }
  const Candidates c = Crop(cloud, options, &roi);
  if (roi.input_points == 0) {
    roi.diagnostics.push_back("no valid points (all NaN or no return)");
    return roi;
  }
  if (c.points.empty()) {
    roi.diagnostics.push_back("no points in the region of interest (floor out of view?)");
    return roi;
  }
  FitFloors(c, options, &roi);
  RemoveFloor(c, cloud, options, &roi);
  RunOutlierFilter(cloud, options, filter, &roi);
  SmoothAlongRays(cloud, options, &roi);
  if (roi.points.empty()) roi.diagnostics.push_back("nothing above the floor in the region of interest");
  return roi;
}

absl::StatusOr<Roi> PreprocessReference(const PointCloud& cloud,
                                        const std::optional<Pose>& T_map_camera,
                                        const v1::PreprocessOptions& o) {
  if (absl::Status s = ValidateInput(cloud, T_map_camera); !s.ok()) return s;
  Roi roi;
  if (cloud.empty()) {
    roi.diagnostics.push_back("empty frame: no points");
    return roi;
  }
  if (!SetWorkFrame(cloud, T_map_camera, o, &roi)) return roi;
  try {
    // Whole cloud into the work frame, then pcl::PassThrough on z with the
    // widest band of the crop.
    const Eigen::Isometry3f T = roi.T_work_camera.cast<float>();
    const Eigen::Vector3f cam = T.translation();
    auto full = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    std::vector<int> pixel_of;
    full->reserve(cloud.size());
    for (size_t i = 0; i < cloud.points.size(); ++i) {
      const Eigen::Vector3f& q = cloud.points[i];
      if (!IsFinite(q)) continue;
      ++roi.input_points;
      const float r = q.norm();
      if (r < o.min_range_m() || r > o.max_range_m()) continue;
      pcl::PointXYZ p;
      p.getVector3fMap() = T * q;
      full->push_back(p);
      pixel_of.push_back(static_cast<int>(i));
    }
    if (full->empty()) {
      roi.diagnostics.push_back("no valid points (all NaN or no return)");
      return roi;
    }
    const double band = o.floor_ransac_threshold_m() +
                        std::tan(o.pose_tilt_tolerance_deg() * kDegToRad) * o.max_range_m();
    pcl::PassThrough<pcl::PointXYZ> pass;
    pass.setInputCloud(full);
    pass.setFilterFieldName("z");
    pass.setFilterLimits(static_cast<float>(o.min_height_m() - band),
                         static_cast<float>(o.max_height_m() + band));
    pcl::Indices cropped;
    pass.filter(cropped);
    roi.cropped_points = cropped.size();
    if (cropped.empty()) {
      roi.diagnostics.push_back("no points in the region of interest (floor out of view?)");
      return roi;
    }
    // Near / far split and pcl::SACSegmentation on each half.
    auto near_idx = std::make_shared<pcl::Indices>();
    auto far_idx = std::make_shared<pcl::Indices>();
    for (auto i : cropped) {
      const auto& p = (*full)[i];
      const float rh = std::hypot(p.x - cam.x(), p.y - cam.y());
      (rh < o.floor_split_m() ? near_idx : far_idx)->push_back(i);
    }
    // A half without a plane is reported in the diagnostics; PCL's own
    // "RANSAC found no model" lines on stderr would only be noise (a
    // process-wide setting, as in core/io/pcd_io.cc).
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setAxis(Eigen::Vector3f::UnitZ());
    seg.setEpsAngle(o.floor_max_tilt_deg() * kDegToRad);
    seg.setDistanceThreshold(o.floor_ransac_threshold_m());
    seg.setMaxIterations(o.floor_ransac_iterations());
    seg.setInputCloud(full);
    auto fit = [&](const std::shared_ptr<pcl::Indices>& idx, FloorFit* out, pcl::Indices* inliers) {
      if (idx->size() < 3) return;
      seg.setIndices(idx);
      pcl::PointIndices in;
      pcl::ModelCoefficients coeff;
      seg.segment(in, coeff);
      if (static_cast<int>(in.indices.size()) < o.floor_min_inliers() || coeff.values.size() != 4) return;
      Plane p{Eigen::Vector3d(coeff.values[0], coeff.values[1], coeff.values[2]), coeff.values[3]};
      const double nrm = p.normal.norm();
      p.normal /= nrm;
      p.d /= nrm;
      const Eigen::Vector3d foot(cam.x(), cam.y(), 0.0);
      if (std::abs(p.SignedDistance(foot)) > o.floor_max_offset_m()) return;
      out->plane = p.OrientedTowards(Eigen::Vector3d::UnitZ());
      out->fitted = true;
      out->inliers = static_cast<int>(in.indices.size());
      *inliers = in.indices;
    };
    pcl::Indices near_in, far_in;
    fit(near_idx, &roi.near_floor, &near_in);
    fit(far_idx, &roi.far_floor, &far_in);
    if (!roi.near_floor.fitted && !roi.far_floor.fitted) {
      roi.diagnostics.push_back("floor not fitted (not in view?): using the pose's floor z = 0");
    } else if (!roi.far_floor.fitted) {
      roi.far_floor.plane = roi.near_floor.plane;
    } else if (!roi.near_floor.fitted) {
      roi.near_floor.plane = roi.far_floor.plane;
    }
    roi.floor_found = true;
    // pcl::ExtractIndices (negative) removes the floor inliers.
    auto floor = std::make_shared<pcl::PointIndices>();
    floor->indices = near_in;
    floor->indices.insert(floor->indices.end(), far_in.begin(), far_in.end());
    pcl::ExtractIndices<pcl::PointXYZ> extract;
    extract.setInputCloud(full);
    extract.setIndices(floor);
    extract.setNegative(true);
    pcl::Indices not_floor;
    extract.filter(not_floor);
    roi.floor_points = floor->indices.size();
    // Height limits with the fitted planes, as the fast path.
    std::vector<Eigen::Vector3f> pts;
    std::vector<float> hts;
    std::vector<int> pix;
    std::vector<char> in_crop(full->size(), 0);
    for (auto i : cropped) in_crop[i] = 1;
    for (auto i : not_floor) {
      if (!in_crop[i]) continue;
      const Eigen::Vector3f p = (*full)[i].getVector3fMap();
      const float rh = std::hypot(p.x() - cam.x(), p.y() - cam.y());
      const Plane& pl = rh < o.floor_split_m() ? roi.near_floor.plane : roi.far_floor.plane;
      const float h = static_cast<float>(pl.SignedDistance(p));
      if (h <= o.floor_removal_distance_m() || h > o.max_height_m()) continue;
      pts.push_back(p);
      hts.push_back(h);
      pix.push_back(pixel_of[i]);
    }
    roi.points = std::move(pts);
    roi.height = std::move(hts);
    roi.pixel = std::move(pix);
    if (cloud.has_labels()) {
      for (int px : roi.pixel) roi.labels.push_back(cloud.labels[px]);
    }
    // pcl::StatisticalOutlierRemoval on the full-resolution result (or the
    // range-normalised test on pcl::KdTreeFLANN neighbours, when asked).
    std::vector<float> depth;
    if (o.outlier_range_normalised()) depth = OpticalDepths(roi.points, roi.T_work_camera);
    KeepOnly(StockOutlierFilter(roi.points, o.outlier_mean_k(), o.outlier_stddev_mul(),
                                depth.empty() ? nullptr : &depth),
             &roi);
    SmoothAlongRays(cloud, o, &roi);
  } catch (const std::exception& e) {
    return absl::InternalError(absl::StrCat("preprocess reference: PCL threw: ", e.what()));
  }
  if (roi.points.empty()) roi.diagnostics.push_back("nothing above the floor in the region of interest");
  return roi;
}

}  // namespace floorwatch
