// floorwatch-health [--server ADDR] [--timeout S] [--tls-ca PEM] [--tls-cert PEM --tls-key PEM]
// The standard gRPC health check of a floorwatch-server, as `floorwatch
// status --health`, in a program of its own that links gRPC and no PCL: the
// health check of the server-only container image (deploy/Dockerfile),
// which then needs none of the client's libraries (PCL's I/O with VTK).
// Prints SERVING or NOT_SERVING; exit 0 only for SERVING, 1 otherwise
// (nothing listening, a timeout, a TLS error: the reason on stderr), 2 on a
// bad argument.
#include <string>

#include <CLI/CLI.hpp>

#include "client/cli_checks.h"
#include "client/connection.h"

int main(int argc, char** argv) {
  CLI::App app{"floorwatch-health: the standard gRPC health check of a floorwatch-server (exit 0 when SERVING)"};
  floorwatch::cli::Connection conn;
  conn.AddOptions(&app);
  double timeout_s = 5.0;
  app.add_option("--timeout", timeout_s, "seconds to wait for the answer")
      ->capture_default_str()
      ->check(floorwatch::cli::FiniteRange(0.001, 3600.0));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return floorwatch::cli::RunHealthCheck(conn, timeout_s, "floorwatch-health");
}
