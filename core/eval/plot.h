// A small line-plot renderer writing PNGs (precision-recall curves), with a
// built-in 5x7 bitmap font so that axes and legend are labelled without a
// font library.
//
//   PlotSeries sv{"SINGLE-VIEW", {0, 120, 255}, {{0.1, 0.95}, {0.7, 0.9}}};
//   FW_RETURN_IF_ERROR(WriteLinePlot("pr.png", "PRECISION-RECALL", "RECALL", "PRECISION", {sv}));
#ifndef FLOORWATCH_CORE_EVAL_PLOT_H_
#define FLOORWATCH_CORE_EVAL_PLOT_H_

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/status.h"

namespace floorwatch {

struct PlotSeries {
  std::string name;                  // upper-case letters, digits, space, - . / ( ) :
  std::array<uint8_t, 3> rgb;
  std::vector<Eigen::Vector2d> points;  // (x, y) in [0, 1] x [0, 1]
};

// A 640x480 plot of the unit square with ticks every 0.1. Lowercase text is
// drawn as uppercase.
absl::Status WriteLinePlot(const std::string& path, const std::string& title,
                           const std::string& x_label, const std::string& y_label,
                           const std::vector<PlotSeries>& series);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_EVAL_PLOT_H_
