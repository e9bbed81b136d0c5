#include "tests/server/server_test_util.h"

#include <chrono>
#include <thread>

#include "absl/strings/str_cat.h"
#include "core/io/map_io.h"
#include "server/convert.h"

namespace floorwatch::testing {

absl::StatusOr<DetectionResult> FakeDetector::Detect(const Frame& frame, const DetectRequest& request) {
  if (delay_ms_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms_));
  DetectionResult r;
  r.timestamp = frame.timestamp;
  r.in_map_frame = frame.T_map_camera.has_value();
  if (!frame.depth) return r;
  const DepthImage& d = *frame.depth;
  r.input_points = d.data.size();
  const float centre = d.MetresAt(d.width() / 2, d.height() / 2);
  if (centre > 0) {
    Detection det;
    det.centroid = r.in_map_frame ? Eigen::Vector3d(centre, 1.0, 0.15)
                                  : Eigen::Vector3d(0.0, 0.0, centre);
    det.obb.center = det.centroid;
    det.obb.extents = Eigen::Vector3d(1.6, 0.5, 0.3);
    det.score = 1.0;
    det.num_patches = 10;
    det.num_positive = 8;
    r.detections.push_back(det);
  }
  // Frame.want_patches: a large answer (4,000 patches, about 100 kB), for
  // tests of a client that stops reading.
  if (request.keep_patches) r.patches.resize(4000);
  return r;
}

CameraIntrinsics TestIntrinsics() { return {32, 24, 20.0, 20.0, 16.0, 12.0}; }

Pose TestPose() {
  Eigen::Matrix3d R;
  // Optical z -> map +x, optical x -> map -y, optical y -> map -z.
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Pose p = Pose::Identity();
  p.linear() = R;
  p.translation() = Eigen::Vector3d(0.0, 1.0, 0.5);
  return p;
}

DepthImage TestDepth(uint16_t centre_mm, uint16_t background_mm) {
  DepthImage d;
  d.intrinsics = TestIntrinsics();
  d.data.assign(static_cast<size_t>(d.width()) * d.height(), background_mm);
  d.data[static_cast<size_t>(d.height() / 2) * d.width() + d.width() / 2] = centre_mm;
  return d;
}

v1::SessionStart TestStart(const std::string& robot, const std::string& site) {
  v1::SessionStart s;
  s.set_robot_id(robot);
  s.set_site_id(site);
  server::IntrinsicsToProto(TestIntrinsics(), s.mutable_intrinsics());
  s.set_depth_scale(0.001);
  return s;
}

v1::PatrolRequest TestFrame(double t, uint16_t centre_mm) {
  v1::PatrolRequest r;
  v1::Frame* f = r.mutable_frame();
  f->set_timestamp_s(t);
  server::PoseToProto(TestPose(), f->mutable_pose());
  f->mutable_depth()->set_data(server::EncodeDepth(TestDepth(centre_mm)));
  return r;
}

std::string WriteTestMap(const std::string& dir) {
  OccupancyMap map;
  map.width = 100;
  map.height = 100;
  map.resolution = 0.05;
  map.data.assign(100 * 100, OccupancyMap::kFree);
  for (int row = 0; row < 100; ++row) {
    for (int col = 80; col < 100; ++col) map.at(col, row) = OccupancyMap::kOccupied;
  }
  const std::string yaml = dir + "/map.yaml";
  absl::Status s = SaveMapTrinary(yaml, map);
  if (!s.ok()) return "";
  return yaml;
}

server::ServerConfig TestConfig(const std::string& dir) {
  server::ServerConfig c;
  c.set_listen_address("127.0.0.1:0");
  c.set_alert_db(dir + "/alerts.db");
  c.set_workers(2);
  c.set_max_fps(0);
  c.set_drain_timeout_s(5);
  server::SiteConfig* site = c.add_sites();
  site->set_id("home");
  site->set_map(WriteTestMap(dir));
  v1::FusionOptions* f = c.mutable_fusion();
  f->set_validation_period_s(1.0);
  f->set_min_detections(3);
  f->set_clear_after_s(1.0);
  return c;
}

server::ServiceDeps FakeDeps(int delay_ms) {
  server::ServiceDeps deps;
  deps.detector_factory = [delay_ms]() -> absl::StatusOr<std::unique_ptr<DetectorInterface>> {
    return std::unique_ptr<DetectorInterface>(new FakeDetector(delay_ms));
  };
  return deps;
}

std::unique_ptr<v1::FallDetector::Stub> Connect(int port) {
  auto channel = grpc::CreateChannel(absl::StrCat("127.0.0.1:", port),
                                     grpc::InsecureChannelCredentials());
  return v1::FallDetector::NewStub(channel);
}

std::unique_ptr<v1::FallDetector::Stub> ConnectWithSmallWindows(int port) {
  grpc::ChannelArguments args;
  args.SetInt("grpc.http2.bdp_probe", 0);
  args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);  // not the other tests' connection
  auto channel = grpc::CreateCustomChannel(absl::StrCat("127.0.0.1:", port),
                                           grpc::InsecureChannelCredentials(), args);
  return v1::FallDetector::NewStub(channel);
}

}  // namespace floorwatch::testing
