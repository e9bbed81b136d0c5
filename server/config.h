// Loading and checking the configuration of floorwatch-server
// (server/config.proto) from a YAML file.
//
//   server::ServerConfig config;                     // defaults
//   FW_RETURN_IF_ERROR(LoadServerConfig("deploy/floorwatch-server.yaml", &config));
//   FW_RETURN_IF_ERROR(ValidateServerConfig(config));
//
// Relative paths in the file (models_dir, sites[].map, alert_db, tls.*,
// tokens_file, port_file) are resolved against the file's folder.
#ifndef FLOORWATCH_SERVER_CONFIG_H_
#define FLOORWATCH_SERVER_CONFIG_H_

#include <string>

#include "absl/status/status.h"
#include "server/config.pb.h"

namespace floorwatch::server {

// Merges the YAML file into *config; NOT_FOUND when unreadable,
// INVALID_ARGUMENT for a syntax error or an unknown key (naming the file).
absl::Status LoadServerConfig(const std::string& path, ServerConfig* config);

// INVALID_ARGUMENT naming the field, its value and its range: workers
// outside 1..256, max_queue/max_sessions outside 1..1000000, max_frame_bytes
// outside 1024..2^31-1, max_fps outside 0..10000 (the flags' ranges),
// duplicate or empty site ids or ones over 128 bytes or with a control
// character, a site without a map, a TLS key without a certificate (or vice
// versa), a non-loopback listen address without TLS unless
// allow_insecure_remote. floorwatch-server checks it before loading the
// models and names the config file.
absl::Status ValidateServerConfig(const ServerConfig& config);

// True for 127.0.0.0/8, [::1], "localhost" and unix: addresses.
bool IsLoopbackAddress(const std::string& listen_address);

// Parses `id=path` (the --site flag) into a SiteConfig.
absl::Status ParseSiteFlag(const std::string& flag, SiteConfig* site);

}  // namespace floorwatch::server

#endif  // FLOORWATCH_SERVER_CONFIG_H_
