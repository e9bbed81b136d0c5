#include "core/features/cluster_context.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace floorwatch {

const char* const kClusterContextFeatureNames[kClusterContextFeatureCount] = {
    "context_border", "context_no_return", "context_occluder"};

std::array<float, kClusterContextFeatureCount> ClusterContext(const ClusterContextInput& in,
                                                              const std::vector<int>& members,
                                                              ClusterContextScratch* scratch) {
  std::array<float, kClusterContextFeatureCount> f{0.0f, 0.0f, 0.0f};
  const PointCloud& cloud = *in.cloud;
  if (!cloud.organised() || in.focal_px <= 0.0 || in.pixel == nullptr) return f;
  const int W = cloud.width, H = cloud.height;
  const size_t n = static_cast<size_t>(W) * static_cast<size_t>(H);
  if (cloud.points.size() != n) return f;
  if (scratch->stamp.size() != n || scratch->next == std::numeric_limits<int>::max()) {
    scratch->stamp.assign(n, 0);
    scratch->next = 0;
  }
  const int id = ++scratch->next;
  const auto& patches = *in.patches;
  const auto& pixel = *in.pixel;
  for (int m : members) {
    for (int k : patches[m].points) scratch->stamp[pixel[k]] = id;
  }
  const float tol = static_cast<float>(kContextDepthToleranceM);
  const float reach = static_cast<float>(in.focal_px * kContextProbeM);
  long border = 0, no_return = 0, occluder = 0, counted = 0;
  for (int m : members) {
    for (int k : patches[m].points) {
      const int pix = pixel[k];
      const float d = cloud.points[pix].z();
      if (!(d > 0.0f)) continue;
      const int r = std::clamp(static_cast<int>(std::lround(reach / d)), 2, 30);
      const int u = pix % W, v = pix / W;
      const int du[4] = {r, -r, 0, 0};
      const int dv[4] = {0, 0, r, -r};
      for (int j = 0; j < 4; ++j) {
        const int uu = u + du[j], vv = v + dv[j];
        if (uu < 0 || vv < 0 || uu >= W || vv >= H) {
          ++border;
          ++counted;
          continue;
        }
        const int q = vv * W + uu;
        if (scratch->stamp[q] == id) continue;
        ++counted;
        const Eigen::Vector3f& p = cloud.points[q];
        if (!IsFinite(p) || !(p.z() > 0.0f)) {
          ++no_return;
        } else if (p.z() < d - tol) {
          ++occluder;
        }
      }
    }
  }
  if (counted > 0) {
    const float c = static_cast<float>(counted);
    f = {static_cast<float>(border) / c, static_cast<float>(no_return) / c,
         static_cast<float>(occluder) / c};
  }
  return f;
}

const char* const kClusterCutFeatureNames[kClusterCutFeatureCount] = {"cut_bottom", "cut_side"};

std::array<float, kClusterCutFeatureCount> ClusterCut(const ClusterCutInput& in,
                                                      const std::vector<int>& members,
                                                      ClusterCutScratch* scratch) {
  std::array<float, kClusterCutFeatureCount> f{0.0f, 0.0f};
  const int W = in.width, H = in.height;
  if (W <= 1 || H <= 1 || in.pixel == nullptr || in.patches == nullptr) return f;
  const long n = static_cast<long>(W) * H;
  const int k = std::max(1, in.edge_px);
  scratch->columns.assign(W, 0);
  scratch->rows.assign(H, 0);
  int u_min = W, u_max = -1, v_min = H, v_max = -1;
  const auto& patches = *in.patches;
  const auto& pixel = *in.pixel;
  for (int m : members) {
    for (int p : patches[m].points) {
      const long pix = pixel[p];
      if (pix < 0 || pix >= n) continue;
      const int u = static_cast<int>(pix % W), v = static_cast<int>(pix / W);
      u_min = std::min(u_min, u);
      u_max = std::max(u_max, u);
      v_min = std::min(v_min, v);
      v_max = std::max(v_max, v);
      if (v >= H - k) scratch->columns[u] = 1;
      if (u < k || u >= W - k) scratch->rows[v] = 1;
    }
  }
  if (u_max < 0) return f;
  long bottom = 0, side = 0;
  for (int u = u_min; u <= u_max; ++u) bottom += scratch->columns[u];
  for (int v = v_min; v <= v_max; ++v) side += scratch->rows[v];
  f[0] = static_cast<float>(bottom) / static_cast<float>(u_max - u_min + 1);
  f[1] = static_cast<float>(side) / static_cast<float>(v_max - v_min + 1);
  return f;
}

}  // namespace floorwatch
