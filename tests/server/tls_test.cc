// TLS and mutual TLS on a real server: certificates are made at test time
// with the openssl command-line tool (a test CA, a server certificate for
// localhost/127.0.0.1, a client certificate).
#include <cstdlib>

#include <gtest/gtest.h>

#include "core/io/text_formats.h"
#include "tests/server/server_test_util.h"
#include "tests/testing/temp_dir.h"

namespace floorwatch::testing {
namespace {

class TlsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string d = dir_.path();
    WriteTextFile(d + "/san.ext", "subjectAltName=DNS:localhost,IP:127.0.0.1\n");
    const std::string ec = " -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes";
    const std::string cmd =
        "cd " + d + " && openssl req -x509" + ec +
        " -keyout ca.key -out ca.crt -days 1 -subj /CN=floorwatch-test-ca &&"
        " openssl req" + ec + " -keyout server.key -out server.csr -subj /CN=localhost &&"
        " openssl x509 -req -in server.csr -CA ca.crt -CAkey ca.key -CAcreateserial"
        " -out server.crt -days 1 -extfile san.ext &&"
        " openssl req" + ec + " -keyout client.key -out client.csr -subj /CN=robot-1 &&"
        " openssl x509 -req -in client.csr -CA ca.crt -CAkey ca.key -CAcreateserial"
        " -out client.crt -days 1";
    ASSERT_EQ(std::system((cmd + " >/dev/null 2>&1").c_str()), 0) << "openssl failed";
    config_ = TestConfig(d);
    config_.mutable_tls()->set_cert_file(d + "/server.crt");
    config_.mutable_tls()->set_key_file(d + "/server.key");
  }

  std::string Read(const std::string& name) { return *ReadFileToString(dir_.file(name)); }

  grpc::Status Info(std::shared_ptr<grpc::ChannelCredentials> creds) {
    auto stub = v1::FallDetector::NewStub(
        grpc::CreateChannel("localhost:" + std::to_string(server_->port()), creds));
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    v1::ServerInfo info;
    return stub->GetServerInfo(&ctx, {}, &info);
  }

  void Start() {
    auto s = server::FloorwatchServer::Start(config_, FakeDeps());
    ASSERT_TRUE(s.ok()) << s.status();
    server_ = std::move(*s);
  }

  TempDir dir_;
  server::ServerConfig config_;
  std::unique_ptr<server::FloorwatchServer> server_;
};

TEST_F(TlsTest, TlsClientTrustingTheCaIsServedAndPlaintextIsNot) {
  Start();
  grpc::SslCredentialsOptions opts;
  opts.pem_root_certs = Read("ca.crt");
  grpc::Status s = Info(grpc::SslCredentials(opts));
  EXPECT_TRUE(s.ok()) << s.error_message();
  EXPECT_FALSE(Info(grpc::InsecureChannelCredentials()).ok());
}

TEST_F(TlsTest, MutualTlsRequiresAClientCertificate) {
  config_.mutable_tls()->set_client_ca_file(dir_.file("ca.crt"));
  Start();
  grpc::SslCredentialsOptions no_cert;
  no_cert.pem_root_certs = Read("ca.crt");
  EXPECT_FALSE(Info(grpc::SslCredentials(no_cert)).ok());
  grpc::SslCredentialsOptions with_cert = no_cert;
  with_cert.pem_cert_chain = Read("client.crt");
  with_cert.pem_private_key = Read("client.key");
  grpc::Status s = Info(grpc::SslCredentials(with_cert));
  EXPECT_TRUE(s.ok()) << s.error_message();
}

TEST_F(TlsTest, KeyWithoutCertificateIsRejectedAtStart) {
  config_.mutable_tls()->clear_cert_file();
  auto s = server::FloorwatchServer::Start(config_, FakeDeps());
  EXPECT_EQ(s.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(TlsTest, AFolderOrANonPemTlsFileIsNamedNotTheListenAddress) {
  // Once "cannot listen on '127.0.0.1:0'": gRPC took the empty or garbled
  // PEM and failed to build the server.
  const std::string d = dir_.path();
  WriteTextFile(d + "/garbage.pem", "not a certificate\n");
  WriteTextFile(d + "/empty.pem", "");
  for (const auto& [field, path] : {std::pair{"tls.cert_file", d},
                                    std::pair{"tls.cert_file", d + "/garbage.pem"},
                                    std::pair{"tls.key_file", d + "/empty.pem"},
                                    std::pair{"tls.client_ca_file", d + "/garbage.pem"}}) {
    server::ServerConfig c = config_;
    if (std::string(field) == "tls.cert_file") c.mutable_tls()->set_cert_file(path);
    if (std::string(field) == "tls.key_file") c.mutable_tls()->set_key_file(path);
    if (std::string(field) == "tls.client_ca_file") c.mutable_tls()->set_client_ca_file(path);
    auto s = server::FloorwatchServer::Start(c, FakeDeps());
    ASSERT_FALSE(s.ok()) << field << " " << path;
    EXPECT_EQ(s.status().code(), absl::StatusCode::kInvalidArgument) << s.status();
    EXPECT_NE(s.status().message().find(field), std::string::npos) << s.status();
    EXPECT_NE(s.status().message().find(path), std::string::npos) << s.status();
  }
}

TEST_F(TlsTest, AKeyThatIsNotTheCertificatesSaysTlsMayBeTheCause) {
  config_.mutable_tls()->set_key_file(dir_.file("client.key"));
  auto s = server::FloorwatchServer::Start(config_, FakeDeps());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("tls.key_file"), std::string::npos) << s.status();
}

}  // namespace
}  // namespace floorwatch::testing
