#include "core/classify/spatial.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace floorwatch {
namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void Unite(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

uint64_t CellKey(int x, int y, int z) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(x) & 0x1FFFFF) << 42) |
         (static_cast<uint64_t>(static_cast<uint32_t>(y) & 0x1FFFFF) << 21) |
         (static_cast<uint64_t>(static_cast<uint32_t>(z) & 0x1FFFFF));
}

}  // namespace

std::vector<bool> NeighbourFilter(const std::vector<Eigen::Vector3f>& points,
                                  const std::vector<bool>& positive, double radius,
                                  int min_neighbours) {
  const size_t n = points.size();
  std::vector<bool> kept(n, false);
  const float r2 = static_cast<float>(radius * radius);
  std::vector<int> pos;
  for (size_t i = 0; i < n; ++i) {
    if (positive[i]) pos.push_back(static_cast<int>(i));
  }
  for (int i : pos) {
    int count = 0;
    for (int j : pos) {
      if (j != i && (points[i] - points[j]).squaredNorm() <= r2) ++count;
    }
    kept[i] = count >= min_neighbours;
  }
  return kept;
}

std::vector<std::vector<int>> EuclideanClusters(const std::vector<Eigen::Vector3f>& points,
                                                const std::vector<bool>& use, double tolerance) {
  const size_t n = points.size();
  std::vector<std::vector<int>> out;
  if (n == 0 || !(tolerance > 0)) return out;
  auto used = [&](size_t i) { return (use.empty() || use[i]) && points[i].allFinite(); };
  const double inv = 1.0 / tolerance;
  std::unordered_map<uint64_t, std::vector<int>> grid;
  grid.reserve(n);
  std::vector<Eigen::Vector3i> cell(n);
  for (size_t i = 0; i < n; ++i) {
    if (!used(i)) continue;
    cell[i] = Eigen::Vector3i(static_cast<int>(std::floor(points[i].x() * inv)),
                              static_cast<int>(std::floor(points[i].y() * inv)),
                              static_cast<int>(std::floor(points[i].z() * inv)));
    grid[CellKey(cell[i].x(), cell[i].y(), cell[i].z())].push_back(static_cast<int>(i));
  }
  UnionFind uf(n);
  const float t2 = static_cast<float>(tolerance * tolerance);
  for (size_t i = 0; i < n; ++i) {
    if (!used(i)) continue;
    const Eigen::Vector3i& c = cell[i];
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(CellKey(c.x() + dx, c.y() + dy, c.z() + dz));
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if (j <= static_cast<int>(i)) continue;
            if (uf.Find(j) == uf.Find(static_cast<int>(i))) continue;
            if ((points[i] - points[j]).squaredNorm() <= t2) uf.Unite(static_cast<int>(i), j);
          }
        }
      }
    }
  }
  std::unordered_map<int, int> slot;
  for (size_t i = 0; i < n; ++i) {
    if (!used(i)) continue;
    const int root = uf.Find(static_cast<int>(i));
    auto [it, inserted] = slot.emplace(root, static_cast<int>(out.size()));
    if (inserted) out.emplace_back();
    out[it->second].push_back(static_cast<int>(i));
  }
  return out;
}

double ClusterLength(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& cluster) {
  float best = 0.0f;
  for (size_t a = 0; a < cluster.size(); ++a) {
    for (size_t b = a + 1; b < cluster.size(); ++b) {
      best = std::max(best, (points[cluster[a]] - points[cluster[b]]).squaredNorm());
    }
  }
  return std::sqrt(static_cast<double>(best));
}

std::vector<std::vector<int>> SplitLongClusters(const std::vector<Eigen::Vector3f>& points,
                                                std::vector<std::vector<int>> clusters,
                                                double tolerance, double max_length,
                                                double min_tolerance) {
  if (!(max_length > 0)) return clusters;
  min_tolerance = std::max(min_tolerance, 0.05);  // a floor, so splitting always ends
  std::vector<std::vector<int>> out;
  // (cluster, the tolerance that made it)
  std::vector<std::pair<std::vector<int>, double>> todo;
  for (auto& c : clusters) todo.emplace_back(std::move(c), tolerance);
  while (!todo.empty()) {
    auto [c, tol] = std::move(todo.back());
    todo.pop_back();
    const double half = tol / 2;
    if (c.size() < 2 || ClusterLength(points, c) <= max_length || half < min_tolerance) {
      out.push_back(std::move(c));
      continue;
    }
    std::vector<bool> use(points.size(), false);
    for (int m : c) use[m] = true;
    std::vector<std::vector<int>> parts = EuclideanClusters(points, use, half);
    if (parts.size() == 1) {
      todo.emplace_back(std::move(parts[0]), half);  // still one piece: try finer
      continue;
    }
    for (auto& p : parts) todo.emplace_back(std::move(p), half);
  }
  std::sort(out.begin(), out.end(),
            [](const std::vector<int>& a, const std::vector<int>& b) { return a.front() < b.front(); });
  return out;
}

std::vector<int> SuppressNearDetections(const std::vector<Eigen::Vector2d>& xy,
                                        const std::vector<double>& scores, double radius) {
  const size_t n = std::min(xy.size(), scores.size());
  std::vector<int> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
  if (radius <= 0.0) return order;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return scores[a] > scores[b]; });
  const double r2 = radius * radius;
  std::vector<int> kept;
  for (int i : order) {
    bool near = false;
    for (int k : kept) near = near || (xy[i] - xy[k]).squaredNorm() <= r2;
    if (!near) kept.push_back(i);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace floorwatch
