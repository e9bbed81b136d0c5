// Bodies, scenes, maps, patrols and whole sequences of the simulator.
#include <algorithm>
#include <cmath>
#include <set>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <iterator>
#include <memory>

#include <gtest/gtest.h>

#include "core/io/sequence.h"
#include "core/sim/body.h"
#include "core/sim/generator.h"
#include "core/sim/patrol.h"
#include "core/sim/scene.h"
#include "core/sim/sensor.h"

namespace floorwatch::sim {
namespace {

namespace fs = std::filesystem;

const BodyModel& Body() {
  static const BodyModel* body = [] {
    auto b = BodyModel::Load(std::string(FLOORWATCH_SHARED_DIR) + "/data/meshes/makehuman");
    EXPECT_TRUE(b.ok()) << b.status();
    return new BodyModel(std::move(*b));
  }();
  return *body;
}

// A small camera (1/4 of the Kinect v2 per axis) to keep the tests fast.
v1::SimOptions SmallOptions() {
  v1::SimOptions o;
  auto* s = o.mutable_sensor();
  s->set_width(128);
  s->set_height(106);
  s->set_fx(365.5 / 4);
  s->set_fy(365.5 / 4);
  s->set_cx(63.5);
  s->set_cy(52.6);
  return o;
}

TEST(BodyTest, StandingBodyHasTheRequestedHeight) {
  for (double h : {1.45, 1.95}) {
    const TriangleMesh m = Body().Posed({h, 1.0}, NominalAngles(BodyPose::kStanding));
    const auto b = m.Bounds();
    EXPECT_NEAR(b.min().z(), 0.0, 1e-5);
    EXPECT_NEAR(b.max().z(), h, 0.06 * h);
  }
}

TEST(BodyTest, GirthWidensTheBody) {
  const auto thin = Body().Posed({1.7, 0.85}, NominalAngles(BodyPose::kSupineArmsBySide)).Bounds();
  const auto wide = Body().Posed({1.7, 1.3}, NominalAngles(BodyPose::kSupineArmsBySide)).Bounds();
  EXPECT_GT(wide.sizes().y(), thin.sizes().y() * 1.2);
  EXPECT_GT(wide.sizes().z(), thin.sizes().z() * 1.2);
}

TEST(BodyTest, LyingPosesRestOnTheFloorAndStayLow) {
  Rng rng(3);
  for (BodyPose p : FloorPoses()) {
    if (p == BodyPose::kHalfSitting) continue;
    const JointAngles a = PerturbAngles(NominalAngles(p), 8.0, &rng);
    const auto b = Body().Posed({1.75, 1.0}, a).Bounds();
    EXPECT_NEAR(b.min().z(), 0.0, 1e-5) << BodyPoseName(p);
    EXPECT_LT(b.max().z(), 0.85) << BodyPoseName(p);
    EXPECT_GT(b.sizes().head<2>().maxCoeff(), 0.8) << BodyPoseName(p);
  }
}

TEST(BodyTest, ArmsUpIsLongerThanArmsBySide) {
  const auto up = Body().Posed({1.7, 1.0}, NominalAngles(BodyPose::kSupineArmsUp)).Bounds();
  const auto side = Body().Posed({1.7, 1.0}, NominalAngles(BodyPose::kSupineArmsBySide)).Bounds();
  EXPECT_GT(up.sizes().x(), side.sizes().x() + 0.15);  // head towards +x: hands beyond it
}

TEST(BodyTest, PaddingBellyAndBulgesMoveTheSurfaceAlongItsNormals) {
  const JointAngles a = NominalAngles(BodyPose::kSupineArmsBySide);
  const TriangleMesh base = Body().Posed({1.7, 1.0}, a);
  // All offsets 0: the base mesh, vertex for vertex.
  BodyShape same{1.7, 1.0};
  same.bulge_seed = 99;
  const TriangleMesh again = Body().Posed(same, a);
  ASSERT_EQ(again.vertices.size(), base.vertices.size());
  for (size_t i = 0; i < base.vertices.size(); i += 97) EXPECT_EQ(again.vertices[i], base.vertices[i]);

  // 3 cm of padding: lying on the back, the body is about 6 cm thicker
  // (front and back) and wider; no vertex moves much more than 3 cm from
  // where it was, relative to the body's (re-centred) position.
  BodyShape padded{1.7, 1.0};
  padded.padding_m = 0.03;
  const auto b0 = base.Bounds(), b1 = Body().Posed(padded, a).Bounds();
  EXPECT_NEAR(b1.sizes().z() - b0.sizes().z(), 0.06, 0.015);
  EXPECT_NEAR(b1.sizes().y() - b0.sizes().y(), 0.06, 0.02);
  EXPECT_NEAR(b1.min().z(), 0.0, 1e-5);  // still on the floor

  // A belly: on the back, the front of the torso (up) rises, by up to
  // belly_m where it sticks out most (the body's top was the chest); the
  // length does not change.
  BodyShape belly{1.7, 1.0};
  belly.belly_m = 0.1;
  const TriangleMesh bm = Body().Posed(belly, a);
  EXPECT_GT(bm.Bounds().sizes().z() - b0.sizes().z(), 0.03);
  EXPECT_LT(bm.Bounds().sizes().z() - b0.sizes().z(), 0.1 + 1e-3);
  EXPECT_NEAR(bm.Bounds().sizes().x(), b0.sizes().x(), 0.01);

  // Bulges: every vertex moves by at most bulge_m, a different seed gives
  // a different body, the same seed the same.
  BodyShape bumpy{1.7, 1.0};
  bumpy.bulge_m = 0.02;
  bumpy.bulge_seed = 5;
  const TriangleMesh u1 = Body().Posed(bumpy, a), u1b = Body().Posed(bumpy, a);
  bumpy.bulge_seed = 6;
  const TriangleMesh u2 = Body().Posed(bumpy, a);
  // The re-centring shift differs a little between bodies; compare the
  // vertex offsets after removing their mean.
  Eigen::Vector3f mean1 = Eigen::Vector3f::Zero();
  for (size_t i = 0; i < base.vertices.size(); ++i) mean1 += u1.vertices[i] - base.vertices[i];
  mean1 /= static_cast<float>(base.vertices.size());
  double max_move = 0, diff12 = 0;
  for (size_t i = 0; i < base.vertices.size(); ++i) {
    max_move = std::max<double>(max_move, (u1.vertices[i] - base.vertices[i] - mean1).norm());
    diff12 += (u1.vertices[i] - u2.vertices[i]).norm();
    ASSERT_EQ(u1.vertices[i], u1b.vertices[i]);
  }
  EXPECT_LT(max_move, 0.02 + 0.01);
  EXPECT_GT(max_move, 0.005);
  EXPECT_GT(diff12 / static_cast<double>(base.vertices.size()), 0.002);
}

TEST(SceneTest, BodyBuildIsItsOwnStreamAndBadRangesAreRefused) {
  v1::SimOptions plain;
  v1::SimOptions built = plain;
  built.mutable_body()->set_max_padding_m(0.03);
  built.mutable_body()->set_max_belly_m(0.1);
  built.mutable_body()->set_max_bulge_m(0.02);
  Rng r1(11), r2(11);
  double padding = 0;
  for (int i = 0; i < 50; ++i) {
    const FallenSpec a = RandomFallenSpec(plain, &r1), b = RandomFallenSpec(built, &r2);
    EXPECT_EQ(a.shape.height_m, b.shape.height_m);
    EXPECT_EQ(a.shape.girth, b.shape.girth);
    EXPECT_EQ(a.pose, b.pose);
    EXPECT_EQ(a.shape.padding_m, 0.0);
    EXPECT_GE(b.shape.padding_m, 0.0);
    EXPECT_LE(b.shape.padding_m, 0.03);
    EXPECT_LE(b.shape.belly_m, 0.1);
    EXPECT_LE(b.shape.bulge_m, 0.02);
    padding += b.shape.padding_m;
  }
  EXPECT_EQ(r1.Next(), r2.Next());  // the main stream is where it was
  EXPECT_NEAR(padding / 50, 0.015, 0.005);

  built.mutable_body()->set_max_bulge_m(0.2);
  EXPECT_EQ(BuildScene(EnvironmentKind::kLabB, built, Body(), {}, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
  built.mutable_body()->set_max_bulge_m(0.02);
  built.mutable_body()->set_max_padding_m(-0.01);
  EXPECT_EQ(BuildScene(EnvironmentKind::kLabB, built, Body(), {}, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(SceneTest, MapCellsMatchTheFootprintsOfTheStaticObjects) {
  const v1::SimOptions o = SmallOptions();
  auto scene = BuildScene(EnvironmentKind::kLabB, o, Body(), {}, 5);
  ASSERT_TRUE(scene.ok()) << scene.status();
  // The default is a laser-like map: geometry between 0.05 and 0.4 m.
  EXPECT_EQ(o.patrol().map_max_height_m(), 0.4);
  const OccupancyMap map = BuildStaticMap(*scene, 0.05, o.patrol());
  int furniture_cells = 0;
  for (const auto& obj : scene->objects) {
    const bool static_obj = obj.kind == ObjectKind::kStructure || obj.kind == ObjectKind::kFurniture;
    for (const auto& fp : obj.footprints) {
      if (fp.z_max < 0.05 || fp.z_min > 0.4) continue;
      OccupancyMap mine = map;
      std::fill(mine.data.begin(), mine.data.end(), 0);
      RasterizeFootprint(fp, 1, &mine);
      for (size_t i = 0; i < mine.data.size(); ++i) {
        if (!mine.data[i]) continue;
        if (static_obj) {
          ASSERT_EQ(map.data[i], OccupancyMap::kOccupied) << obj.name;
          ++furniture_cells;
        }
      }
    }
  }
  EXPECT_GT(furniture_cells, 200);
  // Inside the room away from every footprint: free; outside the walls: unknown.
  const auto& room = scene->free_areas[0];
  int free_cells = 0;
  for (int r = 0; r < map.height; ++r) {
    for (int c = 0; c < map.width; ++c) {
      const Eigen::Vector2d p = map.CellCenter(c, r);
      if (!room.contains(p)) {
        if (p.x() < scene->bounds.min().x() - 0.06 || p.y() < scene->bounds.min().y() - 0.06 ||
            p.x() > scene->bounds.max().x() + 0.06 || p.y() > scene->bounds.max().y() + 0.06) {
          ASSERT_EQ(map.at(c, r), OccupancyMap::kUnknown);
        }
        continue;
      }
      free_cells += map.at(c, r) == OccupancyMap::kFree;
    }
  }
  EXPECT_GT(free_cells, 0.3 * room.volume() / (0.05 * 0.05));
}

// Table tops (furniture geometry only above 0.4 m) are free in the default
// map and occupied with map_max_height_m 1.0, and the map does not change
// the scene: the same seed places the same people either way.
TEST(SceneTest, TableTopsAreInTheMapOnlyWhenAskedAndTheSceneDoesNotDependOnIt) {
  v1::SimOptions laser = SmallOptions();
  v1::SimOptions tops = laser;
  tops.mutable_patrol()->set_map_max_height_m(1.0);
  Rng rng_a(4), rng_b(4);
  const std::vector<FallenSpec> specs_a = {RandomFallenSpec(laser, &rng_a), RandomFallenSpec(laser, &rng_a),
                                           RandomFallenSpec(laser, &rng_a)};
  const std::vector<FallenSpec> specs_b = {RandomFallenSpec(tops, &rng_b), RandomFallenSpec(tops, &rng_b),
                                           RandomFallenSpec(tops, &rng_b)};
  auto a = BuildScene(EnvironmentKind::kLabB, laser, Body(), specs_a, 5);
  auto b = BuildScene(EnvironmentKind::kLabB, tops, Body(), specs_b, 5);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->people.size(), 3u);
  ASSERT_EQ(a->people.size(), b->people.size());
  for (size_t i = 0; i < a->people.size(); ++i) {
    EXPECT_EQ(a->people[i].x, b->people[i].x);
    EXPECT_EQ(a->people[i].y, b->people[i].y);
  }
  ASSERT_EQ(a->objects.size(), b->objects.size());
  const OccupancyMap map_laser = BuildStaticMap(*a, 0.05, laser.patrol());
  const OccupancyMap map_tops = BuildStaticMap(*a, 0.05, tops.patrol());
  // Cells under high geometry only: occupied with the tops, free without.
  int top_cells = 0, free_in_laser = 0;
  for (size_t i = 0; i < map_tops.data.size(); ++i) {
    if (map_tops.data[i] != OccupancyMap::kOccupied || map_laser.data[i] == OccupancyMap::kOccupied) continue;
    ++top_cells;
    free_in_laser += map_laser.data[i] == OccupancyMap::kFree;
  }
  EXPECT_GT(top_cells, 50);  // Lab B has tables and desks
  EXPECT_EQ(free_in_laser, top_cells);
  // Everything the laser map holds, the map with the tops holds too.
  for (size_t i = 0; i < map_laser.data.size(); ++i) {
    if (map_laser.data[i] == OccupancyMap::kOccupied) {
      ASSERT_EQ(map_tops.data[i], OccupancyMap::kOccupied);
    }
  }
}

TEST(SceneTest, FallenPeopleAreNotInTheMapButHaveIds) {
  const v1::SimOptions o = SmallOptions();
  Rng rng(9);
  std::vector<FallenSpec> specs = {RandomFallenSpec(o, &rng), RandomFallenSpec(o, &rng)};
  auto scene = BuildScene(EnvironmentKind::kLabA, o, Body(), specs, 6);
  ASSERT_TRUE(scene.ok()) << scene.status();
  ASSERT_EQ(scene->people.size(), 2u);
  const OccupancyMap map = BuildStaticMap(*scene, 0.05, o.patrol());
  for (const auto& p : scene->people) {
    EXPECT_GE(p.id, 1);
    // Not every person cell is free (tucked under tables), but their centroid
    // is not on a wall and the map was not changed by them.
    EXPECT_NE(map.ValueAt(p.x, p.y), OccupancyMap::kUnknown);
  }
  for (const auto& obj : scene->objects) {
    if (obj.kind == ObjectKind::kFallenPerson) {
      EXPECT_GE(obj.label, 1);
    } else {
      EXPECT_EQ(obj.label, 0) << obj.name;
    }
  }
}

TEST(SceneTest, FallenPeopleKeepTheirClearanceFromEachOther) {
  v1::SimOptions o = SmallOptions();
  const double clearance = o.scene().fallen_clearance_m();
  ASSERT_GE(clearance, 1.0);  // the detector's clustering distance
  for (uint64_t seed : {3, 4, 5}) {
    Rng rng(seed);
    std::vector<FallenSpec> specs;
    for (int i = 0; i < 4; ++i) specs.push_back(RandomFallenSpec(o, &rng));
    auto scene = BuildScene(EnvironmentKind::kLabB, o, Body(), specs, seed);
    ASSERT_TRUE(scene.ok()) << scene.status();
    std::vector<const SceneObject*> bodies;
    for (const auto& obj : scene->objects) {
      if (obj.kind == ObjectKind::kFallenPerson) bodies.push_back(&obj);
    }
    EXPECT_GE(bodies.size(), 3u) << "seed " << seed;
    for (size_t i = 0; i < bodies.size(); ++i) {
      for (size_t j = i + 1; j < bodies.size(); ++j) {
        double gap = 1e9;
        for (size_t a = 0; a < bodies[i]->mesh.vertices.size(); a += 7) {
          for (size_t b = 0; b < bodies[j]->mesh.vertices.size(); b += 7) {
            gap = std::min(gap, static_cast<double>((bodies[i]->mesh.vertices[a].head<2>() -
                                                     bodies[j]->mesh.vertices[b].head<2>())
                                                        .norm()));
          }
        }
        // The clearance is kept on a 5 cm grid.
        EXPECT_GE(gap, clearance - 0.1) << "seed " << seed << " people " << i << ", " << j;
      }
    }
  }
  // 0 lets bodies touch; a negative clearance is an error.
  o.mutable_scene()->set_fallen_clearance_m(-1);
  Rng rng(1);
  EXPECT_EQ(BuildScene(EnvironmentKind::kLabB, o, Body(), {RandomFallenSpec(o, &rng)}, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(SceneTest, FurnitureClutterAndPeopleGetReliefButNotTheRoomOrGlass) {
  v1::SimOptions o = SmallOptions();
  Rng rng(2);
  std::set<std::string> clutter;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    auto scene = BuildScene(EnvironmentKind::kApartment, o, Body(), {RandomFallenSpec(o, &rng)}, seed);
    ASSERT_TRUE(scene.ok()) << scene.status();
    for (const auto& obj : scene->objects) {
      if (obj.kind == ObjectKind::kMovable) clutter.insert(obj.name);
      if (obj.kind == ObjectKind::kStructure || obj.material == Material::kGlass) {
        EXPECT_EQ(obj.relief.amplitude_m, 0.0f) << obj.name;
        continue;
      }
      EXPECT_GE(obj.relief.amplitude_m, 1e-3f * o.scene().min_relief_mm()) << obj.name;
      EXPECT_LE(obj.relief.amplitude_m, 2e-3f * o.scene().max_relief_mm() + 1e-6f) << obj.name;
      EXPECT_GE(obj.relief.wavelength_m, o.scene().min_relief_wavelength_m() - 1e-6) << obj.name;
      EXPECT_LE(obj.relief.wavelength_m, o.scene().max_relief_wavelength_m() + 1e-6) << obj.name;
    }
  }
  // Twelve apartments show most of the 17 kinds of floor clutter.
  EXPECT_GE(clutter.size(), 12u);
  o.mutable_scene()->set_min_relief_mm(5);
  o.mutable_scene()->set_max_relief_mm(2);
  EXPECT_EQ(BuildScene(EnvironmentKind::kLabB, o, Body(), {}, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
}

// Soft things sag (a broad relief), hard ones do not; bodies half as deep.
TEST(SceneTest, SoftThingsSagAndHardOnesDoNot) {
  v1::SimOptions o = SmallOptions();
  Rng rng(3);
  int soft = 0, hard = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    auto scene = BuildScene(EnvironmentKind::kApartment, o, Body(), {RandomFallenSpec(o, &rng)}, seed);
    ASSERT_TRUE(scene.ok()) << scene.status();
    for (const auto& obj : scene->objects) {
      const bool body = obj.kind == ObjectKind::kFallenPerson || obj.kind == ObjectKind::kUprightPerson;
      if (obj.name == "sofa" || obj.name == "bed" || obj.name == "bean_bag" || body) {
        ++soft;
        EXPECT_GE(obj.relief.sag_amplitude_m, 1e-3f * o.scene().min_sag_mm() * (body ? 0.5f : 1.0f) - 1e-6f)
            << obj.name;
        EXPECT_LE(obj.relief.sag_amplitude_m, 1e-3f * o.scene().max_sag_mm() + 1e-6f) << obj.name;
        EXPECT_GE(obj.relief.sag_wavelength_m, o.scene().min_sag_wavelength_m() - 1e-6) << obj.name;
      } else if (obj.name == "boxes" || obj.name == "bin" || obj.kind == ObjectKind::kStructure) {
        ++hard;
        EXPECT_EQ(obj.relief.sag_amplitude_m, 0.0f) << obj.name;
      }
    }
  }
  EXPECT_GT(soft, 6);
  EXPECT_GT(hard, 6);
  o.mutable_scene()->set_min_sag_mm(0);  // off: nothing sags
  o.mutable_scene()->set_max_sag_mm(0);
  auto scene = BuildScene(EnvironmentKind::kApartment, o, Body(), {RandomFallenSpec(o, &rng)}, 1);
  ASSERT_TRUE(scene.ok());
  for (const auto& obj : scene->objects) EXPECT_EQ(obj.relief.sag_amplitude_m, 0.0f) << obj.name;
  o.mutable_scene()->set_min_sag_mm(3);  // min > max (0)
  EXPECT_EQ(BuildScene(EnvironmentKind::kLabB, o, Body(), {}, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
}

// scene.furniture_dressing_probability puts things on sofas, beds, shelves
// and tables: each is its own object on (or hanging just over) a piece of
// furniture, the soft ones with soft relief, and the rest of the scene is
// what it is without them.
TEST(SceneTest, FurnitureDressingAddsThingsOnFurnitureAndChangesNothingElse) {
  const v1::SimOptions plain = SmallOptions();
  v1::SimOptions dressed = plain;
  dressed.mutable_scene()->set_furniture_dressing_probability(1.0);
  std::set<std::string> names;
  int items = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    for (EnvironmentKind kind : {EnvironmentKind::kApartment, EnvironmentKind::kLabB}) {
      Rng r1(seed), r2(seed);
      auto a = BuildScene(kind, plain, Body(), {RandomFallenSpec(plain, &r1)}, seed);
      auto b = BuildScene(kind, dressed, Body(), {RandomFallenSpec(dressed, &r2)}, seed);
      ASSERT_TRUE(a.ok() && b.ok());
      std::vector<const SceneObject*> rest;
      for (const auto& o : b->objects) {
        if (!o.dressing) {
          rest.push_back(&o);
          continue;
        }
        ++items;
        names.insert(o.name);
        EXPECT_EQ(o.kind, ObjectKind::kFurniture);
        EXPECT_EQ(o.label, 0);
        EXPECT_TRUE(o.footprints.empty()) << o.name;  // not in the map, no obstacle for placement
        // On a sofa, bed, shelf or table: inside one's box grown by 0.1 m
        // sideways, and up to 0.5 m above it.
        const Eigen::AlignedBox3f box = o.mesh.Bounds();
        EXPECT_GE(box.min().z(), -1e-3f) << o.name;
        bool on = false;
        for (const auto& f : b->objects) {
          if (f.dressing || f.kind != ObjectKind::kFurniture) continue;
          Eigen::AlignedBox3f g = f.mesh.Bounds();
          g.min() -= Eigen::Vector3f(0.1f, 0.1f, 0.0f);
          g.max() += Eigen::Vector3f(0.1f, 0.1f, 0.5f);
          on = on || g.contains(box);
        }
        if (!on) {  // say what it overlaps
          for (const auto& f : b->objects) {
            const Eigen::AlignedBox3f g = f.mesh.Bounds();
            if (g.intersects(box)) {
              std::cerr << "  overlaps " << f.name << " " << g.min().transpose() << " / " << g.max().transpose() << "\n";
            }
          }
        }
        EXPECT_TRUE(on) << o.name << " is not on any furniture: " << box.min().transpose() << " / " << box.max().transpose();
        EXPECT_GT(o.relief.amplitude_m, 0.0f) << o.name;
        const bool soft = o.name == "cushions" || o.name == "throw_pillow" || o.name == "blanket" ||
                          o.name == "clothes_pile";
        EXPECT_EQ(o.relief.sag_amplitude_m > 0.0f, soft) << o.name;
      }
      // Everything else (layout, relief, people) is the plain scene's.
      ASSERT_EQ(rest.size(), a->objects.size()) << "seed " << seed;
      for (size_t i = 0; i < rest.size(); ++i) {
        EXPECT_EQ(rest[i]->name, a->objects[i].name);
        EXPECT_EQ(rest[i]->mesh.vertices.size(), a->objects[i].mesh.vertices.size());
        EXPECT_TRUE(rest[i]->mesh.Bounds().isApprox(a->objects[i].mesh.Bounds())) << rest[i]->name;
        EXPECT_EQ(rest[i]->relief.amplitude_m, a->objects[i].relief.amplitude_m) << rest[i]->name;
        EXPECT_FALSE(a->objects[i].dressing);
      }
      ASSERT_EQ(a->people.size(), b->people.size());
      for (size_t i = 0; i < a->people.size(); ++i) {
        EXPECT_EQ(a->people[i].x, b->people[i].x);
        EXPECT_EQ(a->people[i].y, b->people[i].y);
      }
    }
  }
  EXPECT_GT(items, 30);
  for (const char* n : {"cushions", "throw_pillow", "blanket", "books", "tabletop_items"}) {
    EXPECT_TRUE(names.count(n)) << n << " never appeared";
  }
}

// Some clutter lies tipped over: it rests on the floor, its footprints
// still cover its mesh, and without tipping every piece stands upright.
TEST(SceneTest, SomeClutterIsTippedOverAndStillRestsOnTheFloor) {
  auto tipped_share = [](const v1::SimOptions& o) {
    int tipped = 0, total = 0;
    for (uint64_t seed = 1; seed <= 8; ++seed) {
      auto scene = BuildScene(EnvironmentKind::kApartment, o, Body(), {}, seed);
      EXPECT_TRUE(scene.ok()) << scene.status();
      if (!scene.ok()) return -1.0;
      for (const auto& obj : scene->objects) {
        if (obj.kind != ObjectKind::kMovable || obj.name == "rug") continue;
        const auto b = obj.mesh.Bounds();
        EXPECT_NEAR(b.min().z(), 0.0f, 0.02f) << obj.name;  // on the floor, not in it or floating
        Eigen::AlignedBox2d fp;
        double zmax = 0;
        for (const auto& f : obj.footprints) {
          for (const auto& p : f.polygon) fp.extend(p);
          zmax = std::max(zmax, f.z_max);
        }
        EXPECT_TRUE(fp.contains(Eigen::Vector2d(b.center().x(), b.center().y()))) << obj.name;
        if (obj.tipped) {  // the footprint covers the whole tipped mesh
          const Eigen::AlignedBox2d grown(fp.min() - Eigen::Vector2d::Constant(1e-3),
                                          fp.max() + Eigen::Vector2d::Constant(1e-3));
          EXPECT_TRUE(grown.contains(Eigen::Vector2d(b.min().x(), b.min().y())) &&
                      grown.contains(Eigen::Vector2d(b.max().x(), b.max().y())))
              << obj.name;
          EXPECT_GE(zmax, b.max().z() - 1e-6) << obj.name;
        }
        ++total;
        tipped += obj.tipped;
      }
    }
    return total ? static_cast<double>(tipped) / total : 0.0;
  };
  v1::SimOptions o = SmallOptions();
  const double share = tipped_share(o);
  EXPECT_GT(share, 0.1);
  EXPECT_LT(share, 0.4);
  o.mutable_scene()->set_clutter_tip_probability(0.0);
  EXPECT_EQ(tipped_share(o), 0.0);
  o.mutable_scene()->set_clutter_tip_probability(1.5);
  EXPECT_EQ(BuildScene(EnvironmentKind::kLabB, o, Body(), {}, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(PatrolTest, PathIsCollisionFreeAndSpeedsAreWithinLimits) {
  const v1::SimOptions o = SmallOptions();
  auto scene = BuildScene(EnvironmentKind::kApartment, o, Body(), {}, 8);
  ASSERT_TRUE(scene.ok()) << scene.status();
  const OccupancyMap grid = BuildObstacleGrid(*scene, 0.05, 1.4);
  Rng rng(2);
  auto plan = PlanPatrol(grid, {}, o.patrol(), 600, &rng);
  ASSERT_TRUE(plan.ok()) << plan.status();
  ASSERT_EQ(plan->states.size(), 600u);
  const OccupancyMap inflated = InflateObstacles(grid, o.patrol().robot_radius_m() - 0.06);
  const double dt = 1.0 / o.patrol().frame_rate_hz();
  for (size_t i = 0; i < plan->states.size(); ++i) {
    const auto& s = plan->states[i];
    ASSERT_EQ(inflated.ValueAt(s.x, s.y), 0) << "frame " << i;
    if (i == 0) continue;
    const auto& p = plan->states[i - 1];
    EXPECT_NEAR(s.t - p.t, dt, 1e-9);
    EXPECT_LE(std::hypot(s.x - p.x, s.y - p.y) / dt, o.patrol().max_speed_mps() + 1e-6);
  }
}

// Share of the free floor (inside the scene's free areas, clear of the
// obstacles grown by the robot radius) in the largest connected region: what
// a patrol starting there can reach.
double ReachableShare(const Scene& scene, double robot_radius) {
  const OccupancyMap grid = InflateObstacles(BuildObstacleGrid(scene, 0.05, 1.4), robot_radius);
  std::vector<int> region(grid.data.size(), -1);
  std::vector<int> sizes;
  int total = 0;
  for (int r = 0; r < grid.height; ++r) {
    for (int c = 0; c < grid.width; ++c) {
      const size_t i = static_cast<size_t>(r) * grid.width + c;
      if (grid.data[i] != 0 || region[i] >= 0) continue;
      const Eigen::Vector2d p = grid.CellCenter(c, r);
      bool inside = false;
      for (const auto& a : scene.free_areas) inside = inside || a.contains(p);
      if (!inside) continue;
      // Flood fill from this cell.
      const int id = static_cast<int>(sizes.size());
      sizes.push_back(0);
      std::vector<size_t> stack = {i};
      region[i] = id;
      while (!stack.empty()) {
        const size_t j = stack.back();
        stack.pop_back();
        ++sizes[id];
        const int jc = static_cast<int>(j % grid.width), jr = static_cast<int>(j / grid.width);
        const int dc[] = {1, -1, 0, 0}, dr[] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int nc = jc + dc[k], nr = jr + dr[k];
          if (!grid.InBounds(nc, nr)) continue;
          const size_t q = static_cast<size_t>(nr) * grid.width + nc;
          if (grid.data[q] != 0 || region[q] >= 0) continue;
          region[q] = id;
          stack.push_back(q);
        }
      }
      total += sizes[id];
    }
  }
  if (total == 0) return 0.0;
  return static_cast<double>(*std::max_element(sizes.begin(), sizes.end())) / total;
}

// Every room of an apartment stays reachable: furniture, clutter and people
// that would cut off part of the floor go elsewhere (keep_floor_connected),
// and doorways are kept clear. Without both, these apartments had rooms
// closed off (a patrol never saw the people there).
TEST(SceneTest, EveryRoomOfAnApartmentStaysReachable) {
  v1::SimOptions o = SmallOptions();
  const double radius = o.patrol().robot_radius_m();
  auto worst_share = [&](const v1::SimOptions& opt, int* cut_off) {
    Rng rng(4);
    double worst = 1.0;
    *cut_off = 0;
    for (uint64_t seed = 1; seed <= 12; ++seed) {
      const std::vector<FallenSpec> specs = {RandomFallenSpec(opt, &rng), RandomFallenSpec(opt, &rng)};
      auto scene = BuildScene(EnvironmentKind::kApartment, opt, Body(), specs, seed);
      EXPECT_TRUE(scene.ok()) << scene.status();
      if (!scene.ok()) return 0.0;
      const double share = ReachableShare(*scene, radius);
      worst = std::min(worst, share);
      *cut_off += share < 0.9;
    }
    return worst;
  };
  int cut_off = 0;
  // Pockets under 0.1 m^2 (behind clutter near a wall) are allowed, so the
  // share is not 1: 0.964 at worst over these 12 (0.97+ before the clutter
  // could tip over and there were 4..10 pieces, not 3..8).
  EXPECT_GT(worst_share(o, &cut_off), 0.95);
  EXPECT_EQ(cut_off, 0);
  o.mutable_scene()->set_keep_floor_connected(false);
  o.mutable_scene()->set_doorway_clearance_m(0.0);
  EXPECT_LT(worst_share(o, &cut_off), 0.7);
  EXPECT_GE(cut_off, 3);
}

// Staircases (Lab A and apartments' living rooms) and office chairs at
// desks: there with probability 1, absent with 0; the stairs are furniture
// (in the map) whose lowest tread is one rise (0.15-0.19 m) up, and each
// desk chair stands within a metre of a desk.
TEST(SceneTest, StaircasesAndOfficeChairsAtDesksFollowTheirProbabilities) {
  v1::SimOptions o = SmallOptions();
  o.mutable_scene()->set_staircase_probability(1.0);
  o.mutable_scene()->set_office_chair_probability(1.0);
  int stairs = 0, desk_chairs = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    auto scene = BuildScene(EnvironmentKind::kLabA, o, Body(), {}, seed);
    ASSERT_TRUE(scene.ok()) << scene.status();
    std::vector<Eigen::AlignedBox3f> desks;
    for (const auto& obj : scene->objects) {
      if (obj.name == "desk") desks.push_back(obj.mesh.Bounds());
    }
    for (const auto& obj : scene->objects) {
      if (obj.name == "staircase") {
        ++stairs;
        EXPECT_EQ(obj.kind, ObjectKind::kFurniture);
        EXPECT_GT(obj.mesh.Bounds().max().z(), 0.3);
        // The lowest horizontal surface above the floor: the first tread.
        float lowest = 1e9f;
        for (const Eigen::Vector3i& t : obj.mesh.triangles) {
          const Eigen::Vector3f& a = obj.mesh.vertices[t[0]];
          const Eigen::Vector3f& b = obj.mesh.vertices[t[1]];
          const Eigen::Vector3f& c = obj.mesh.vertices[t[2]];
          const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
          if (n.z() > 0.99f && a.z() > 0.05f) lowest = std::min(lowest, a.z());
        }
        EXPECT_GE(lowest, 0.15f - 1e-3f);
        EXPECT_LE(lowest, 0.19f + 1e-3f);
      }
      if (obj.name == "office_chair" && obj.kind == ObjectKind::kFurniture) {
        ++desk_chairs;
        const Eigen::Vector3f c = obj.mesh.Bounds().center();
        double nearest = 1e9;
        for (const auto& d : desks) {
          nearest = std::min(nearest, static_cast<double>(d.exteriorDistance(Eigen::Vector3f(c.x(), c.y(), d.center().z()))));
        }
        EXPECT_LT(nearest, 1.0) << "an office chair " << nearest << " m from the nearest desk";
      }
    }
  }
  EXPECT_GE(stairs, 3);
  EXPECT_GE(desk_chairs, 3);
  o.mutable_scene()->set_staircase_probability(0.0);
  o.mutable_scene()->set_office_chair_probability(0.0);
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    auto scene = BuildScene(EnvironmentKind::kLabA, o, Body(), {}, seed);
    ASSERT_TRUE(scene.ok()) << scene.status();
    for (const auto& obj : scene->objects) {
      EXPECT_NE(obj.name, "staircase");
      EXPECT_FALSE(obj.name == "office_chair" && obj.kind == ObjectKind::kFurniture);
    }
  }
}

std::string ReadAll(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

TEST(PatrolTest, TheRobotFacesEachPointOfInterestFromNearby) {
  const v1::SimOptions o = SmallOptions();
  Rng srng(5);
  const std::vector<FallenSpec> specs = {RandomFallenSpec(o, &srng), RandomFallenSpec(o, &srng)};
  // Five rooms; two minutes of patrol, so that every person's waypoint comes
  // up (in one minute, a long first leg sometimes left one person for later).
  for (uint64_t seed = 10; seed < 15; ++seed) {
    auto scene = BuildScene(EnvironmentKind::kLabB, o, Body(), specs, seed);
    ASSERT_TRUE(scene.ok()) << scene.status();
    ASSERT_EQ(scene->people.size(), 2u);
    std::vector<Eigen::Vector2d> poi;
    for (const auto& p : scene->people) poi.emplace_back(p.x, p.y);
    const OccupancyMap grid = BuildObstacleGrid(*scene, 0.05, 1.4);
    Rng rng(3);
    auto plan = PlanPatrol(grid, poi, o.patrol(), 1800, &rng);
    ASSERT_TRUE(plan.ok()) << plan.status();
    for (const Eigen::Vector2d& p : poi) {
      // Some paused frame within 3 m (the waypoint rule) looks straight at it.
      int facing = 0;
      for (const RobotState& s : plan->states) {
        const Eigen::Vector2d d = p - Eigen::Vector2d(s.x, s.y);
        const double off = std::abs(std::remainder(std::atan2(d.y(), d.x()) - s.yaw, 2 * M_PI));
        if (!s.driving && d.norm() <= 3.05 && off < 2.0 * M_PI / 180) ++facing;
      }
      EXPECT_GE(facing, 3) << "scene " << seed << ", point of interest " << p.transpose();
    }
  }
}

class SequenceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fw_sim_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SequenceTest, SameSeedGivesByteIdenticalFiles) {
  const v1::SimOptions o = SmallOptions();
  {
    const absl::Status st_ = GeneratePatrol(EnvironmentKind::kLabB, 4, 6, (dir_ / "a").string(), "a", o, Body(), false, nullptr);
    ASSERT_TRUE(st_.ok()) << st_;
  }
  {
    const absl::Status st_ = GeneratePatrol(EnvironmentKind::kLabB, 4, 6, (dir_ / "b").string(), "a", o, Body(), false, nullptr);
    ASSERT_TRUE(st_.ok()) << st_;
  }
  {
    const absl::Status st_ = GeneratePatrol(EnvironmentKind::kLabB, 5, 6, (dir_ / "c").string(), "a", o, Body(), false, nullptr);
    ASSERT_TRUE(st_.ok()) << st_;
  }
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir_ / "a")) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), dir_ / "a");
    ASSERT_TRUE(fs::exists(dir_ / "b" / rel)) << rel;
    EXPECT_EQ(ReadAll(e.path()), ReadAll(dir_ / "b" / rel)) << rel;
    ++files;
  }
  EXPECT_GE(files, 6 * 2 + 5);
  EXPECT_NE(ReadAll(dir_ / "a" / "poses.txt"), ReadAll(dir_ / "c" / "poses.txt"));
}

TEST_F(SequenceTest, PatrolReadsBackWithFloorAtZeroCameraAtItsHeightAndConsistentLabels) {
  v1::SimOptions o = SmallOptions();
  o.mutable_sensor()->set_height_jitter_m(0.0);
  const int frames = 20;
  {
    const absl::Status st_ = GeneratePatrol(EnvironmentKind::kLabB, 7, frames, dir_.string(), "p", o, Body(), false, nullptr);
    ASSERT_TRUE(st_.ok()) << st_;
  }
  auto seq = Sequence::Open(dir_.string());
  ASSERT_TRUE(seq.ok()) << seq.status();
  ASSERT_EQ(seq->size(), static_cast<size_t>(frames));
  ASSERT_TRUE(seq->map().has_value());
  // The small Lab B sometimes has room for one person fewer than asked
  // (1 m between bodies, passages kept open; docs/simulator.md).
  EXPECT_LE(seq->people().size(), static_cast<size_t>(o.patrol().people()));
  EXPECT_GE(seq->people().size(), static_cast<size_t>(o.patrol().people()) - 1);
  int labelled = 0;
  for (size_t i = 0; i < seq->size(); ++i) {
    auto frame = seq->LoadFrame(i);
    ASSERT_TRUE(frame.ok()) << frame.status();
    ASSERT_TRUE(frame->T_map_camera.has_value());
    EXPECT_NEAR(frame->T_map_camera->translation().z(), o.sensor().height_m(), 1e-6);
    const PointCloud map_cloud = TransformCloud(FrameCloud(*frame), *frame->T_map_camera);
    ASSERT_TRUE(map_cloud.has_labels());
    // The floor: the most populated 1 cm height bin below 0.3 m is at z = 0.
    int hist[40] = {0};
    int low = 0;
    for (size_t k = 0; k < map_cloud.size(); ++k) {
      const auto& p = map_cloud.points[k];
      if (map_cloud.labels[k] != 0) {
        ASSERT_TRUE(IsFinite(p)) << "labelled pixel without depth";
        EXPECT_LT(p.z(), 1.2f);  // bodies on the floor (half-sitting is the tallest)
        EXPECT_GT(p.z(), -0.1f);
        ++labelled;
        bool known = false;
        for (const auto& person : seq->people()) known |= person.id == static_cast<int>(map_cloud.labels[k]);
        ASSERT_TRUE(known);
      }
      if (IsFinite(p) && p.z() >= -0.1f && p.z() < 0.3f) {
        ++hist[static_cast<int>((p.z() + 0.1f) * 100.0f)];
        ++low;
      }
    }
    if (low > 500) {
      const int best = static_cast<int>(std::max_element(hist, hist + 40) - hist);
      EXPECT_NEAR(-0.1 + (best + 0.5) / 100.0, 0.0, 0.011) << "frame " << i;
    }
  }
  (void)labelled;
}

TEST_F(SequenceTest, RoomSizesFrameRatesAndCountsOutOfRangeAreInvalidArgument) {
  // Once: negative room sizes aborted (std::length_error), 1e6 m rooms ran
  // out of memory, a frame rate of 1e-300 Hz planned a patrol for ever.
  for (auto bad : std::vector<std::function<void(v1::SimOptions*)>>{
           [](v1::SimOptions* o) { o->mutable_scene()->set_lab_b_min_width_m(-5); },
           [](v1::SimOptions* o) { o->mutable_scene()->set_lab_b_max_width_m(1e6); },
           [](v1::SimOptions* o) { o->mutable_scene()->set_apartment_min_depth_m(20); },  // above max
           [](v1::SimOptions* o) { o->mutable_scene()->set_max_floor_clutter(10000); },
           [](v1::SimOptions* o) { o->mutable_scene()->set_min_wall_height_m(0.1); },
           [](v1::SimOptions* o) { o->mutable_patrol()->set_frame_rate_hz(1e-300); },
           [](v1::SimOptions* o) { o->mutable_patrol()->set_frame_rate_hz(1e300); },
           [](v1::SimOptions* o) { o->mutable_patrol()->set_people(200); }}) {
    v1::SimOptions o = SmallOptions();
    bad(&o);
    absl::Status s = GenerateStatic(3, 2, dir_.string(), "s", o, Body(), false, nullptr);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << s;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "sequence.yaml"));
  }
}

TEST_F(SequenceTest, RangesGivenTheWrongWayRoundAndNegativeTimesAreInvalidArgument) {
  // Once accepted: a negative pause, min above max of the speeds, the map's
  // height band or the grazing dropout, a zero cell of the correlated error.
  for (const auto& [field, bad] : std::vector<std::pair<std::string, std::function<void(v1::SimOptions*)>>>{
           {"waypoint_pause_s", [](v1::SimOptions* o) { o->mutable_patrol()->set_waypoint_pause_s(-1); }},
           {"speeds", [](v1::SimOptions* o) { o->mutable_patrol()->set_max_speed_mps(0.1); }},
           {"map_min_height_m", [](v1::SimOptions* o) { o->mutable_patrol()->set_map_min_height_m(0.5); }},
           {"grazing_start_deg", [](v1::SimOptions* o) { o->mutable_noise()->set_grazing_start_deg(88); }},
           {"correlated_cell_px", [](v1::SimOptions* o) { o->mutable_noise()->set_correlated_cell_px(0); }},
           {"height_jitter_m", [](v1::SimOptions* o) { o->mutable_sensor()->set_height_jitter_m(100); }}}) {
    v1::SimOptions o = SmallOptions();
    bad(&o);
    absl::Status s = GenerateStatic(3, 2, dir_.string(), "s", o, Body(), false, nullptr);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << field << ": " << s;
    EXPECT_NE(s.message().find(field), std::string::npos) << s;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "sequence.yaml"));
  }
}

TEST_F(SequenceTest, NonFiniteNumbersProbabilitiesAboveOneAndHugeCountsAreInvalidArgument) {
  // Once: a NaN or infinite pitch, height or rocking sigma aborted in
  // Embree's ray check, an infinite map resolution in std::bad_alloc, 2e9
  // static subjects in std::bad_alloc, 1000 m of clearance round a fallen
  // person hung; a NaN turn rate and a probability of 5 were taken.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [field, bad] : std::vector<std::pair<std::string, std::function<void(v1::SimOptions*)>>>{
           {"sensor.pitch_deg", [=](v1::SimOptions* o) { o->mutable_sensor()->set_pitch_deg(nan); }},
           {"sensor.roll_deg", [=](v1::SimOptions* o) { o->mutable_sensor()->set_roll_deg(inf); }},
           {"sensor.frame_pitch_sigma_deg",
            [=](v1::SimOptions* o) { o->mutable_sensor()->set_frame_pitch_sigma_deg(nan); }},
           {"patrol.map_resolution_m", [=](v1::SimOptions* o) { o->mutable_patrol()->set_map_resolution_m(inf); }},
           {"patrol.turn_rate_radps", [=](v1::SimOptions* o) { o->mutable_patrol()->set_turn_rate_radps(nan); }},
           {"sensor.rocking_still_fraction",
            [](v1::SimOptions* o) { o->mutable_sensor()->set_rocking_still_fraction(5); }},
           {"noise.dropout_probability", [](v1::SimOptions* o) { o->mutable_noise()->set_dropout_probability(-0.1); }},
           {"scene.furniture_dressing_probability",
            [](v1::SimOptions* o) { o->mutable_scene()->set_furniture_dressing_probability(1.5); }},
           {"scene.fallen_clearance_m", [](v1::SimOptions* o) { o->mutable_scene()->set_fallen_clearance_m(1000); }},
           {"subjects", [](v1::SimOptions* o) { o->mutable_static_frames()->set_subjects(2000000000); }},
           {"static_frames.frame_interval_s",
            [](v1::SimOptions* o) { o->mutable_static_frames()->set_frame_interval_s(0); }}}) {
    v1::SimOptions o = SmallOptions();
    bad(&o);
    absl::Status s = GenerateStatic(3, 2, dir_.string(), "s", o, Body(), false, nullptr);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << field << ": " << s;
    EXPECT_NE(s.message().find(field), std::string::npos) << s;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "sequence.yaml"));
  }
}

TEST_F(SequenceTest, BadCorrelatedErrorRangesAreInvalidArgumentAndWriteNothing) {
  v1::SimOptions o = SmallOptions();
  o.mutable_noise()->set_correlated_sigma_1m_mm(2.0);
  o.mutable_noise()->set_correlated_sigma_max_1m_mm(1.0);  // below the minimum
  absl::Status s = GenerateStatic(3, 2, dir_.string(), "s", o, Body(), false, nullptr);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << s;
  o.mutable_noise()->set_correlated_sigma_max_1m_mm(4.0);
  o.mutable_noise()->set_correlated_cell_px(8);
  o.mutable_noise()->set_correlated_cell_px_max(6);  // below the minimum
  s = GenerateStatic(3, 2, dir_.string(), "s", o, Body(), false, nullptr);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << s;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "sequence.yaml"));
  o.mutable_noise()->set_correlated_cell_px_max(12);
  // Lateral smoothing: negative, above 20 px, a maximum below the minimum,
  // a non-positive edge tolerance.
  for (auto bad : std::vector<std::function<void(v1::SimNoiseOptions*)>>{
           [](v1::SimNoiseOptions* n) { n->set_lateral_smoothing_px(-1); },
           [](v1::SimNoiseOptions* n) { n->set_lateral_smoothing_px(25); },
           [](v1::SimNoiseOptions* n) { n->set_lateral_smoothing_px(2); n->set_lateral_smoothing_max_px(1); },
           [](v1::SimNoiseOptions* n) { n->set_lateral_smoothing_px(1); n->set_lateral_smoothing_edge(0); }}) {
    v1::SimOptions b = o;
    bad(b.mutable_noise());
    s = GenerateStatic(3, 2, dir_.string(), "s", b, Body(), false, nullptr);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << s;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "sequence.yaml"));
  }
  o.mutable_noise()->set_lateral_smoothing_px(0.5);
  o.mutable_noise()->set_lateral_smoothing_max_px(2.0);
  // Noise exponents: negative, above 4, a maximum below the exponent.
  for (auto bad : std::vector<std::function<void(v1::SimNoiseOptions*)>>{
           [](v1::SimNoiseOptions* n) { n->set_sigma_exponent(-0.5); },
           [](v1::SimNoiseOptions* n) { n->set_incidence_exponent(5); },
           [](v1::SimNoiseOptions* n) { n->set_sigma_exponent_max(1.2); },  // below 1.5
           [](v1::SimNoiseOptions* n) { n->set_incidence_exponent_max(4.5); }}) {
    v1::SimOptions b = o;
    bad(b.mutable_noise());
    s = GenerateStatic(3, 2, dir_.string(), "s", b, Body(), false, nullptr);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << s;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "sequence.yaml"));
  }
  o.mutable_noise()->set_sigma_exponent_max(2.0);
  o.mutable_noise()->set_incidence_exponent_max(1.0);
  s = GenerateStatic(3, 2, dir_.string(), "s", o, Body(), false, nullptr);
  EXPECT_TRUE(s.ok()) << s;
}

TEST_F(SequenceTest, StaticFramesLabelOnePersonEachWithItsOwnId) {
  v1::SimOptions o = SmallOptions();
  auto st = o.mutable_static_frames();
  st->set_subjects(1);
  st->set_views(1);
  {
    const absl::Status st_ = GenerateStatic(3, 4, dir_.string(), "s", o, Body(), false, nullptr);
    ASSERT_TRUE(st_.ok()) << st_;
  }
  auto seq = Sequence::Open(dir_.string());
  ASSERT_TRUE(seq.ok()) << seq.status();
  ASSERT_EQ(seq->size(), 4u);
  EXPECT_EQ(seq->poses().size(), 4u);
  std::set<int> ids;
  for (const auto& p : seq->people()) ids.insert(p.id);
  EXPECT_EQ(ids.size(), seq->people().size());
  std::set<int> seen;
  for (size_t i = 0; i < seq->size(); ++i) {
    auto frame = seq->LoadFrame(i);
    ASSERT_TRUE(frame.ok());
    std::set<int> here;
    for (uint16_t l : frame->labels->data) if (l) here.insert(l);
    EXPECT_LE(here.size(), 1u);
    for (int id : here) {
      EXPECT_TRUE(ids.count(id));
      EXPECT_FALSE(seen.count(id)) << "id reused across frames";
      seen.insert(id);
    }
  }
}

}  // namespace
}  // namespace floorwatch::sim
