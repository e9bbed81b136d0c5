// Procedural indoor scenes for the simulator, all from a seed: the shell
// (floor, walls with doors, ceiling), furniture, hard negatives on the floor,
// upright people (standing, sitting: label 0) and fallen people (label =
// their id in people.txt), plus the occupancy map a robot's SLAM would
// have of the static part.
//
// Map frame: z up, floor z = 0, metres. Environments:
//   kLabA      large (about 10 x 8 m) sparse laboratory: desks, cabinets,
//              pillars, a workbench, a planter; the full sensor range.
//   kLabB      small cluttered domestic room (about 6 x 5 m): sofa,
//              coffee and dining tables with chairs, shelves, a bed, glass
//              cabinets and a glass door (noisy returns).
//   kApartment 2 to 4 rooms with doorways (living room, bedroom, kitchen,
//              study), furnished by room type.
//
//   FW_ASSIGN_OR_RETURN(BodyModel body, BodyModel::Load(dir));
//   Rng rng(seed);
//   std::vector<FallenSpec> fallen = {RandomFallenSpec(options, &rng)};
//   FW_ASSIGN_OR_RETURN(Scene scene, BuildScene(EnvironmentKind::kLabB, options, body,
//                                               fallen, seed));
//   Renderer r;  AddSceneToRenderer(scene, &r);  r.Commit();
//   OccupancyMap map = BuildStaticMap(scene, 0.05, options.patrol());
#ifndef FLOORWATCH_CORE_SIM_SCENE_H_
#define FLOORWATCH_CORE_SIM_SCENE_H_

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "absl/status/statusor.h"
#include "core/io/map_io.h"
#include "core/io/text_formats.h"
#include "core/sim/body.h"
#include "core/sim/mesh.h"
#include "core/sim/random.h"
#include "core/sim/renderer.h"
#include "floorwatch/v1/sim_options.pb.h"

namespace floorwatch::sim {

enum class EnvironmentKind { kLabA, kLabB, kApartment };
const char* EnvironmentName(EnvironmentKind kind);

enum class ObjectKind {
  kStructure,      // floor, walls, ceiling, door frames: in the map
  kFurniture,      // static furniture: in the map
  kMovable,        // floor clutter (hard negatives): not in the map
  kUprightPerson,  // standing / sitting people: not in the map, label 0
  kFallenPerson,   // people on the floor: not in the map, label = id
};

// A convex polygon (counter-clockwise, map frame) and the height range of
// the geometry above it.
struct Footprint {
  std::vector<Eigen::Vector2d> polygon;
  double z_min = 0.0;
  double z_max = 0.0;
};

struct SceneObject {
  std::string name;
  ObjectKind kind = ObjectKind::kFurniture;
  Material material = Material::kDiffuse;
  uint16_t label = 0;
  SurfaceRelief relief;  // static bumps (mesh.h); none by default
  bool tipped = false;   // floor clutter lying on its side or leaning
  bool dressing = false; // put on furniture by scene.furniture_dressing_probability
  TriangleMesh mesh;
  std::vector<Footprint> footprints;
};

// A fallen person to place: shape, pose, clothes.
struct FallenSpec {
  BodyShape shape;
  BodyPose pose = BodyPose::kSupineStraight;
  bool dark_clothes = false;
};
// Height, girth and clothes from the body options, pose uniform over the
// 15 floor poses.
FallenSpec RandomFallenSpec(const v1::SimOptions& options, Rng* rng);

struct Scene {
  std::string name;
  EnvironmentKind kind = EnvironmentKind::kLabB;
  std::vector<SceneObject> objects;
  std::vector<Eigen::AlignedBox2d> free_areas;  // the rooms' floor inside the walls (and doorways)
  Eigen::AlignedBox2d bounds;                   // everything, walls included
  std::vector<PersonLocation> people;           // fallen people: id and floor centroid
  std::vector<BodyPose> people_poses;           // pose of each entry of `people`
};

// Builds a scene of `kind` with the given fallen people (ids 1..n in order;
// a person that cannot be placed after many tries is left out, so
// scene.people may be shorter). INVALID_ARGUMENT for contradictory options.
absl::StatusOr<Scene> BuildScene(EnvironmentKind kind, const v1::SimOptions& options,
                                 const BodyModel& body, const std::vector<FallenSpec>& fallen,
                                 uint64_t seed);

// Adds every object to the renderer (material and label per object).
void AddSceneToRenderer(const Scene& scene, Renderer* renderer);

// The static occupancy map: cells whose centre lies in the footprint of a
// structure or furniture object with geometry between map_min_height_m and
// map_max_height_m are occupied (100); other cells of the free areas are
// free (0); the rest is unknown (-1). People and movable objects are not in
// it. 0.5 m margin around the scene bounds.
OccupancyMap BuildStaticMap(const Scene& scene, double resolution,
                            const v1::SimPatrolOptions& patrol);

// The grid a robot plans on: 100 where any object (people and clutter
// included) below `max_height_m` stands or where the map is unknown, else 0.
// Not inflated.
OccupancyMap BuildObstacleGrid(const Scene& scene, double resolution, double max_height_m);

// Marks every cell whose centre is inside `fp` (and the cell of its
// centroid) with `value`.
void RasterizeFootprint(const Footprint& fp, int8_t value, OccupancyMap* map);

}  // namespace floorwatch::sim

#endif  // FLOORWATCH_CORE_SIM_SCENE_H_
