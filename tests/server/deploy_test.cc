// deploy/ is not exercised by a container or a systemd run here (no docker,
// no systemd in the test environment), so this checks what can be checked
// without them: the configurations load and validate as their comments
// say, and the Dockerfile and the unit name files and paths that exist
// and agree with each other and with the build.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "server/config.h"

namespace floorwatch::server {
namespace {

const std::string kRepo = FLOORWATCH_SOURCE_DIR;

std::string Read(const std::string& relative) {
  std::ifstream in(kRepo + "/" + relative);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool Exists(const std::string& relative) { return std::ifstream(kRepo + "/" + relative).good(); }

// The Dockerfile with its continuation lines joined.
std::string DockerfileJoined() {
  return std::regex_replace(Read("deploy/Dockerfile"), std::regex("\\\\\\n"), " ");
}

TEST(DeployTest, SystemdConfigLoadsAndValidatesWithInstalledPaths) {
  ServerConfig config;
  ASSERT_TRUE(LoadServerConfig(kRepo + "/deploy/floorwatch-server.yaml", &config).ok());
  EXPECT_TRUE(ValidateServerConfig(config).ok());
  EXPECT_TRUE(IsLoopbackAddress(config.listen_address()));
  EXPECT_EQ(config.models_dir(), "/opt/floorwatch/models/default");
  // The unit's state directory is where the log and the maps live.
  const std::string unit = Read("deploy/floorwatch-server.service");
  EXPECT_NE(unit.find("StateDirectory=floorwatch"), std::string::npos);
  EXPECT_EQ(config.alert_db().rfind("/var/lib/floorwatch/", 0), 0u) << config.alert_db();
  for (const SiteConfig& site : config.sites()) {
    EXPECT_EQ(site.map().rfind("/var/lib/floorwatch/", 0), 0u) << site.map();
  }
  EXPECT_NE(unit.find("ExecStart=/usr/local/bin/floorwatch-server --config "
                      "/etc/floorwatch/floorwatch-server.yaml"),
            std::string::npos);
  // A configuration error (the server's exit 2) is not retried; exit 1 (a
  // file that cannot be opened) is (deploy/smoke-test.sh runs both under
  // systemd).
  EXPECT_NE(unit.find("\nRestart=on-failure\n"), std::string::npos);
  EXPECT_NE(unit.find("\nRestartPreventExitStatus=2\n"), std::string::npos);
  // systemd's stop timeout outlasts the drain (plus gRPC's 1 s grace).
  std::smatch m;
  ASSERT_TRUE(std::regex_search(unit, m, std::regex("TimeoutStopSec=([0-9]+)")));
  EXPECT_GT(std::stod(m[1]), config.drain_timeout_s() + 1.0);
}

TEST(DeployTest, ContainerConfigNeedsTlsOrAnExplicitInsecureFlag) {
  ServerConfig config;
  ASSERT_TRUE(LoadServerConfig(kRepo + "/deploy/container.yaml", &config).ok());
  EXPECT_FALSE(IsLoopbackAddress(config.listen_address()));
  const absl::Status refused = ValidateServerConfig(config);
  EXPECT_EQ(refused.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(refused.message().find("allow_insecure_remote"), std::string::npos);
  ServerConfig insecure = config;  // --allow-insecure-remote
  insecure.set_allow_insecure_remote(true);
  EXPECT_TRUE(ValidateServerConfig(insecure).ok());
  ServerConfig tls = config;  // --tls-cert/--tls-key
  tls.mutable_tls()->set_cert_file("/etc/floorwatch/tls/server.crt");
  tls.mutable_tls()->set_key_file("/etc/floorwatch/tls/server.key");
  EXPECT_TRUE(ValidateServerConfig(tls).ok());
  // docker stop sends SIGKILL 10 s after SIGTERM.
  EXPECT_LT(config.drain_timeout_s() + 1.0, 10.0);
  EXPECT_EQ(config.alert_db().rfind("/var/lib/floorwatch/", 0), 0u);
}

TEST(DeployTest, DockerfilePathsAgreeWithTheRepoTheBuildAndTheConfig) {
  const std::string docker = DockerfileJoined();
  // Every COPY from the context names something in the repository.
  const std::regex copy_from_context(R"(\nCOPY (?!--from)(\S+) (\S+))");
  std::set<std::string> destinations;
  for (std::sregex_iterator it(docker.begin(), docker.end(), copy_from_context), end; it != end;
       ++it) {
    const std::string source = (*it)[1];
    if (source != ".") {
      EXPECT_TRUE(Exists(source)) << source;
    }
    destinations.insert((*it)[2]);
  }
  EXPECT_TRUE(destinations.count("/etc/floorwatch/floorwatch-server.yaml"));
  // The entrypoint reads the config that was copied in, and the config's
  // models are where the image puts them.
  EXPECT_NE(docker.find(R"(ENTRYPOINT ["/usr/local/bin/floorwatch-server", "--config", )"
                        R"("/etc/floorwatch/floorwatch-server.yaml"])"),
            std::string::npos);
  EXPECT_NE(docker.find("COPY deploy/container.yaml /etc/floorwatch/floorwatch-server.yaml"),
            std::string::npos);
  ServerConfig config;
  ASSERT_TRUE(LoadServerConfig(kRepo + "/deploy/container.yaml", &config).ok());
  EXPECT_NE(docker.find("COPY --from=build /src/models /opt/floorwatch/models"), std::string::npos);
  EXPECT_EQ(config.models_dir().rfind("/opt/floorwatch/models/", 0), 0u);
  EXPECT_TRUE(Exists("models/default/metadata.yaml"));
  // The programs come from where CMake puts them: floorwatch-server is
  // defined in server/ (server.cmake, included by server/CMakeLists.txt),
  // floorwatch in client/.
  EXPECT_NE(docker.find("/build/server/floorwatch-server"), std::string::npos);
  EXPECT_NE(docker.find("/build/client/floorwatch"), std::string::npos);
  EXPECT_NE(Read("server/server.cmake").find("add_executable(floorwatch-server "),
            std::string::npos);
  EXPECT_NE(Read("client/CMakeLists.txt").find("add_executable(floorwatch\n"), std::string::npos);
  EXPECT_NE(Read("client/CMakeLists.txt").find("add_executable(floorwatch-health "), std::string::npos);
  EXPECT_NE(docker.find("ninja -C /build floorwatch-server floorwatch-health floorwatch"),
            std::string::npos);
  EXPECT_NE(docker.find("COPY --from=build /build/server/floorwatch-server /build/client/floorwatch-health "
                        "/usr/local/bin/"),
            std::string::npos);
  EXPECT_NE(docker.find("COPY --from=build /build/client/floorwatch /usr/local/bin/"), std::string::npos);
  // The default image is the last stage, the server's alone; the client is
  // in --target full.
  EXPECT_NE(docker.find("\nFROM runtime AS full"), std::string::npos);
  EXPECT_EQ(docker.rfind("\nFROM "), docker.find("\nFROM runtime AS server"));
  // Runs as an unprivileged user; the volume holds the log; the health
  // check is floorwatch-health (no PCL) on the container's port.
  EXPECT_NE(docker.find("\nUSER floorwatch"), std::string::npos);
  EXPECT_NE(docker.find("\nVOLUME /var/lib/floorwatch"), std::string::npos);
  EXPECT_NE(docker.find("CMD floorwatch-health --timeout 5"), std::string::npos);
  EXPECT_NE(docker.find("--server 127.0.0.1:" +
                        config.listen_address().substr(config.listen_address().rfind(':') + 1)),
            std::string::npos);
  EXPECT_NE(docker.find("\nEXPOSE 50051"), std::string::npos);
  EXPECT_NE(config.listen_address().find(":50051"), std::string::npos);
  // The build context leaves build trees and generated data out; the file
  // is the root's .dockerignore, which the classic builder (Debian's
  // docker.io) reads too.
  const std::string ignore = Read(".dockerignore");
  for (const char* p : {"\nbuild\n", "\nbuild-*\n", "\nout\n"}) {
    EXPECT_NE(ignore.find(p), std::string::npos) << p;
  }
}

TEST(DeployTest, RuntimePackagesOfABuiltProgramAreDebianPackages) {
  if (std::system("command -v dpkg-query >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "not a Debian system";
  }
  // runtime-packages.sh on a program: its output, and whether it exited 0.
  auto packages_of = [](const std::string& program, std::string* out) {
    FILE* p = popen(("bash " + kRepo + "/deploy/runtime-packages.sh " + program + " 2>&1").c_str(), "r");
    if (p == nullptr) return false;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out->append(buf, n);
    return pclose(p) == 0;
  };
  std::string out;
  ASSERT_TRUE(packages_of(FLOORWATCH_TEST_SERVER, &out)) << out;
  std::set<std::string> packages;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) packages.insert(line);
  for (const char* expected : {"libgrpc++1.51", "libprotobuf32", "libsqlite3-0", "libc6"}) {
    EXPECT_TRUE(packages.count(expected)) << expected << " not in:\n" << out;
  }
  // Only package names (no paths, no messages).
  for (const std::string& pkg : packages) {
    EXPECT_TRUE(std::regex_match(pkg, std::regex("[a-z0-9][a-z0-9+.-]+"))) << pkg;
  }
  // The server image's health check needs none of PCL or VTK (the client's
  // libpcl_io loads VTK: 932 MB of image with it).
  std::string health_out;
  ASSERT_TRUE(packages_of(FLOORWATCH_HEALTH, &health_out)) << health_out;
  EXPECT_NE(health_out.find("libgrpc++1.51"), std::string::npos) << health_out;
  EXPECT_EQ(health_out.find("libpcl"), std::string::npos) << health_out;
  EXPECT_EQ(health_out.find("libvtk"), std::string::npos) << health_out;
  // A missing program fails.
  EXPECT_NE(
      std::system(
          ("bash " + kRepo + "/deploy/runtime-packages.sh /nonexistent >/dev/null 2>&1").c_str()),
      0);
}

}  // namespace
}  // namespace floorwatch::server
