#include "server/config.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <set>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "core/common/options_io.h"
#include "core/fusion/fusion.h"
#include "core/map/map_verification.h"
#include "server/convert.h"

namespace floorwatch::server {
namespace {

std::string Resolve(const std::filesystem::path& base, const std::string& p) {
  if (p.empty() || std::filesystem::path(p).is_absolute()) return p;
  return (base / p).lexically_normal().string();
}

}  // namespace

absl::Status LoadServerConfig(const std::string& path, ServerConfig* config) {
  ServerConfig loaded;
  absl::Status s = MergeOptionsFromYamlFile(path, &loaded);
  if (!s.ok()) return s;
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  if (loaded.has_models_dir()) loaded.set_models_dir(Resolve(base, loaded.models_dir()));
  if (loaded.has_alert_db()) loaded.set_alert_db(Resolve(base, loaded.alert_db()));
  if (loaded.has_tokens_file()) loaded.set_tokens_file(Resolve(base, loaded.tokens_file()));
  if (loaded.has_port_file()) loaded.set_port_file(Resolve(base, loaded.port_file()));
  for (SiteConfig& site : *loaded.mutable_sites()) site.set_map(Resolve(base, site.map()));
  if (loaded.has_tls()) {
    TlsConfig* tls = loaded.mutable_tls();
    if (tls->has_cert_file()) tls->set_cert_file(Resolve(base, tls->cert_file()));
    if (tls->has_key_file()) tls->set_key_file(Resolve(base, tls->key_file()));
    if (tls->has_client_ca_file()) tls->set_client_ca_file(Resolve(base, tls->client_ca_file()));
  }
  config->MergeFrom(loaded);
  return absl::OkStatus();
}

bool IsLoopbackAddress(const std::string& a) {
  return absl::StartsWith(a, "127.") || absl::StartsWith(a, "localhost:") ||
         absl::StartsWith(a, "[::1]:") || absl::StartsWith(a, "unix:") ||
         absl::StartsWith(a, "ipv4:127.");
}

absl::Status ValidateServerConfig(const ServerConfig& c) {
  auto bad = [](const std::string& m) { return absl::InvalidArgumentError("config: " + m); };
  if (c.listen_address().empty()) return bad("listen_address is empty");
  // The same ranges as the command-line flags: gRPC's receive limit is an
  // int (a larger max_frame_bytes was cut to 2^31-1 while SessionStarted
  // promised the robots the larger value), and max_fps 1e300 was no limit.
  if (c.workers() < 1 || c.workers() > 256) {
    return bad(absl::StrCat("workers = ", c.workers(), ", must be in 1..256"));
  }
  if (c.max_queue() < 1 || c.max_queue() > 1000000) {
    return bad(absl::StrCat("max_queue = ", c.max_queue(), ", must be in 1..1000000"));
  }
  if (c.max_sessions() < 1 || c.max_sessions() > 1000000) {
    return bad(absl::StrCat("max_sessions = ", c.max_sessions(), ", must be in 1..1000000"));
  }
  if (c.max_frame_bytes() < 1024 || c.max_frame_bytes() > INT32_MAX) {
    return bad(absl::StrCat("max_frame_bytes = ", c.max_frame_bytes(), ", must be in 1024..",
                            INT32_MAX));
  }
  if (!(c.max_fps() >= 0 && c.max_fps() <= 10000)) {
    return bad(absl::StrCat("max_fps = ", c.max_fps(), ", must be in 0..10000 (0 = no limit)"));
  }
  if (!(c.recent_alerts_s() >= 0) || !std::isfinite(c.recent_alerts_s())) {
    return bad("recent_alerts_s must be >= 0 and finite");
  }
  if (!(c.drain_timeout_s() >= 0) || c.drain_timeout_s() > 86400) {
    return bad("drain_timeout_s must be in 0..86400");
  }
  if (!(c.session_idle_timeout_s() >= 0) || c.session_idle_timeout_s() > 1e7 ||
      (c.session_idle_timeout_s() > 0 && c.session_idle_timeout_s() < 0.01)) {
    return bad("session_idle_timeout_s must be 0 (no idle timeout) or in 0.01..1e7");
  }
  // Checked here, not only when a site is made from them: a server with no
  // site yet (sites come with the config of a later deployment) must not
  // start on options every site would refuse.
  if (absl::Status s = ValidateFusionOptions(c.fusion()); !s.ok()) {
    return bad(absl::StrCat("fusion: ", s.message()));
  }
  if (absl::Status s = ValidateMapVerificationOptions(c.map_verification()); !s.ok()) {
    return bad(absl::StrCat("map_verification: ", s.message()));
  }
  std::set<std::string> ids;
  for (const SiteConfig& s : c.sites()) {
    if (s.id().empty()) return bad("sites[].id is empty");
    // Robots name it in SessionStart (robot ids have the same bounds), and
    // it starts every alert id in the log.
    if (s.id().size() > 128 || HasControlByte(s.id())) {
      return bad(absl::StrCat("site id ", QuoteId(s.id()),
                              " must be 1..128 bytes without control characters"));
    }
    if (s.map().empty()) return bad(absl::StrCat("site '", s.id(), "' has no map"));
    if (!ids.insert(s.id()).second) return bad(absl::StrCat("duplicate site id '", s.id(), "'"));
  }
  const bool tls = c.has_tls() && (c.tls().has_cert_file() || c.tls().has_key_file());
  if (tls && (c.tls().cert_file().empty() || c.tls().key_file().empty())) {
    return bad("tls needs both cert_file and key_file");
  }
  if (c.has_tls() && c.tls().has_client_ca_file() && !tls) {
    return bad("tls.client_ca_file needs cert_file and key_file");
  }
  if (!tls && !IsLoopbackAddress(c.listen_address()) && !c.allow_insecure_remote()) {
    return bad(absl::StrCat("listen_address '", c.listen_address(),
                            "' is not loopback and TLS is off; configure tls or set "
                            "allow_insecure_remote"));
  }
  return absl::OkStatus();
}

absl::Status ParseSiteFlag(const std::string& flag, SiteConfig* site) {
  const size_t eq = flag.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == flag.size()) {
    return absl::InvalidArgumentError(absl::StrCat("--site '", flag, "': expected ID=MAP_YAML"));
  }
  site->set_id(flag.substr(0, eq));
  site->set_map(flag.substr(eq + 1));
  return absl::OkStatus();
}

}  // namespace floorwatch::server
