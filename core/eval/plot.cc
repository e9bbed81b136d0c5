#include "core/eval/plot.h"

#include <cctype>
#include <cmath>
#include <map>

#include "absl/strings/str_format.h"
#include "core/io/image_io.h"

namespace floorwatch {
namespace {

// 5x7 glyphs, one byte per row, bit 4 = leftmost column.
const std::map<char, std::array<uint8_t, 7>>& Font() {
  static const auto* font = new std::map<char, std::array<uint8_t, 7>>{
      {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}}, {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
      {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}}, {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
      {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}}, {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
      {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}}, {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
      {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}}, {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
      {'A', {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}}, {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
      {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}}, {'D', {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}},
      {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}}, {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
      {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}}, {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
      {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}}, {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
      {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}}, {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
      {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}}, {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
      {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
      {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}}, {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
      {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}}, {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
      {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
      {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}}, {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
      {'Y', {0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04}}, {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
      {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}}, {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
      {'/', {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}}, {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}},
      {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}}, {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},
      {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}}, {'=', {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},
  };
  return *font;
}

class Canvas {
 public:
  Canvas(int w, int h) : img_() {
    img_.width = w;
    img_.height = h;
    img_.channels = 3;
    img_.samples.assign(static_cast<size_t>(w) * h * 3, 255);
  }
  void Set(int x, int y, const std::array<uint8_t, 3>& c) {
    if (x < 0 || y < 0 || x >= img_.width || y >= img_.height) return;
    const size_t i = (static_cast<size_t>(y) * img_.width + x) * 3;
    for (int k = 0; k < 3; ++k) img_.samples[i + k] = c[k];
  }
  void Line(double x0, double y0, double x1, double y1, const std::array<uint8_t, 3>& c, int thick = 1) {
    const int n = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
      const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
      for (int dx = -(thick / 2); dx <= thick / 2; ++dx) {
        for (int dy = -(thick / 2); dy <= thick / 2; ++dy) Set(x + dx, y + dy, c);
      }
    }
  }
  // Text at (x, y) top-left, `scale` pixels per font pixel; vertical when `up`.
  void Text(int x, int y, const std::string& s, int scale, const std::array<uint8_t, 3>& c, bool up = false) {
    int pen = 0;
    for (char ch : s) {
      const char u = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      auto it = Font().find(u);
      if (it != Font().end()) {
        for (int row = 0; row < 7; ++row) {
          for (int col = 0; col < 5; ++col) {
            if (!(it->second[row] >> (4 - col) & 1)) continue;
            for (int a = 0; a < scale; ++a) {
              for (int b = 0; b < scale; ++b) {
                const int px = (pen + col) * scale + a, py = row * scale + b;
                if (up) {
                  Set(x + py, y - px, c);
                } else {
                  Set(x + px, y + py, c);
                }
              }
            }
          }
        }
      }
      pen += 6;
    }
  }
  static int TextWidth(const std::string& s, int scale) { return static_cast<int>(s.size()) * 6 * scale; }
  const RasterImage& image() const { return img_; }

 private:
  RasterImage img_;
};

}  // namespace

absl::Status WriteLinePlot(const std::string& path, const std::string& title,
                           const std::string& x_label, const std::string& y_label,
                           const std::vector<PlotSeries>& series) {
  constexpr int kW = 640, kH = 480, kLeft = 70, kRight = 20, kTop = 40, kBottom = 60;
  Canvas c(kW, kH);
  const std::array<uint8_t, 3> black{0, 0, 0}, grid{225, 225, 225};
  const double pw = kW - kLeft - kRight, ph = kH - kTop - kBottom;
  auto X = [&](double v) { return kLeft + v * pw; };
  auto Y = [&](double v) { return kTop + (1.0 - v) * ph; };
  for (int i = 0; i <= 10; ++i) {
    const double v = i / 10.0;
    c.Line(X(v), Y(0), X(v), Y(1), grid);
    c.Line(X(0), Y(v), X(1), Y(v), grid);
    const std::string label = absl::StrFormat("%.1f", v);
    c.Text(static_cast<int>(X(v)) - Canvas::TextWidth(label, 1) / 2, static_cast<int>(Y(0)) + 6, label, 1, black);
    c.Text(static_cast<int>(X(0)) - Canvas::TextWidth(label, 1) - 6, static_cast<int>(Y(v)) - 3, label, 1, black);
  }
  c.Line(X(0), Y(0), X(1), Y(0), black);
  c.Line(X(0), Y(0), X(0), Y(1), black);
  c.Line(X(1), Y(0), X(1), Y(1), black);
  c.Line(X(0), Y(1), X(1), Y(1), black);
  c.Text((kW - Canvas::TextWidth(title, 2)) / 2, 10, title, 2, black);
  c.Text(static_cast<int>(X(0.5)) - Canvas::TextWidth(x_label, 2) / 2, kH - 30, x_label, 2, black);
  c.Text(12, static_cast<int>(Y(0.5)) + Canvas::TextWidth(y_label, 2) / 2, y_label, 2, black, true);
  int legend_y = kTop + 10;
  for (const PlotSeries& s : series) {
    for (size_t i = 1; i < s.points.size(); ++i) {
      c.Line(X(s.points[i - 1].x()), Y(s.points[i - 1].y()), X(s.points[i].x()), Y(s.points[i].y()), s.rgb, 3);
    }
    for (const auto& p : s.points) c.Line(X(p.x()) - 2, Y(p.y()), X(p.x()) + 2, Y(p.y()), s.rgb, 3);
    const int lx = static_cast<int>(X(0.05));
    c.Line(lx, legend_y + 7, lx + 24, legend_y + 7, s.rgb, 5);
    c.Text(lx + 32, legend_y, s.name, 2, black);
    legend_y += 24;
  }
  return WritePng(path, c.image());
}

}  // namespace floorwatch
