#include "core/features/patch_features.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "core/features/obb.h"

namespace floorwatch {

const char* const kPatchFeatureNames[kPatchFeatureCount] = {
    "compactness",   "planarity",    "linearity",   "angle_mean",   "angle_std",  "top_height",
    "bottom_height", "obb_width",    "obb_height",  "obb_depth",    "area_front", "area_side",
    "area_top",      "elong_h_w",    "elong_d_w",   "elong_h_d"};

OrientedBox PatchObb(const std::vector<Eigen::Vector3f>& points, const Patch& patch,
                     const Eigen::Vector3d& up) {
  return GravityAlignedObb(points, patch.points, up);
}

std::vector<float> PatchFeatures(const std::vector<Eigen::Vector3f>& points,
                                 const std::vector<float>& heights, const Patch& patch,
                                 const Eigen::Vector3d& up_in, bool shape_from_voxels) {
  std::vector<float> f(kPatchFeatureCount, 0.0f);
  if (patch.points.empty()) return f;
  const Eigen::Vector3d up = up_in.normalized();
  Eigenvalues ev;
  if (shape_from_voxels && patch.voxel_centroids.size() >= 3) {
    std::vector<int> all(patch.voxel_centroids.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    ev = ScatterEigenvalues(patch.voxel_centroids, all);
  } else {
    ev = ScatterEigenvalues(points, patch.points);
  }
  f[0] = static_cast<float>(ev.l0);
  f[1] = static_cast<float>(ev.l1 - ev.l0);
  f[2] = static_cast<float>(ev.l2 - ev.l1);

  constexpr double kRadToDeg = 180.0 / M_PI;
  auto angle = [&](const Eigen::Vector3d& n) {
    return std::acos(std::clamp(std::abs(n.dot(up)), 0.0, 1.0)) * kRadToDeg;
  };
  if (!patch.voxel_normals.empty()) {
    double s = 0, s2 = 0;
    for (const auto& n : patch.voxel_normals) {
      const double a = angle(n.cast<double>());
      s += a;
      s2 += a * a;
    }
    const double m = s / patch.voxel_normals.size();
    f[3] = static_cast<float>(m);
    f[4] = static_cast<float>(std::sqrt(std::max(0.0, s2 / patch.voxel_normals.size() - m * m)));
  } else {
    f[3] = static_cast<float>(angle(ev.normal));
    f[4] = 0.0f;
  }

  float top = -std::numeric_limits<float>::infinity();
  float bottom = std::numeric_limits<float>::infinity();
  for (int i : patch.points) {
    const float h = heights.empty() ? static_cast<float>(up.dot(points[i].cast<double>())) : heights[i];
    top = std::max(top, h);
    bottom = std::min(bottom, h);
  }
  f[5] = top;
  f[6] = bottom;

  const OrientedBox box = GravityAlignedObb(points, patch.points, up);
  const double W = box.extents.x(), D = box.extents.y(), H = box.extents.z();
  f[7] = static_cast<float>(W);
  f[8] = static_cast<float>(H);
  f[9] = static_cast<float>(D);
  f[10] = static_cast<float>(W * H);
  f[11] = static_cast<float>(D * H);
  f[12] = static_cast<float>(W * D);
  constexpr double kMin = 1e-3;
  f[13] = static_cast<float>(H / std::max(W, kMin));
  f[14] = static_cast<float>(D / std::max(W, kMin));
  f[15] = static_cast<float>(H / std::max(D, kMin));
  return f;
}

void AppendPatchContextFeatures(const std::vector<Patch>& patches, double radius,
                                std::vector<std::vector<float>>* features) {
  const size_t n = std::min(patches.size(), features->size());
  if (n == 0 || !(radius > 0)) return;
  // A horizontal grid of cell `radius`: the neighbours of a patch are in its
  // cell and the 8 around it.
  const double inv = 1.0 / radius;
  auto cell_of = [&](size_t i) {
    return std::pair<int64_t, int64_t>(static_cast<int64_t>(std::floor(patches[i].centroid.x() * inv)),
                                       static_cast<int64_t>(std::floor(patches[i].centroid.y() * inv)));
  };
  auto key = [](int64_t x, int64_t y) {
    return (static_cast<uint64_t>(x) << 32) ^ (static_cast<uint64_t>(y) & 0xffffffffull);
  };
  std::unordered_map<uint64_t, std::vector<int>> grid;
  grid.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    if (!patches[i].centroid.allFinite()) continue;
    const auto [cx, cy] = cell_of(i);
    grid[key(cx, cy)].push_back(static_cast<int>(i));
  }
  const double r2 = radius * radius;
  std::vector<std::array<float, kPatchContextFeatureCount>> out(n);
  for (size_t i = 0; i < n; ++i) {
    std::array<float, kPatchContextFeatureCount>& f = out[i];
    f.fill(0.0f);
    if (!patches[i].centroid.allFinite()) continue;
    const auto [cx, cy] = cell_of(i);
    // Weighted by their point counts, so the sparse fragments a noisy
    // sensor leaves of the floor around a body (a few points each) hardly
    // move the features; a patch's neighbours lie at about its range, so
    // their point counts compare like their areas.
    double w_sum = 0, w_sq = 0, top_max = -1e30, top_sum = 0, top_sq = 0, angle_sum = 0;
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        auto it = grid.find(key(cx + dx, cy + dy));
        if (it == grid.end()) continue;
        for (int j : it->second) {
          const Eigen::Vector2f d = patches[j].centroid.head<2>() - patches[i].centroid.head<2>();
          if (d.squaredNorm() > r2) continue;
          const std::vector<float>& fj = (*features)[j];
          const double top = fj[5];
          const double w = static_cast<double>(std::max<size_t>(1, patches[j].points.size()));
          w_sum += w;
          w_sq += w * w;
          top_max = std::max(top_max, top);
          top_sum += w * top;
          top_sq += w * top * top;
          angle_sum += w * fj[3];
        }
      }
    }
    if (!(w_sum > 0)) continue;  // cannot happen: the patch itself is in range
    const double mean = top_sum / w_sum;
    f[0] = static_cast<float>(w_sum * w_sum / w_sq);
    f[1] = static_cast<float>(top_max);
    f[2] = static_cast<float>(mean);
    f[3] = static_cast<float>(std::sqrt(std::max(0.0, top_sq / w_sum - mean * mean)));
    f[4] = static_cast<float>(angle_sum / w_sum);
  }
  for (size_t i = 0; i < n; ++i) {
    (*features)[i].insert((*features)[i].end(), out[i].begin(), out[i].end());
  }
}

}  // namespace floorwatch
