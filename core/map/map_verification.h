// Map verification (§III-B of the paper): a detection is rejected when the
// static occupancy-map cell under it is unknown or occupied with probability
// >= K (0.30). Rejected detections are kept and flagged (Detection::map_ok =
// false, Detection::map_reason) so that they stay visible for debugging.
//
//   FW_ASSIGN_OR_RETURN(OccupancyMap map, LoadMapYaml("site/map.yaml"));
//   FW_ASSIGN_OR_RETURN(MapVerifier verifier,
//                       MapVerifier::Create(std::move(map), v1::MapVerificationOptions()));
//   verifier.VerifyAll(&result.detections);   // sets map_ok / map_reason
//
// Which point is checked: the detection's centroid (map frame, metres),
// projected vertically onto the map plane (its z is ignored). With
// `check_footprint` the cells under the oriented bounding box's horizontal
// footprint are checked too (see MapVerificationOptions). A centroid outside
// the map's extent is rejected as "outside the map" when `reject_outside`
// (default), else it is treated like an unknown cell. Cell values are nav2's:
// -1 unknown, 0 free, 1..100 occupancy percent; a value v is "occupied" when
// v / 100 >= K. Free cells (0) are never rejected.
#ifndef FLOORWATCH_CORE_MAP_MAP_VERIFICATION_H_
#define FLOORWATCH_CORE_MAP_MAP_VERIFICATION_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/detect/detection.h"
#include "core/io/map_io.h"
#include "floorwatch/v1/options.pb.h"

namespace floorwatch {

// The verdict for one map-frame point.
struct MapCheck {
  bool ok = true;
  bool inside = true;       // the point is inside the map's extent
  int8_t value = -1;        // the cell's nav2 value (-1 outside)
  std::string reason;       // empty when ok: "unknown cell", "occupied 100%", "outside the map"
};

// INVALID_ARGUMENT, naming the field, when occupied_threshold is not in
// (0, 1] or footprint_max_bad_fraction is not in [0, 1]. Create checks it
// too; callers that take options before any map (floorwatch-server's
// config, `floorwatch eval --map-config`) check them up front with it.
absl::Status ValidateMapVerificationOptions(const v1::MapVerificationOptions& options);

class MapVerifier {
 public:
  // INVALID_ARGUMENT when the map is empty or inconsistent (data size !=
  // width*height, resolution not positive) or occupied_threshold is not in
  // (0, 1] or footprint_max_bad_fraction is not in [0, 1].
  static absl::StatusOr<MapVerifier> Create(OccupancyMap map,
                                            const v1::MapVerificationOptions& options);

  // The verdict for map-frame point (x, y), metres.
  MapCheck CheckPoint(double x, double y) const;

  // Sets d->map_ok and d->map_reason (keeps an earlier rejection: a detection
  // already flagged stays flagged). Returns d->map_ok. A non-finite centroid
  // is rejected ("non-finite centroid").
  bool Verify(Detection* d) const;
  // Verify on each; returns how many were rejected by this call.
  int VerifyAll(std::vector<Detection>* detections) const;

  const OccupancyMap& map() const { return map_; }
  const v1::MapVerificationOptions& options() const { return options_; }

 private:
  MapVerifier(OccupancyMap map, const v1::MapVerificationOptions& options);
  bool Occupied(int8_t value) const;
  // The reason the footprint is rejected, or empty.
  std::string CheckFootprint(const OrientedBox& box) const;

  OccupancyMap map_;
  v1::MapVerificationOptions options_;
};

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_MAP_MAP_VERIFICATION_H_
