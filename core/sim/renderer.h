// Ray casting of triangle meshes with Embree 3: the geometric core of the
// simulated depth sensor.
//
// A Renderer holds one Embree scene. Add meshes (map frame, metres), each
// with a material and a label (0 = not a fallen person, k > 0 = person k),
// Commit(), then cast rays. RenderIdeal() gives the noise-free depth image
// of a pinhole camera (depth = z along the optical axis, metres) with the
// hit geometry of every pixel; sensor.h adds the Kinect v2 noise on top.
//
//   Renderer r;
//   r.AddMesh(MakeBox({4, 4, 0.1f}), Material::kDiffuse, 0);
//   r.Commit();
//   RayImage img = r.RenderIdeal(CameraIntrinsics::KinectV2(), T_map_camera);
//
// Not thread-safe while adding meshes; after Commit() Intersect() may be
// called concurrently. Embree runs with one thread (deterministic, and the
// machine's cores are shared).
#ifndef FLOORWATCH_CORE_SIM_RENDERER_H_
#define FLOORWATCH_CORE_SIM_RENDERER_H_

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/types.h"
#include "core/sim/mesh.h"

namespace floorwatch::sim {

struct SurfaceInfo {
  Material material = Material::kDiffuse;
  uint16_t label = 0;
  SurfaceRelief relief;
};

struct RayHit {
  float t = 0.0f;                 // ray parameter of the hit (distance if dir is unit)
  int geometry = -1;              // index returned by AddMesh, -1 = miss
  Eigen::Vector3f normal{0, 0, 1};  // unit geometric normal, map frame
};

// Per pixel, noise free: depth z (metres, 0 = miss), the hit geometry (-1 =
// miss) and the cosine of the incidence angle.
struct RayImage {
  int width = 0;
  int height = 0;
  std::vector<float> depth;
  std::vector<int> geometry;
  std::vector<float> cos_incidence;
};

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Adds a mesh; returns its geometry index. Empty meshes are ignored (-1).
  int AddMesh(const TriangleMesh& mesh, Material material, uint16_t label,
              SurfaceRelief relief = {});
  // Builds the acceleration structure; required before casting rays.
  void Commit();
  // Removes every mesh.
  void Clear();

  // Closest hit along origin + t * dir for t in (t_near, t_far).
  bool Intersect(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float t_near,
                 float t_far, RayHit* hit) const;
  const SurfaceInfo& surface(int geometry) const { return surfaces_[geometry]; }
  int num_geometries() const { return static_cast<int>(surfaces_.size()); }
  size_t num_triangles() const { return num_triangles_; }

  // The first hit of every pixel's ray (row-major), cast in coherent 4x4
  // packets (rtcIntersect16). Rays as in RenderIdeal; hit.t is the depth z.
  void CastPrimary(const CameraIntrinsics& k, const Pose& T_map_camera, float max_depth,
                   std::vector<RayHit>* hits) const;

  // Noise-free pinhole render. Pixel (u, v) looks along
  // ((u - cx) / fx, (v - cy) / fy, 1) in the optical frame (the convention of
  // DepthToCloud), so depth * that ray is the 3D point.
  RayImage RenderIdeal(const CameraIntrinsics& k, const Pose& T_map_camera,
                       float max_depth = 100.0f) const;

 private:
  void* device_ = nullptr;  // RTCDevice
  void* scene_ = nullptr;   // RTCScene
  bool committed_ = false;
  std::vector<SurfaceInfo> surfaces_;
  size_t num_triangles_ = 0;
};

}  // namespace floorwatch::sim

#endif  // FLOORWATCH_CORE_SIM_RENDERER_H_
