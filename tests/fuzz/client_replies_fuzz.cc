// The `floorwatch` client's service commands (stream, watch, status,
// resolve) against a scripted server: a gRPC service in this process whose
// every reply and every call's status come from the input. What is fuzzed
// is what the client does with a server's answers: replies out of order or
// missing, any field values (NaN and huge positions, a zero or tiny frame
// rate, any sequence numbers), any status codes. Each command must return
// an exit code, within libFuzzer's time limit.
//
// The input: its first byte picks the command (% 4: stream, watch, status,
// resolve); then records, each an op byte, a little-endian uint16 length
// and that many bytes, queued for the server:
//   op % 6 == 0: a PatrolResponse (the bytes, parsed; empty when they do not parse),
//   op % 6 == 1: an AlertEvent for WatchAlerts,
//   op % 6 == 2: a ServerInfo for GetServerInfo,
//   op % 6 == 3: a ListAlertsResponse for ListAlerts,
//   op % 6 == 4: a ResolveAlertResponse for ResolveAlert,
//   op % 6 == 5: the status ending the next call: code = first byte % 17,
//                the message the rest.
// (A `started` reply's max_fps in [0.001, 1) is raised to 1, so that the
// client's pacing stays within the time limit.)
// Patrol answers each request with the next PatrolResponse and ends the
// call with the next status (OK when none) once they run out; WatchAlerts
// sends every queued event and ends with the next status (NOT_FOUND when
// none, so that the watch stops; at most 2 calls are scripted); the unary
// calls answer their next reply (empty when none) with the next status.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <grpcpp/grpcpp.h>

#include "client/commands.h"
#include "core/io/sequence.h"
#include "floorwatch/v1/detector.grpc.pb.h"
#include "tests/fuzz/fuzz_util.h"
#include "tests/server/server_test_util.h"

namespace {

namespace v1 = floorwatch::v1;

struct Script {
  std::deque<std::string> patrol, events, info, list, resolve;
  std::deque<grpc::Status> statuses;
  int watch_calls = 0;
};

std::mutex g_mu;
Script g_script;

template <typename T>
T Pop(std::deque<std::string>* q) {
  T m;
  if (!q->empty()) {
    (void)m.ParseFromString(q->front());
    q->pop_front();
  }
  return m;
}

grpc::Status PopStatus(const grpc::Status& otherwise) {
  if (g_script.statuses.empty()) return otherwise;
  grpc::Status s = g_script.statuses.front();
  g_script.statuses.pop_front();
  return s;
}

class ScriptedServer final : public v1::FallDetector::Service {
 public:
  grpc::Status Patrol(grpc::ServerContext*,
                      grpc::ServerReaderWriter<v1::PatrolResponse, v1::PatrolRequest>* stream) override {
    v1::PatrolRequest request;
    while (stream->Read(&request)) {
      v1::PatrolResponse reply;
      {
        std::lock_guard<std::mutex> lock(g_mu);
        if (g_script.patrol.empty()) return PopStatus(grpc::Status::OK);
        reply = Pop<v1::PatrolResponse>(&g_script.patrol);
      }
      // A limit of 0.001-1 fps is one the client keeps by waiting 1-1000 s
      // per frame, as it should; raised to 1 fps so that an input stays
      // within the fuzzer's time limit. Other values reach the client.
      const double fps = reply.started().max_fps();
      if (reply.has_started() && fps >= 0.001 && fps < 1) reply.mutable_started()->set_max_fps(1);
      if (!stream->Write(reply)) break;
    }
    std::lock_guard<std::mutex> lock(g_mu);
    return PopStatus(grpc::Status::OK);
  }
  grpc::Status WatchAlerts(grpc::ServerContext*, const v1::WatchAlertsRequest*,
                           grpc::ServerWriter<v1::AlertEvent>* writer) override {
    std::deque<std::string> events;
    {
      std::lock_guard<std::mutex> lock(g_mu);
      const grpc::Status end(grpc::StatusCode::NOT_FOUND, "the script has ended");
      if (++g_script.watch_calls > 2) return end;
      events.swap(g_script.events);
    }
    while (!events.empty()) {
      if (!writer->Write(Pop<v1::AlertEvent>(&events))) break;
    }
    std::lock_guard<std::mutex> lock(g_mu);
    return PopStatus(grpc::Status(grpc::StatusCode::NOT_FOUND, "the script has ended"));
  }
  grpc::Status ListAlerts(grpc::ServerContext*, const v1::ListAlertsRequest*,
                          v1::ListAlertsResponse* reply) override {
    std::lock_guard<std::mutex> lock(g_mu);
    *reply = Pop<v1::ListAlertsResponse>(&g_script.list);
    return PopStatus(grpc::Status::OK);
  }
  grpc::Status ResolveAlert(grpc::ServerContext*, const v1::ResolveAlertRequest*,
                            v1::ResolveAlertResponse* reply) override {
    std::lock_guard<std::mutex> lock(g_mu);
    *reply = Pop<v1::ResolveAlertResponse>(&g_script.resolve);
    return PopStatus(grpc::Status::OK);
  }
  grpc::Status GetServerInfo(grpc::ServerContext*, const v1::GetServerInfoRequest*,
                             v1::ServerInfo* reply) override {
    std::lock_guard<std::mutex> lock(g_mu);
    *reply = Pop<v1::ServerInfo>(&g_script.info);
    return PopStatus(grpc::Status::OK);
  }
};

ScriptedServer* g_service;
grpc::Server* g_server;
std::string* g_address;
std::string* g_sequence;
std::ostringstream* g_sink;

uint16_t U16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }

// Three frames of the test camera with poses and a 4 x 4 m map, so that
// `stream --png` draws the replies' positions on it.
std::string WriteSequence() {
  const std::string dir = floorwatch::fuzz::ScratchDir() + "/seq";
  floorwatch::SequenceInfo info;
  info.name = "home";
  info.kind = floorwatch::SequenceKind::kPatrol;
  info.camera = floorwatch::testing::TestIntrinsics();
  auto w = floorwatch::SequenceWriter::Create(dir, info);
  if (!w.ok()) std::abort();
  const floorwatch::Pose pose = floorwatch::testing::TestPose();
  for (int i = 0; i < 3; ++i) {
    if (!w->AddFrame(0.1 * i, floorwatch::testing::TestDepth(2000), nullptr, &pose).ok()) std::abort();
  }
  floorwatch::OccupancyMap map;
  map.width = map.height = 80;
  map.origin_x = map.origin_y = -2.0;
  map.data.assign(80 * 80, floorwatch::OccupancyMap::kFree);
  if (!w->WriteMap(map).ok() || !w->Finish().ok()) std::abort();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  g_service = new ScriptedServer;
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  builder.RegisterService(g_service);
  g_server = builder.BuildAndStart().release();
  if (g_server == nullptr || port <= 0) std::abort();
  g_address = new std::string("127.0.0.1:" + std::to_string(port));
  g_sequence = new std::string(WriteSequence());
  // The commands' output goes nowhere (FLOORWATCH_FUZZ_VERBOSE: to the terminal).
  if (std::getenv("FLOORWATCH_FUZZ_VERBOSE") == nullptr) {
    g_sink = new std::ostringstream;
    std::cout.rdbuf(g_sink->rdbuf());
    std::cerr.rdbuf(g_sink->rdbuf());
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const int command = data[0] % 4;
  {
    std::lock_guard<std::mutex> lock(g_mu);
    g_script = Script{};
    size_t pos = 1;
    while (pos + 3 <= size) {
      const uint8_t op = data[pos];
      const size_t len = std::min<size_t>(U16(data + pos + 1), size - pos - 3);
      const std::string payload(reinterpret_cast<const char*>(data + pos + 3), len);
      pos += 3 + len;
      switch (op % 6) {
        case 0: g_script.patrol.push_back(payload); break;
        case 1: g_script.events.push_back(payload); break;
        case 2: g_script.info.push_back(payload); break;
        case 3: g_script.list.push_back(payload); break;
        case 4: g_script.resolve.push_back(payload); break;
        default: {
          const int code = payload.empty() ? 0 : static_cast<uint8_t>(payload[0]) % 17;
          g_script.statuses.emplace_back(static_cast<grpc::StatusCode>(code),
                                         payload.empty() ? "" : payload.substr(1));
        }
      }
    }
  }
  const std::string scratch = floorwatch::fuzz::ScratchDir();
  std::vector<std::string> args = {"floorwatch"};
  switch (command) {
    case 0:
      args.insert(args.end(), {"stream", *g_sequence, "--server", *g_address, "--rate", "max", "--quiet",
                               "--png", scratch + "/patrol.png"});
      break;
    case 1:
      std::remove((scratch + "/watch.state").c_str());
      args.insert(args.end(), {"watch", "--server", *g_address, "--state-file", scratch + "/watch.state",
                               "--count", std::to_string(size % 5)});
      break;
    case 2:
      args.insert(args.end(), {"status", "--server", *g_address});
      break;
    default:
      args.insert(args.end(), {"resolve", "alert-1", "--by", "fuzz", "--server", *g_address});
  }
  CLI::App app("floorwatch");
  app.require_subcommand(1);
  int exit_code = -1;
  floorwatch::cli::RegisterServiceCommands(app, &exit_code);
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    std::abort();  // the arguments are fixed: a parse error is the harness's bug
  }
  if (exit_code < 0) std::abort();  // every command sets its exit code
  if (g_sink != nullptr) g_sink->str("");
  floorwatch::fuzz::Report(args[1].c_str(),
                           exit_code == 0 ? absl::OkStatus()
                                          : absl::UnknownError("exit code " + std::to_string(exit_code)));
  return 0;
}
