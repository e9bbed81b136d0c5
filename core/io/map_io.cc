#include "core/io/map_io.h"

#include <cmath>

#include <yaml-cpp/yaml.h>

#include "absl/strings/str_cat.h"
#include "core/common/options_io.h"
#include "absl/strings/str_format.h"
#include "core/common/status_macros.h"
#include "core/io/image_io.h"
#include "core/io/text_formats.h"

namespace floorwatch {

bool OccupancyMap::WorldToCell(double x, double y, int* col, int* row) const {
  if (width <= 0 || height <= 0 || resolution <= 0) return false;
  const double dx = x - origin_x, dy = y - origin_y;
  const double c = std::cos(origin_yaw), s = std::sin(origin_yaw);
  const double gx = c * dx + s * dy;  // rotate into the grid frame
  const double gy = -s * dx + c * dy;
  const double fc = std::floor(gx / resolution), fr = std::floor(gy / resolution);
  if (!(fc >= 0 && fr >= 0 && fc < width && fr < height)) return false;
  *col = static_cast<int>(fc);
  *row = static_cast<int>(fr);
  return true;
}

Eigen::Vector2d OccupancyMap::CellCenter(int col, int row) const {
  const double gx = (col + 0.5) * resolution, gy = (row + 0.5) * resolution;
  const double c = std::cos(origin_yaw), s = std::sin(origin_yaw);
  return {origin_x + c * gx - s * gy, origin_y + s * gx + c * gy};
}

int8_t OccupancyMap::ValueAt(double x, double y) const {
  int col, row;
  if (!WorldToCell(x, y, &col, &row)) return kUnknown;
  return at(col, row);
}

OccupancyMap MapFromImage(const RasterImage& img, const MapLoadParameters& p) {
  OccupancyMap map;
  map.width = img.width;
  map.height = img.height;
  map.data.assign(static_cast<size_t>(img.width) * img.height, OccupancyMap::kUnknown);
  const bool has_alpha = img.channels == 2 || img.channels == 4;
  const int colour_channels = img.channels >= 3 ? 3 : 1;
  const double max = img.max_value;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      // As GraphicsMagick: a gray pixel has red = green = blue = gray.
      double sum = 0;
      int n = 3;
      for (int c = 0; c < colour_channels; ++c) sum += img.at(x, y, c);
      if (colour_channels == 1) sum *= 3;
      const double alpha = has_alpha ? img.at(x, y, img.channels - 1) : max;
      if (p.mode == MapMode::kTrinary && has_alpha) {
        sum += alpha;  // nav2 averages alpha (opaque = bright) in trinary mode
        ++n;
      }
      const double shade = sum / n / max;
      const double occ = p.negate ? shade : 1.0 - shade;
      int8_t cell;
      switch (p.mode) {
        case MapMode::kTrinary:
          if (p.occupied_thresh < occ) {
            cell = OccupancyMap::kOccupied;
          } else if (occ < p.free_thresh) {
            cell = OccupancyMap::kFree;
          } else {
            cell = OccupancyMap::kUnknown;
          }
          break;
        case MapMode::kScale:
          if (alpha != max) {
            cell = OccupancyMap::kUnknown;
          } else if (p.occupied_thresh < occ) {
            cell = OccupancyMap::kOccupied;
          } else if (occ < p.free_thresh) {
            cell = OccupancyMap::kFree;
          } else {
            cell = static_cast<int8_t>(
                std::rint((occ - p.free_thresh) / (p.occupied_thresh - p.free_thresh) * 100.0));
          }
          break;
        case MapMode::kRaw:
        default: {
          const double percent = std::round(shade * 255);
          cell = (percent >= 0 && percent <= 100) ? static_cast<int8_t>(percent)
                                                  : OccupancyMap::kUnknown;
          break;
        }
      }
      map.data[static_cast<size_t>(map.width) * (map.height - y - 1) + x] = cell;
    }
  }
  return map;
}

absl::StatusOr<OccupancyMap> LoadMapYaml(const std::string& yaml_path) {
  FW_ASSIGN_OR_RETURN(std::string text, ReadFileToString(yaml_path));
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(
        absl::StrCat(yaml_path, ":", e.mark.line + 1, ": YAML syntax error: ", e.msg));
  }
  if (!doc.IsMap()) return absl::InvalidArgumentError(absl::StrCat(yaml_path, ": not a YAML mapping"));
  if (absl::Status s = CheckYamlKeysUnique(doc, yaml_path); !s.ok()) return s;
  MapLoadParameters params;
  std::string image;
  double resolution = 0;
  std::vector<double> origin;
  std::string key;
  try {
    for (const char* required : {"image", "resolution", "origin", "negate", "occupied_thresh",
                                 "free_thresh"}) {
      if (!doc[required]) {
        return absl::InvalidArgumentError(
            absl::StrCat(yaml_path, ": missing required key '", required, "'"));
      }
    }
    key = "image";
    image = doc["image"].as<std::string>();
    key = "resolution";
    resolution = doc["resolution"].as<double>();
    key = "origin";
    origin = doc["origin"].as<std::vector<double>>();
    key = "occupied_thresh";
    params.occupied_thresh = doc["occupied_thresh"].as<double>();
    key = "free_thresh";
    params.free_thresh = doc["free_thresh"].as<double>();
    key = "negate";
    try {
      params.negate = doc["negate"].as<int>() != 0;
    } catch (const YAML::Exception&) {
      params.negate = doc["negate"].as<bool>();
    }
    if (doc["mode"]) {
      key = "mode";
      const std::string m = doc["mode"].as<std::string>();
      if (m == "trinary") {
        params.mode = MapMode::kTrinary;
      } else if (m == "scale") {
        params.mode = MapMode::kScale;
      } else if (m == "raw") {
        params.mode = MapMode::kRaw;
      } else {
        return absl::InvalidArgumentError(
            absl::StrCat(yaml_path, ": mode must be trinary, scale or raw, got '", m, "'"));
      }
    }
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(
        absl::StrCat(yaml_path, ":", e.mark.line + 1, ": bad value of '", key, "': ", e.msg));
  }
  if (image.empty()) return absl::InvalidArgumentError(absl::StrCat(yaml_path, ": empty 'image'"));
  // nav2 reads occupancy as probabilities in [0, 1], free below occupied
  // (the scale mode divides by their difference).
  if (!(params.free_thresh >= 0 && params.free_thresh < params.occupied_thresh &&
        params.occupied_thresh <= 1)) {
    return absl::InvalidArgumentError(absl::StrCat(
        yaml_path, ": need 0 <= free_thresh < occupied_thresh <= 1, got free_thresh ",
        params.free_thresh, " and occupied_thresh ", params.occupied_thresh));
  }
  // Bounded like a real map: 1 mm .. 10 m cells, an origin within 1e6 m.
  if (!(resolution >= 1e-3 && resolution <= 10.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat(yaml_path, ": resolution ", resolution, " m is not in [0.001, 10] m"));
  }
  if (origin.size() != 3) {
    return absl::InvalidArgumentError(absl::StrCat(
        yaml_path, ": origin must have 3 elements [x, y, yaw], not ", origin.size()));
  }
  for (double v : origin) {
    if (!std::isfinite(v) || std::abs(v) > 1e6) {
      return absl::InvalidArgumentError(absl::StrCat(yaml_path, ": origin not finite or beyond 1e6"));
    }
  }
  if (image[0] != '/') {
    const size_t slash = yaml_path.find_last_of('/');
    image = (slash == std::string::npos ? std::string(".") : yaml_path.substr(0, slash)) + "/" + image;
  }
  auto raster = ReadImage(image);
  if (!raster.ok()) return Annotate(raster.status(), absl::StrCat(yaml_path, ": map image"));
  OccupancyMap map = MapFromImage(*raster, params);
  map.resolution = resolution;
  map.origin_x = origin[0];
  map.origin_y = origin[1];
  map.origin_yaw = origin[2];
  return map;
}

absl::Status SaveMapTrinary(const std::string& yaml_path, const OccupancyMap& map,
                            double occupied_thresh, double free_thresh) {
  if (map.width <= 0 || map.height <= 0 ||
      map.data.size() != static_cast<size_t>(map.width) * map.height) {
    return absl::InvalidArgumentError(absl::StrCat(yaml_path, ": inconsistent map to save"));
  }
  std::string stem = yaml_path;
  if (stem.size() > 5 && stem.substr(stem.size() - 5) == ".yaml") stem.resize(stem.size() - 5);
  const std::string pgm_path = stem + ".pgm";
  const std::string pgm_name = pgm_path.substr(pgm_path.find_last_of('/') + 1);
  RasterImage img;
  img.width = map.width;
  img.height = map.height;
  img.samples.resize(map.data.size());
  const int free_i = static_cast<int>(std::rint(free_thresh * 100.0));
  const int occ_i = static_cast<int>(std::rint(occupied_thresh * 100.0));
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const int v = map.at(x, map.height - y - 1);
      uint16_t px;
      if (v < 0 || v > 100) {
        px = 205;
      } else if (v <= free_i) {
        px = 254;
      } else if (v >= occ_i) {
        px = 0;
      } else {
        px = 205;
      }
      img.samples[static_cast<size_t>(y) * map.width + x] = px;
    }
  }
  FW_RETURN_IF_ERROR(WritePgm(pgm_path, img));
  const std::string yaml = absl::StrFormat(
      "image: %s\nmode: trinary\nresolution: %.6g\norigin: [%.6f, %.6f, %.6f]\nnegate: 0\n"
      "occupied_thresh: %.6g\nfree_thresh: %.6g\n",
      pgm_name, map.resolution, map.origin_x, map.origin_y, map.origin_yaw, occupied_thresh,
      free_thresh);
  return WriteStringToFile(yaml_path, yaml);
}

}  // namespace floorwatch
