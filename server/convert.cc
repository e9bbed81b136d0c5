#include "server/convert.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"

namespace floorwatch::server {
namespace {

// The wire is little-endian; so is every platform this builds on (x86-64,
// aarch64); the static_assert keeps it honest.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "big-endian hosts need byte swapping");

bool Finite(const v1::Vector3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace

absl::StatusOr<CameraIntrinsics> IntrinsicsFromProto(const v1::CameraIntrinsics& k) {
  CameraIntrinsics c{k.width(), k.height(), k.fx(), k.fy(), k.cx(), k.cy()};
  absl::Status s = c.Validate();
  if (!s.ok()) return absl::InvalidArgumentError(absl::StrCat("intrinsics: ", s.message()));
  return c;
}

void IntrinsicsToProto(const CameraIntrinsics& k, v1::CameraIntrinsics* out) {
  out->set_width(k.width);
  out->set_height(k.height);
  out->set_fx(k.fx);
  out->set_fy(k.fy);
  out->set_cx(k.cx);
  out->set_cy(k.cy);
}

absl::StatusOr<Pose> PoseFromProto(const v1::Pose& pose) {
  const v1::Vector3& t = pose.translation();
  const v1::Quaternion& q = pose.rotation();
  if (!Finite(t) || !std::isfinite(q.x()) || !std::isfinite(q.y()) || !std::isfinite(q.z()) ||
      !std::isfinite(q.w())) {
    return absl::InvalidArgumentError("frame.pose: non-finite translation or rotation");
  }
  if (std::max({std::abs(t.x()), std::abs(t.y()), std::abs(t.z())}) > kMaxPoseTranslationM) {
    return absl::InvalidArgumentError(absl::StrCat(
        "frame.pose.translation: each coordinate must be within +-", kMaxPoseTranslationM, " m"));
  }
  const double norm = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
  if (std::abs(norm - 1.0) > 1e-3) {
    return absl::InvalidArgumentError(
        absl::StrCat("frame.pose.rotation: quaternion norm ", norm, " is not 1 (tolerance 1e-3)"));
  }
  return MakePose(Eigen::Vector3d(t.x(), t.y(), t.z()),
                  Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()));
}

void PoseToProto(const Pose& pose, v1::Pose* out) {
  const Eigen::Vector3d t = pose.translation();
  const Eigen::Quaterniond q(pose.rotation());
  out->mutable_translation()->set_x(t.x());
  out->mutable_translation()->set_y(t.y());
  out->mutable_translation()->set_z(t.z());
  out->mutable_rotation()->set_x(q.x());
  out->mutable_rotation()->set_y(q.y());
  out->mutable_rotation()->set_z(q.z());
  out->mutable_rotation()->set_w(q.w());
}

absl::StatusOr<Frame> FrameFromProto(const v1::Frame& in, const CameraIntrinsics& k,
                                     double depth_scale, bool require_pose) {
  Frame f;
  if (!std::isfinite(in.timestamp_s())) {
    return absl::InvalidArgumentError("frame.timestamp_s is not finite");
  }
  if (std::abs(in.timestamp_s()) > kMaxTimestampS) {
    return absl::InvalidArgumentError(absl::StrCat("frame.timestamp_s ", in.timestamp_s(),
                                                   " is beyond +-", kMaxTimestampS,
                                                   " s (timestamps are seconds)"));
  }
  f.timestamp = in.timestamp_s();
  if (in.has_pose()) {
    auto pose = PoseFromProto(in.pose());
    if (!pose.ok()) return pose.status();
    f.T_map_camera = *pose;
  } else if (require_pose) {
    return absl::InvalidArgumentError("frame.pose is required in a Patrol session");
  }
  if (depth_scale == 0) depth_scale = 0.001;
  if (absl::Status s = ValidateDepthScale(depth_scale); !s.ok()) return s;
  const size_t pixels = static_cast<size_t>(k.width) * static_cast<size_t>(k.height);
  if (in.has_depth()) {
    const std::string& bytes = in.depth().data();
    if (bytes.size() != 2 * pixels) {
      return absl::InvalidArgumentError(absl::StrCat(
          "frame.depth.data: ", bytes.size(), " bytes, the intrinsics (", k.width, "x", k.height,
          ") need ", 2 * pixels, " (", bytes.size() < 2 * pixels ? "truncated" : "oversized",
          " image data or intrinsics not matching the image)"));
    }
    DepthImage d;
    d.intrinsics = k;
    d.depth_scale = depth_scale;
    d.data.resize(pixels);
    std::memcpy(d.data.data(), bytes.data(), bytes.size());
    f.depth = std::move(d);
  } else if (in.has_cloud()) {
    const v1::PointCloudXYZ& c = in.cloud();
    if (c.width() <= 0 || c.height() <= 0) {
      return absl::InvalidArgumentError("frame.cloud: width and height must be positive");
    }
    const size_t n = static_cast<size_t>(c.width()) * static_cast<size_t>(c.height());
    if (c.height() > 1 && (c.width() != k.width || c.height() != k.height)) {
      return absl::InvalidArgumentError(absl::StrCat("frame.cloud: organised ", c.width(), "x",
                                                     c.height(), " does not match the intrinsics ",
                                                     k.width, "x", k.height));
    }
    if (c.xyz().size() != 12 * n) {
      return absl::InvalidArgumentError(absl::StrCat("frame.cloud.xyz: ", c.xyz().size(),
                                                     " bytes, ", c.width(), "x", c.height(),
                                                     " points need ", 12 * n,
                                                     c.xyz().size() < 12 * n ? " (truncated)" : ""));
    }
    PointCloud cloud;
    cloud.width = c.width();
    cloud.height = c.height();
    cloud.points.resize(n);
    const char* p = c.xyz().data();
    for (size_t i = 0; i < n; ++i) {
      float xyz[3];
      std::memcpy(xyz, p + 12 * i, 12);
      cloud.points[i] = Eigen::Vector3f(xyz[0], xyz[1], xyz[2]);
    }
    f.cloud = std::move(cloud);
  } else {
    return absl::InvalidArgumentError("frame: neither depth nor cloud is set");
  }
  f.source = "request";
  return f;
}

std::string EncodeDepth(const DepthImage& depth) {
  std::string out(depth.data.size() * 2, '\0');
  std::memcpy(out.data(), depth.data.data(), out.size());
  return out;
}

std::string EncodeCloud(const PointCloud& cloud) {
  std::string out(cloud.points.size() * 12, '\0');
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    const float xyz[3] = {cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z()};
    std::memcpy(out.data() + 12 * i, xyz, 12);
  }
  return out;
}

void FrameToProto(const Frame& f, v1::Frame* out) {
  out->set_timestamp_s(f.timestamp);
  if (f.T_map_camera) PoseToProto(*f.T_map_camera, out->mutable_pose());
  if (f.depth) {
    out->mutable_depth()->set_data(EncodeDepth(*f.depth));
  } else if (f.cloud) {
    out->mutable_cloud()->set_width(f.cloud->width);
    out->mutable_cloud()->set_height(f.cloud->height);
    out->mutable_cloud()->set_xyz(EncodeCloud(*f.cloud));
  }
}

void DetectionToProto(const Detection& d, v1::Detection* out) {
  out->mutable_centroid()->set_x(d.centroid.x());
  out->mutable_centroid()->set_y(d.centroid.y());
  out->mutable_centroid()->set_z(d.centroid.z());
  v1::OrientedBox* box = out->mutable_box();
  box->mutable_center()->set_x(d.obb.center.x());
  box->mutable_center()->set_y(d.obb.center.y());
  box->mutable_center()->set_z(d.obb.center.z());
  Eigen::Matrix3d axes = d.obb.axes;
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // a rotation for the quaternion
  const Eigen::Quaterniond q(axes);
  box->mutable_orientation()->set_x(q.x());
  box->mutable_orientation()->set_y(q.y());
  box->mutable_orientation()->set_z(q.z());
  box->mutable_orientation()->set_w(q.w());
  box->mutable_extents()->set_x(d.obb.extents.x());
  box->mutable_extents()->set_y(d.obb.extents.y());
  box->mutable_extents()->set_z(d.obb.extents.z());
  out->set_score(d.score);
  out->set_num_patches(d.num_patches);
  out->set_num_positive(d.num_positive);
  out->set_map_ok(d.map_ok);
  out->set_map_reason(d.map_reason);
}

void DetectionResultToProto(const DetectionResult& r, bool patches, v1::FrameResult* out) {
  out->set_timestamp_s(r.timestamp);
  for (const Detection& d : r.detections) {
    DetectionToProto(d, d.map_ok ? out->add_kept() : out->add_map_rejected());
  }
  if (patches) {
    for (const PatchResult& p : r.patches) {
      v1::Patch* o = out->add_patches();
      o->mutable_centroid()->set_x(p.centroid.x());
      o->mutable_centroid()->set_y(p.centroid.y());
      o->mutable_centroid()->set_z(p.centroid.z());
      o->set_decision(p.decision);
      o->set_positive(p.positive);
      o->set_kept(p.kept);
      o->set_cluster(p.cluster);
    }
  }
  v1::StageTimings* t = out->mutable_timings();
  t->set_preprocess_ms(r.timings.preprocess_ms);
  t->set_supervoxels_ms(r.timings.supervoxels_ms);
  t->set_patch_features_ms(r.timings.patch_features_ms);
  t->set_patch_svm_ms(r.timings.patch_svm_ms);
  t->set_clustering_ms(r.timings.clustering_ms);
  t->set_cluster_features_ms(r.timings.cluster_features_ms);
  t->set_cluster_svm_ms(r.timings.cluster_svm_ms);
  t->set_detector_total_ms(r.timings.total_ms);
  for (const std::string& s : r.diagnostics) out->add_diagnostics(s);
  out->set_input_points(r.input_points);
  out->set_roi_points(r.roi_points);
}

grpc::Status ToGrpcStatus(const absl::Status& status) {
  if (status.ok()) return grpc::Status::OK;
  return grpc::Status(static_cast<grpc::StatusCode>(status.code()), std::string(status.message()));
}

std::string QuoteId(const std::string& id) {
  constexpr size_t kShown = 64;
  if (id.size() <= kShown) return absl::StrCat("'", absl::CHexEscape(id), "'");
  return absl::StrCat("'", absl::CHexEscape(id.substr(0, kShown)), "...' (", id.size(), " bytes)");
}

bool HasControlByte(const std::string& s) {
  return std::any_of(s.begin(), s.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u == 0x7f;
  });
}

}  // namespace floorwatch::server
