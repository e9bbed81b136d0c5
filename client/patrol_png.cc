#include "client/patrol_png.h"

#include <algorithm>
#include <cmath>

#include "core/io/image_io.h"
#include "core/sim/preview.h"

namespace floorwatch::cli {
namespace {

void Put(RasterImage* img, int x, int y, uint8_t r, uint8_t g, uint8_t b) {
  if (x < 0 || y < 0 || x >= img->width || y >= img->height) return;
  const size_t i = (static_cast<size_t>(y) * img->width + x) * 3;
  img->samples[i] = r;
  img->samples[i + 1] = g;
  img->samples[i + 2] = b;
}

}  // namespace

absl::Status WritePatrolPng(const std::string& path, const OccupancyMap& map,
                            const PatrolPicture& picture, int scale) {
  RasterImage img = sim::PatrolPreview(map, picture.path, picture.truth, scale);
  // Pixel of a map position. The positions come from a server's replies:
  // NaN lands off the image, and anything far off it is held at 1e6 px so
  // that the marks' offsets cannot overflow an int.
  auto to_px = [&](const Eigen::Vector2d& p, int* px, int* py) {
    auto clamp = [](double v) { return std::isnan(v) ? -1e6 : std::clamp(v, -1e6, 1e6); };
    *px = static_cast<int>(std::lround(clamp((p.x() - map.origin_x) / map.resolution * scale)));
    *py = static_cast<int>(std::lround(clamp(img.height - (p.y() - map.origin_y) / map.resolution * scale)));
  };
  int x, y;
  for (const auto& p : picture.rejected) {
    to_px(p, &x, &y);
    for (int k = -3; k <= 3; ++k) {
      Put(&img, x + k, y + k, 150, 40, 200);
      Put(&img, x + k, y - k, 150, 40, 200);
    }
  }
  for (const auto& p : picture.kept) {
    to_px(p, &x, &y);
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) Put(&img, x + dx, y + dy, 255, 140, 0);
    }
  }
  for (const auto& p : picture.validated) {
    to_px(p, &x, &y);
    for (int d = -7; d <= 7; ++d) {
      for (int t = 0; t < 3; ++t) {
        Put(&img, x + d, y - 7 + t, 0, 170, 60);
        Put(&img, x + d, y + 7 - t, 0, 170, 60);
        Put(&img, x - 7 + t, y + d, 0, 170, 60);
        Put(&img, x + 7 - t, y + d, 0, 170, 60);
      }
    }
  }
  return WritePng(path, img);
}

}  // namespace floorwatch::cli
