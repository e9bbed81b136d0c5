// The picture of a patrol a person looks at after the demo: the occupancy
// map (white free, black occupied, grey unknown), the robot's path (blue,
// start in green), the ground-truth fallen people when known (red dot with
// the 1 m matching circle), single-view detections kept by the map check
// (orange dots) and rejected by it (violet crosses), and the validated
// people (green squares).
#ifndef FLOORWATCH_CLIENT_PATROL_PNG_H_
#define FLOORWATCH_CLIENT_PATROL_PNG_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/status.h"
#include "core/io/map_io.h"
#include "core/io/text_formats.h"

namespace floorwatch::cli {

struct PatrolPicture {
  std::vector<Eigen::Vector2d> path;       // camera positions, map frame
  std::vector<PersonLocation> truth;       // may be empty
  std::vector<Eigen::Vector2d> kept;       // detections that passed the map check
  std::vector<Eigen::Vector2d> rejected;   // detections the map check rejected
  std::vector<Eigen::Vector2d> validated;  // validated people
};

// Writes an RGB PNG, `scale` pixels per map cell.
absl::Status WritePatrolPng(const std::string& path, const OccupancyMap& map,
                            const PatrolPicture& picture, int scale = 4);

}  // namespace floorwatch::cli

#endif  // FLOORWATCH_CLIENT_PATROL_PNG_H_
