// The static 2D occupancy map in the nav2 / ROS map_server format: a YAML
// file (image, resolution, origin [x, y, yaw], negate, occupied_thresh,
// free_thresh, optional mode trinary|scale|raw) and a PGM or PNG image.
//
// The cell values are exactly those of nav2_map_server's loadMapFromFile:
// -1 unknown, 0 free, 1..100 occupied probability in percent, rows flipped
// so that row 0 is the bottom of the image (smallest y), as in
// nav_msgs/OccupancyGrid.
//
//   FW_ASSIGN_OR_RETURN(OccupancyMap map, LoadMapYaml("site/map.yaml"));
//   int8_t v = map.ValueAt(1.2, 3.4);   // -1 when unknown or outside
#ifndef FLOORWATCH_CORE_IO_MAP_IO_H_
#define FLOORWATCH_CORE_IO_MAP_IO_H_

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"

namespace floorwatch {

enum class MapMode { kTrinary, kScale, kRaw };

struct OccupancyMap {
  int width = 0;             // cells
  int height = 0;            // cells
  double resolution = 0.05;  // metres per cell
  double origin_x = 0.0;     // map-frame pose of the lower-left corner of cell (0, 0)
  double origin_y = 0.0;
  double origin_yaw = 0.0;   // radians
  std::vector<int8_t> data;  // width * height, index = row * width + col, row 0 = bottom

  static constexpr int8_t kUnknown = -1;
  static constexpr int8_t kFree = 0;
  static constexpr int8_t kOccupied = 100;

  int8_t at(int col, int row) const { return data[static_cast<size_t>(row) * width + col]; }
  int8_t& at(int col, int row) { return data[static_cast<size_t>(row) * width + col]; }
  bool InBounds(int col, int row) const {
    return col >= 0 && row >= 0 && col < width && row < height;
  }
  // The cell containing map-frame point (x, y); false when outside the map.
  // The origin's yaw rotates the grid about its origin (REP 105 semantics of
  // nav_msgs/MapMetaData.origin).
  bool WorldToCell(double x, double y, int* col, int* row) const;
  // Map-frame centre of a cell.
  Eigen::Vector2d CellCenter(int col, int row) const;
  // The value at a map-frame point; kUnknown outside the map.
  int8_t ValueAt(double x, double y) const;
};

// Loads as nav2 does. Keys image, resolution, origin, negate,
// occupied_thresh and free_thresh are required, mode is optional (trinary);
// like nav2, other keys are ignored. A relative image path is relative to the
// YAML file's folder. INVALID_ARGUMENT for malformed metadata, NOT_FOUND for
// a missing YAML or image file, DATA_LOSS for a truncated image.
absl::StatusOr<OccupancyMap> LoadMapYaml(const std::string& yaml_path);

// The nav2 conversion of one image into cells (exposed for tests).
struct MapLoadParameters {
  MapMode mode = MapMode::kTrinary;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.25;
};
struct RasterImage;
OccupancyMap MapFromImage(const RasterImage& image, const MapLoadParameters& params);

// Saves in trinary mode as ROS map_saver does: `<stem>.yaml` and
// `<stem>.pgm` (free 254, occupied 0, unknown 205). The default free
// threshold is 0.196 (ROS map_saver) rather than nav2's 0.25, under which
// the unknown shade 205 (occ = 0.196) would load back as free.
absl::Status SaveMapTrinary(const std::string& yaml_path, const OccupancyMap& map,
                            double occupied_thresh = 0.65, double free_thresh = 0.196);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_IO_MAP_IO_H_
