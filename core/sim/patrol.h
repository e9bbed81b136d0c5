// Robot patrols for the simulator: a collision-free path through the free
// space of an obstacle grid (waypoints joined by A* on the inflated grid,
// shortened by line of sight), driven as a differential robot would — turn
// in place towards the next point, drive straight at 0.2-0.5 m/s, pause at
// waypoints — and sampled at the frame rate. Also the camera pose of a
// robot state.
//
//   OccupancyMap grid = BuildObstacleGrid(scene, 0.05, 1.4);
//   FW_ASSIGN_OR_RETURN(PatrolPlan plan, PlanPatrol(grid, people_xy, options.patrol(), 300, &rng));
//   Pose T = CameraPose(plan.states[0], 1.16, 0.0, 0.0);
#ifndef FLOORWATCH_CORE_SIM_PATROL_H_
#define FLOORWATCH_CORE_SIM_PATROL_H_

#include <vector>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/geometry/types.h"
#include "core/io/map_io.h"
#include "core/sim/random.h"
#include "floorwatch/v1/sim_options.pb.h"

namespace floorwatch::sim {

// The robot base on the floor: map-frame position (m), heading (rad, 0 =
// +x), time (s), and whether it is driving (false while turning or paused).
struct RobotState {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  bool driving = false;
};

struct PatrolPlan {
  std::vector<RobotState> states;             // one per frame
  std::vector<Eigen::Vector2d> waypoints;     // in visiting order
  std::vector<Eigen::Vector2d> path;          // the driven polyline
};

// Cells of `grid` with value > 0 (or unknown) are obstacles; they are
// inflated by the robot radius. Waypoints alternate between places 1.2-3 m
// from the points of interest (the people) and random free places; at a
// point of interest's waypoint the robot turns to face it before pausing.
// FAILED_PRECONDITION when the free space is too small to patrol.
absl::StatusOr<PatrolPlan> PlanPatrol(const OccupancyMap& grid,
                                      const std::vector<Eigen::Vector2d>& points_of_interest,
                                      const v1::SimPatrolOptions& options, int frames, Rng* rng);

// T_map_camera of a level camera mounted `height_m` above the base, looking
// forward, with the given pitch (negative = down) and roll, degrees. Optical
// frame: x right, y down, z forward.
Pose CameraPose(double x, double y, double yaw, double height_m, double pitch_deg, double roll_deg);
inline Pose CameraPose(const RobotState& s, double height_m, double pitch_deg, double roll_deg) {
  return CameraPose(s.x, s.y, s.yaw, height_m, pitch_deg, roll_deg);
}

// The grid with obstacles grown by `radius_m` (value 100), free cells 0.
OccupancyMap InflateObstacles(const OccupancyMap& grid, double radius_m);

}  // namespace floorwatch::sim

#endif  // FLOORWATCH_CORE_SIM_PATROL_H_
