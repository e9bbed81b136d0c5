#include "core/map/map_verification.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "absl/strings/str_format.h"

namespace floorwatch {

absl::StatusOr<MapVerifier> MapVerifier::Create(OccupancyMap map,
                                                const v1::MapVerificationOptions& options) {
  if (map.width <= 0 || map.height <= 0) {
    return absl::InvalidArgumentError(
        absl::StrFormat("map verification: empty map (%d x %d cells)", map.width, map.height));
  }
  if (map.data.size() != static_cast<size_t>(map.width) * map.height) {
    return absl::InvalidArgumentError(
        absl::StrFormat("map verification: map data has %d cells, expected %d x %d",
                        map.data.size(), map.width, map.height));
  }
  if (!(map.resolution > 0) || !std::isfinite(map.resolution)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("map verification: map resolution %g is not positive", map.resolution));
  }
  if (!std::isfinite(map.origin_x) || !std::isfinite(map.origin_y) ||
      !std::isfinite(map.origin_yaw)) {
    return absl::InvalidArgumentError("map verification: map origin is not finite");
  }
  if (absl::Status s = ValidateMapVerificationOptions(options); !s.ok()) return s;
  return MapVerifier(std::move(map), options);
}

absl::Status ValidateMapVerificationOptions(const v1::MapVerificationOptions& options) {
  const double k = options.occupied_threshold();
  if (!(k > 0.0 && k <= 1.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "MapVerificationOptions.occupied_threshold = %g, must be in (0, 1]", k));
  }
  const double f = options.footprint_max_bad_fraction();
  if (!(f >= 0.0 && f <= 1.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "MapVerificationOptions.footprint_max_bad_fraction = %g, must be in [0, 1]", f));
  }
  return absl::OkStatus();
}

MapVerifier::MapVerifier(OccupancyMap map, const v1::MapVerificationOptions& options)
    : map_(std::move(map)), options_(options) {}

bool MapVerifier::Occupied(int8_t value) const {
  // nav2 percent; a tiny tolerance so that K = 0.30 rejects exactly 30..100.
  return value > 0 && value / 100.0 >= options_.occupied_threshold() - 1e-9;
}

MapCheck MapVerifier::CheckPoint(double x, double y) const {
  MapCheck check;
  int col = 0, row = 0;
  if (!std::isfinite(x) || !std::isfinite(y) || !map_.WorldToCell(x, y, &col, &row)) {
    check.inside = false;
    check.value = OccupancyMap::kUnknown;
    if (options_.reject_outside()) {
      check.ok = false;
      check.reason = "outside the map";
    } else if (options_.reject_unknown()) {
      check.ok = false;
      check.reason = "unknown cell (outside the map)";
    }
    return check;
  }
  check.value = map_.at(col, row);
  if (check.value < 0) {
    if (options_.reject_unknown()) {
      check.ok = false;
      check.reason = "unknown cell";
    }
  } else if (Occupied(check.value)) {
    check.ok = false;
    check.reason = absl::StrFormat("occupied %d%%", check.value);
  }
  return check;
}

std::string MapVerifier::CheckFootprint(const OrientedBox& box) const {
  // Samples the box's volume at half the cell size and collects the cells
  // under it: the footprint is the vertical projection of the whole box.
  const double step = map_.resolution * 0.5;
  constexpr int kMaxSamplesPerAxis = 200;
  int n[3];
  for (int a = 0; a < 3; ++a) {
    const double e = std::max(0.0, box.extents[a]);
    // Clamped as a double: an int cast of a count beyond int's range is undefined.
    n[a] = static_cast<int>(std::clamp(std::ceil(e / step) + 1.0, 1.0, double{kMaxSamplesPerAxis}));
  }
  std::set<std::pair<int, int>> cells;
  int outside = 0;  // samples outside the map (counted once per distinct point)
  std::set<std::pair<long long, long long>> outside_points;
  for (int i = 0; i < n[0]; ++i) {
    for (int j = 0; j < n[1]; ++j) {
      for (int k = 0; k < n[2]; ++k) {
        const double s[3] = {n[0] > 1 ? static_cast<double>(i) / (n[0] - 1) - 0.5 : 0.0,
                             n[1] > 1 ? static_cast<double>(j) / (n[1] - 1) - 0.5 : 0.0,
                             n[2] > 1 ? static_cast<double>(k) / (n[2] - 1) - 0.5 : 0.0};
        const Eigen::Vector3d p = box.center + box.axes.col(0) * (s[0] * box.extents[0]) +
                                  box.axes.col(1) * (s[1] * box.extents[1]) +
                                  box.axes.col(2) * (s[2] * box.extents[2]);
        int col = 0, row = 0;
        if (map_.WorldToCell(p.x(), p.y(), &col, &row)) {
          cells.insert({col, row});
        } else {
          // Virtual cell index on the unbounded grid, so that each outside
          // cell counts once.
          outside_points.insert({static_cast<long long>(std::floor(p.x() / map_.resolution)),
                                 static_cast<long long>(std::floor(p.y() / map_.resolution))});
        }
      }
    }
  }
  outside = static_cast<int>(outside_points.size());
  int bad = outside;
  for (const auto& [col, row] : cells) {
    const int8_t v = map_.at(col, row);
    if ((v < 0 && options_.reject_unknown()) || Occupied(v)) ++bad;
  }
  const int total = static_cast<int>(cells.size()) + outside;
  if (total == 0) return "";
  const double fraction = static_cast<double>(bad) / total;
  if (fraction > options_.footprint_max_bad_fraction()) {
    return absl::StrFormat("footprint %.0f%% unknown or occupied", 100.0 * fraction);
  }
  return "";
}

bool MapVerifier::Verify(Detection* d) const {
  if (!d->map_ok) return false;
  if (!d->centroid.allFinite()) {
    d->map_ok = false;
    d->map_reason = "non-finite centroid";
    return false;
  }
  const MapCheck check = CheckPoint(d->centroid.x(), d->centroid.y());
  if (!check.ok) {
    d->map_ok = false;
    d->map_reason = check.reason;
    return false;
  }
  if (options_.check_footprint() && d->obb.extents.allFinite() && d->obb.center.allFinite() &&
      d->obb.axes.allFinite()) {
    std::string reason = CheckFootprint(d->obb);
    if (!reason.empty()) {
      d->map_ok = false;
      d->map_reason = std::move(reason);
      return false;
    }
  }
  return true;
}

int MapVerifier::VerifyAll(std::vector<Detection>* detections) const {
  int rejected = 0;
  for (Detection& d : *detections) {
    const bool was_ok = d.map_ok;
    if (!Verify(&d) && was_ok) ++rejected;
  }
  return rejected;
}

}  // namespace floorwatch
