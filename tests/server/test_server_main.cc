// floorwatch-test-server: floorwatch-server with the fake detector and the
// test site (tests/server/server_test_util.h), for tests that need a server
// process (kill and restart, the Python client).
//
//   floorwatch-test-server DIR [PORT]   # writes DIR/port once serving; alert log DIR/alerts.db;
//                                       # bearer tokens from DIR/tokens when it exists
#include <signal.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "tests/server/server_test_util.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: floorwatch-test-server DIR [PORT]\n";
    return 2;
  }
  const std::string dir = argv[1];
  floorwatch::server::ServerConfig config = floorwatch::testing::TestConfig(dir);
  config.set_listen_address(std::string("127.0.0.1:") + (argc > 2 ? argv[2] : "0"));
  config.set_port_file(dir + "/port");
  if (std::filesystem::exists(dir + "/tokens")) config.set_tokens_file(dir + "/tokens");
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  auto server = floorwatch::server::FloorwatchServer::Start(config, floorwatch::testing::FakeDeps());
  if (!server.ok()) {
    std::cerr << "floorwatch-test-server: " << server.status() << "\n";
    return 1;
  }
  int sig = 0;
  sigwait(&signals, &sig);
  (*server)->Shutdown();
  return 0;
}
