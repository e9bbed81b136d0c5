// Test helpers for the service: a fake single-view detector, a small test
// site map, frames of a fake robot, and a server started on a free
// loopback port.
//
// The fake detector reports one detection when the centre pixel of a depth
// frame has a return (and 4,000 empty patches when the frame wants patches)
// frame has a return: at map point (depth_m, 1.0, 0.15) (x = the centre
// depth in metres), so a test chooses where the "person" is. The test map
// (5 m x 5 m, 5 cm cells, origin 0,0) is free except a wall at x >= 4 m, so
// a centre depth of 4.5 m gives a detection the map rejects.
#ifndef FLOORWATCH_TESTS_SERVER_SERVER_TEST_UTIL_H_
#define FLOORWATCH_TESTS_SERVER_SERVER_TEST_UTIL_H_

#include <atomic>
#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>

#include "core/detect/detection.h"
#include "floorwatch/v1/detector.grpc.pb.h"
#include "server/config.pb.h"
#include "server/server.h"

namespace floorwatch::testing {

class FakeDetector final : public DetectorInterface {
 public:
  explicit FakeDetector(int delay_ms = 0) : delay_ms_(delay_ms) {}
  absl::StatusOr<DetectionResult> Detect(const Frame& frame, const DetectRequest& request) override;
  std::string name() const override { return "fake"; }

 private:
  int delay_ms_;
};

// 32x24 pixels, f = 20 px.
CameraIntrinsics TestIntrinsics();
// T_map_camera of a camera at (0, 1, 0.5) m looking along map +x.
Pose TestPose();
// A depth frame: every pixel `background_mm`, the centre pixel `centre_mm`.
DepthImage TestDepth(uint16_t centre_mm, uint16_t background_mm = 2000);

v1::SessionStart TestStart(const std::string& robot = "robot-1", const std::string& site = "home");
// A Patrol frame at time t with TestPose and TestDepth(centre_mm).
v1::PatrolRequest TestFrame(double t, uint16_t centre_mm);

// Writes the test map (map.yaml + map.pgm) into `dir`; returns the YAML path.
std::string WriteTestMap(const std::string& dir);

// A config for tests: port 0 on 127.0.0.1, one site "home" with the test
// map, alert log in `dir`, fast fusion (validation every 1 s, 3 detections,
// cleared after 1 s of empty views).
server::ServerConfig TestConfig(const std::string& dir);

// Deps with FakeDetector(delay_ms).
server::ServiceDeps FakeDeps(int delay_ms = 0);

std::unique_ptr<v1::FallDetector::Stub> Connect(int port);
// A stub on its own channel with HTTP/2 window growth (BDP probing) off, so
// that a client that stops reading fills the server's send window soon.
std::unique_ptr<v1::FallDetector::Stub> ConnectWithSmallWindows(int port);

}  // namespace floorwatch::testing

#endif  // FLOORWATCH_TESTS_SERVER_SERVER_TEST_UTIL_H_
