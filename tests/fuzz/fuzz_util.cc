#include "tests/fuzz/fuzz_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <Eigen/Geometry>

#include "absl/strings/str_cat.h"
#include "core/features/feature_defs.h"

namespace floorwatch::fuzz {
namespace {

struct Box {
  Eigen::Vector3d lo, hi;
};

// Smallest t > 0 where origin + t * dir meets the box, or +inf (slabs).
double HitBox(const Box& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0 > 0 ? t0 : std::numeric_limits<double>::infinity();
}

CameraIntrinsics Scaled(int width, int height) {
  const CameraIntrinsics k = CameraIntrinsics::KinectV2();
  const double s = static_cast<double>(width) / k.width;
  return {width, height, k.fx * s, k.fy * s, k.cx * s, k.cy * static_cast<double>(height) / k.height};
}

Pose CameraPose() {
  const double pitch = 20.0 * M_PI / 180.0;
  const Eigen::Vector3d forward(std::cos(pitch), 0, -std::sin(pitch));
  const Eigen::Vector3d right(0, -1, 0);
  const Eigen::Vector3d down = forward.cross(right);
  Pose T = Pose::Identity();
  T.linear().col(0) = right;
  T.linear().col(1) = down;
  T.linear().col(2) = forward;
  T.translation() = Eigen::Vector3d(0, 0, 0.9);
  return T;
}

// Depth along the optical axis at pixel (u, v), 0 = no return.
double CastDepth(const CameraIntrinsics& k, const Pose& T, int u, int v) {
  const Eigen::Vector3d ray_c((u + 0.5 - k.cx) / k.fx, (v + 0.5 - k.cy) / k.fy, 1.0);
  const Eigen::Vector3d d = T.linear() * ray_c;  // t along it is the optical depth
  const Eigen::Vector3d o = T.translation();
  double t = std::numeric_limits<double>::infinity();
  if (d.z() < -1e-9) t = -o.z() / d.z();  // the floor, z = 0
  const Box body{{1.8, -0.25, 0.0}, {3.5, 0.2, 0.24}};
  const Box cabinet{{2.4, 0.7, 0.0}, {2.9, 1.2, 0.45}};
  t = std::min({t, HitBox(body, o, d), HitBox(cabinet, o, d)});
  return t <= 8.0 ? t : 0.0;
}

}  // namespace

Frame SyntheticFrame(int width, int height) {
  Frame f;
  f.timestamp = 1.0;
  f.T_map_camera = CameraPose();
  DepthImage depth;
  depth.intrinsics = Scaled(width, height);
  depth.depth_scale = 0.001;
  depth.data.resize(static_cast<size_t>(width) * height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const double z = CastDepth(depth.intrinsics, *f.T_map_camera, u, v);
      depth.data[static_cast<size_t>(v) * width + u] = static_cast<uint16_t>(std::lround(z * 1000));
    }
  }
  f.depth = std::move(depth);
  f.source = "synthetic";
  return f;
}

Frame SyntheticCloudFrame(int width, int height) {
  Frame f = SyntheticFrame(width, height);
  const DepthImage& d = *f.depth;
  PointCloud cloud;
  cloud.width = width;
  cloud.height = height;
  cloud.points.resize(d.data.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const float z = d.MetresAt(u, v);
      cloud.points[static_cast<size_t>(v) * width + u] =
          z > 0 ? Eigen::Vector3f(static_cast<float>((u + 0.5 - d.intrinsics.cx) / d.intrinsics.fx) * z,
                                  static_cast<float>((v + 0.5 - d.intrinsics.cy) / d.intrinsics.fy) * z, z)
                : Eigen::Vector3f(nan, nan, nan);
    }
  }
  f.depth.reset();
  f.cloud = std::move(cloud);
  return f;
}

void Report(const char* stage, const absl::Status& status) {
  static const bool verbose = std::getenv("FLOORWATCH_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "  %s: %s\n", stage, status.ToString().c_str());
}

std::string TinyPatchModel() {
  std::string m =
      "svm_type c_svc\nkernel_type rbf\ngamma 0.5\nnr_class 2\ntotal_sv 2\nrho 0.1\n"
      "label 1 -1\nnr_sv 1 1\nSV\n";
  for (int sign : {1, -1}) {
    absl::StrAppend(&m, sign);
    for (int i = 1; i <= kPatchFeatureCount; ++i) absl::StrAppend(&m, " ", i, ":", 0.05 * sign * i);
    m += "\n";
  }
  return m;
}

std::string TinyPatchScale() {
  std::string s = absl::StrCat("floorwatch-scale v1\n", kPatchFeatureCount, "\n");
  for (int i = 0; i < kPatchFeatureCount; ++i) absl::StrAppend(&s, "0 ", i + 1, "\n");
  return s;
}

std::string TinyMetadata() { return absl::StrCat("feature_version: ", kFeatureVersion, "\n"); }

const ModelSet& DefaultModels() {
  static const ModelSet* models = [] {
    auto loaded = LoadModelSet(std::string(FLOORWATCH_SOURCE_DIR) + "/models/default");
    if (!loaded.ok()) {
      std::fprintf(stderr, "models/default: %s\n", std::string(loaded.status().message()).c_str());
      std::abort();
    }
    return new ModelSet(*std::move(loaded));
  }();
  return *models;
}

}  // namespace floorwatch::fuzz
