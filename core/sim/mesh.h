// Triangle meshes for the simulator: primitives (boxes, cylinders,
// ellipsoids) to build rooms and furniture from, transforms, and a small
// Wavefront OBJ reader for the MakeHuman body.
//
// Units are metres; meshes are in whatever frame the caller builds them in
// (the scene builders use the map frame: z up, floor z = 0).
//
//   TriangleMesh table = MakeBox({1.2f, 0.8f, 0.04f});           // centred at 0
//   table.Transform(Eigen::Translation3f(2, 1, 0.74f) * Eigen::AngleAxisf(yaw, Z));
#ifndef FLOORWATCH_CORE_SIM_MESH_H_
#define FLOORWATCH_CORE_SIM_MESH_H_

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "absl/status/statusor.h"

namespace floorwatch::sim {

// How a surface returns the sensor's light (see sensor.h for the effect).
enum class Material : uint8_t {
  kDiffuse = 0,   // walls, wood, fabric: clean returns
  kDark = 1,      // black fabric, dark plastic: frequent dropouts, more noise
  kSpecular = 2,  // polished metal, screens: dropouts and multipath errors
  kGlass = 3,     // glass doors and cabinets: pass-through or noisy returns
};

// Static small-scale relief of a surface (cloth wrinkles, upholstery, worn
// wood): the sensor displaces each return along its ray by
// amplitude_m * n(p / wavelength_m), n a smooth value noise in [-1, 1]
// fixed to the surface (the same bumps in every frame; sensor.cc).
struct SurfaceRelief {
  float amplitude_m = 0.0f;
  float wavelength_m = 0.1f;
  // A second, broad component (sag of cushions, drape of cloth), the same
  // noise at its own scale; 0 = none.
  float sag_amplitude_m = 0.0f;
  float sag_wavelength_m = 0.4f;
};

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices, CCW = outward

  bool empty() const { return triangles.empty(); }
  void Append(const TriangleMesh& other);
  void Transform(const Eigen::Affine3f& T);
  // Axis-aligned bounds of the vertices (empty box for an empty mesh).
  Eigen::AlignedBox3f Bounds() const;
};

// A box of the given full size centred at the origin, axis-aligned.
TriangleMesh MakeBox(const Eigen::Vector3f& size);
// A closed cylinder of `radius` and full `length` along z, centred at 0.
TriangleMesh MakeCylinder(float radius, float length, int segments = 24);
// An ellipsoid with the given semi-axes, centred at 0.
TriangleMesh MakeEllipsoid(const Eigen::Vector3f& radii, int rings = 10, int segments = 16);

// The faces of one `g` group of an OBJ file, triangulated as fans, with the
// file's vertices scaled by `scale`. Only the vertices the group uses are
// kept; `original_index` (when not null) receives, for each kept vertex, its
// 0-based index among all `v` lines of the file. NOT_FOUND when the file
// cannot be read, INVALID_ARGUMENT for a malformed line or a missing group.
absl::StatusOr<TriangleMesh> ReadObjGroup(const std::string& path, const std::string& group,
                                          float scale, std::vector<int>* original_index,
                                          std::vector<Eigen::Vector3f>* all_vertices = nullptr);

}  // namespace floorwatch::sim

#endif  // FLOORWATCH_CORE_SIM_MESH_H_
