#include "client/connection.h"

#include <cerrno>
#include <iostream>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "absl/status/statusor.h"
#include "server/health_check.h"

namespace floorwatch::cli {
namespace {

// A PEM file. Read here rather than with core/io's ReadFileToString so that
// floorwatch-health links no PCL (and the server image needs no VTK). A
// folder or an empty file is an error: an empty --tls-ca would make gRPC
// fall back to its default roots without a word.
bool ReadPem(const std::string& path, std::string* out, std::string* error) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    *error = path + ": a folder, not a PEM file";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open (" + std::strerror(errno) + ")";
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    *error = path + ": read error";
    return false;
  }
  *out = text.str();
  if (out->empty()) {
    *error = path + ": empty, not a PEM file";
    return false;
  }
  return true;
}

}  // namespace

void Connection::AddOptions(CLI::App* sub) {
  sub->add_option("--server", server, "server address host:port")->capture_default_str();
  sub->add_option("--token", token, "bearer token (default: $FLOORWATCH_TOKEN)");
  sub->add_option("--tls-ca", tls_ca, "PEM CA of the server certificate (enables TLS)");
  sub->add_option("--tls-cert", tls_cert,
                  "PEM client certificate (mTLS; enables TLS, with gRPC's default roots without --tls-ca)");
  sub->add_option("--tls-key", tls_key, "PEM client key (mTLS, with --tls-cert)");
}

std::shared_ptr<grpc::Channel> Connection::Channel(std::string* error) const {
  std::shared_ptr<grpc::ChannelCredentials> creds;
  if (tls_cert.empty() != tls_key.empty()) {
    *error = "--tls-cert and --tls-key go together (mTLS)";
    return nullptr;
  }
  // TLS when any --tls-* is given; without --tls-ca the server
  // certificate is checked against gRPC's default roots.
  if (tls_ca.empty() && tls_cert.empty()) {
    creds = grpc::InsecureChannelCredentials();
  } else {
    grpc::SslCredentialsOptions opts;
    for (auto [path, out] : {std::pair{&tls_ca, &opts.pem_root_certs},
                             std::pair{&tls_cert, &opts.pem_cert_chain},
                             std::pair{&tls_key, &opts.pem_private_key}}) {
      if (path->empty()) continue;
      if (!ReadPem(*path, out, error)) return nullptr;
    }
    creds = grpc::SslCredentials(opts);
  }
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(64 << 20);
  // Ping the server every 15 s of a call and drop the connection when a
  // ping goes unanswered for 5 s: a server that froze, lost power or
  // network keeps the TCP connection open, and without this `stream` and
  // `watch` waited on it forever (watch never reconnected). The server
  // accepts pings every 10 s (server/server.cc); 0 = pings without data
  // are never throttled (gRPC's default, 2, stops an idle watch's pings).
  args.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, kKeepaliveTimeMs);
  args.SetInt(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, kKeepaliveTimeoutMs);
  args.SetInt(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
  return grpc::CreateCustomChannel(server, creds, args);
}

void Connection::Prepare(grpc::ClientContext* ctx) const {
  std::string t = token;
  if (t.empty()) {
    if (const char* env = std::getenv("FLOORWATCH_TOKEN")) t = env;
  }
  if (!t.empty()) ctx->AddMetadata("authorization", "Bearer " + t);
}

int RunHealthCheck(const Connection& conn, double timeout_s, const std::string& program) {
  std::string error;
  auto channel = conn.Channel(&error);
  if (!channel) {
    std::cerr << program << ": " << error << "\n";
    return 1;
  }
  absl::StatusOr<server::HealthStatus> health = server::CheckHealth(channel, timeout_s);
  if (!health.ok()) {
    std::cerr << program << ": " << health.status() << "\n";
    return 1;
  }
  std::cout << server::HealthStatusName(*health) << "\n";
  return *health == server::HealthStatus::kServing ? 0 : 1;
}

}  // namespace floorwatch::cli
