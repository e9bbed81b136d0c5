// Client side of the standard gRPC health service (grpc.health.v1.Health),
// which floorwatch-server runs beside FallDetector (server/server.h): the
// `floorwatch status --health` command and the tests call it. The messages
// are encoded by hand (an empty HealthCheckRequest is zero bytes; a
// HealthCheckResponse is field 1, a varint status), so no generated health
// code is needed. Part of floorwatch::server_convert (no server code).
//
//   auto channel = grpc::CreateChannel("127.0.0.1:50051", grpc::InsecureChannelCredentials());
//   absl::StatusOr<HealthStatus> s = CheckHealth(channel, /*timeout_s=*/5);
//   if (s.ok() && *s == HealthStatus::kServing) ...
//
// The health service needs no bearer token even when FallDetector does.
#ifndef FLOORWATCH_SERVER_HEALTH_CHECK_H_
#define FLOORWATCH_SERVER_HEALTH_CHECK_H_

#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>

#include "absl/status/statusor.h"

namespace floorwatch::server {

// grpc.health.v1.HealthCheckResponse.ServingStatus.
enum class HealthStatus { kUnknown = 0, kServing = 1, kNotServing = 2, kServiceUnknown = 3 };
const char* HealthStatusName(HealthStatus s);  // "SERVING", ...

// Health/Check for `service` ("" = the whole server), waiting at most
// `timeout_s` seconds. The call's gRPC status when it fails (UNAVAILABLE
// when nothing listens, DEADLINE_EXCEEDED, NOT_FOUND for an unknown
// service), as an absl::Status with the same code; DATA_LOSS for an answer
// that is not a HealthCheckResponse.
absl::StatusOr<HealthStatus> CheckHealth(const std::shared_ptr<grpc::Channel>& channel,
                                         double timeout_s, const std::string& service = "");

}  // namespace floorwatch::server

#endif  // FLOORWATCH_SERVER_HEALTH_CHECK_H_
