// floorwatch-server as a library: builds the gRPC server around a
// FallDetectorService (TLS/mTLS, message size limit, health service,
// reflection), starts it, and shuts it down gracefully.
//
//   FW_ASSIGN_OR_RETURN(auto server, FloorwatchServer::Start(config, std::move(deps)));
//   std::cout << "listening on port " << server->port() << "\n";
//   server->Shutdown();   // drain (in-flight frames finish), then stop
//
// Health: the standard grpc.health.v1 service reports SERVING for "" and
// "floorwatch.v1.FallDetector" once Start returns. The port opens first and
// says NOT_SERVING (every FallDetector call UNAVAILABLE) while the models and
// maps load; NOT_SERVING again from the start of Shutdown.
#ifndef FLOORWATCH_SERVER_SERVER_H_
#define FLOORWATCH_SERVER_SERVER_H_

#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>

#include "absl/status/statusor.h"
#include "server/config.pb.h"
#include "server/service.h"

namespace floorwatch::server {

// Reads config.tls's files as Start does, so that floorwatch-server can
// refuse them before it loads the models: INVALID_ARGUMENT for a folder or
// a file that is not PEM (no -----BEGIN line; a configuration error), the
// read's own status (NOT_FOUND, PERMISSION_DENIED) for a file it cannot
// read. OK without TLS.
absl::Status CheckTlsFiles(const ServerConfig& config);

class FloorwatchServer {
 public:
  // Validates the config, builds the service (loads maps, detectors, alert
  // log, tokens), binds the listen address. FAILED_PRECONDITION when the
  // address cannot be bound; others as ValidateServerConfig and
  // FallDetectorService::Load.
  static absl::StatusOr<std::unique_ptr<FloorwatchServer>> Start(const ServerConfig& config,
                                                                 ServiceDeps deps);
  ~FloorwatchServer();  // Shutdown()

  int port() const { return port_; }
  // Drain: health NOT_SERVING, new work refused, streams waiting for their
  // client end with UNAVAILABLE, in-flight frames finish and are answered
  // (up to config.drain_timeout_s) and their streams end with UNAVAILABLE;
  // then the server stops (what is still open is cancelled after a 1 s
  // grace). Idempotent.
  void Shutdown();
  // Blocks until the server has shut down.
  void Wait();
  FallDetectorService* service() { return service_.get(); }

 private:
  FloorwatchServer() = default;
  ServerConfig config_;
  std::unique_ptr<FallDetectorService> service_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  bool shut_down_ = false;
};

}  // namespace floorwatch::server

#endif  // FLOORWATCH_SERVER_SERVER_H_
