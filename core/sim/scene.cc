#include "core/sim/scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace floorwatch::sim {
namespace {

constexpr double kWallT = 0.15;      // outer wall thickness, m
constexpr double kInnerWallT = 0.1;  // inner wall thickness, m
constexpr double kDoorH = 2.05;
constexpr double kGrid = 0.05;       // layout grid, m
constexpr int kClutterTypes = 17;    // MakeClutter's cases

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// ---------------------------------------------------------------------------
// Building objects from primitives in a local frame, then placing them.

class ObjectBuilder {
 public:
  ObjectBuilder(std::string name, ObjectKind kind, Material material) {
    obj_.name = std::move(name);
    obj_.kind = kind;
    obj_.material = material;
  }
  // Axis-aligned (in the local frame, after `yaw` about z) box with its
  // centre at `c`.
  void Box(const Vec3& c, const Vec3& size, double yaw = 0.0, bool footprint = true) {
    TriangleMesh m = MakeBox(size.cast<float>());
    const Eigen::Affine3f T = Eigen::Translation3f(c.cast<float>()) *
                              Eigen::AngleAxisf(static_cast<float>(yaw), Eigen::Vector3f::UnitZ());
    m.Transform(T);
    obj_.mesh.Append(m);
    if (!footprint) return;
    Footprint fp;
    const double hx = size.x() / 2, hy = size.y() / 2;
    const Eigen::Rotation2Dd R(yaw);
    for (const Vec2& p : {Vec2(-hx, -hy), Vec2(hx, -hy), Vec2(hx, hy), Vec2(-hx, hy)}) {
      fp.polygon.push_back(c.head<2>() + R * p);
    }
    fp.z_min = c.z() - size.z() / 2;
    fp.z_max = c.z() + size.z() / 2;
    obj_.footprints.push_back(fp);
  }
  // Any mesh in the local frame, without a footprint.
  void Mesh(const TriangleMesh& m) { obj_.mesh.Append(m); }
  // Upright cylinder, base centre (x, y, z0).
  void CylinderZ(const Vec3& base, double r, double h, int segments = 16) {
    TriangleMesh m = MakeCylinder(static_cast<float>(r), static_cast<float>(h), segments);
    m.Transform(Eigen::Affine3f(Eigen::Translation3f(
        static_cast<float>(base.x()), static_cast<float>(base.y()), static_cast<float>(base.z() + h / 2))));
    obj_.mesh.Append(m);
    Footprint fp;
    for (int i = 0; i < 12; ++i) {
      const double a = 2 * M_PI * i / 12;
      fp.polygon.push_back(base.head<2>() + r * Vec2(std::cos(a), std::sin(a)));
    }
    fp.z_min = base.z();
    fp.z_max = base.z() + h;
    obj_.footprints.push_back(fp);
  }
  // Cylinder lying on its side, axis along `yaw`, centre `c`.
  void CylinderLying(const Vec3& c, double r, double len, double yaw) {
    TriangleMesh m = MakeCylinder(static_cast<float>(r), static_cast<float>(len), 20);
    const Eigen::Affine3f T =
        Eigen::Translation3f(c.cast<float>()) *
        Eigen::AngleAxisf(static_cast<float>(yaw), Eigen::Vector3f::UnitZ()) *
        Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitY());
    m.Transform(T);
    obj_.mesh.Append(m);
    AddRectFootprint(c, len, 2 * r, yaw, c.z() - r, c.z() + r);
  }
  void Ellipsoid(const Vec3& c, const Vec3& radii, double yaw) {
    TriangleMesh m = MakeEllipsoid(radii.cast<float>(), 8, 14);
    const Eigen::Affine3f T = Eigen::Translation3f(c.cast<float>()) *
                              Eigen::AngleAxisf(static_cast<float>(yaw), Eigen::Vector3f::UnitZ());
    m.Transform(T);
    obj_.mesh.Append(m);
    AddRectFootprint(c, 2 * radii.x(), 2 * radii.y(), yaw, c.z() - radii.z(), c.z() + radii.z());
  }
  void AddRectFootprint(const Vec3& c, double sx, double sy, double yaw, double z0, double z1) {
    Footprint fp;
    const Eigen::Rotation2Dd R(yaw);
    for (const Vec2& p : {Vec2(-sx / 2, -sy / 2), Vec2(sx / 2, -sy / 2), Vec2(sx / 2, sy / 2),
                          Vec2(-sx / 2, sy / 2)}) {
      fp.polygon.push_back(c.head<2>() + R * p);
    }
    fp.z_min = z0;
    fp.z_max = z1;
    obj_.footprints.push_back(fp);
  }
  // Moves the whole object: local frame rotated by yaw, then translated.
  SceneObject Place(double x, double y, double yaw) {
    const Eigen::Affine3f T = Eigen::Translation3f(static_cast<float>(x), static_cast<float>(y), 0.f) *
                              Eigen::AngleAxisf(static_cast<float>(yaw), Eigen::Vector3f::UnitZ());
    obj_.mesh.Transform(T);
    const Eigen::Rotation2Dd R(yaw);
    for (auto& fp : obj_.footprints) {
      for (auto& p : fp.polygon) p = Vec2(x, y) + R * p;
    }
    return std::move(obj_);
  }

 private:
  SceneObject obj_;
};

Material PickMaterial(Rng* rng, double p_dark, double p_specular = 0.0) {
  const double r = rng->Uniform();
  if (r < p_dark) return Material::kDark;
  if (r < p_dark + p_specular) return Material::kSpecular;
  return Material::kDiffuse;
}

// A piece of furniture in its local frame: back at y = -depth/2, front at
// +depth/2 facing +y, standing on z = 0.
struct Furniture {
  SceneObject object;  // local frame
  double width = 1.0;  // local x extent
  double depth = 1.0;  // local y extent
  bool seat = false;   // someone can sit on it (chair, sofa)
  double seat_depth = 0.45;
  // Extra objects of other materials (glass fronts, screens), local frame.
  std::vector<SceneObject> parts;
  // What DressFurniture may put on it, and where (local frame).
  enum class Dress { kNone, kSofa, kBed, kShelf, kTop } dress = Dress::kNone;
  double seat_height = 0.0;     // kSofa: top of the seat; kBed: top of the mattress
  double back_thickness = 0.0;  // kSofa
  double arm_thickness = 0.0;   // kSofa
  double top_height = 0.0;      // kTop: the surface things are put on
  std::vector<double> shelf_levels;  // kShelf: tops of the boards below 1.2 m
  double shelf_gap = 0.0;            // kShelf: clear height above a board
};

void Legs(ObjectBuilder* b, double w, double d, double h, double t) {
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      b->Box({sx * (w / 2 - t / 2), sy * (d / 2 - t / 2), h / 2}, {t, t, h});
    }
  }
}

Furniture MakeTable(Rng* rng, bool coffee, const char* name = "table") {
  Furniture f;
  f.width = coffee ? rng->Uniform(0.8, 1.3) : rng->Uniform(0.8, 1.8);
  f.depth = coffee ? rng->Uniform(0.45, 0.7) : rng->Uniform(0.6, 1.0);
  const double h = coffee ? rng->Uniform(0.32, 0.46) : rng->Uniform(0.70, 0.78);
  ObjectBuilder b(name, ObjectKind::kFurniture, PickMaterial(rng, 0.2, 0.1));
  const double top = rng->Uniform(0.025, 0.05);
  b.Box({0, 0, h - top / 2}, {f.width, f.depth, top});
  if (rng->Bernoulli(0.2) && !coffee) {
    b.CylinderZ({0, 0, 0}, 0.05, h - top);  // pedestal table
    b.CylinderZ({0, 0, 0}, 0.3, 0.03);
  } else {
    Legs(&b, f.width, f.depth, h - top, rng->Uniform(0.04, 0.07));
  }
  if (coffee && rng->Bernoulli(0.4)) b.Box({0, 0, 0.12}, {f.width * 0.9, f.depth * 0.9, 0.02});
  f.object = b.Place(0, 0, 0);
  if (coffee) {
    f.dress = Furniture::Dress::kTop;
    f.top_height = h;
  }
  return f;
}

Furniture MakeChair(Rng* rng) {
  Furniture f;
  f.width = rng->Uniform(0.42, 0.52);
  f.depth = rng->Uniform(0.42, 0.52);
  f.seat = true;
  f.seat_depth = f.depth;
  const double sh = rng->Uniform(0.43, 0.48);
  ObjectBuilder b("chair", ObjectKind::kFurniture, PickMaterial(rng, 0.3, 0.1));
  b.Box({0, 0, sh - 0.02}, {f.width, f.depth, 0.04});
  {
    // 40 % have a domed seat cushion. Its own random stream (seeded from the
    // draws above), so scenes keep their layout.
    Rng pad(static_cast<uint64_t>(f.width * 1e9) ^ static_cast<uint64_t>(sh * 1e12) ^ 0xc4a1c05410ull);
    if (pad.Bernoulli(0.4)) {
      b.Ellipsoid({0, 0, sh}, {f.width * 0.47, f.depth * 0.47, pad.Uniform(0.02, 0.05)}, 0);
    }
  }
  Legs(&b, f.width, f.depth, sh - 0.04, 0.035);
  b.Box({0, -f.depth / 2 + 0.02, sh + 0.22}, {f.width, 0.04, rng->Uniform(0.3, 0.5)});
  f.object = b.Place(0, 0, 0);
  return f;
}

Furniture MakeSofa(Rng* rng, bool armchair) {
  Furniture f;
  f.width = armchair ? rng->Uniform(0.75, 1.0) : rng->Uniform(1.5, 2.4);
  f.depth = rng->Uniform(0.8, 1.0);
  f.seat = true;
  const double seat_h = rng->Uniform(0.38, 0.46);
  const double back_t = rng->Uniform(0.15, 0.25);
  const double arm_t = rng->Uniform(0.1, 0.25);
  f.seat_depth = f.depth - back_t;
  ObjectBuilder b(armchair ? "armchair" : "sofa", ObjectKind::kFurniture, PickMaterial(rng, 0.3));
  b.Box({0, back_t / 2, seat_h / 2}, {f.width - 2 * arm_t, f.depth - back_t, seat_h});
  const double back_h = rng->Uniform(0.75, 0.95);
  b.Box({0, -f.depth / 2 + back_t / 2, back_h / 2}, {f.width, back_t, back_h});
  const double arm_h = rng->Uniform(0.55, 0.7);
  for (int s : {-1, 1}) b.Box({s * (f.width / 2 - arm_t / 2), back_t / 2, arm_h / 2}, {arm_t, f.depth - back_t, arm_h});
  f.object = b.Place(0, 0, 0);
  f.dress = Furniture::Dress::kSofa;
  f.seat_height = seat_h;
  f.back_thickness = back_t;
  f.arm_thickness = arm_t;
  return f;
}

Furniture MakeBed(Rng* rng) {
  Furniture f;
  f.width = rng->Bernoulli(0.5) ? rng->Uniform(0.9, 1.1) : rng->Uniform(1.4, 1.8);
  f.depth = rng->Uniform(1.95, 2.15);
  ObjectBuilder b("bed", ObjectKind::kFurniture, PickMaterial(rng, 0.2));
  const bool legs = rng->Bernoulli(0.5);
  const double base0 = legs ? rng->Uniform(0.28, 0.35) : 0.0;
  const double base1 = base0 + rng->Uniform(0.15, 0.25);
  b.Box({0, 0, (base0 + base1) / 2}, {f.width, f.depth, base1 - base0});
  if (legs) Legs(&b, f.width, f.depth, base0, 0.06);
  const double mat = rng->Uniform(0.15, 0.25);
  b.Box({0, 0.02, base1 + mat / 2}, {f.width - 0.04, f.depth - 0.06, mat});
  b.Box({0, -f.depth / 2 + 0.03, 0.5}, {f.width, 0.06, rng->Uniform(0.8, 1.1)});
  if (rng->Bernoulli(0.6)) b.Ellipsoid({0, -f.depth / 2 + 0.3, base1 + mat + 0.06}, {f.width * 0.35, 0.2, 0.07}, 0);
  f.object = b.Place(0, 0, 0);
  f.dress = Furniture::Dress::kBed;
  f.seat_height = base1 + mat;
  return f;
}

// Open shelf or cabinet; `glass` adds a glass front.
Furniture MakeShelf(Rng* rng, bool glass, bool metal) {
  Furniture f;
  f.width = rng->Uniform(0.6, 1.4);
  f.depth = rng->Uniform(0.3, 0.5);
  const double h = rng->Uniform(0.8, 2.1);
  ObjectBuilder b(glass ? "glass_cabinet" : (metal ? "metal_cabinet" : "shelf"), ObjectKind::kFurniture,
                  metal ? Material::kSpecular : PickMaterial(rng, 0.2));
  const double t = 0.03;
  if (metal) {
    b.Box({0, 0, h / 2}, {f.width, f.depth, h});
  } else {
    b.Box({-f.width / 2 + t / 2, 0, h / 2}, {t, f.depth, h});
    b.Box({f.width / 2 - t / 2, 0, h / 2}, {t, f.depth, h});
    b.Box({0, -f.depth / 2 + t / 2, h / 2}, {f.width, t, h});
    const int n = std::max(2, static_cast<int>(h / 0.38));
    f.dress = Furniture::Dress::kShelf;
    f.shelf_gap = (h - 0.05) / n - t;
    for (int i = 0; i <= n; ++i) {
      const double z = std::min(h - t / 2, 0.05 + i * (h - 0.05) / n);
      if (i < n && z < 1.2) f.shelf_levels.push_back(z + t / 2);
      b.Box({0, 0, z}, {f.width, f.depth, t});
      if (i < n && rng->Bernoulli(0.7)) {  // books / boxes on the shelf
        const double bw = rng->Uniform(0.2, f.width - 0.1);
        const double bh = rng->Uniform(0.15, 0.3);
        b.Box({rng->Uniform(-0.1, 0.1), -0.02, z + bh / 2 + t / 2}, {bw, f.depth * 0.7, bh}, 0, false);
      }
    }
  }
  f.object = b.Place(0, 0, 0);
  if (glass) {
    ObjectBuilder g("glass_front", ObjectKind::kFurniture, Material::kGlass);
    g.Box({0, f.depth / 2 - 0.01, h / 2}, {f.width, 0.01, h}, 0, false);
    f.parts.push_back(g.Place(0, 0, 0));
  }
  return f;
}

Furniture MakeBox(Rng* rng, const char* name, double w0, double w1, double d0, double d1, double h0,
                  double h1, Material m) {
  Furniture f;
  f.width = rng->Uniform(w0, w1);
  f.depth = rng->Uniform(d0, d1);
  const double h = rng->Uniform(h0, h1);
  ObjectBuilder b(name, ObjectKind::kFurniture, m);
  b.Box({0, 0, h / 2}, {f.width, f.depth, h});
  f.object = b.Place(0, 0, 0);
  if (std::strcmp(name, "nightstand") == 0 || std::strcmp(name, "tv_stand") == 0) {
    f.dress = Furniture::Dress::kTop;
    f.top_height = h;
  }
  return f;
}

Furniture MakeDesk(Rng* rng) {
  Furniture f = MakeTable(rng, false, "desk");
  const double h = f.object.mesh.Bounds().max().z();
  if (rng->Bernoulli(0.7)) {
    ObjectBuilder s("monitor", ObjectKind::kFurniture, Material::kSpecular);
    const double mw = rng->Uniform(0.45, 0.7);
    s.Box({rng->Uniform(-0.2, 0.2), -f.depth / 2 + 0.15, h + 0.25}, {mw, 0.03, 0.35}, 0, false);
    s.Box({0, -f.depth / 2 + 0.15, h + 0.04}, {0.2, 0.15, 0.08}, 0, false);
    f.parts.push_back(s.Place(0, 0, 0));
  }
  if (rng->Bernoulli(0.5)) {
    ObjectBuilder pc("computer", ObjectKind::kFurniture, Material::kDark);
    pc.Box({f.width / 2 - 0.25, 0, 0.23}, {0.2, 0.45, 0.45});
    f.parts.push_back(pc.Place(0, 0, 0));
  }
  return f;
}

Furniture MakeTvStand(Rng* rng) {
  Furniture f = MakeBox(rng, "tv_stand", 1.0, 1.8, 0.35, 0.5, 0.4, 0.6, PickMaterial(rng, 0.4));
  const double h = f.object.mesh.Bounds().max().z();
  ObjectBuilder tv("tv", ObjectKind::kFurniture, Material::kSpecular);
  const double tw = std::min(f.width - 0.1, rng->Uniform(0.9, 1.4));
  tv.Box({0, 0, h + 0.05 + tw * 0.3}, {tw, 0.05, tw * 0.58}, 0, false);
  f.parts.push_back(tv.Place(0, 0, 0));
  return f;
}

Furniture MakePlanter(Rng* rng) {
  Furniture f;
  ObjectBuilder b("planter", ObjectKind::kFurniture, PickMaterial(rng, 0.3));
  if (rng->Bernoulli(0.5)) {  // a low log / tree trunk (the paper's hard negative)
    const double r = rng->Uniform(0.15, 0.25), len = rng->Uniform(1.0, 1.8);
    b.CylinderLying({0, 0, r}, r, len, 0);
    f.width = len;
    f.depth = 2 * r;
    f.object = b.Place(0, 0, 0);
    f.object.name = "log";
  } else {
    f.width = rng->Uniform(0.8, 1.5);
    f.depth = rng->Uniform(0.3, 0.45);
    const double h = rng->Uniform(0.3, 0.5);
    b.Box({0, 0, h / 2}, {f.width, f.depth, h});
    b.Ellipsoid({0, 0, h + 0.25}, {f.width * 0.45, f.depth * 0.6, 0.3}, 0);
    f.object = b.Place(0, 0, 0);
  }
  return f;
}

// An office chair in `b`'s local frame, seat front facing +y: five-star base
// on casters, gas column, seat, back. Returns the seat depth.
// ---------------------------------------------------------------------------
// Dressing furniture (scene.furniture_dressing_probability): what people
// leave on it. Every item is a part of its own (own material, own relief via
// AssignRelief: the soft ones are named as soft things), without a footprint
// (it lies within the furniture's, or hangs a few centimetres over its edge),
// in the furniture's local frame.

// A mesh moved to `c`, turned by `yaw` about z after tilting it by `tilt_x`
// about x and `tilt_y` about y.
TriangleMesh PlacedMesh(TriangleMesh m, const Vec3& c, double yaw, double tilt_x = 0.0, double tilt_y = 0.0) {
  m.Transform(Eigen::Translation3f(c.cast<float>()) *
              Eigen::AngleAxisf(static_cast<float>(yaw), Eigen::Vector3f::UnitZ()) *
              Eigen::AngleAxisf(static_cast<float>(tilt_x), Eigen::Vector3f::UnitX()) *
              Eigen::AngleAxisf(static_cast<float>(tilt_y), Eigen::Vector3f::UnitY()));
  return m;
}

TriangleMesh BoxMesh(const Vec3& c, const Vec3& size, double yaw = 0.0, double tilt_x = 0.0, double tilt_y = 0.0) {
  return PlacedMesh(sim::MakeBox(size.cast<float>()), c, yaw, tilt_x, tilt_y);
}

TriangleMesh EllipsoidMesh(const Vec3& c, const Vec3& radii, double yaw = 0.0, double tilt_x = 0.0) {
  return PlacedMesh(MakeEllipsoid(radii.cast<float>(), 8, 14), c, yaw, tilt_x);
}

// Upright cylinder standing on z = base.z().
TriangleMesh CylinderMesh(const Vec3& base, double r, double h) {
  return PlacedMesh(MakeCylinder(static_cast<float>(r), static_cast<float>(h), 14), base + Vec3(0, 0, h / 2), 0.0);
}

SceneObject DressingPart(const char* name, Material m, const TriangleMesh& mesh) {
  SceneObject o;
  o.name = name;
  o.kind = ObjectKind::kFurniture;
  o.material = m;
  o.mesh = mesh;
  o.dressing = true;
  return o;
}

// Small things on a surface at height z inside the rectangle x0..x1, y0..y1
// (mugs, vases, books, boxes, bowls), at most `max_h` tall.
void ThingsOnTop(Rng* d, double x0, double x1, double y0, double y1, double z, double max_h, int n, TriangleMesh* out) {
  if (x1 - x0 < 0.1 || y1 - y0 < 0.1) return;
  for (int i = 0; i < n; ++i) {
    const double x = d->Uniform(x0 + 0.05, x1 - 0.05), y = d->Uniform(y0 + 0.05, y1 - 0.05);
    switch (d->UniformInt(0, 3)) {
      case 0:  // mug, vase, bottle
        out->Append(CylinderMesh({x, y, z}, d->Uniform(0.03, 0.08), std::min(max_h, d->Uniform(0.08, 0.35))));
        break;
      case 1:  // a stack of books or magazines
        out->Append(BoxMesh({x, y, z + 0.03}, {d->Uniform(0.15, 0.3), d->Uniform(0.12, 0.25), 0.06},
                            d->Uniform(-M_PI, M_PI)));
        break;
      case 2:  // a box, a lamp's base, a speaker
        {
          const double h = std::min(max_h, d->Uniform(0.08, 0.3));
          out->Append(BoxMesh({x, y, z + h / 2}, {d->Uniform(0.08, 0.25), d->Uniform(0.08, 0.2), h},
                              d->Uniform(-M_PI, M_PI)));
        }
        break;
      default:  // a bowl
        out->Append(EllipsoidMesh({x, y, z}, {d->Uniform(0.08, 0.15), d->Uniform(0.08, 0.15), d->Uniform(0.04, 0.08)}));
        break;
    }
  }
}

void DressFurniture(double probability, Furniture* f) {
  using D = Furniture::Dress;
  if (probability <= 0.0 || f->dress == D::kNone) return;
  Rng d(static_cast<uint64_t>(f->width * 1e9) ^ static_cast<uint64_t>(f->depth * 1e12) ^ 0xd7e55ed0f5e5ull);
  if (!d.Bernoulli(probability)) return;
  const double w = f->width, dp = f->depth;
  // A centre in [lo, hi] for something of half-size r that keeps it inside.
  auto within = [&](double lo, double hi, double r) { return hi - lo <= 2 * r ? (lo + hi) / 2 : d.Uniform(lo + r, hi - r); };
  auto soft = [&](const char* name, const TriangleMesh& m) {
    if (!m.triangles.empty()) f->parts.push_back(DressingPart(name, PickMaterial(&d, 0.3), m));
  };
  switch (f->dress) {
    case D::kSofa: {
      const double x0 = -w / 2 + f->arm_thickness, x1 = w / 2 - f->arm_thickness;
      const double y0 = -dp / 2 + f->back_thickness, y1 = dp / 2;
      double top = f->seat_height;
      if (d.Bernoulli(0.6)) {  // loose seat cushions, each sagging its own way
        const int n = (x1 - x0) < 1.0 ? 1 : d.UniformInt(2, 3);
        const double cw = (x1 - x0) / n;
        const double t = d.Uniform(0.06, 0.12);
        TriangleMesh m;
        for (int i = 0; i < n; ++i) {
          m.Append(BoxMesh({x0 + (i + 0.5) * cw, (y0 + y1) / 2, top + t / 2 - d.Uniform(0.0, 0.03)},
                           {cw - 0.015, y1 - y0 - 0.03, t}, d.Uniform(-0.03, 0.03), d.Uniform(-0.08, 0.08),
                           d.Uniform(-0.05, 0.05)));
        }
        soft("cushions", m);
        top += t;
      }
      {  // throw pillows leaning against the back and the arms
        TriangleMesh m;
        const int n = d.UniformInt(0, (x1 - x0) < 1.0 ? 1 : 3);
        for (int i = 0; i < n; ++i) {
          const Vec3 r(d.Uniform(0.16, 0.25), d.Uniform(0.05, 0.09), d.Uniform(0.14, 0.22));
          const double x = d.Uniform(x0 + r.x(), std::max(x0 + r.x(), x1 - r.x()));
          m.Append(EllipsoidMesh({x, y0 + r.y() + 0.03, top + r.z() * 0.85}, r, d.Uniform(-0.4, 0.4),
                                 d.Uniform(0.15, 0.5)));  // the top leaning back (towards -y)
        }
        if (n > 0) f->parts.push_back(DressingPart("throw_pillow", PickMaterial(&d, 0.3), m));
      }
      if (d.Bernoulli(0.35)) {  // a blanket over the seat and down its front
        const double bw = std::min(x1 - x0, d.Uniform(0.5, 1.3));
        const double bx = d.Uniform(x0 + bw / 2, std::max(x0 + bw / 2, x1 - bw / 2));
        const double seat_part = (y1 - y0) * d.Uniform(0.4, 0.9);
        const double hang = d.Uniform(0.1, std::max(0.12, top - 0.05));
        TriangleMesh m;
        m.Append(BoxMesh({bx, y1 - seat_part / 2, top + 0.012}, {bw, seat_part, 0.025}, d.Uniform(-0.1, 0.1)));
        m.Append(BoxMesh({bx, y1 + 0.015, top - hang / 2}, {bw, 0.025, hang}, 0.0, d.Uniform(-0.15, 0.15)));
        soft("blanket", m);
      }
      if (d.Bernoulli(0.3)) {  // a bag or clothes left on the seat
        const Vec3 r(d.Uniform(0.15, 0.3), d.Uniform(0.1, 0.2), d.Uniform(0.06, 0.14));
        soft("clothes_pile", EllipsoidMesh({d.Uniform(x0 + 0.15, std::max(x0 + 0.15, x1 - 0.15)), (y0 + y1) / 2 + 0.05,
                                            top + r.z() * 0.7},
                                           r, d.Uniform(-M_PI, M_PI)));
      }
      break;
    }
    case D::kBed: {
      const double top = f->seat_height;
      if (d.Bernoulli(0.75)) {  // a rumpled duvet, often hanging over the sides
        const double len = dp * d.Uniform(0.55, 0.85);
        const double t = d.Uniform(0.03, 0.08);
        const double yc = dp / 2 - len / 2;
        TriangleMesh m;
        m.Append(BoxMesh({0, yc, top + t / 2}, {w + 0.04, len, t}, d.Uniform(-0.04, 0.04)));
        const int rumples = d.UniformInt(2, 6);
        for (int i = 0; i < rumples; ++i) {
          const Vec3 r(d.Uniform(0.12, 0.4), d.Uniform(0.1, 0.3), d.Uniform(0.03, 0.09));
          const double reach = std::hypot(r.x(), r.y());  // any yaw
          m.Append(EllipsoidMesh({within(-w / 2, w / 2, reach), within(yc - len / 2, yc + len / 2, reach), top + t * 0.6},
                                 r, d.Uniform(-M_PI, M_PI)));
        }
        for (int s : {-1, 1}) {
          if (!d.Bernoulli(0.5)) continue;
          const double hang = d.Uniform(0.1, std::max(0.12, top - 0.08));
          m.Append(BoxMesh({s * (w / 2 + 0.025), yc, top + t / 2 - hang / 2}, {0.025, len, hang + t}, 0.0,
                           0.0, s * d.Uniform(0.0, 0.15)));
        }
        soft("blanket", m);
      }
      {  // pillows at the head
        TriangleMesh m;
        const int n = d.UniformInt(0, w > 1.2 ? 3 : 2);
        for (int i = 0; i < n; ++i) {
          m.Append(EllipsoidMesh({d.Uniform(-w / 2 + 0.3, w / 2 - 0.3), -dp / 2 + d.Uniform(0.2, 0.45), top + 0.07},
                                 {d.Uniform(0.25, 0.35), d.Uniform(0.15, 0.22), d.Uniform(0.05, 0.1)},
                                 d.Uniform(-0.3, 0.3), d.Uniform(0.0, 0.4)));
        }
        if (n > 0) f->parts.push_back(DressingPart("throw_pillow", PickMaterial(&d, 0.3), m));
      }
      if (d.Bernoulli(0.35)) {  // clothes or a bag on the bed
        const Vec3 r(d.Uniform(0.15, 0.35), d.Uniform(0.12, 0.25), d.Uniform(0.05, 0.15));
        soft("clothes_pile", EllipsoidMesh({within(-w / 2, w / 2, r.x()), within(-dp / 2 + 0.3, dp / 2, r.x()), top + 0.05},
                                           r, d.Uniform(-M_PI, M_PI)));
      }
      break;
    }
    case D::kShelf: {
      // Rows of books, boxes, bins and baskets of many sizes, set back by
      // different amounts; some books leaning.
      TriangleMesh books, things;
      const double t = 0.03;
      for (double z : f->shelf_levels) {
        if (!d.Bernoulli(0.85)) continue;
        double x = -w / 2 + t + d.Uniform(0.0, 0.1);
        while (x < w / 2 - t - 0.04) {
          const double iw = std::min(w / 2 - t - x, d.Uniform(0.04, 0.35));
          const double ih = std::min(f->shelf_gap - 0.02, d.Uniform(0.1, 0.32));
          const double id = dp * d.Uniform(0.45, 0.95);
          const double y = -dp / 2 + t + id / 2 + d.Uniform(0.0, std::max(0.0, dp - t - id - 0.01));
          if (ih > 0.04) {
            switch (d.UniformInt(0, 3)) {
              case 0:
              case 1:  // a row of books
                books.Append(BoxMesh({x + iw / 2, y, z + ih / 2}, {iw, id, ih}));
                break;
              case 2: {  // a book or two leaning, resting on the board, inside the sides
                const double bw = std::min(iw, 0.05), a = d.Uniform(0.15, 0.45);
                const double hx = (bw * std::cos(a) + ih * std::sin(a)) / 2;
                const double hz = (bw * std::sin(a) + ih * std::cos(a)) / 2;
                const double cx = std::clamp(x + iw / 2, -w / 2 + t + hx, std::max(-w / 2 + t + hx, w / 2 - t - hx));
                books.Append(BoxMesh({cx, y, z + hz}, {bw, id, ih}, 0.0, 0.0, d.Bernoulli(0.5) ? a : -a));
                break;
              }
              default:  // a box, a bin or a basket
                if (d.Bernoulli(0.5)) {
                  things.Append(BoxMesh({x + iw / 2, y, z + ih * 0.4}, {iw, id, ih * 0.8}, d.Uniform(-0.15, 0.15)));
                } else {
                  const double r = std::min(iw / 2, std::min(id / 2, d.Uniform(0.04, 0.14)));
                  things.Append(CylinderMesh({x + iw / 2, -dp / 2 + t + r + 0.01, z}, r, ih * d.Uniform(0.5, 1.0)));
                }
                break;
            }
          }
          x += iw + d.Uniform(0.0, 0.2);
        }
      }
      if (!books.triangles.empty()) f->parts.push_back(DressingPart("books", PickMaterial(&d, 0.3, 0.05), books));
      if (!things.triangles.empty()) f->parts.push_back(DressingPart("shelf_things", PickMaterial(&d, 0.3, 0.2), things));
      break;
    }
    case D::kTop: {
      TriangleMesh m;
      // A TV stand's TV stands at y = 0: things go in front of it.
      const bool tv = f->object.name == "tv_stand";
      ThingsOnTop(&d, -w / 2, w / 2, tv ? 0.05 : -dp / 2, dp / 2, f->top_height, 0.35, d.UniformInt(1, 4), &m);
      if (!m.triangles.empty()) f->parts.push_back(DressingPart("tabletop_items", PickMaterial(&d, 0.3, 0.2), m));
      break;
    }
    case D::kNone:
      break;
  }
}

double OfficeChair(ObjectBuilder* b, Rng* rng) {
  const double arm = rng->Uniform(0.28, 0.34), sh = rng->Uniform(0.42, 0.52);
  const double a0 = rng->Uniform(0.0, 2 * M_PI / 5);
  for (int i = 0; i < 5; ++i) {
    const double a = a0 + 2 * M_PI * i / 5;
    const Vec2 dir(std::cos(a), std::sin(a));
    b->Box({dir.x() * arm / 2, dir.y() * arm / 2, 0.08}, {arm, 0.045, 0.035}, a, false);
    b->CylinderZ({dir.x() * arm, dir.y() * arm, 0.0}, 0.025, 0.06, 8);
  }
  b->CylinderZ({0, 0, 0.08}, 0.028, sh - 0.12, 10);
  const Vec3 seat(rng->Uniform(0.44, 0.52), rng->Uniform(0.42, 0.5), rng->Uniform(0.06, 0.1));
  b->Box({0, 0, sh - seat.z() / 2}, seat);
  const double back_h = rng->Uniform(0.35, 0.6);
  b->Box({0, -seat.y() / 2 + 0.03, sh + 0.1 + back_h / 2}, {seat.x() * 0.95, 0.06, back_h}, 0, false);
  {
    // Upholstery: a domed seat cushion and a padded back (real office
    // chairs are not flat boxes). Its own random stream, seeded from the
    // draws above, so scenes keep their layout.
    Rng pad(static_cast<uint64_t>(arm * 1e9) ^ static_cast<uint64_t>(sh * 1e12) ^ 0x0ff1cec4a1full);
    const double dome = pad.Uniform(0.025, 0.06);
    b->Ellipsoid({0, 0.01, sh - 0.01}, {seat.x() * 0.48, seat.y() * 0.47, dome}, 0);
    b->Ellipsoid({0, -seat.y() / 2 + 0.07, sh + 0.1 + back_h / 2},
                 {seat.x() * 0.45, pad.Uniform(0.02, 0.05), back_h * 0.48}, 0);
  }
  if (rng->Bernoulli(0.6)) {  // arm rests
    for (int s : {-1, 1}) b->Box({s * seat.x() / 2, 0, sh + 0.2}, {0.05, seat.y() * 0.7, 0.04}, 0, false);
  }
  return seat.y();
}

Furniture MakeOfficeChair(Rng* rng) {
  Furniture f;
  ObjectBuilder b("office_chair", ObjectKind::kFurniture, PickMaterial(rng, 0.4));
  f.seat = true;
  f.seat_depth = OfficeChair(&b, rng);
  f.width = f.depth = 0.7;  // the base's circle, casters included
  f.object = b.Place(0, 0, 0);
  return f;
}

// Stairs against a wall, back at y = -depth/2, in one of two layouts:
//   * along the wall (60 %): a straight flight up to the ceiling (`wall_h`),
//     local x along the wall, the steps rising towards +x (or -x);
//   * facing the room: 2-6 steps rising towards the wall (to a landing or a
//     door), their fronts parallel to it, width 0.9-1.8 m.
// Only the lowest steps reach into the detector's 0.66 m region: horizontal
// treads every 0.15-0.19 m, the hard negative of the real captures'
// staircase. Half the flights are solid (risers down to the floor), half
// open (tread slabs between two stringer boards, the floor and the wall
// seen between them); treads may overhang (nosing); an open side may have
// railing posts.
Furniture MakeStairs(Rng* rng, double wall_h) {
  Furniture f;
  const double rise = rng->Uniform(0.15, 0.19), run = rng->Uniform(0.24, 0.31);
  const bool along = rng->Bernoulli(0.6);
  const bool open = rng->Bernoulli(0.5);
  const double width = along ? rng->Uniform(0.8, 1.2) : rng->Uniform(0.9, 1.8);
  const int steps = along ? static_cast<int>(std::ceil(wall_h / rise)) : rng->UniformInt(2, 6);
  const double mirror = rng->Bernoulli(0.5) ? 1.0 : -1.0;
  const double nosing = rng->Bernoulli(0.5) ? rng->Uniform(0.02, 0.04) : 0.0;
  const double tread_t = rng->Uniform(0.03, 0.06), stringer_t = 0.04;
  const double length = steps * run;  // along the direction of travel
  f.width = along ? length : width;
  f.depth = along ? width : length;
  ObjectBuilder b("staircase", ObjectKind::kFurniture, PickMaterial(rng, 0.25, 0.15));
  // Step i in (u, v, z): u along the travel (rising with u), v across.
  // Along the wall u = mirror * x, v = y; facing the room u = -y (rising
  // towards the wall at -y), v = x.
  auto box = [&](double u, double v, double z, double su, double sv, double sz, bool fp) {
    if (along) {
      b.Box({mirror * u, v, z}, {su, sv, sz}, 0, fp);
    } else {
      b.Box({v, -u, z}, {sv, su, sz}, 0, fp);
    }
  };
  for (int i = 0; i < steps; ++i) {
    const double u0 = -length / 2 + i * run, top = (i + 1) * rise;
    if (!open) box(u0 + run / 2, 0, top / 2, run, width, top, true);  // solid step, riser down to the floor
    if (open || nosing > 0) {  // the tread slab, over the riser below by the nosing
      box(u0 + run / 2 - nosing / 2, 0, top - tread_t / 2, run + nosing, open ? width - 2 * stringer_t : width,
          tread_t, open);
    }
  }
  if (open) {  // two stringer boards following the slope, from the floor
    const double len = std::hypot(length, steps * rise), ang = std::atan2(steps * rise, length);
    for (int side : {-1, 1}) {
      TriangleMesh m = sim::MakeBox(Eigen::Vector3f(static_cast<float>(len), static_cast<float>(stringer_t), 0.25f));
      const double v = side * (width / 2 - stringer_t / 2);
      const Eigen::Vector3f c = along ? Eigen::Vector3f(0.f, static_cast<float>(v), static_cast<float>(steps * rise / 2 - 0.05))
                                      : Eigen::Vector3f(static_cast<float>(v), 0.f, static_cast<float>(steps * rise / 2 - 0.05));
      const Eigen::Vector3f axis = along ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitX();
      const float a = static_cast<float>(along ? -mirror * ang : -ang);
      m.Transform(Eigen::Translation3f(c) * Eigen::AngleAxisf(a, axis) *
                  (along ? Eigen::Affine3f::Identity() : Eigen::Affine3f(Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitZ()))));
      b.Mesh(m);
    }
    // The stringers' footprints: the flight's whole rectangle, from the floor.
    b.AddRectFootprint({0, 0, 0}, f.width, f.depth, 0, 0.0, steps * rise);
  }
  if (rng->Bernoulli(0.4)) {  // railing posts on the open side, one every other step
    for (int i = 0; i < steps; i += 2) {
      const double u = -length / 2 + (i + 0.5) * run;
      const double v = along ? width / 2 - 0.04 : (rng->Bernoulli(0.5) ? 1 : -1) * (width / 2 - 0.04);
      if (along) {
        b.CylinderZ({mirror * u, v, (i + 1) * rise}, 0.015, 0.9, 8);
      } else {
        b.CylinderZ({v, -u, (i + 1) * rise}, 0.015, 0.9, 8);
      }
    }
  }
  f.object = b.Place(0, 0, 0);
  return f;
}

// ---------------------------------------------------------------------------
// Layout: which cells are taken, so that objects do not overlap.

OccupancyMap EmptyMap(const Scene& scene, double resolution, int8_t fill);
void FillBox(const Eigen::AlignedBox2d& box, int8_t value, OccupancyMap* map);

// Squared Euclidean distance transform of one line (Felzenszwalb and
// Huttenlocher's lower envelope of parabolas): n values of f (stride apart)
// in, of d out.
void DistanceTransform1D(const double* f, int n, int stride, double* d, std::vector<int>* v_buf,
                         std::vector<double>* z_buf) {
  std::vector<int>& v = *v_buf;
  std::vector<double>& z = *z_buf;
  v.assign(n, 0);
  z.assign(n + 1, 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  int k = 0;
  z[0] = -inf;
  z[1] = inf;
  auto meet = [&](int q, int p) {
    return ((f[q * stride] + double(q) * q) - (f[p * stride] + double(p) * p)) / (2.0 * (q - p));
  };
  for (int q = 1; q < n; ++q) {
    double sv = meet(q, v[k]);
    while (sv <= z[k]) sv = meet(q, v[--k]);
    ++k;
    v[k] = q;
    z[k] = sv;
    z[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const int p = v[k];
    d[q * stride] = double(q - p) * (q - p) + f[p * stride];
  }
}

// Regions (4-connected, at least min_area_m2) of the cells where a robot of
// radius `radius_m` can have its centre: free cells (value 0) farther than
// the radius from every other cell, exactly as InflateObstacles leaves
// them (exact Euclidean distance transform).
int DrivableRegions(const OccupancyMap& grid, double radius_m, double min_area_m2) {
  const int w = grid.width, h = grid.height;
  const double big = 1e12;  // no obstacle (finite: the envelope arithmetic stays exact)
  std::vector<double> f(static_cast<size_t>(w) * h), d(f.size());
  for (size_t i = 0; i < f.size(); ++i) f[i] = grid.data[i] != 0 ? 0.0 : big;
  std::vector<int> vb;
  std::vector<double> zb;
  for (int c = 0; c < w; ++c) DistanceTransform1D(&f[c], h, w, &d[c], &vb, &zb);  // columns
  for (int r = 0; r < h; ++r) {
    DistanceTransform1D(&d[static_cast<size_t>(r) * w], w, 1, &f[static_cast<size_t>(r) * w], &vb, &zb);
  }
  // f = squared distance in cells; InflateObstacles blocks hypot <= r.
  const double rc = radius_m / grid.resolution;
  const std::vector<double>& dist2 = f;
  auto drivable = [&](size_t i) { return dist2[i] > rc * rc + 1e-6; };
  const int min_cells = static_cast<int>(std::ceil(min_area_m2 / (grid.resolution * grid.resolution)));
  std::vector<uint8_t> seen(d.size(), 0);
  std::vector<size_t> stack;
  int regions = 0;
  for (size_t i = 0; i < d.size(); ++i) {
    if (seen[i] || !drivable(i)) continue;
    int size = 0;
    stack.assign(1, i);
    seen[i] = 1;
    while (!stack.empty()) {
      const size_t j = stack.back();
      stack.pop_back();
      ++size;
      const int jc = static_cast<int>(j % w), jr = static_cast<int>(j / w);
      const int dc[] = {1, -1, 0, 0}, dr[] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int nc = jc + dc[k], nr = jr + dr[k];
        if (nc < 0 || nr < 0 || nc >= w || nr >= h) continue;
        const size_t q = static_cast<size_t>(nr) * w + nc;
        if (seen[q] || !drivable(q)) continue;
        seen[q] = 1;
        stack.push_back(q);
      }
    }
    regions += size >= min_cells;
  }
  return regions;
}

// Marks what blocks the robot (up to max_height_m) of one object, as
// BuildObstacleGrid does for the whole scene.
void AddObstacle(const SceneObject& o, double max_height_m, OccupancyMap* m) {
  if (o.name == "floor" || o.name == "ceiling" || o.name == "rug" || o.name == "corridor_floor") return;
  if (o.kind == ObjectKind::kFallenPerson || o.kind == ObjectKind::kUprightPerson) {
    // The cells the body covers (its convex hull would close passages).
    for (const auto& v : o.mesh.vertices) {
      int c, r;
      if (v.z() <= max_height_m && m->WorldToCell(v.x(), v.y(), &c, &r)) m->at(c, r) = OccupancyMap::kOccupied;
    }
    return;
  }
  for (const auto& fp : o.footprints) {
    if (fp.z_min > max_height_m || fp.z_max < 0.02) continue;
    RasterizeFootprint(fp, OccupancyMap::kOccupied, m);
  }
}

class Layout {
 public:
  explicit Layout(const Eigen::AlignedBox2d& bounds) {
    map_.resolution = kGrid;
    map_.origin_x = bounds.min().x() - 0.5;
    map_.origin_y = bounds.min().y() - 0.5;
    map_.width = static_cast<int>(std::ceil((bounds.sizes().x() + 1.0) / kGrid));
    map_.height = static_cast<int>(std::ceil((bounds.sizes().y() + 1.0) / kGrid));
    map_.data.assign(static_cast<size_t>(map_.width) * map_.height, 0);
    solid_ = map_;
    free_ = map_;
    clear_ = map_;
  }
  // Cells no furniture or clutter may take (in front of doorways).
  void AddKeepClear(const Eigen::AlignedBox2d& box) {
    Footprint fp;
    fp.polygon = {box.corner(Eigen::AlignedBox2d::BottomLeft), box.corner(Eigen::AlignedBox2d::BottomRight),
                  box.corner(Eigen::AlignedBox2d::TopRight), box.corner(Eigen::AlignedBox2d::TopLeft)};
    RasterizeFootprint(fp, 1, &clear_);
  }
  void AddFreeArea(const Eigen::AlignedBox2d& box) {
    Footprint fp;
    fp.polygon = {box.corner(Eigen::AlignedBox2d::BottomLeft), box.corner(Eigen::AlignedBox2d::BottomRight),
                  box.corner(Eigen::AlignedBox2d::TopRight), box.corner(Eigen::AlignedBox2d::TopLeft)};
    RasterizeFootprint(fp, 1, &free_);
  }
  void Claim(const SceneObject& o) {
    for (const auto& fp : o.footprints) {
      if (fp.z_min < 1.2) RasterizeFootprint(fp, 1, &map_);
      if (fp.z_min < 0.3) RasterizeFootprint(fp, 1, &solid_);
    }
  }
  // True when every cell of the object's low footprints is inside the free
  // area and no claimed cell lies within `margin` of it.
  bool Fits(const SceneObject& o, double margin) const {
    const int m = static_cast<int>(std::ceil(margin / kGrid));
    for (const auto& fp : o.footprints) {
      if (fp.z_min >= 1.2) continue;
      OccupancyMap tmp = EmptyLike();
      RasterizeFootprint(fp, 1, &tmp);
      for (int r = 0; r < tmp.height; ++r) {
        for (int c = 0; c < tmp.width; ++c) {
          if (!tmp.at(c, r)) continue;
          if (!free_.at(c, r) || clear_.at(c, r)) return false;
          for (int dr = -m; dr <= m; ++dr) {
            for (int dc = -m; dc <= m; ++dc) {
              if (map_.InBounds(c + dc, r + dr) && map_.at(c + dc, r + dr)) return false;
            }
          }
        }
      }
    }
    return true;
  }
  // For a body: the cells of its vertices below 0.3 m must be in the free
  // area, at most `max_overlap` of them on solid ground-level geometry, and
  // none on claimed cells of other people.
  bool BodyFits(const TriangleMesh& body, double max_overlap) const {
    int total = 0, overlap = 0;
    OccupancyMap tmp = EmptyLike();
    for (const auto& v : body.vertices) {
      int c, r;
      if (!map_.WorldToCell(v.x(), v.y(), &c, &r)) return false;
      if (tmp.at(c, r)) continue;
      tmp.at(c, r) = 1;
      if (!free_.at(c, r)) return false;
      if (v.z() > 0.3f) continue;
      if (clear_.at(c, r)) return false;  // not across a doorway
      ++total;
      if (solid_.at(c, r)) ++overlap;
      if (people_.InBounds(c, r) && people_.at(c, r)) return false;
    }
    return total > 0 && overlap <= max_overlap * total;
  }
  // True when no vertex of the body lies within the clearance zone that
  // ClaimFallen drew around the fallen people placed so far.
  bool ClearOfFallen(const TriangleMesh& body) const {
    if (fallen_zone_.data.empty()) return true;
    for (const auto& v : body.vertices) {
      int c, r;
      if (fallen_zone_.WorldToCell(v.x(), v.y(), &c, &r) && fallen_zone_.at(c, r)) return false;
    }
    return true;
  }
  // Marks every cell within `clearance` metres of the body's footprint.
  void ClaimFallen(const TriangleMesh& body, double clearance) {
    if (clearance <= 0.0) return;
    if (fallen_zone_.data.empty()) fallen_zone_ = EmptyLike();
    OccupancyMap cells = EmptyLike();
    for (const auto& v : body.vertices) {
      int c, r;
      if (cells.WorldToCell(v.x(), v.y(), &c, &r)) cells.at(c, r) = 1;
    }
    const int m = static_cast<int>(std::ceil(clearance / kGrid));
    for (int r = 0; r < cells.height; ++r) {
      for (int c = 0; c < cells.width; ++c) {
        if (!cells.at(c, r)) continue;
        for (int dr = -m; dr <= m; ++dr) {
          for (int dc = -m; dc <= m; ++dc) {
            if (dr * dr + dc * dc > m * m || !fallen_zone_.InBounds(c + dc, r + dr)) continue;
            fallen_zone_.at(c + dc, r + dr) = 1;
          }
        }
      }
    }
  }
  void ClaimPerson(const SceneObject& o) {
    if (people_.data.empty()) people_ = EmptyLike();
    Claim(o);
    for (const auto& v : o.mesh.vertices) {
      int c, r;
      if (map_.WorldToCell(v.x(), v.y(), &c, &r)) people_.at(c, r) = 1;
    }
  }

 private:
  OccupancyMap EmptyLike() const {
    OccupancyMap m = map_;
    std::fill(m.data.begin(), m.data.end(), 0);
    return m;
  }
  OccupancyMap map_, solid_, free_, clear_, people_, fallen_zone_;
};

bool InsideConvex(const std::vector<Vec2>& poly, const Vec2& p);

// A place against a wall or a piece of furniture: point and inward normal.
struct Anchor {
  Vec2 point;
  Vec2 normal;
};

struct Builder {
  const v1::SimOptions& opt;
  const BodyModel& body;
  Rng rng;
  Scene scene;
  Layout* layout = nullptr;
  std::vector<Anchor> anchors;
  std::vector<std::pair<Vec2, double>> seats;  // seat centre (map) and facing yaw, seat depth in .second? no: yaw
  std::vector<double> seat_depths;

  // The relief of the things DressFurniture adds is drawn from a stream of
  // its own, so turning the dressing on changes no other draw of a scene.
  Rng dressing_rng;

  Builder(const v1::SimOptions& o, const BodyModel& b, uint64_t seed)
      : opt(o), body(b), rng(seed), dressing_rng(DeriveSeed(seed, "furniture-dressing")) {}
  // StaysConnected's obstacle grid of the first drive_objects_ objects.
  OccupancyMap drive_;
  size_t drive_objects_ = 0;
  int drive_regions_[2] = {-1, -1};  // objects, bodies

  // False when adding these objects (and the body, if any) would split the
  // floor the robot can drive on (the patrol's obstacle grid, robot radius)
  // into more regions than it has now: a wardrobe, a box or a person closing
  // off a room or a corner the patrol would then never reach. Regions count
  // from 0.1 m^2 for objects; for a body from 1 m^2 (a body may still close
  // off a small corner, or the small rooms would hold fewer people).
  bool StaysConnected(const std::vector<const SceneObject*>& objects, const TriangleMesh* body = nullptr) {
    if (!opt.scene().keep_floor_connected()) return true;
    const double h = opt.patrol().robot_height_m(), radius = opt.patrol().robot_radius_m();
    const int which = body != nullptr ? 1 : 0;
    const double min_area = which == 1 ? 1.0 : 0.1;
    if (drive_.data.empty()) {
      drive_ = EmptyMap(scene, kGrid, OccupancyMap::kOccupied);
      for (const auto& a : scene.free_areas) FillBox(a, 0, &drive_);
    }
    if (drive_objects_ != scene.objects.size()) {
      for (size_t i = drive_objects_; i < scene.objects.size(); ++i) AddObstacle(scene.objects[i], h, &drive_);
      drive_objects_ = scene.objects.size();
      drive_regions_[0] = drive_regions_[1] = -1;
    }
    if (drive_regions_[which] < 0) drive_regions_[which] = DrivableRegions(drive_, radius, min_area);
    OccupancyMap trial = drive_;
    for (const SceneObject* o : objects) AddObstacle(*o, h, &trial);
    if (body != nullptr) {
      SceneObject b;
      b.kind = ObjectKind::kFallenPerson;
      b.mesh = *body;
      AddObstacle(b, h, &trial);
    }
    return DrivableRegions(trial, radius, min_area) <= drive_regions_[which];
  }

  void Add(SceneObject o) {
    layout->Claim(o);
    scene.objects.push_back(std::move(o));
  }

  // Places furniture with its back against a side of `room` (side 0..3 =
  // y-min, x-max, y-max, x-min). Returns false when it does not fit.
  bool PlaceAgainstWall(Furniture f, const Eigen::AlignedBox2d& room, int side, double along,
                        double margin = 0.05) {
    Vec2 p, n;
    double yaw;
    const Vec2 lo = room.min(), hi = room.max();
    switch (side) {
      case 0: p = {lo.x() + along, lo.y()}; n = {0, 1}; yaw = 0; break;
      case 1: p = {hi.x(), lo.y() + along}; n = {-1, 0}; yaw = M_PI / 2; break;
      case 2: p = {hi.x() - along, hi.y()}; n = {0, -1}; yaw = M_PI; break;
      default: p = {lo.x(), hi.y() - along}; n = {1, 0}; yaw = -M_PI / 2; break;
    }
    const Vec2 c = p + n * (f.depth / 2 + 0.02);
    return PlaceAt(std::move(f), c.x(), c.y(), yaw, 0.0, true);
  }

  bool PlaceAt(Furniture f, double x, double y, double yaw, double margin, bool front_anchor) {
    DressFurniture(opt.scene().furniture_dressing_probability(), &f);
    SceneObject o = f.object;
    o = ObjectBuilderPlace(std::move(o), x, y, yaw);
    if (!layout->Fits(o, margin)) return false;
    std::vector<SceneObject> parts;
    for (auto& part : f.parts) parts.push_back(ObjectBuilderPlace(std::move(part), x, y, yaw));
    std::vector<const SceneObject*> all = {&o};
    for (const auto& part : parts) all.push_back(&part);
    if (!StaysConnected(all)) return false;
    const Eigen::Rotation2Dd R(yaw);
    const Vec2 front_n = R * Vec2(0, 1);
    if (front_anchor) anchors.push_back({Vec2(x, y) + front_n * (f.depth / 2), front_n});
    if (f.seat) {
      seats.emplace_back(Vec2(x, y) + front_n * (f.depth / 2 - f.seat_depth / 2), std::atan2(front_n.y(), front_n.x()));
      seat_depths.push_back(f.seat_depth);
    }
    Add(std::move(o));
    for (auto& part : parts) Add(std::move(part));
    return true;
  }

  static SceneObject ObjectBuilderPlace(SceneObject o, double x, double y, double yaw) {
    const Eigen::Affine3f T = Eigen::Translation3f(static_cast<float>(x), static_cast<float>(y), 0.f) *
                              Eigen::AngleAxisf(static_cast<float>(yaw), Eigen::Vector3f::UnitZ());
    o.mesh.Transform(T);
    const Eigen::Rotation2Dd R(yaw);
    for (auto& fp : o.footprints) {
      for (auto& p : fp.polygon) p = Vec2(x, y) + R * p;
    }
    return o;
  }

  // Tries a few positions along random walls of `room`.
  bool TryWall(const std::function<Furniture()>& make, const Eigen::AlignedBox2d& room, int tries = 25) {
    for (int i = 0; i < tries; ++i) {
      Furniture f = make();
      const int side = rng.UniformInt(0, 3);
      const double len = (side % 2 == 0) ? room.sizes().x() : room.sizes().y();
      if (f.width + 0.1 > len) continue;
      const double along = rng.Uniform(f.width / 2 + 0.05, len - f.width / 2 - 0.05);
      if (PlaceAgainstWall(std::move(f), room, side, along)) return true;
    }
    return false;
  }
  // Free-standing somewhere in the room with a margin around it.
  bool TryFree(const std::function<Furniture()>& make, const Eigen::AlignedBox2d& room, double margin,
               int tries = 30, Furniture* placed = nullptr, Vec3* where = nullptr) {
    for (int i = 0; i < tries; ++i) {
      Furniture f = make();
      const double x = rng.Uniform(room.min().x() + 0.5, room.max().x() - 0.5);
      const double y = rng.Uniform(room.min().y() + 0.5, room.max().y() - 0.5);
      const double yaw = rng.Bernoulli(0.7) ? rng.UniformInt(0, 3) * M_PI / 2 : rng.Uniform(-M_PI, M_PI);
      Furniture copy = f;
      if (PlaceAt(std::move(f), x, y, yaw, margin, false)) {
        if (placed) *placed = std::move(copy);
        if (where) *where = Vec3(x, y, yaw);
        return true;
      }
    }
    return false;
  }
  // The chair of the desk placed last (its front anchor is the last one):
  // an office chair (office_chair_probability) or a four-legged one, pulled
  // out 0.25-0.6 m in front of the desk, swivelled; elsewhere in the room
  // when it does not fit there.
  void DeskChair(const Eigen::AlignedBox2d& room, double margin) {
    const bool office = rng.Bernoulli(opt.scene().office_chair_probability());
    auto make = [&] { return office ? MakeOfficeChair(&rng) : MakeChair(&rng); };
    if (!anchors.empty()) {
      const Anchor an = anchors.back();
      const Vec2 tangent(-an.normal.y(), an.normal.x());
      for (int i = 0; i < 6; ++i) {
        const Vec2 p = an.point + an.normal * rng.Uniform(0.25, 0.6) + tangent * rng.Uniform(-0.35, 0.35);
        // Seat front (local +y) towards the desk, then swivelled.
        const double yaw = std::atan2(an.normal.x(), -an.normal.y()) + rng.Uniform(-0.9, 0.9);
        if (PlaceAt(make(), p.x(), p.y(), yaw, 0.0, false)) return;
      }
    }
    TryFree(make, room, margin, 10);
  }
  // A flight of stairs along a wall of `room`, with staircase_probability.
  void Staircase(const Eigen::AlignedBox2d& room, double wall_h) {
    if (!rng.Bernoulli(opt.scene().staircase_probability())) return;
    TryWall([&] { return MakeStairs(&rng, wall_h); }, room, 40);
  }
  // A table with chairs around it.
  void DiningSet(const Eigen::AlignedBox2d& room, bool coffee = false) {
    Furniture t;
    Vec3 w;
    if (!TryFree([&] { return MakeTable(&rng, coffee); }, room, coffee ? 0.4 : 0.6, 30, &t, &w)) return;
    anchors.push_back({w.head<2>(), Vec2(std::cos(w.z()), std::sin(w.z()))});
    if (coffee) return;
    const int chairs = rng.UniformInt(1, 4);
    const Eigen::Rotation2Dd R(w.z());
    for (int i = 0; i < chairs; ++i) {
      const int side = rng.UniformInt(0, 3);
      Vec2 local;
      double cyaw;  // chair front faces the table
      const double off = 0.25;
      switch (side) {
        case 0: local = {rng.Uniform(-t.width / 3, t.width / 3), -t.depth / 2 - off}; cyaw = 0; break;
        case 1: local = {rng.Uniform(-t.width / 3, t.width / 3), t.depth / 2 + off}; cyaw = M_PI; break;
        case 2: local = {-t.width / 2 - off, 0}; cyaw = -M_PI / 2; break;
        default: local = {t.width / 2 + off, 0}; cyaw = M_PI / 2; break;
      }
      // Chairs pulled out or turned a bit.
      local.y() += rng.Uniform(-0.05, 0.15) * (side == 0 ? -1 : side == 1 ? 1 : 0);
      const Vec2 p = w.head<2>() + R * local;
      PlaceAt(MakeChair(&rng), p.x(), p.y(), w.z() + cyaw + rng.Uniform(-0.3, 0.3), 0.0, false);
    }
  }

  // ---- shell ----
  void Floor(const Eigen::AlignedBox2d& b, double wall_h) {
    ObjectBuilder f("floor", ObjectKind::kStructure, PickMaterial(&rng, 0.1));
    const Vec2 c = b.center();
    f.Box({c.x(), c.y(), -0.05}, {b.sizes().x(), b.sizes().y(), 0.1}, 0, false);
    scene.objects.push_back(f.Place(0, 0, 0));
    ObjectBuilder ce("ceiling", ObjectKind::kStructure, Material::kDiffuse);
    ce.Box({c.x(), c.y(), wall_h + 0.05}, {b.sizes().x(), b.sizes().y(), 0.1}, 0, false);
    scene.objects.push_back(ce.Place(0, 0, 0));
  }
  // A straight wall from a to b (axis-aligned) of thickness t with door
  // openings at the given distances from a (centre, width).
  void Wall(const Vec2& a, const Vec2& b, double t, double h, const std::vector<std::pair<double, double>>& doors,
            bool glass_doors, Material m) {
    const Vec2 d = b - a;
    const double len = d.norm();
    const Vec2 u = d / len;
    const double yaw = std::atan2(u.y(), u.x());
    ObjectBuilder w("wall", ObjectKind::kStructure, m);
    double s = 0;
    std::vector<std::pair<double, double>> sorted = doors;
    std::sort(sorted.begin(), sorted.end());
    auto segment = [&](double s0, double s1, double z0, double z1, bool fp) {
      if (s1 - s0 < 1e-3) return;
      const Vec2 c = a + u * ((s0 + s1) / 2);
      w.Box({c.x(), c.y(), (z0 + z1) / 2}, {s1 - s0, t, z1 - z0}, yaw, fp);
    };
    const double keep = opt.scene().doorway_clearance_m();
    for (const auto& [centre, width] : sorted) {
      if (keep > 0 && layout != nullptr) {
        const Vec2 c = a + u * centre, n(-u.y(), u.x());
        const Vec2 half = u.cwiseAbs() * (width / 2 + 0.1) + n.cwiseAbs() * (t / 2 + keep);
        layout->AddKeepClear(Eigen::AlignedBox2d(c - half, c + half));
      }
      segment(s, centre - width / 2, 0, h, true);
      segment(centre - width / 2, centre + width / 2, kDoorH, h, false);
      if (glass_doors) {
        ObjectBuilder g("glass_door", ObjectKind::kStructure, Material::kGlass);
        const Vec2 c = a + u * centre;
        g.Box({c.x(), c.y(), kDoorH / 2}, {width, 0.02, kDoorH}, yaw, true);
        ObjectBuilder fr("door_frame", ObjectKind::kStructure, Material::kSpecular);
        fr.Box({c.x(), c.y(), kDoorH / 2 + 0.45}, {width, 0.05, 0.08}, yaw, false);
        scene.objects.push_back(g.Place(0, 0, 0));
        scene.objects.push_back(fr.Place(0, 0, 0));
      }
      s = centre + width / 2;
    }
    segment(s, len, 0, h, true);
    Add(w.Place(0, 0, 0));
  }
  // Outer walls of a rectangle with inner face on `room`; optional glass
  // door on one side with a corridor behind it (not in the map).
  void OuterWalls(const Eigen::AlignedBox2d& room, double h, bool glass_door, Material m) {
    const Vec2 lo = room.min(), hi = room.max();
    const double t = kWallT;
    const int door_side = glass_door ? rng.UniformInt(0, 3) : -1;
    for (int side = 0; side < 4; ++side) {
      Vec2 a, b;
      switch (side) {
        case 0: a = {lo.x() - t, lo.y() - t / 2}; b = {hi.x() + t, lo.y() - t / 2}; break;
        case 1: a = {hi.x() + t / 2, lo.y() - t}; b = {hi.x() + t / 2, hi.y() + t}; break;
        case 2: a = {hi.x() + t, hi.y() + t / 2}; b = {lo.x() - t, hi.y() + t / 2}; break;
        default: a = {lo.x() - t / 2, hi.y() + t}; b = {lo.x() - t / 2, lo.y() - t}; break;
      }
      std::vector<std::pair<double, double>> doors;
      if (side == door_side) {
        const double len = (b - a).norm();
        const double wd = rng.Uniform(0.9, 1.6);
        doors.emplace_back(rng.Uniform(t + wd / 2 + 0.3, len - t - wd / 2 - 0.3), wd);
        // Corridor behind the glass: geometry only, not in the map.
        const Vec2 u = (b - a).normalized();
        const Vec2 out(u.y(), -u.x());  // walls run counter-clockwise: outward is to the right
        const Vec2 c = a + u * doors[0].first + out * (t / 2 + 1.0);
        ObjectBuilder cw("corridor", ObjectKind::kStructure, Material::kDiffuse);
        const double yaw = std::atan2(u.y(), u.x());
        cw.Box({c.x() + out.x() * 0.9, c.y() + out.y() * 0.9, h / 2}, {4.0, 0.1, h}, yaw, false);
        ObjectBuilder cf("corridor_floor", ObjectKind::kStructure, Material::kDiffuse);
        cf.Box({c.x(), c.y(), -0.05}, {4.0, 2.0, 0.1}, yaw, false);
        scene.objects.push_back(cw.Place(0, 0, 0));
        scene.objects.push_back(cf.Place(0, 0, 0));
      }
      Wall(a, b, t, h, doors, side == door_side, m);
    }
  }
  void AddWallAnchors(const Eigen::AlignedBox2d& room) {
    for (int i = 0; i < 6; ++i) {
      const int side = rng.UniformInt(0, 3);
      const double f = rng.Uniform(0.15, 0.85);
      const Vec2 lo = room.min(), hi = room.max();
      switch (side) {
        case 0: anchors.push_back({{lo.x() + f * (hi.x() - lo.x()), lo.y()}, {0, 1}}); break;
        case 1: anchors.push_back({{hi.x(), lo.y() + f * (hi.y() - lo.y())}, {-1, 0}}); break;
        case 2: anchors.push_back({{lo.x() + f * (hi.x() - lo.x()), hi.y()}, {0, -1}}); break;
        default: anchors.push_back({{lo.x(), lo.y() + f * (hi.y() - lo.y())}, {1, 0}}); break;
      }
    }
  }

  // ---- environments ----
  void LabB() {
    const auto& so = opt.scene();
    const double W = rng.Uniform(so.lab_b_min_width_m(), so.lab_b_max_width_m());
    const double D = rng.Uniform(so.lab_b_min_depth_m(), so.lab_b_max_depth_m());
    const double H = rng.Uniform(so.min_wall_height_m(), so.max_wall_height_m());
    const Eigen::AlignedBox2d room(Vec2(0, 0), Vec2(W, D));
    Init(room, H);
    OuterWalls(room, H, true, PickMaterial(&rng, 0.05));
    AddWallAnchors(room);
    TryWall([&] { return MakeSofa(&rng, false); }, room);
    if (rng.Bernoulli(0.8)) TryWall([&] { return MakeBed(&rng); }, room);
    TryWall([&] { return MakeShelf(&rng, false, false); }, room);
    TryWall([&] { return MakeShelf(&rng, true, false); }, room);
    if (rng.Bernoulli(0.6)) TryWall([&] { return MakeShelf(&rng, true, false); }, room);
    if (rng.Bernoulli(0.5)) TryWall([&] { return MakeTvStand(&rng); }, room);
    if (rng.Bernoulli(0.5)) TryWall([&] { return MakeSofa(&rng, true); }, room);
    DiningSet(room);
    DiningSet(room, true);
    if (rng.Bernoulli(0.4)) TryFree([&] { return MakeChair(&rng); }, room, 0.2);
    if (rng.Bernoulli(0.3)) TryWall([&] { return MakePlanter(&rng); }, room);
  }
  void LabA() {
    const auto& so = opt.scene();
    const double W = rng.Uniform(so.lab_a_min_width_m(), so.lab_a_max_width_m());
    const double D = rng.Uniform(so.lab_a_min_depth_m(), so.lab_a_max_depth_m());
    const double H = rng.Uniform(so.min_wall_height_m() + 0.2, so.max_wall_height_m() + 0.3);
    const Eigen::AlignedBox2d room(Vec2(0, 0), Vec2(W, D));
    Init(room, H);
    OuterWalls(room, H, rng.Bernoulli(0.7), PickMaterial(&rng, 0.05));
    AddWallAnchors(room);
    Staircase(room, H);
    const int desks = rng.UniformInt(2, 6);
    for (int i = 0; i < desks; ++i) {
      if (!TryWall([&] { return MakeDesk(&rng); }, room)) continue;
      if (rng.Bernoulli(0.7)) DeskChair(room, 0.1);
    }
    const int cabinets = rng.UniformInt(1, 4);
    for (int i = 0; i < cabinets; ++i) {
      TryWall([&] { return MakeShelf(&rng, rng.Bernoulli(0.3), rng.Bernoulli(0.6)); }, room);
    }
    const int pillars = rng.UniformInt(0, 2);
    for (int i = 0; i < pillars; ++i) {
      TryFree([&] { return MakeBox(&rng, "pillar", 0.3, 0.5, 0.3, 0.5, H, H, Material::kDiffuse); }, room, 1.0);
    }
    if (rng.Bernoulli(0.5)) {
      TryFree([&] { return MakeBox(&rng, "workbench", 1.6, 2.4, 0.8, 1.0, 0.85, 0.95, PickMaterial(&rng, 0.2, 0.3)); },
              room, 1.0);
    }
    if (rng.Bernoulli(0.7)) TryFree([&] { return MakePlanter(&rng); }, room, 0.8);
    if (rng.Bernoulli(0.5)) TryWall([&] { return MakeSofa(&rng, rng.Bernoulli(0.5)); }, room);
    if (rng.Bernoulli(0.5)) DiningSet(room);
  }
  void Apartment() {
    const auto& so = opt.scene();
    const double W = rng.Uniform(so.apartment_min_width_m(), so.apartment_max_width_m());
    const double D = rng.Uniform(so.apartment_min_depth_m(), so.apartment_max_depth_m());
    const double H = rng.Uniform(so.min_wall_height_m(), so.max_wall_height_m());
    const Eigen::AlignedBox2d outer(Vec2(0, 0), Vec2(W, D));
    Init(outer, H);  // the whole outline is free but for the walls (doorways stay free)
    OuterWalls(outer, H, rng.Bernoulli(0.3), PickMaterial(&rng, 0.05));
    const double t = kInnerWallT;
    const int n_rooms = rng.UniformInt(2, 4);
    const double xs = W * rng.Uniform(0.4, 0.6);
    std::vector<Eigen::AlignedBox2d> rooms;
    auto door = [&](double len) {
      const double wd = rng.Uniform(0.85, 1.1);
      return std::vector<std::pair<double, double>>{{rng.Uniform(wd / 2 + 0.2, len - wd / 2 - 0.2), wd}};
    };
    const Material wm = PickMaterial(&rng, 0.05);
    // The vertical wall at xs, split where rooms on either side change.
    double yl = -1, yr = -1;
    if (n_rooms >= 3) yr = D * rng.Uniform(0.35, 0.65);
    if (n_rooms >= 4) yl = D * rng.Uniform(0.35, 0.65);
    std::vector<double> cuts = {0, D};
    if (yl > 0) cuts.push_back(yl);
    if (yr > 0) cuts.push_back(yr);
    std::sort(cuts.begin(), cuts.end());
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
      const double len = cuts[i + 1] - cuts[i];
      Wall({xs, cuts[i]}, {xs, cuts[i + 1]}, t, H, len > 1.3 ? door(len) : std::vector<std::pair<double, double>>{}, false, wm);
    }
    auto add_side = [&](double x0, double x1, double ysplit) {
      if (ysplit > 0) {
        Wall({x0, ysplit}, {x1, ysplit}, t, H, door(x1 - x0), false, wm);
        rooms.emplace_back(Vec2(x0, 0), Vec2(x1, ysplit - t / 2));
        rooms.emplace_back(Vec2(x0, ysplit + t / 2), Vec2(x1, D));
      } else {
        rooms.emplace_back(Vec2(x0, 0), Vec2(x1, D));
      }
    };
    add_side(0, xs - t / 2, yl);
    add_side(xs + t / 2, W, yr);
    // Furnish: the largest room is the living room.
    std::vector<size_t> order(rooms.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return rooms[a].volume() > rooms[b].volume();
    });
    for (size_t k = 0; k < order.size(); ++k) {
      const auto& r = rooms[order[k]];
      AddWallAnchors(r);
      const int type = k == 0 ? 0 : rng.UniformInt(1, 3);
      switch (type) {
        case 0:  // living room
          Staircase(r, H);
          TryWall([&] { return MakeSofa(&rng, false); }, r);
          if (rng.Bernoulli(0.6)) TryWall([&] { return MakeTvStand(&rng); }, r);
          if (rng.Bernoulli(0.6)) TryWall([&] { return MakeShelf(&rng, rng.Bernoulli(0.4), false); }, r);
          if (rng.Bernoulli(0.5)) TryWall([&] { return MakeSofa(&rng, true); }, r);
          DiningSet(r, true);
          if (rng.Bernoulli(0.6)) DiningSet(r);
          if (rng.Bernoulli(0.4)) TryWall([&] { return MakePlanter(&rng); }, r);
          break;
        case 1:  // bedroom
          TryWall([&] { return MakeBed(&rng); }, r);
          TryWall([&] { return MakeBox(&rng, "wardrobe", 0.9, 2.0, 0.55, 0.65, 1.8, 2.2, PickMaterial(&rng, 0.2)); }, r);
          if (rng.Bernoulli(0.6)) TryWall([&] { return MakeBox(&rng, "nightstand", 0.4, 0.5, 0.35, 0.45, 0.45, 0.6, Material::kDiffuse); }, r);
          if (rng.Bernoulli(0.4)) TryFree([&] { return MakeChair(&rng); }, r, 0.2);
          break;
        case 2:  // kitchen
          TryWall([&] { return MakeBox(&rng, "counter", 1.5, std::min(3.0, r.sizes().maxCoeff() - 0.3), 0.58, 0.65, 0.88, 0.92, PickMaterial(&rng, 0.2, 0.2)); }, r);
          TryWall([&] { return MakeBox(&rng, "fridge", 0.6, 0.75, 0.6, 0.7, 1.7, 2.0, Material::kSpecular); }, r);
          DiningSet(r);
          break;
        default:  // study
          if (TryWall([&] { return MakeDesk(&rng); }, r)) {
            DeskChair(r, 0.2);
          } else {
            TryFree([&] { return MakeChair(&rng); }, r, 0.2);
          }
          TryWall([&] { return MakeShelf(&rng, rng.Bernoulli(0.5), false); }, r);
          break;
      }
    }
  }

  void Init(const Eigen::AlignedBox2d& room, double wall_h) {
    scene.bounds = Eigen::AlignedBox2d(room.min() - Vec2(kWallT, kWallT), room.max() + Vec2(kWallT, kWallT));
    layout_storage_ = std::make_unique<Layout>(scene.bounds);
    layout = layout_storage_.get();
    scene.free_areas = {room};
    layout->AddFreeArea(room);
    Floor(Eigen::AlignedBox2d(scene.bounds.min() - Vec2(0.1, 0.1), scene.bounds.max() + Vec2(0.1, 0.1)), wall_h);
    wall_h_ = wall_h;
  }

  // ---- people and clutter ----
  Vec2 RandomFreePoint() {
    double total = 0;
    for (const auto& a : scene.free_areas) total += a.volume();
    double r = rng.Uniform(0, total);
    for (const auto& a : scene.free_areas) {
      if (r <= a.volume()) return Vec2(rng.Uniform(a.min().x(), a.max().x()), rng.Uniform(a.min().y(), a.max().y()));
      r -= a.volume();
    }
    const auto& a = scene.free_areas.back();
    return Vec2(rng.Uniform(a.min().x(), a.max().x()), rng.Uniform(a.min().y(), a.max().y()));
  }

  static SceneObject BodyObject(TriangleMesh mesh, const char* name, ObjectKind kind, Material m,
                                uint16_t label) {
    SceneObject o;
    o.name = name;
    o.kind = kind;
    o.material = m;
    o.label = label;
    // Footprint: convex hull of the vertices (monotone chain).
    std::vector<Vec2> pts;
    double zmax = 0;
    for (const auto& v : mesh.vertices) {
      pts.emplace_back(std::round(v.x() * 100) / 100, std::round(v.y() * 100) / 100);
      zmax = std::max(zmax, static_cast<double>(v.z()));
    }
    std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
      return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    std::vector<Vec2> hull(2 * pts.size());
    size_t k = 0;
    auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
      return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
    };
    for (size_t i = 0; i < pts.size(); ++i) {
      while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
      hull[k++] = pts[i];
    }
    for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
      while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
      hull[k++] = pts[i - 1];
    }
    hull.resize(k > 1 ? k - 1 : k);
    Footprint fp;
    fp.polygon = hull;
    fp.z_min = 0;
    fp.z_max = zmax;
    o.footprints.push_back(fp);
    o.mesh = std::move(mesh);
    return o;
  }

  static TriangleMesh Moved(const TriangleMesh& m, double x, double y, double yaw) {
    TriangleMesh out = m;
    out.Transform(Eigen::Translation3f(static_cast<float>(x), static_cast<float>(y), 0.f) *
                  Eigen::AngleAxisf(static_cast<float>(yaw), Eigen::Vector3f::UnitZ()));
    return out;
  }

  // Whether p lies in the footprint of structure or furniture geometry
  // between the map's lowest height and kPlacementMaxHeightM, table tops
  // included. Fixed, not the map's top (patrol.map_max_height_m): the
  // scenes, and so every frame, are the same whatever map is written.
  static constexpr double kPlacementMaxHeightM = 1.0;
  bool InMapFootprint(const Vec2& p) const {
    const auto& po = opt.patrol();
    for (const auto& o : scene.objects) {
      if (o.kind != ObjectKind::kStructure && o.kind != ObjectKind::kFurniture) continue;
      for (const auto& fp : o.footprints) {
        if (fp.z_max < po.map_min_height_m() || fp.z_min > kPlacementMaxHeightM) continue;
        if (InsideConvex(fp.polygon, p)) return true;
      }
    }
    return false;
  }

  bool PlaceFallen(const FallenSpec& spec, int id) {
    const double tucked = opt.scene().tucked_probability();
    const double sigma = opt.body().joint_sigma_deg();
    const Material mat = spec.dark_clothes ? Material::kDark : Material::kDiffuse;
    for (int attempt = 0; attempt < 500; ++attempt) {
      const JointAngles a = PerturbAngles(NominalAngles(spec.pose), sigma, &rng);
      const TriangleMesh local = body.Posed(spec.shape, a);
      double x, y, yaw;
      if (spec.pose == BodyPose::kHalfSitting && !anchors.empty()) {
        const Anchor& an = anchors[rng.UniformInt(0, static_cast<int>(anchors.size()) - 1)];
        const double back = -local.Bounds().min().x();
        const Vec2 tangent(-an.normal.y(), an.normal.x());
        const Vec2 p = an.point + an.normal * (back + 0.02) + tangent * rng.Uniform(-0.3, 0.3);
        x = p.x();
        y = p.y();
        yaw = std::atan2(an.normal.y(), an.normal.x()) + rng.Uniform(-0.15, 0.15);
      } else if (!anchors.empty() && rng.Bernoulli(tucked)) {
        const Anchor& an = anchors[rng.UniformInt(0, static_cast<int>(anchors.size()) - 1)];
        const Vec2 tangent(-an.normal.y(), an.normal.x());
        const Vec2 p = an.point + an.normal * rng.Uniform(0.25, 0.7) + tangent * rng.Uniform(-0.6, 0.6);
        x = p.x();
        y = p.y();
        const double along = std::atan2(tangent.y(), tangent.x());
        yaw = rng.Bernoulli(0.5) ? along + (rng.Bernoulli(0.5) ? 0 : M_PI) + rng.Uniform(-0.3, 0.3)
                                 : rng.Uniform(-M_PI, M_PI);
      } else {
        const Vec2 p = RandomFreePoint();
        x = p.x();
        y = p.y();
        yaw = rng.Uniform(-M_PI, M_PI);
      }
      TriangleMesh placed = Moved(local, x, y, yaw);
      if (!layout->BodyFits(placed, spec.pose == BodyPose::kHalfSitting ? 0.04 : 0.01)) continue;
      if (!layout->ClearOfFallen(placed)) continue;
      if (!StaysConnected({}, &placed)) continue;
      double cx = 0, cy = 0;
      for (const auto& v : placed.vertices) {
        cx += v.x();
        cy += v.y();
      }
      cx /= placed.vertices.size();
      cy /= placed.vertices.size();
      // Partly under a table is fine, but the centroid (the ground truth
      // position) must not be in a furniture footprint, table tops
      // included (so it is never in the map's occupied space either).
      if (InMapFootprint(Vec2(cx, cy))) continue;
      SceneObject o = BodyObject(std::move(placed), "fallen_person", ObjectKind::kFallenPerson, mat,
                                 static_cast<uint16_t>(id));
      layout->ClaimPerson(o);
      layout->ClaimFallen(o.mesh, opt.scene().fallen_clearance_m());
      scene.objects.push_back(std::move(o));
      scene.people.push_back({id, cx, cy});
      scene.people_poses.push_back(spec.pose);
      return true;
    }
    return false;
  }

  void PlaceUpright() {
    const auto& so = opt.scene();
    const int n = rng.UniformInt(so.min_upright_people(), so.max_upright_people());
    for (int i = 0; i < n; ++i) {
      const FallenSpec s = RandomFallenSpec(opt, &rng);
      const bool sit = !seats.empty() && rng.Bernoulli(0.5);
      const Material mat = s.dark_clothes ? Material::kDark : Material::kDiffuse;
      if (sit) {
        const size_t k = static_cast<size_t>(rng.UniformInt(0, static_cast<int>(seats.size()) - 1));
        const TriangleMesh local =
            body.Posed(s.shape, PerturbAngles(NominalAngles(BodyPose::kSitting), 5.0, &rng));
        // Put the buttocks (the back-most point) at the back of the seat.
        const double back = -local.Bounds().min().x();
        const double yaw = seats[k].second;
        const Vec2 dir(std::cos(yaw), std::sin(yaw));
        const Vec2 p = seats[k].first - dir * (seat_depths[k] / 2) + dir * (back + 0.03);
        TriangleMesh placed = Moved(local, p.x(), p.y(), yaw);
        seats.erase(seats.begin() + k);
        seat_depths.erase(seat_depths.begin() + k);
        if (!StaysConnected({}, &placed)) continue;  // feet out across a passage: the seat stays empty
        scene.objects.push_back(BodyObject(std::move(placed), "sitting_person", ObjectKind::kUprightPerson, mat, 0));
        continue;
      }
      for (int attempt = 0; attempt < 40; ++attempt) {
        const TriangleMesh local =
            body.Posed(s.shape, PerturbAngles(NominalAngles(BodyPose::kStanding), 5.0, &rng));
        const Vec2 p = RandomFreePoint();
        TriangleMesh placed = Moved(local, p.x(), p.y(), rng.Uniform(-M_PI, M_PI));
        if (!layout->BodyFits(placed, 0.0)) continue;
        if (!StaysConnected({}, &placed)) continue;
        SceneObject o = BodyObject(std::move(placed), "standing_person", ObjectKind::kUprightPerson, mat, 0);
        layout->ClaimPerson(o);
        scene.objects.push_back(std::move(o));
        break;
      }
    }
  }

  SceneObject MakeClutter(int type) {
    ObjectBuilder b("clutter", ObjectKind::kMovable, PickMaterial(&rng, 0.3));
    switch (type) {
      case 0: {  // rolled carpet
        const double r = rng.Uniform(0.07, 0.15), len = rng.Uniform(1.2, 2.4);
        b.CylinderLying({0, 0, r}, r, len, 0);
        break;
      }
      case 1: {  // duffel bag
        const double r = rng.Uniform(0.14, 0.22), len = rng.Uniform(0.5, 0.9);
        b.Ellipsoid({0, 0, r * 0.9}, {len / 2, r, r * 0.9}, 0);
        break;
      }
      case 2: {  // pile of clothes
        const int n = rng.UniformInt(3, 7);
        double z = 0;
        for (int i = 0; i < n; ++i) {
          const double h = rng.Uniform(0.03, 0.08);
          b.Ellipsoid({rng.Uniform(-0.25, 0.25), rng.Uniform(-0.2, 0.2), z + h}, {rng.Uniform(0.15, 0.4), rng.Uniform(0.12, 0.3), h},
                      rng.Uniform(-M_PI, M_PI));
          z += h * 0.8;
        }
        break;
      }
      case 3: {  // boxes
        const int n = rng.UniformInt(1, 3);
        double z = 0;
        for (int i = 0; i < n; ++i) {
          const Vec3 s(rng.Uniform(0.3, 0.7), rng.Uniform(0.25, 0.5), rng.Uniform(0.2, 0.45));
          b.Box({rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1), z + s.z() / 2}, s, rng.Uniform(-0.4, 0.4));
          z += s.z();
          if (rng.Bernoulli(0.5)) z = 0;  // side by side instead of stacked
        }
        break;
      }
      case 4: {  // pet bed: a ring of cushions on a flat base
        const double r = rng.Uniform(0.3, 0.5);
        b.CylinderZ({0, 0, 0}, r, 0.06);
        for (int i = 0; i < 8; ++i) {
          const double a = 2 * M_PI * i / 8;
          b.Ellipsoid({r * 0.8 * std::cos(a), r * 0.8 * std::sin(a), 0.1}, {r * 0.4, 0.09, 0.1}, a + M_PI / 2);
        }
        break;
      }
      case 5: {  // log
        const double r = rng.Uniform(0.1, 0.22), len = rng.Uniform(0.8, 1.8);
        b.CylinderLying({0, 0, r}, r, len, 0);
        break;
      }
      case 6: {  // low planter with a shrub
        const Vec3 s(rng.Uniform(0.7, 1.5), rng.Uniform(0.3, 0.45), rng.Uniform(0.25, 0.45));
        b.Box({0, 0, s.z() / 2}, s);
        b.Ellipsoid({0, 0, s.z() + 0.2}, {s.x() * 0.45, s.y() * 0.7, 0.25}, 0);
        break;
      }
      case 7: {  // cushions / backpack
        b.Ellipsoid({0, 0, 0.12}, {rng.Uniform(0.2, 0.35), rng.Uniform(0.15, 0.25), 0.12}, 0);
        b.Ellipsoid({0.3, 0.1, 0.1}, {0.2, 0.2, 0.1}, 0.5);
        break;
      }
      case 9:  // office chair
        OfficeChair(&b, &rng);
        break;
      case 10: {  // pack of bottles: a grid of cylinders, sometimes a second layer
        const int nx = rng.UniformInt(2, 4), ny = rng.UniformInt(2, 6);
        const double r = rng.Uniform(0.03, 0.045), h = rng.Uniform(0.2, 0.34);
        for (int ix = 0; ix < nx; ++ix) {
          for (int iy = 0; iy < ny; ++iy) {
            const Vec3 base((ix - (nx - 1) / 2.0) * (2 * r + 0.004), (iy - (ny - 1) / 2.0) * (2 * r + 0.004), 0);
            b.CylinderZ(base, r, h, 12);
            b.CylinderZ(base + Vec3(0, 0, h), r * 0.4, 0.05, 8);  // neck
          }
        }
        if (rng.Bernoulli(0.3)) b.Box({0, 0, 0.02}, {nx * 2 * r + 0.02, ny * 2 * r + 0.02, 0.04});  // crate base
        break;
      }
      case 11: {  // waste bin or bucket
        const double r = rng.Uniform(0.12, 0.22), h = rng.Uniform(0.25, 0.5);
        b.CylinderZ({0, 0, 0}, r, h, 16);
        if (rng.Bernoulli(0.4)) b.CylinderZ({r * 0.3, 0, h}, r * 0.5, 0.04, 10);  // lid / something on top
        break;
      }
      case 12: {  // blanket or laundry: a wide low heap of cloth, or a basket
        if (rng.Bernoulli(0.5)) {
          const double w = rng.Uniform(0.8, 1.6), d = rng.Uniform(0.6, 1.1);
          for (int i = 0; i < 6; ++i) {
            const double h = rng.Uniform(0.02, 0.09);
            b.Ellipsoid({rng.Uniform(-w / 4, w / 4), rng.Uniform(-d / 4, d / 4), h * 0.8},
                        {w * rng.Uniform(0.2, 0.45), d * rng.Uniform(0.2, 0.45), h}, rng.Uniform(-M_PI, M_PI));
          }
        } else {
          const Vec3 s(rng.Uniform(0.4, 0.6), rng.Uniform(0.3, 0.45), rng.Uniform(0.25, 0.4));
          b.Box({0, 0, s.z() / 2}, s);
          b.Ellipsoid({0, 0, s.z()}, {s.x() * 0.45, s.y() * 0.45, 0.08}, 0);
        }
        break;
      }
      case 13: {  // shoes and toys scattered over about a metre
        const int n = rng.UniformInt(3, 8);
        for (int i = 0; i < n; ++i) {
          const Vec3 c(rng.Uniform(-0.45, 0.45), rng.Uniform(-0.35, 0.35), 0);
          const double yaw = rng.Uniform(-M_PI, M_PI);
          if (rng.Bernoulli(0.5)) {
            const Vec3 s(rng.Uniform(0.1, 0.3), rng.Uniform(0.08, 0.2), rng.Uniform(0.06, 0.2));
            b.Box(c + Vec3(0, 0, s.z() / 2), s, yaw);
          } else {
            const Vec3 rad(rng.Uniform(0.05, 0.15), rng.Uniform(0.04, 0.1), rng.Uniform(0.04, 0.1));
            b.Ellipsoid(c + Vec3(0, 0, rad.z()), rad, yaw);
          }
        }
        break;
      }
      case 14: {  // stool or small side table: a round top on three or four thin legs
        const double r = rng.Uniform(0.15, 0.3), h = rng.Uniform(0.4, 0.65);
        b.CylinderZ({0, 0, h - 0.03}, r, 0.03, 16);
        const int legs = rng.UniformInt(3, 4);
        for (int i = 0; i < legs; ++i) {
          const double a = 2 * M_PI * i / legs;
          b.CylinderZ({0.8 * r * std::cos(a), 0.8 * r * std::sin(a), 0}, 0.015, h - 0.03, 6);
        }
        break;
      }
      case 15: {  // a dog lying on the floor: body, head, legs (a pet is no fallen person)
        const double len = rng.Uniform(0.22, 0.45), r = len * rng.Uniform(0.35, 0.45);
        b.Ellipsoid({0, 0, r * 0.85}, {len, r, r * 0.85}, 0);
        const double hr = r * rng.Uniform(0.6, 0.8);
        b.Ellipsoid({len * 0.95, rng.Uniform(-0.05, 0.05), hr * (rng.Bernoulli(0.5) ? 1.0 : 1.8)},
                    {hr * 1.3, hr, hr * 0.9}, rng.Uniform(-0.6, 0.6));
        for (int i = 0; i < 4; ++i) {  // legs stretched out to one side
          const double along = (i < 2 ? 0.6 : -0.6) * len + (i % 2) * 0.08;
          b.CylinderLying({along, r * 1.1, 0.03}, 0.03, r * 1.2, M_PI / 2 + rng.Uniform(-0.4, 0.4));
        }
        break;
      }
      case 16: {  // bean bag or floor cushion: a squashed, dented heap of cloth
        const double w = rng.Uniform(0.35, 0.55), h = rng.Uniform(0.2, 0.4);
        b.Ellipsoid({0, 0, h}, {w, w * rng.Uniform(0.8, 1.0), h}, rng.Uniform(-M_PI, M_PI));
        b.Ellipsoid({rng.Uniform(-0.1, 0.1), w * 0.5, h * 1.5}, {w * 0.7, w * 0.4, h * 0.5}, rng.Uniform(-0.5, 0.5));
        break;
      }
      default: {  // rug (flat)
        b.Box({0, 0, 0.005}, {rng.Uniform(1.0, 2.0), rng.Uniform(0.7, 1.4), 0.01}, 0, false);
        break;
      }
    }
    static const char* kNames[] = {"rolled_carpet", "duffel_bag", "clothes_pile", "boxes",   "pet_bed",
                                   "log",           "low_planter", "cushions",   "rug",     "office_chair",
                                   "bottle_pack",   "bin",         "blanket",    "toys",    "stool",
                                   "dog",           "bean_bag"};
    static_assert(sizeof(kNames) / sizeof(kNames[0]) == kClutterTypes, "one name per clutter type");
    SceneObject o = b.Place(0, 0, 0);
    o.name = kNames[type];
    // Things on a floor are not all upright: a bin or a chair knocked over,
    // a box or a bag leaning. Flat and heaped things (rug, clothes,
    // blanket, toys) and the dog stay as they are.
    const bool can_tip = type != 2 && type != 8 && type != 12 && type != 13 && type != 15;
    if (can_tip && rng.Bernoulli(opt.scene().clutter_tip_probability())) {
      const double angle = rng.Bernoulli(0.5) ? M_PI / 2 : rng.Uniform(10.0, 35.0) * M_PI / 180.0;
      Tip(&o, rng.Uniform(-M_PI, M_PI), angle);
    }
    return o;
  }

  // Rotates `o` (in its local frame, at the origin) by `angle` about the
  // horizontal axis at `axis_yaw` and sets it back on the floor (lowest
  // vertex at z = 0). Its footprint becomes the bounding rectangle of the
  // whole rotated mesh: parts that had none (a chair's back, above the
  // robot) may now lie on the floor.
  static void Tip(SceneObject* o, double axis_yaw, double angle) {
    const Eigen::Vector3f axis(static_cast<float>(std::cos(axis_yaw)), static_cast<float>(std::sin(axis_yaw)), 0.f);
    o->mesh.Transform(Eigen::Affine3f(Eigen::AngleAxisf(static_cast<float>(angle), axis)));
    const float lift = -o->mesh.Bounds().min().z();
    o->mesh.Transform(Eigen::Affine3f(Eigen::Translation3f(0.f, 0.f, lift)));
    o->tipped = true;
    const Eigen::AlignedBox3f box = o->mesh.Bounds();
    Footprint fp;
    fp.polygon = {Vec2(box.min().x(), box.min().y()), Vec2(box.max().x(), box.min().y()),
                  Vec2(box.max().x(), box.max().y()), Vec2(box.min().x(), box.max().y())};
    fp.z_min = 0.0;
    fp.z_max = box.max().z();
    o->footprints = {fp};
  }


  void PlaceClutter() {
    const auto& so = opt.scene();
    const int n = rng.UniformInt(so.min_floor_clutter(), so.max_floor_clutter());
    for (int i = 0; i < n; ++i) {
      const int type = rng.UniformInt(0, kClutterTypes - 1);
      for (int attempt = 0; attempt < 30; ++attempt) {
        SceneObject o = MakeClutter(type);
        Vec2 p = RandomFreePoint();
        double yaw = rng.Uniform(-M_PI, M_PI);
        if (!anchors.empty() && rng.Bernoulli(0.3)) {
          const Anchor& an = anchors[rng.UniformInt(0, static_cast<int>(anchors.size()) - 1)];
          p = an.point + an.normal * rng.Uniform(0.3, 0.6);
          yaw = std::atan2(an.normal.y(), an.normal.x()) + M_PI / 2;
        }
        o = ObjectBuilderPlace(std::move(o), p.x(), p.y(), yaw);
        if (o.name != "rug" && !layout->Fits(o, 0.05)) continue;
        if (o.name != "rug" && !StaysConnected({&o})) continue;
        if (o.name != "rug") layout->Claim(o);
        scene.objects.push_back(std::move(o));
        break;
      }
    }
  }

  // Static surface relief (SurfaceRelief) for everything but the room's
  // structure (the floor stays a plane, walls stay flat) and glass: an
  // amplitude and wavelength per object, doubled on soft things (cloth,
  // upholstery, bodies in clothes), which wrinkle most.
  void AssignRelief() {
    const auto& so = opt.scene();
    for (SceneObject& o : scene.objects) {
      if (o.kind == ObjectKind::kStructure || o.material == Material::kGlass) continue;
      static const char* kSoft[] = {"sofa", "armchair", "bed", "cushions", "clothes_pile", "duffel_bag", "office_chair",
                                    "pet_bed", "blanket", "laundry", "bean_bag", "dog", "fallen_person",
                                    "sitting_person", "standing_person", "throw_pillow"};
      bool soft = false;
      for (const char* n : kSoft) soft = soft || o.name == n;
      Rng& r = o.dressing ? dressing_rng : rng;
      const double a = r.Uniform(so.min_relief_mm(), so.max_relief_mm()) * (soft ? 2.0 : 1.0);
      o.relief.amplitude_m = static_cast<float>(1e-3 * a);
      o.relief.wavelength_m =
          static_cast<float>(r.Uniform(so.min_relief_wavelength_m(), so.max_relief_wavelength_m()));
      // Sag of soft things (seat cushions, draped cloth, folds of clothes):
      // broad dents and bulges; half as deep on clothed bodies, whose own
      // shape is already curved.
      if (soft && so.max_sag_mm() > 0) {
        const bool body = o.kind == ObjectKind::kFallenPerson || o.kind == ObjectKind::kUprightPerson;
        const double sag = r.Uniform(so.min_sag_mm(), so.max_sag_mm()) * (body ? 0.5 : 1.0);
        o.relief.sag_amplitude_m = static_cast<float>(1e-3 * sag);
        o.relief.sag_wavelength_m =
            static_cast<float>(r.Uniform(so.min_sag_wavelength_m(), so.max_sag_wavelength_m()));
      }
    }
  }

  std::unique_ptr<Layout> layout_storage_;
  double wall_h_ = 2.7;
};

bool InsideConvex(const std::vector<Vec2>& poly, const Vec2& p) {
  const size_t n = poly.size();
  if (n < 3) return false;
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    if ((b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x()) < 0) return false;
  }
  return true;
}

OccupancyMap EmptyMap(const Scene& scene, double resolution, int8_t fill) {
  OccupancyMap m;
  m.resolution = resolution;
  m.origin_x = std::floor((scene.bounds.min().x() - 0.5) / resolution) * resolution;
  m.origin_y = std::floor((scene.bounds.min().y() - 0.5) / resolution) * resolution;
  m.width = static_cast<int>(std::ceil((scene.bounds.max().x() + 0.5 - m.origin_x) / resolution));
  m.height = static_cast<int>(std::ceil((scene.bounds.max().y() + 0.5 - m.origin_y) / resolution));
  m.data.assign(static_cast<size_t>(m.width) * m.height, fill);
  return m;
}

void FillBox(const Eigen::AlignedBox2d& box, int8_t value, OccupancyMap* map) {
  Footprint fp;
  fp.polygon = {box.corner(Eigen::AlignedBox2d::BottomLeft), box.corner(Eigen::AlignedBox2d::BottomRight),
                box.corner(Eigen::AlignedBox2d::TopRight), box.corner(Eigen::AlignedBox2d::TopLeft)};
  RasterizeFootprint(fp, value, map);
}

}  // namespace

const char* EnvironmentName(EnvironmentKind kind) {
  switch (kind) {
    case EnvironmentKind::kLabA: return "lab_a";
    case EnvironmentKind::kLabB: return "lab_b";
    case EnvironmentKind::kApartment: return "apartment";
  }
  return "unknown";
}

FallenSpec RandomFallenSpec(const v1::SimOptions& options, Rng* rng) {
  const auto& b = options.body();
  FallenSpec s;
  s.shape.height_m = rng->Uniform(b.min_height_m(), b.max_height_m());
  s.shape.girth = rng->Uniform(b.min_girth(), b.max_girth());
  if (b.max_padding_m() > 0 || b.max_belly_m() > 0 || b.max_bulge_m() > 0) {
    // A stream of its own, seeded from the two draws above: the build
    // takes no draw from `rng`, so the rest of the scene stays as it was.
    uint64_t hb, gb;
    std::memcpy(&hb, &s.shape.height_m, sizeof hb);
    std::memcpy(&gb, &s.shape.girth, sizeof gb);
    Rng build(DeriveSeed(hb, "body-build", gb));
    s.shape.padding_m = build.Uniform(0.0, b.max_padding_m());
    s.shape.belly_m = build.Uniform(0.0, b.max_belly_m());
    s.shape.bulge_m = build.Uniform(0.0, b.max_bulge_m());
    s.shape.bulge_seed = build.Next();
  }
  s.pose = static_cast<BodyPose>(rng->UniformInt(0, 14));
  s.dark_clothes = rng->Bernoulli(b.dark_clothes_probability());
  return s;
}

void RasterizeFootprint(const Footprint& fp, int8_t value, OccupancyMap* map) {
  if (fp.polygon.empty()) return;
  Eigen::AlignedBox2d box;
  Vec2 centroid = Vec2::Zero();
  for (const auto& p : fp.polygon) {
    box.extend(p);
    centroid += p;
  }
  centroid /= static_cast<double>(fp.polygon.size());
  const double res = map->resolution;
  const int c0 = std::max(0, static_cast<int>(std::floor((box.min().x() - map->origin_x) / res)));
  const int r0 = std::max(0, static_cast<int>(std::floor((box.min().y() - map->origin_y) / res)));
  const int c1 = std::min(map->width - 1, static_cast<int>(std::floor((box.max().x() - map->origin_x) / res)));
  const int r1 = std::min(map->height - 1, static_cast<int>(std::floor((box.max().y() - map->origin_y) / res)));
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const Vec2 centre(map->origin_x + (c + 0.5) * res, map->origin_y + (r + 0.5) * res);
      if (InsideConvex(fp.polygon, centre)) map->at(c, r) = value;
    }
  }
  int c, r;
  if (map->WorldToCell(centroid.x(), centroid.y(), &c, &r)) map->at(c, r) = value;
}

absl::StatusOr<Scene> BuildScene(EnvironmentKind kind, const v1::SimOptions& options,
                                 const BodyModel& body, const std::vector<FallenSpec>& fallen,
                                 uint64_t seed) {
  const auto& so = options.scene();
  if (so.min_floor_clutter() > so.max_floor_clutter() || so.min_upright_people() > so.max_upright_people() ||
      so.min_floor_clutter() < 0 || so.min_upright_people() < 0) {
    return absl::InvalidArgumentError("scene: min_* counts must be >= 0 and <= max_*");
  }
  if (so.fallen_clearance_m() < 0 || so.doorway_clearance_m() < 0 || so.min_relief_mm() < 0 || so.min_relief_mm() > so.max_relief_mm() ||
      so.max_relief_mm() > 50 || so.min_relief_wavelength_m() < 0.01 ||
      so.min_relief_wavelength_m() > so.max_relief_wavelength_m()) {
    return absl::InvalidArgumentError(
        "scene: fallen_clearance_m and doorway_clearance_m must be >= 0, relief 0 <= min <= max <= 50 mm, wavelengths "
        "0.01 m <= min <= max");
  }
  if (!(so.clutter_tip_probability() >= 0 && so.clutter_tip_probability() <= 1) || so.min_sag_mm() < 0 ||
      so.min_sag_mm() > so.max_sag_mm() || so.max_sag_mm() > 100 || so.min_sag_wavelength_m() < 0.05 ||
      so.min_sag_wavelength_m() > so.max_sag_wavelength_m()) {
    return absl::InvalidArgumentError(
        "scene: clutter_tip_probability must be in [0, 1], sag 0 <= min_sag_mm <= max_sag_mm <= 100 mm, sag "
        "wavelengths 0.05 m <= min <= max");
  }
  if (so.min_wall_height_m() < 2.1 || so.min_wall_height_m() > so.max_wall_height_m()) {
    return absl::InvalidArgumentError("scene: wall heights must be >= 2.1 m and min <= max");
  }
  if (options.body().min_height_m() <= 0.5 || options.body().min_height_m() > options.body().max_height_m() ||
      options.body().min_girth() <= 0.3 || options.body().min_girth() > options.body().max_girth()) {
    return absl::InvalidArgumentError("body: height/girth ranges must be positive with min <= max");
  }
  if (options.body().max_padding_m() < 0 || options.body().max_padding_m() > 0.1 ||
      options.body().max_belly_m() < 0 || options.body().max_belly_m() > 0.2 ||
      options.body().max_bulge_m() < 0 || options.body().max_bulge_m() > 0.05) {
    return absl::InvalidArgumentError(
        "body: max_padding_m must be in [0, 0.1], max_belly_m in [0, 0.2], max_bulge_m in [0, 0.05] m");
  }
  Builder b(options, body, seed);
  b.scene.kind = kind;
  b.scene.name = EnvironmentName(kind);
  switch (kind) {
    case EnvironmentKind::kLabA: b.LabA(); break;
    case EnvironmentKind::kLabB: b.LabB(); break;
    case EnvironmentKind::kApartment: b.Apartment(); break;
  }
  for (size_t i = 0; i < fallen.size(); ++i) b.PlaceFallen(fallen[i], static_cast<int>(i) + 1);
  b.PlaceClutter();
  b.PlaceUpright();
  b.AssignRelief();
  return std::move(b.scene);
}

void AddSceneToRenderer(const Scene& scene, Renderer* renderer) {
  for (const auto& o : scene.objects) renderer->AddMesh(o.mesh, o.material, o.label, o.relief);
}

OccupancyMap BuildStaticMap(const Scene& scene, double resolution, const v1::SimPatrolOptions& patrol) {
  OccupancyMap m = EmptyMap(scene, resolution, OccupancyMap::kUnknown);
  for (const auto& a : scene.free_areas) FillBox(a, OccupancyMap::kFree, &m);
  for (const auto& o : scene.objects) {
    if (o.kind != ObjectKind::kStructure && o.kind != ObjectKind::kFurniture) continue;
    for (const auto& fp : o.footprints) {
      if (fp.z_max < patrol.map_min_height_m() || fp.z_min > patrol.map_max_height_m()) continue;
      RasterizeFootprint(fp, OccupancyMap::kOccupied, &m);
    }
  }
  return m;
}

OccupancyMap BuildObstacleGrid(const Scene& scene, double resolution, double max_height_m) {
  OccupancyMap m = EmptyMap(scene, resolution, OccupancyMap::kOccupied);
  for (const auto& a : scene.free_areas) FillBox(a, 0, &m);
  for (const auto& o : scene.objects) AddObstacle(o, max_height_m, &m);
  return m;
}

}  // namespace floorwatch::sim
