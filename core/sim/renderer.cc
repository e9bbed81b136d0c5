#include "core/sim/renderer.h"

#include <cmath>
#include <cstring>

#include <embree3/rtcore.h>

namespace floorwatch::sim {
namespace {
RTCDevice Dev(void* p) { return static_cast<RTCDevice>(p); }
RTCScene Scn(void* p) { return static_cast<RTCScene>(p); }
}  // namespace

Renderer::Renderer() {
  device_ = rtcNewDevice("threads=1,set_affinity=0");
  scene_ = rtcNewScene(Dev(device_));
  rtcSetSceneBuildQuality(Scn(scene_), RTC_BUILD_QUALITY_MEDIUM);
}

Renderer::~Renderer() {
  if (scene_) rtcReleaseScene(Scn(scene_));
  if (device_) rtcReleaseDevice(Dev(device_));
}

void Renderer::Clear() {
  rtcReleaseScene(Scn(scene_));
  scene_ = rtcNewScene(Dev(device_));
  rtcSetSceneBuildQuality(Scn(scene_), RTC_BUILD_QUALITY_MEDIUM);
  surfaces_.clear();
  num_triangles_ = 0;
  committed_ = false;
}

int Renderer::AddMesh(const TriangleMesh& mesh, Material material, uint16_t label,
                      SurfaceRelief relief) {
  if (mesh.empty()) return -1;
  RTCGeometry geom = rtcNewGeometry(Dev(device_), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                        mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    v[3 * i + 0] = mesh.vertices[i].x();
    v[3 * i + 1] = mesh.vertices[i].y();
    v[3 * i + 2] = mesh.vertices[i].z();
  }
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0,
                                                             RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                             mesh.triangles.size()));
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    idx[3 * i + 0] = static_cast<unsigned>(mesh.triangles[i][0]);
    idx[3 * i + 1] = static_cast<unsigned>(mesh.triangles[i][1]);
    idx[3 * i + 2] = static_cast<unsigned>(mesh.triangles[i][2]);
  }
  rtcCommitGeometry(geom);
  const unsigned id = rtcAttachGeometry(Scn(scene_), geom);
  rtcReleaseGeometry(geom);
  if (id >= surfaces_.size()) surfaces_.resize(id + 1);
  surfaces_[id] = SurfaceInfo{material, label, relief};
  num_triangles_ += mesh.triangles.size();
  committed_ = false;
  return static_cast<int>(id);
}

void Renderer::Commit() {
  rtcCommitScene(Scn(scene_));
  committed_ = true;
}

bool Renderer::Intersect(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float t_near,
                         float t_far, RayHit* hit) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = origin.x();
  rh.ray.org_y = origin.y();
  rh.ray.org_z = origin.z();
  rh.ray.dir_x = dir.x();
  rh.ray.dir_y = dir.y();
  rh.ray.dir_z = dir.z();
  rh.ray.tnear = t_near;
  rh.ray.tfar = t_far;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(Scn(scene_), &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
    hit->geometry = -1;
    return false;
  }
  hit->t = rh.ray.tfar;
  hit->geometry = static_cast<int>(rh.hit.geomID);
  Eigen::Vector3f n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  const float len = n.norm();
  hit->normal = len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f(0, 0, 1);
  return true;
}

void Renderer::CastPrimary(const CameraIntrinsics& k, const Pose& T_map_camera, float max_depth,
                           std::vector<RayHit>* hits) const {
  hits->assign(static_cast<size_t>(k.width) * k.height, RayHit());
  const Eigen::Matrix3f R = T_map_camera.linear().cast<float>();
  const Eigen::Vector3f o = T_map_camera.translation().cast<float>();
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) int valid[16];
  alignas(64) RTCRayHit16 rh;
  for (int v0 = 0; v0 < k.height; v0 += 4) {
    for (int u0 = 0; u0 < k.width; u0 += 4) {
      for (int j = 0; j < 16; ++j) {
        const int u = u0 + (j & 3), v = v0 + (j >> 2);
        valid[j] = (u < k.width && v < k.height) ? -1 : 0;
        const Eigen::Vector3f d = R * Eigen::Vector3f(static_cast<float>((u - k.cx) / k.fx),
                                                      static_cast<float>((v - k.cy) / k.fy), 1.0f);
        rh.ray.org_x[j] = o.x();
        rh.ray.org_y[j] = o.y();
        rh.ray.org_z[j] = o.z();
        rh.ray.dir_x[j] = d.x();
        rh.ray.dir_y[j] = d.y();
        rh.ray.dir_z[j] = d.z();
        rh.ray.tnear[j] = 1e-3f;
        rh.ray.tfar[j] = max_depth;
        rh.ray.time[j] = 0.0f;
        rh.ray.mask[j] = 0xFFFFFFFFu;
        rh.ray.id[j] = static_cast<unsigned>(j);
        rh.ray.flags[j] = 0;
        rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, Scn(scene_), &ctx, &rh);
      for (int j = 0; j < 16; ++j) {
        if (!valid[j] || rh.hit.geomID[j] == RTC_INVALID_GEOMETRY_ID) continue;
        const int u = u0 + (j & 3), v = v0 + (j >> 2);
        RayHit& h = (*hits)[static_cast<size_t>(v) * k.width + u];
        h.t = rh.ray.tfar[j];
        h.geometry = static_cast<int>(rh.hit.geomID[j]);
        Eigen::Vector3f n(rh.hit.Ng_x[j], rh.hit.Ng_y[j], rh.hit.Ng_z[j]);
        const float len = n.norm();
        h.normal = len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f(0, 0, 1);
      }
    }
  }
}

RayImage Renderer::RenderIdeal(const CameraIntrinsics& k, const Pose& T_map_camera,
                               float max_depth) const {
  RayImage img;
  img.width = k.width;
  img.height = k.height;
  const size_t n = static_cast<size_t>(k.width) * k.height;
  img.depth.assign(n, 0.0f);
  img.geometry.assign(n, -1);
  img.cos_incidence.assign(n, 0.0f);
  const Eigen::Matrix3f R = T_map_camera.linear().cast<float>();
  std::vector<RayHit> hits;
  CastPrimary(k, T_map_camera, max_depth, &hits);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const size_t i = static_cast<size_t>(v) * k.width + u;
      if (hits[i].geometry < 0) continue;
      const Eigen::Vector3f d = R * Eigen::Vector3f(static_cast<float>((u - k.cx) / k.fx),
                                                    static_cast<float>((v - k.cy) / k.fy), 1.0f);
      // With d_cam.z == 1 the ray parameter t is the depth z itself.
      img.depth[i] = hits[i].t;
      img.geometry[i] = hits[i].geometry;
      img.cos_incidence[i] = std::abs(hits[i].normal.dot(d)) / d.norm();
    }
  }
  return img;
}

}  // namespace floorwatch::sim
