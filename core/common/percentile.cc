#include "core/common/percentile.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace floorwatch {
namespace {

double ClampQ(double q) { return std::isnan(q) ? 0.0 : std::clamp(q, 0.0, 1.0); }

// The value of 0-based rank `k` (ascending).
double ValueOfRank(std::vector<double>& v, size_t k) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

double NearestRankPercentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const size_t n = values.size();
  const double rank = std::ceil(ClampQ(q) * static_cast<double>(n));  // 1-based, 0 for q = 0
  const size_t k = rank < 1.0 ? 0 : std::min(n - 1, static_cast<size_t>(rank) - 1);
  return ValueOfRank(values, k);
}

double InterpolatedPercentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const double pos = ClampQ(q) * static_cast<double>(values.size() - 1);
  const size_t lo = static_cast<size_t>(pos);
  const double low = ValueOfRank(values, lo);
  if (lo + 1 >= values.size() || pos == static_cast<double>(lo)) return low;
  // After nth_element every value past `lo` is >= low: the next rank is their minimum.
  const double high =
      *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(lo) + 1, values.end());
  return low + (pos - static_cast<double>(lo)) * (high - low);
}

}  // namespace floorwatch
