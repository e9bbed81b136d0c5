// A Patrol stream as a robot sends it, to a real server (in this process,
// on a loopback port) with the test site and a fake single-view detector
// (tests/server/server_test_util.h), so that what is fuzzed is the
// session logic: the order of starts and frames, their contents, the
// rate limit, multi-view fusion and the alert log. The input is a list of
// records, each an op byte, a little-endian uint16 length and that many
// bytes:
//   op % 4 == 0: the bytes as a PatrolRequest (skipped when they do not parse),
//   op % 4 == 1: a valid test frame at time t (a uint16 in ms, from the
//                payload) with a return at the centre pixel (the next uint16, mm),
//   op % 4 == 2: a valid SessionStart for the site "home",
//   op % 4 == 3: the client stops writing here.
// Every response is read; the stream must end with a status, and the
// server must still answer GetServerInfo afterwards.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <thread>

#include <grpcpp/grpcpp.h>

#include "floorwatch/v1/detector.grpc.pb.h"
#include "server/server.h"
#include "tests/fuzz/fuzz_util.h"
#include "tests/server/server_test_util.h"

namespace {

std::unique_ptr<floorwatch::server::FloorwatchServer>* g_server;
std::unique_ptr<floorwatch::v1::FallDetector::Stub>* g_stub;

uint16_t U16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  floorwatch::server::ServerConfig config = floorwatch::testing::TestConfig(floorwatch::fuzz::ScratchDir());
  auto server = floorwatch::server::FloorwatchServer::Start(config, floorwatch::testing::FakeDeps(0));
  if (!server.ok()) {
    std::fprintf(stderr, "server: %s\n", server.status().ToString().c_str());
    std::abort();
  }
  g_server = new std::unique_ptr<floorwatch::server::FloorwatchServer>(std::move(*server));
  g_stub = new std::unique_ptr<floorwatch::v1::FallDetector::Stub>(
      floorwatch::testing::Connect((*g_server)->port()));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  grpc::ClientContext ctx;
  auto stream = (*g_stub)->Patrol(&ctx);
  std::thread reader([&stream] {
    floorwatch::v1::PatrolResponse response;
    while (stream->Read(&response)) {
    }
  });
  size_t pos = 0;
  while (pos + 3 <= size) {
    const uint8_t op = data[pos];
    const size_t len = std::min<size_t>(U16(data + pos + 1), size - pos - 3);
    const uint8_t* payload = data + pos + 3;
    pos += 3 + len;
    floorwatch::v1::PatrolRequest request;
    if (op % 4 == 0) {
      if (!request.ParseFromArray(payload, static_cast<int>(len))) continue;
    } else if (op % 4 == 1) {
      const double t = len >= 2 ? U16(payload) / 1000.0 : 0.0;
      const uint16_t centre = len >= 4 ? U16(payload + 2) : 1500;
      request = floorwatch::testing::TestFrame(t, centre);
    } else if (op % 4 == 2) {
      *request.mutable_start() = floorwatch::testing::TestStart();
    } else {
      break;
    }
    if (!stream->Write(request)) break;
  }
  stream->WritesDone();
  reader.join();
  const grpc::Status status = stream->Finish();
  floorwatch::fuzz::Report("patrol", absl::Status(static_cast<absl::StatusCode>(status.error_code()),
                                                  status.error_message()));
  grpc::ClientContext info_ctx;
  floorwatch::v1::ServerInfo info;
  if (!(*g_stub)->GetServerInfo(&info_ctx, floorwatch::v1::GetServerInfoRequest(), &info).ok()) {
    std::fprintf(stderr, "the server stopped answering after a patrol\n");
    std::abort();
  }
  return 0;
}
