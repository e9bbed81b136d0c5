#include "server/server.h"

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "core/io/text_formats.h"
#include "grpc/health/v1/health.pb.h"
#include "server/config.h"

namespace floorwatch::server {
namespace {

// A TLS file's text. gRPC takes an empty or garbled PEM (a folder reads as
// empty) only to fail in BuildAndStart, which the server reported as
// "cannot listen on ADDRESS": the file and the field are named here instead.
absl::StatusOr<std::string> ReadPemFile(const char* field, const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return absl::InvalidArgumentError(absl::StrCat("config: ", field, " '", path, "' is a folder, not a PEM file"));
  }
  auto text = ReadFileToString(path);
  if (!text.ok()) {
    return absl::Status(text.status().code(), absl::StrCat("config: ", field, ": ", text.status().message()));
  }
  if (text->find("-----BEGIN ") == std::string::npos) {
    return absl::InvalidArgumentError(absl::StrCat("config: ", field, " '", path,
                                                   "' is not a PEM file (no -----BEGIN line)"));
  }
  return text;
}

absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> MakeCredentials(const ServerConfig& c) {
  if (!c.has_tls() || c.tls().cert_file().empty()) return grpc::InsecureServerCredentials();
  auto cert = ReadPemFile("tls.cert_file", c.tls().cert_file());
  if (!cert.ok()) return cert.status();
  auto key = ReadPemFile("tls.key_file", c.tls().key_file());
  if (!key.ok()) return key.status();
  grpc::SslServerCredentialsOptions opts;
  opts.pem_key_cert_pairs.push_back({*key, *cert});
  if (!c.tls().client_ca_file().empty()) {
    auto ca = ReadPemFile("tls.client_ca_file", c.tls().client_ca_file());
    if (!ca.ok()) return ca.status();
    opts.pem_root_certs = *ca;
    opts.client_certificate_request = GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY;
  }
  return grpc::SslServerCredentials(opts);
}

}  // namespace

absl::Status CheckTlsFiles(const ServerConfig& config) { return MakeCredentials(config).status(); }

absl::StatusOr<std::unique_ptr<FloorwatchServer>> FloorwatchServer::Start(
    const ServerConfig& config, ServiceDeps deps) {
  absl::Status valid = ValidateServerConfig(config);
  if (!valid.ok()) return valid;
  auto creds = MakeCredentials(config);
  if (!creds.ok()) return creds.status();
  std::unique_ptr<FloorwatchServer> server(new FloorwatchServer());
  server->config_ = config;
  server->service_ = std::make_unique<FallDetectorService>(config);
  grpc::EnableDefaultHealthCheckService(true);
  // Reflection answers from the generated descriptor pool: naming the health
  // messages links their descriptors in, so reflection clients (grpcurl,
  // buf curl) can describe and call grpc.health.v1.Health (gRPC's built-in
  // health service carries no descriptors of its own).
  (void)grpc::health::v1::HealthCheckRequest::descriptor();
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  builder.AddListeningPort(config.listen_address(), *creds, &server->port_);
  builder.RegisterService(server->service_.get());
  const int max_bytes = static_cast<int>(std::min<uint64_t>(config.max_frame_bytes(), INT32_MAX));
  builder.SetMaxReceiveMessageSize(max_bytes);
  builder.SetMaxSendMessageSize(64 << 20);
  // Keepalive pings find a robot that lost power or network (docs/service.md,
  // "Dead peers"): its stream is cancelled and its session freed within
  // about 40 s. Clients may ping too, no more often than every 10 s.
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, 30000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 10000);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 10000);
  server->server_ = builder.BuildAndStart();
  if (!server->server_ || server->port_ == 0) {
    const bool tls = config.has_tls() && !config.tls().cert_file().empty();
    return absl::FailedPreconditionError(absl::StrCat(
        "cannot listen on '", config.listen_address(), "'",
        tls ? " (or gRPC refused tls.cert_file / tls.key_file: a key that is not the "
              "certificate's, or a PEM it cannot parse; see its log above)"
            : ""));
  }
  // The port is up; the health service says NOT_SERVING until the models
  // and maps are loaded.
  grpc::HealthCheckServiceInterface* health = server->server_->GetHealthCheckService();
  if (health != nullptr) {
    health->SetServingStatus(false);
    health->SetServingStatus("floorwatch.v1.FallDetector", false);
  }
  absl::Status loaded = server->service_->Load(std::move(deps));
  if (!loaded.ok()) {
    server->Shutdown();
    return loaded;
  }
  if (health != nullptr) {
    health->SetServingStatus(true);
    health->SetServingStatus("floorwatch.v1.FallDetector", true);
  }
  if (!config.port_file().empty()) {
    absl::Status w = WriteStringToFile(config.port_file(), absl::StrCat(server->port_, "\n"));
    if (!w.ok()) return w;
  }
  return server;
}

FloorwatchServer::~FloorwatchServer() { Shutdown(); }

void FloorwatchServer::Shutdown() {
  if (shut_down_ || !server_) return;
  shut_down_ = true;
  if (grpc::HealthCheckServiceInterface* health = server_->GetHealthCheckService()) {
    health->SetServingStatus(false);
  }
  service_->BeginDrain();
  const auto drain = std::chrono::steady_clock::now() +
                     std::chrono::milliseconds(static_cast<int64_t>(config_.drain_timeout_s() * 1e3));
  service_->WaitIdle(drain);
  server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(1));
  service_->StopWorkers();
}

void FloorwatchServer::Wait() {
  if (server_) server_->Wait();
}

}  // namespace floorwatch::server
