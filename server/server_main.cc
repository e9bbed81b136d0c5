// floorwatch-server: the gRPC fallen-person detection service.
//
//   floorwatch-server --config deploy/floorwatch-server.yaml
//   floorwatch-server --listen 127.0.0.1:0 --port-file /tmp/port
//       --models models/default --site home=maps/home.yaml --alert-db /tmp/alerts.db
//   (one command line)
//
// SIGTERM / SIGINT: drain (refuse new work, finish in-flight frames), stop.
#include <signal.h>

#include <climits>
#include <clocale>
#include <cstdint>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>

#include "core/common/allocator.h"
#include "server/config.h"
#include "server/detector_factory.h"
#include "server/server.h"

namespace {

int Run(int argc, char** argv) {
  CLI::App app{"floorwatch-server: fallen-person detection over gRPC"};
  std::string config_file, listen, models, alert_db, tokens_file, port_file;
  std::string tls_cert, tls_key, tls_client_ca;
  std::vector<std::string> sites;
  int workers = 0, max_sessions = 0;
  double max_fps = -1;
  uint64_t max_frame_bytes = 0;
  bool allow_insecure_remote = false;
  app.add_option("--config", config_file, "YAML configuration (server/config.proto keys)");
  app.add_option("--listen", listen, "host:port (default 127.0.0.1:50051; port 0 = any)");
  app.add_option("--models", models, "models folder (default models/default)");
  app.add_option("--site", sites, "a site and its map: ID=MAP_YAML (repeatable)");
  app.add_option("--alert-db", alert_db, "SQLite alert log");
  app.add_option("--tokens-file", tokens_file, "bearer tokens, one per line");
  app.add_option("--port-file", port_file, "write the bound port here");
  app.add_option("--tls-cert", tls_cert, "PEM certificate chain (enables TLS)");
  app.add_option("--tls-key", tls_key, "PEM private key");
  app.add_option("--tls-client-ca", tls_client_ca, "PEM CA for client certificates (mTLS)");
  app.add_option("--workers", workers, "detector worker threads")->check(CLI::Range(1, 256));
  app.add_option("--max-sessions", max_sessions, "concurrent Patrol sessions")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--max-fps", max_fps, "frames per second per session (0 = no limit)")
      ->check(CLI::Range(0.0, 10000.0));
  app.add_option("--max-frame-bytes", max_frame_bytes, "largest request message, bytes")
      ->check(CLI::Range(uint64_t{1024}, uint64_t{INT32_MAX}));
  app.add_flag("--allow-insecure-remote", allow_insecure_remote,
               "allow a non-loopback address without TLS");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error (an unknown flag, a
    // missing argument, a value out of range) exits 2 with CLI11's message,
    // not CLI11's own codes (105, 106, 109, ...).
    return app.exit(e) == 0 ? 0 : 2;
  }

  floorwatch::server::ServerConfig config;
  if (!config_file.empty()) {
    absl::Status s = floorwatch::server::LoadServerConfig(config_file, &config);
    if (!s.ok()) {
      std::cerr << "floorwatch-server: " << s << "\n";
      return 2;
    }
  }
  if (!listen.empty()) config.set_listen_address(listen);
  if (!models.empty()) config.set_models_dir(models);
  if (!alert_db.empty()) config.set_alert_db(alert_db);
  if (!tokens_file.empty()) config.set_tokens_file(tokens_file);
  if (!port_file.empty()) config.set_port_file(port_file);
  if (!tls_cert.empty()) config.mutable_tls()->set_cert_file(tls_cert);
  if (!tls_key.empty()) config.mutable_tls()->set_key_file(tls_key);
  if (!tls_client_ca.empty()) config.mutable_tls()->set_client_ca_file(tls_client_ca);
  if (workers > 0) config.set_workers(workers);
  if (max_sessions > 0) config.set_max_sessions(max_sessions);
  if (max_fps >= 0) config.set_max_fps(max_fps);
  if (max_frame_bytes > 0) config.set_max_frame_bytes(max_frame_bytes);
  if (allow_insecure_remote) config.set_allow_insecure_remote(true);
  for (const std::string& flag : sites) {
    floorwatch::server::SiteConfig site;
    absl::Status s = floorwatch::server::ParseSiteFlag(flag, &site);
    if (!s.ok()) {
      std::cerr << "floorwatch-server: " << s << "\n";
      return 2;
    }
    *config.add_sites() = site;
  }

  // Checked before the models load, naming the file: the flags above
  // override it, so the message names both when a file was given.
  if (absl::Status s = floorwatch::server::ValidateServerConfig(config); !s.ok()) {
    std::cerr << "floorwatch-server: "
              << (config_file.empty() ? "" : config_file + " (with the command line's flags): ")
              << s << "\n";
    return 2;
  }

  // The TLS files too, before the models load: one that is not PEM is a
  // configuration error (exit 2, not retried by the systemd unit); one that
  // cannot be read (a volume not mounted yet) exits 1 like a map.
  if (absl::Status s = floorwatch::server::CheckTlsFiles(config); !s.ok()) {
    std::cerr << "floorwatch-server: " << s << "\n";
    return s.code() == absl::StatusCode::kInvalidArgument ? 2 : 1;
  }

  // Block the signals in every thread; one thread waits for them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  auto deps = floorwatch::server::MakeDefaultDeps(config);
  if (!deps.ok()) {
    // INVALID_ARGUMENT here is the `detector:` block (under the models'
    // own options): a configuration error, named and exit 2 like the rest.
    const bool bad_config = deps.status().code() == absl::StatusCode::kInvalidArgument;
    std::cerr << "floorwatch-server: "
              << (bad_config && !config_file.empty()
                      ? "the detector: block of " + config_file + " (over the options of " +
                            config.models_dir() + "/metadata.yaml): "
                      : "")
              << deps.status() << "\n";
    return bad_config ? 2 : 1;
  }
  auto server = floorwatch::server::FloorwatchServer::Start(config, std::move(*deps));
  if (!server.ok()) {
    std::cerr << "floorwatch-server: " << server.status() << "\n";
    return 1;
  }
  std::cerr << "floorwatch-server: serving on " << config.listen_address() << " (port "
            << (*server)->port() << "), " << config.sites_size() << " site(s), "
            << config.workers() << " worker(s)" << std::endl;
  int sig = 0;
  sigwait(&signals, &sig);
  std::cerr << "floorwatch-server: signal " << sig << ", draining" << std::endl;
  (*server)->Shutdown();
  std::cerr << "floorwatch-server: stopped" << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::setlocale(LC_NUMERIC, "C");
  floorwatch::KeepFreedMemoryForReuse();
  return Run(argc, argv);
}
