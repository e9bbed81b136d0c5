#include "core/sim/preview.h"

#include <algorithm>
#include <cmath>

namespace floorwatch::sim {
namespace {

// A compact "turbo"-like colour ramp, t in [0, 1].
void Ramp(double t, uint16_t* rgb) {
  t = std::clamp(t, 0.0, 1.0);
  const double r = std::clamp(1.5 - std::abs(4.0 * t - 3.0), 0.0, 1.0);
  const double g = std::clamp(1.5 - std::abs(4.0 * t - 2.0), 0.0, 1.0);
  const double b = std::clamp(1.5 - std::abs(4.0 * t - 1.0), 0.0, 1.0);
  rgb[0] = static_cast<uint16_t>(255 * r);
  rgb[1] = static_cast<uint16_t>(255 * g);
  rgb[2] = static_cast<uint16_t>(255 * b);
}

void Put(RasterImage* img, int x, int y, uint16_t r, uint16_t g, uint16_t b) {
  if (x < 0 || y < 0 || x >= img->width || y >= img->height) return;
  uint16_t* p = &img->samples[(static_cast<size_t>(y) * img->width + x) * 3];
  p[0] = r;
  p[1] = g;
  p[2] = b;
}

}  // namespace

RasterImage DepthPreview(const DepthImage& depth, const LabelImage* labels, double max_depth_m) {
  RasterImage img;
  img.width = depth.width();
  img.height = depth.height();
  img.channels = 3;
  img.bit_depth = 8;
  img.max_value = 255;
  img.samples.assign(static_cast<size_t>(img.width) * img.height * 3, 0);
  for (int v = 0; v < img.height; ++v) {
    for (int u = 0; u < img.width; ++u) {
      const uint16_t raw = depth.at(u, v);
      if (raw == 0) continue;
      uint16_t rgb[3];
      Ramp(1.0 - raw * depth.depth_scale / max_depth_m, rgb);
      Put(&img, u, v, rgb[0], rgb[1], rgb[2]);
    }
  }
  if (labels && labels->width == img.width && labels->height == img.height) {
    for (int v = 0; v < img.height; ++v) {
      for (int u = 0; u < img.width; ++u) {
        const uint16_t l = labels->at(u, v);
        if (l == 0) continue;
        bool edge = u == 0 || v == 0 || u + 1 == img.width || v + 1 == img.height;
        if (!edge) {
          edge = labels->at(u - 1, v) != l || labels->at(u + 1, v) != l || labels->at(u, v - 1) != l ||
                 labels->at(u, v + 1) != l;
        }
        if (edge) {
          for (int d = -1; d <= 0; ++d) {
            Put(&img, u + d, v, 255, 255, 255);
            Put(&img, u, v + d, 255, 255, 255);
          }
        }
      }
    }
  }
  return img;
}

RasterImage PatrolPreview(const OccupancyMap& map, const std::vector<Eigen::Vector2d>& path,
                          const std::vector<PersonLocation>& people, int scale) {
  RasterImage img;
  img.width = map.width * scale;
  img.height = map.height * scale;
  img.channels = 3;
  img.bit_depth = 8;
  img.max_value = 255;
  img.samples.assign(static_cast<size_t>(img.width) * img.height * 3, 0);
  for (int r = 0; r < map.height; ++r) {
    for (int c = 0; c < map.width; ++c) {
      const int8_t v = map.at(c, r);
      const uint16_t g = v < 0 ? 160 : (v == 0 ? 255 : 0);
      for (int dy = 0; dy < scale; ++dy) {
        for (int dx = 0; dx < scale; ++dx) {
          Put(&img, c * scale + dx, (map.height - 1 - r) * scale + dy, g, g, g);
        }
      }
    }
  }
  auto to_px = [&](double x, double y, double* px, double* py) {
    *px = (x - map.origin_x) / map.resolution * scale;
    *py = img.height - (y - map.origin_y) / map.resolution * scale;
  };
  for (const auto& p : people) {
    double px, py;
    to_px(p.x, p.y, &px, &py);
    const double rad = 1.0 / map.resolution * scale;
    for (int k = 0; k < 360; ++k) {
      const double a = k * M_PI / 180;
      Put(&img, static_cast<int>(px + rad * std::cos(a)), static_cast<int>(py + rad * std::sin(a)), 220, 0, 0);
    }
    for (int dy = -4; dy <= 4; ++dy) {
      for (int dx = -4; dx <= 4; ++dx) {
        if (dx * dx + dy * dy <= 16) Put(&img, static_cast<int>(px) + dx, static_cast<int>(py) + dy, 220, 0, 0);
      }
    }
  }
  for (size_t i = 1; i < path.size(); ++i) {
    double x0, y0, x1, y1;
    to_px(path[i - 1].x(), path[i - 1].y(), &x0, &y0);
    to_px(path[i].x(), path[i].y(), &x1, &y1);
    const int n = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int k = 0; k <= n; ++k) {
      const double s = static_cast<double>(k) / n;
      Put(&img, static_cast<int>(x0 + s * (x1 - x0)), static_cast<int>(y0 + s * (y1 - y0)), 30, 80, 230);
    }
  }
  if (!path.empty()) {
    double px, py;
    to_px(path[0].x(), path[0].y(), &px, &py);
    for (int dy = -3; dy <= 3; ++dy) {
      for (int dx = -3; dx <= 3; ++dx) Put(&img, static_cast<int>(px) + dx, static_cast<int>(py) + dy, 0, 180, 0);
    }
  }
  return img;
}

}  // namespace floorwatch::sim
