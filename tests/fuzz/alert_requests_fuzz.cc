// The alert RPCs of a real server (in this process, on a loopback port,
// with the test site and a fake single-view detector; tests/server/
// server_test_util.h): WatchAlerts, ListAlerts and ResolveAlert requests
// from the input, against an alert log that a fixed patrol fills before
// each input (a person seen in 12 frames, validated after 3 detections).
// The input is a list of records, each an op byte, a little-endian uint16
// length and that many bytes:
//   op % 4 == 0: the bytes as a WatchAlertsRequest (skipped when they do
//                not parse); its events are read for at most 50 ms,
//   op % 4 == 1: the bytes as a ListAlertsRequest,
//   op % 4 == 2: the bytes as a ResolveAlertRequest,
//   op % 4 == 3: ResolveAlert of the first alert ListAlerts gives, with the
//                bytes as resolved_by (so that the fuzzer reaches an id it
//                cannot guess: ids carry the server's clock).
// Every call must end with a status, and the server must still answer
// GetServerInfo after each input.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include <grpcpp/grpcpp.h>

#include "floorwatch/v1/detector.grpc.pb.h"
#include "server/server.h"
#include "tests/fuzz/fuzz_util.h"
#include "tests/server/server_test_util.h"

namespace {

namespace v1 = floorwatch::v1;

std::unique_ptr<floorwatch::server::FloorwatchServer>* g_server;
std::unique_ptr<v1::FallDetector::Stub>* g_stub;
double g_clock = 0;  // sensor time of the patrols, s: each starts where the last ended

uint16_t U16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }

void ReportStatus(const char* stage, const grpc::Status& s) {
  floorwatch::fuzz::Report(stage, absl::Status(static_cast<absl::StatusCode>(s.error_code()), s.error_message()));
}

// A patrol that validates one person: an alert for the input to work on.
void Patrol() {
  grpc::ClientContext ctx;
  auto stream = (*g_stub)->Patrol(&ctx);
  v1::PatrolRequest start;
  *start.mutable_start() = floorwatch::testing::TestStart("robot-fuzz");
  v1::PatrolResponse response;
  bool ok = stream->Write(start) && stream->Read(&response);
  for (int i = 0; ok && i < 12; ++i) {
    ok = stream->Write(floorwatch::testing::TestFrame(g_clock, 1500)) && stream->Read(&response);
    g_clock += 0.1;
  }
  g_clock += 10.0;
  stream->WritesDone();
  ReportStatus("patrol", stream->Finish());
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  floorwatch::server::ServerConfig config = floorwatch::testing::TestConfig(floorwatch::fuzz::ScratchDir());
  auto server = floorwatch::server::FloorwatchServer::Start(config, floorwatch::testing::FakeDeps(0));
  if (!server.ok()) {
    std::fprintf(stderr, "server: %s\n", server.status().ToString().c_str());
    std::abort();
  }
  g_server = new std::unique_ptr<floorwatch::server::FloorwatchServer>(std::move(*server));
  g_stub = new std::unique_ptr<v1::FallDetector::Stub>(floorwatch::testing::Connect((*g_server)->port()));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Patrol();
  size_t pos = 0;
  while (pos + 3 <= size) {
    const uint8_t op = data[pos];
    const size_t len = std::min<size_t>(U16(data + pos + 1), size - pos - 3);
    const std::string payload(reinterpret_cast<const char*>(data + pos + 3), len);
    pos += 3 + len;
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::milliseconds(op % 4 == 0 ? 50 : 2000));
    if (op % 4 == 0) {
      v1::WatchAlertsRequest request;
      if (!request.ParseFromString(payload)) continue;
      auto reader = (*g_stub)->WatchAlerts(&ctx, request);
      v1::AlertEvent event;
      while (reader->Read(&event)) {
      }
      const grpc::Status s = reader->Finish();
      // The deadline ends a watch that is still live; anything else is the
      // server's answer to the request.
      if (s.error_code() != grpc::StatusCode::DEADLINE_EXCEEDED) ReportStatus("watch", s);
    } else if (op % 4 == 1) {
      v1::ListAlertsRequest request;
      if (!request.ParseFromString(payload)) continue;
      v1::ListAlertsResponse response;
      ReportStatus("list", (*g_stub)->ListAlerts(&ctx, request, &response));
    } else {
      v1::ResolveAlertRequest request;
      if (op % 4 == 2) {
        if (!request.ParseFromString(payload)) continue;
      } else {
        grpc::ClientContext list_ctx;
        v1::ListAlertsResponse alerts;
        if (!(*g_stub)->ListAlerts(&list_ctx, v1::ListAlertsRequest(), &alerts).ok() ||
            alerts.alerts_size() == 0) {
          continue;
        }
        request.set_alert_id(alerts.alerts(0).alert_id());
        request.set_resolved_by(payload);
      }
      v1::ResolveAlertResponse response;
      ReportStatus("resolve", (*g_stub)->ResolveAlert(&ctx, request, &response));
    }
  }
  grpc::ClientContext info_ctx;
  v1::ServerInfo info;
  if (!(*g_stub)->GetServerInfo(&info_ctx, v1::GetServerInfoRequest(), &info).ok()) {
    std::fprintf(stderr, "the server stopped answering after the alert requests\n");
    std::abort();
  }
  return 0;
}
