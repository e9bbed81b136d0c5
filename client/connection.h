// The client side of a connection to floorwatch-server, shared by the
// `floorwatch` client's service commands and `floorwatch-health`: the
// --server / --token / --tls-* options, the channel (TLS when any --tls-*
// is given, keepalive pings) and the bearer token on each call.
//
//   Connection conn;
//   conn.AddOptions(sub);                 // CLI11 subcommand
//   std::string error;
//   auto channel = conn.Channel(&error);  // nullptr and a message on bad TLS options
//   grpc::ClientContext ctx;
//   conn.Prepare(&ctx);                   // authorization: Bearer <token or $FLOORWATCH_TOKEN>
#ifndef FLOORWATCH_CLIENT_CONNECTION_H_
#define FLOORWATCH_CLIENT_CONNECTION_H_

#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

namespace floorwatch::cli {

// Keepalive of every client channel: a ping every 15 s of a call, the
// connection dropped when one goes unanswered for 5 s.
inline constexpr int kKeepaliveTimeMs = 15000;
inline constexpr int kKeepaliveTimeoutMs = 5000;

struct Connection {
  std::string server = "127.0.0.1:50051";
  std::string token;
  std::string tls_ca, tls_cert, tls_key;

  void AddOptions(CLI::App* sub);
  // nullptr with *error set when --tls-cert and --tls-key do not go
  // together or a PEM file cannot be read.
  std::shared_ptr<grpc::Channel> Channel(std::string* error) const;
  void Prepare(grpc::ClientContext* ctx) const;
};

// The standard health service for the whole server (server/health_check.h),
// waiting at most timeout_s: prints SERVING / NOT_SERVING on stdout and
// returns 0 only for SERVING; on a failed call prints "PROGRAM: <status>" on
// stderr and returns 1. Needs no bearer token (the server leaves health
// open). `floorwatch status --health` and `floorwatch-health`.
int RunHealthCheck(const Connection& conn, double timeout_s, const std::string& program);

}  // namespace floorwatch::cli

#endif  // FLOORWATCH_CLIENT_CONNECTION_H_
