// The `floorwatch` service commands against a real server process
// (floorwatch-test-server: fake detector, test site "home"): stream a
// sequence, print status, watch alerts across a server restart, a merge of
// two alerts as each command shows it, and the health check.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <regex>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/sequence.h"
#include "tests/server/server_test_util.h"
#include "tests/testing/temp_dir.h"

namespace floorwatch::testing {
namespace {

class ServerProcess {
 public:
  ServerProcess(const std::string& dir, int port) : dir_(dir) {
    std::remove((dir + "/port").c_str());
    const std::string port_arg = std::to_string(port);
    pid_ = fork();
    if (pid_ == 0) {
      execl(FLOORWATCH_TEST_SERVER, FLOORWATCH_TEST_SERVER, dir.c_str(), port_arg.c_str(),
            nullptr);
      _exit(127);
    }
  }
  ~ServerProcess() {
    Signal(SIGCONT);
    Stop(SIGKILL);
  }
  int WaitPort() {
    for (int i = 0; i < 500; ++i) {
      std::ifstream in(dir_ + "/port");
      int port = 0;
      if (in >> port && port > 0) return port;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return 0;
  }
  // Sends `sig` without waiting (SIGSTOP freezes the server: its
  // connections stay open but nothing answers).
  void Signal(int sig) {
    if (pid_ > 0) kill(pid_, sig);
  }
  void Stop(int sig) {
    if (pid_ <= 0) return;
    kill(pid_, sig);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  std::string dir_;
  pid_t pid_ = -1;
};

// Runs a shell command; returns its exit status and stdout.
int RunCommand(const std::string& cmd, std::string* out) {
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out->append(buf.data(), n);
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A patrol sequence in the test camera: `n` frames at 10 Hz from t0; in
// frame i the "person" (centre pixel) is at x = centre_mm(i) / 1000 m and
// every other pixel is at background_mm (0 = no return).
std::string WriteSequence(const std::string& dir, int n, double t0,
                          const std::function<uint16_t(int)>& centre_mm,
                          uint16_t background_mm = 2000) {
  SequenceInfo info;
  info.name = "home";
  info.kind = SequenceKind::kPatrol;
  info.camera = TestIntrinsics();
  auto w = SequenceWriter::Create(dir, info);
  if (!w.ok()) return "";
  const Pose pose = TestPose();
  for (int i = 0; i < n; ++i) {
    if (!w->AddFrame(t0 + 0.1 * i, TestDepth(centre_mm(i), background_mm), nullptr, &pose).ok()) {
      return "";
    }
  }
  if (!w->Finish().ok()) return "";
  return dir;
}
std::string WriteSequence(const std::string& dir, int n, double t0, uint16_t centre_mm) {
  return WriteSequence(dir, n, t0, [centre_mm](int) { return centre_mm; });
}

std::string Floorwatch() { return FLOORWATCH_CLI; }

// A patrol that validates one person as two alerts and then merges them
// (tests/server/alert_merge_test.cc has the timeline): detections alternate
// between x = 2.0 and 3.2 m for 1 s, then stay at 2.5 m. No background
// returns, so nobody is cleared by looking.
std::string WriteMergingSequence(const std::string& dir) {
  return WriteSequence(
      dir, 23, 1.0,
      [](int i) -> uint16_t { return i >= 10 ? 2500 : (i % 2 == 0 ? 2000 : 3200); },
      /*background_mm=*/0);
}

TEST(ServiceCommandsTest, StreamPrintsDetectionsAndValidatedPeopleThenStatus) {
  TempDir dir;
  ServerProcess server(dir.path(), 0);
  const int port = server.WaitPort();
  ASSERT_GT(port, 0);
  const std::string seq = WriteSequence(dir.file("seq"), 25, 10.0, 2000);
  ASSERT_FALSE(seq.empty());
  std::string out;
  const std::string addr = "127.0.0.1:" + std::to_string(port);
  ASSERT_EQ(RunCommand(Floorwatch() + " stream " + seq + " --server " + addr +
                    " --rate max --quiet 2>/dev/null",
                &out),
            0)
      << out;
  EXPECT_NE(out.find("streamed 25/25 frames"), std::string::npos) << out;
  EXPECT_NE(out.find("person (2.00, 1.00)"), std::string::npos) << out;
  EXPECT_NE(out.find("ALERT CONFIRMED"), std::string::npos) << out;
  EXPECT_NE(out.find("validated people: 1"), std::string::npos) << out;

  std::string status;
  ASSERT_EQ(RunCommand(Floorwatch() + " status --server " + addr, &status), 0) << status;
  EXPECT_NE(status.find("detector: fake"), std::string::npos) << status;
  EXPECT_NE(status.find("site home"), std::string::npos) << status;
  EXPECT_NE(status.find("25 processed"), std::string::npos) << status;
  EXPECT_NE(status.find("ACTIVE"), std::string::npos) << status;
}

// `stream` reads each next frame while the server works on the current one;
// a frame that cannot be read still ends the patrol at that frame: the ones
// before it are all streamed and answered, the file is named, and the exit
// status is 1 (not every frame was sent).
TEST(ServiceCommandsTest, StreamStopsAtAFrameThatCannotBeReadAfterStreamingTheOnesBefore) {
  TempDir dir;
  ServerProcess server(dir.path(), 0);
  const int port = server.WaitPort();
  ASSERT_GT(port, 0);
  const std::string seq = WriteSequence(dir.file("seq"), 10, 10.0, 2000);
  ASSERT_FALSE(seq.empty());
  {
    std::ofstream broken(seq + "/depth/000006.png", std::ios::binary | std::ios::trunc);
    broken << "not a PNG";
  }
  std::string out;
  const std::string addr = "127.0.0.1:" + std::to_string(port);
  EXPECT_EQ(
      RunCommand(Floorwatch() + " stream " + seq + " --server " + addr + " --rate max --quiet 2>&1",
                 &out),
      1)
      << out;
  EXPECT_NE(out.find("000006.png"), std::string::npos) << out;
  EXPECT_NE(out.find("streamed 6/10 frames"), std::string::npos) << out;
  std::string status;
  ASSERT_EQ(RunCommand(Floorwatch() + " status --server " + addr, &status), 0) << status;
  EXPECT_NE(status.find("6 processed"), std::string::npos) << status;
}

// The server's notes reach the user: the same recording streamed again is
// a resend of every frame (not fused again), which `stream` showed only as
// "0 alert events". Each kind of note is printed once, when it first comes,
// and counted at the end.
TEST(ServiceCommandsTest, StreamReportsTheServersNotesOncePerKindWithTheirCount) {
  TempDir dir;
  ServerProcess server(dir.path(), 0);
  const int port = server.WaitPort();
  ASSERT_GT(port, 0);
  const std::string seq = WriteSequence(dir.file("seq"), 12, 10.0, 2000);
  ASSERT_FALSE(seq.empty());
  const std::string cmd = Floorwatch() + " stream " + seq + " --server 127.0.0.1:" +
                          std::to_string(port) + " --rate max --quiet 2>&1";
  std::string first;
  ASSERT_EQ(RunCommand(cmd, &first), 0) << first;
  EXPECT_EQ(first.find("server note"), std::string::npos) << first;
  std::string again;
  ASSERT_EQ(RunCommand(cmd, &again), 0) << again;
  EXPECT_NE(again.find("0 alert events"), std::string::npos) << again;
  // Once as it comes (frame 0), with the first frame's time...
  const std::regex note("frame 0: server note: robot \\S+ already sent a frame at 10\\.0+ s");
  EXPECT_TRUE(std::regex_search(again, note)) << again;
  size_t count = 0;
  for (size_t at = again.find("already sent a frame"); at != std::string::npos;
       at = again.find("already sent a frame", at + 1)) {
    ++count;
  }
  // ... and once in the summary: the 12 resends are one kind.
  EXPECT_EQ(count, 2u) << again;
  EXPECT_NE(again.find("server note in 12 of 12 frames: robot"), std::string::npos) << again;
  EXPECT_NE(again.find("(the first; the others alike)"), std::string::npos) << again;
}

// Ctrl-C (SIGINT) during `stream` ends the patrol as if the sequence had:
// the frames sent so far are summarised, the server's closing validation
// runs (the validated people are listed) and the exit status is 130.
TEST(ServiceCommandsTest, StreamInterruptedBySigintEndsThePatrolAndPrintsTheSummary) {
  TempDir dir;
  ServerProcess server(dir.path(), 0);
  const int port = server.WaitPort();
  ASSERT_GT(port, 0);
  // 100 frames at 10 Hz, streamed at the recorded rate: 10 s.
  const std::string seq = WriteSequence(dir.file("seq"), 100, 10.0, 2000);
  ASSERT_FALSE(seq.empty());
  std::string out;
  const std::string addr = "127.0.0.1:" + std::to_string(port);
  const int rc = RunCommand("sh -c '" + Floorwatch() + " stream " + seq + " --server " + addr +
                                " --quiet 2>&1 & p=$!; sleep 2.5; kill -INT $p; wait $p'",
                            &out);
  EXPECT_EQ(rc, 130) << out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(streamed (\d+)/100 frames)"))) << out;
  const int sent = std::stoi(m[1]);
  EXPECT_GT(sent, 5) << out;
  EXPECT_LT(sent, 100) << out;
  EXPECT_NE(out.find("interrupted (SIGINT) after " + std::to_string(sent) + " of 100 frames"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("validated people: 1"), std::string::npos) << out;
}

TEST(ServiceCommandsTest, StreamWatchAndStatusShowAMergeOfTwoAlerts) {
  TempDir dir;
  ServerProcess server(dir.path(), 0);
  const int port = server.WaitPort();
  ASSERT_GT(port, 0);
  const std::string addr = "127.0.0.1:" + std::to_string(port);
  const std::string seq = WriteMergingSequence(dir.file("seq"));
  ASSERT_FALSE(seq.empty());
  std::string out;
  ASSERT_EQ(RunCommand(Floorwatch() + " stream " + seq + " --server " + addr +
                           " --rate max --quiet 2>/dev/null",
                       &out),
            0)
      << out;
  const std::regex merged_alert(R"(ALERT CLEARED (home/[0-9]+/2) at \S+ \S+ #4 merged into (home/[0-9]+/1);)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, merged_alert)) << out;
  const std::string gone = m[1], kept = m[2];
  EXPECT_NE(out.find("validated people: 1\n  " + kept + " "), std::string::npos) << out;

  std::string watched;
  ASSERT_EQ(RunCommand(Floorwatch() + " watch --server " + addr + " --count 4 --give-up 10", &watched),
            0)
      << watched;
  EXPECT_NE(watched.find("#3 UPDATED " + kept), std::string::npos) << watched;
  EXPECT_NE(watched.find("#4 CLEARED " + gone), std::string::npos) << watched;
  EXPECT_NE(watched.find("merged_into=" + kept + "\n"), std::string::npos) << watched;

  std::string status;
  ASSERT_EQ(RunCommand(Floorwatch() + " status --server " + addr, &status), 0) << status;
  EXPECT_NE(status.find(gone + " cleared at"), std::string::npos) << status;
  EXPECT_NE(status.find("merged into " + kept), std::string::npos) << status;
  EXPECT_NE(status.find(kept + " ACTIVE"), std::string::npos) << status;
}

TEST(ServiceCommandsTest, ResolveEndsAnAlertAsWatchAndStatusShow) {
  TempDir dir;
  ServerProcess server(dir.path(), 0);
  const int port = server.WaitPort();
  ASSERT_GT(port, 0);
  const std::string addr = "127.0.0.1:" + std::to_string(port);
  const std::string seq = WriteSequence(dir.file("seq"), 25, 10.0, 2000);
  ASSERT_FALSE(seq.empty());
  std::string out;
  ASSERT_EQ(RunCommand(Floorwatch() + " stream " + seq + " --server " + addr +
                           " --rate max --quiet 2>/dev/null",
                       &out),
            0)
      << out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(ALERT CONFIRMED (home/[0-9]+/1) )"))) << out;
  const std::string alert = m[1];

  std::string resolved;
  ASSERT_EQ(RunCommand(Floorwatch() + " resolve " + alert + " --by carer:anna --server " + addr,
                       &resolved),
            0)
      << resolved;
  ASSERT_TRUE(std::regex_search(resolved, m,
                                std::regex(alert + R"( resolved by carer:anna \(event #([0-9]+)\))")))
      << resolved;
  const std::string sequence = m[1];
  std::string status;
  ASSERT_EQ(RunCommand(Floorwatch() + " status --server " + addr, &status), 0) << status;
  EXPECT_NE(status.find(alert + " cleared at"), std::string::npos) << status;
  EXPECT_NE(status.find("resolved by carer:anna"), std::string::npos) << status;
  std::string watched;
  ASSERT_EQ(RunCommand(Floorwatch() + " watch --server " + addr + " --count " + sequence +
                           " --give-up 10",
                       &watched),
            0)
      << watched;
  EXPECT_NE(watched.find("#" + sequence + " CLEARED " + alert + " site=home robot= "),
            std::string::npos)
      << watched;
  EXPECT_NE(watched.find("resolved_by=carer:anna\n"), std::string::npos) << watched;

  // Exit codes: 2 for a bad argument (INVALID_ARGUMENT), 1 for an unknown
  // alert (NOT_FOUND), with the status on stderr.
  std::string err;
  EXPECT_EQ(RunCommand(Floorwatch() + " resolve " + alert + " --by '' --server " + addr + " 2>&1",
                       &err),
            2)
      << err;
  EXPECT_NE(err.find("INVALID_ARGUMENT"), std::string::npos) << err;
  err.clear();
  EXPECT_EQ(RunCommand(Floorwatch() + " resolve home/1/99 --by carer --server " + addr + " 2>&1", &err),
            1)
      << err;
  EXPECT_NE(err.find("NOT_FOUND"), std::string::npos) << err;
}

TEST(ServiceCommandsTest, StatusHealthIsZeroOnlyWhenServing) {
  // `floorwatch status --health` and `floorwatch-health` (the server-only
  // image's health check, which links no PCL) answer alike.
  const std::vector<std::pair<std::string, std::string>> probes = {
      {"status --health", Floorwatch() + " status --health"}, {"floorwatch-health", FLOORWATCH_HEALTH}};
  TempDir dir;
  int port = 0;
  {
    ServerProcess server(dir.path(), 0);
    port = server.WaitPort();
    ASSERT_GT(port, 0);
    for (const auto& [what, probe] : probes) {
      std::string out;
      EXPECT_EQ(RunCommand(probe + " --server 127.0.0.1:" + std::to_string(port), &out), 0) << what;
      EXPECT_EQ(out, "SERVING\n") << what;
    }
    server.Stop(SIGKILL);
  }
  for (const auto& [what, probe] : probes) {
    std::string out;
    EXPECT_EQ(RunCommand(probe + " --timeout 1 --server 127.0.0.1:" + std::to_string(port) + " 2>&1", &out), 1)
        << what;
    EXPECT_NE(out.find("health check"), std::string::npos) << what << ": " << out;
  }
  // A bad argument: exit 2 with CLI11's message.
  std::string out;
  EXPECT_EQ(RunCommand(std::string(FLOORWATCH_HEALTH) + " --timeout nan 2>&1", &out), 2) << out;
  EXPECT_NE(out.find("--timeout"), std::string::npos) << out;
  // An empty or folder --tls-ca is refused (gRPC would take an empty one
  // for its default roots), by both probes: exit 1 naming the file.
  const std::string empty_pem = dir.file("empty.pem");
  std::ofstream(empty_pem).close();
  for (const auto& [what, probe] : probes) {
    for (const auto& [pem, says] : {std::pair{empty_pem, std::string("empty, not a PEM file")},
                                    std::pair{dir.path(), std::string("a folder, not a PEM file")}}) {
      out.clear();
      EXPECT_EQ(RunCommand(probe + " --tls-ca " + pem + " --server 127.0.0.1:1 2>&1", &out), 1) << what;
      EXPECT_NE(out.find(pem + ": " + says), std::string::npos) << what << ": " << out;
    }
  }
}

TEST(ServiceCommandsTest, AStateFileThatIsNotASequenceNumberIsRefusedAndKept) {
  // Once read as 0 and overwritten: a --state-file naming another file by
  // mistake lost that file.
  TempDir dir;
  const std::string state = dir.file("state");
  std::ofstream(state) << "not a number\n";
  std::string out;
  EXPECT_EQ(RunCommand(Floorwatch() + " watch --server 127.0.0.1:1 --give-up 1 --state-file " + state +
                           " 2>&1",
                       &out),
            2);
  EXPECT_NE(out.find("does not hold a sequence number"), std::string::npos) << out;
  std::ifstream in(state);
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "not a number");
}

TEST(ServiceCommandsTest, StreamWithAPictureThatCannotBeWrittenExitsOne) {
  TempDir dir;
  ServerProcess server(dir.path(), 0);
  const int port = server.WaitPort();
  ASSERT_GT(port, 0);
  const std::string seq = WriteSequence(dir.file("seq"), 3, 1.0, 2000);
  std::string out;
  EXPECT_EQ(RunCommand(Floorwatch() + " stream " + seq + " --server 127.0.0.1:" + std::to_string(port) +
                           " --quiet --png " + dir.file("no/such/folder/x.png") + " 2>&1",
                       &out),
            1);
}

TEST(ServiceCommandsTest, StreamToUnknownSiteFailsWithNotFound) {
  TempDir dir;
  ServerProcess server(dir.path(), 0);
  const int port = server.WaitPort();
  ASSERT_GT(port, 0);
  const std::string seq = WriteSequence(dir.file("seq"), 3, 1.0, 2000);
  std::string out;
  EXPECT_EQ(RunCommand(Floorwatch() + " stream " + seq + " --server 127.0.0.1:" + std::to_string(port) +
                    " --site nowhere --quiet 2>&1",
                &out),
            1);
  EXPECT_NE(out.find("NOT_FOUND"), std::string::npos) << out;
  // What to do about it, and about a server that is not there.
  EXPECT_NE(out.find("`floorwatch status` lists them"), std::string::npos) << out;
  server.Stop(SIGKILL);
  EXPECT_EQ(RunCommand(Floorwatch() + " status --server 127.0.0.1:" + std::to_string(port) + " 2>&1", &out), 1);
  EXPECT_NE(out.find("is floorwatch-server running at --server?"), std::string::npos) << out;
}

TEST(ServiceCommandsTest, AMissingTokenSaysHowToGiveOne) {
  TempDir dir;
  std::ofstream(dir.file("tokens")) << "secret\n";
  ServerProcess server(dir.path(), 0);  // serves with DIR/tokens
  const int port = server.WaitPort();
  ASSERT_GT(port, 0);
  std::string out;
  EXPECT_EQ(RunCommand("env -u FLOORWATCH_TOKEN " + Floorwatch() + " status --server 127.0.0.1:" +
                           std::to_string(port) + " 2>&1",
                       &out),
            1);
  EXPECT_NE(out.find("UNAUTHENTICATED"), std::string::npos) << out;
  EXPECT_NE(out.find("--token TOKEN or $FLOORWATCH_TOKEN"), std::string::npos) << out;
  EXPECT_EQ(RunCommand(Floorwatch() + " status --token secret --server 127.0.0.1:" + std::to_string(port) +
                           " 2>&1",
                       &out),
            0)
      << out;
}

TEST(ServiceCommandsTest, WatchResumesAfterServerRestartWithoutLoss) {
  TempDir dir;
  int port = 0;
  const std::string seq1 = WriteSequence(dir.file("seq1"), 25, 10.0, 2000);
  const std::string seq2 = WriteSequence(dir.file("seq2"), 25, 50.0, 3000);
  std::string out;
  auto first = std::make_unique<ServerProcess>(dir.path(), 0);
  port = first->WaitPort();
  ASSERT_GT(port, 0);
  const std::string addr = "127.0.0.1:" + std::to_string(port);
  // The watcher follows the first server, sees its events, then the server
  // dies; it retries until the second server is up and resumes after the
  // last sequence it saw.
  const std::string watch_out = dir.file("watch.txt");
  std::thread watcher([&] {
    std::string ignored;
    RunCommand(Floorwatch() + " watch --server " + addr + " --count 4 --give-up 30 --state-file " +
            dir.file("watch.state") + " > " + watch_out + " 2>/dev/null",
        &ignored);
  });
  ASSERT_EQ(RunCommand(Floorwatch() + " stream " + seq1 + " --server " + addr +
                    " --rate max --quiet >/dev/null 2>&1",
                &out),
            0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the watcher prints #1, #2
  first->Stop(SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ServerProcess second(dir.path(), port);
  ASSERT_EQ(second.WaitPort(), port);
  ASSERT_EQ(RunCommand(Floorwatch() + " stream " + seq2 + " --server " + addr +
                    " --rate max --quiet >/dev/null 2>&1",
                &out),
            0);
  watcher.join();
  std::ifstream in(watch_out);
  std::string line;
  std::vector<int> sequences;
  const std::regex re("^#([0-9]+) (CONFIRMED|UPDATED|CLEARED) ");
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, re)) sequences.push_back(std::stoi(m[1]));
  }
  ASSERT_EQ(sequences.size(), 4u);
  for (size_t i = 0; i < sequences.size(); ++i) EXPECT_EQ(sequences[i], static_cast<int>(i) + 1);
  std::ifstream state(dir.file("watch.state"));
  int saved = 0;
  state >> saved;
  EXPECT_EQ(saved, 4);
}

TEST(ServiceCommandsTest, WatchFromBeyondAResetLogReplaysItFromTheStart) {
  TempDir dir;
  const std::string seq = WriteSequence(dir.file("seq"), 25, 10.0, 2000);
  ServerProcess server(dir.path(), 0);
  const int port = server.WaitPort();
  ASSERT_GT(port, 0);
  const std::string addr = "127.0.0.1:" + std::to_string(port);
  std::string out;
  ASSERT_EQ(RunCommand(Floorwatch() + " stream " + seq + " --server " + addr +
                           " --rate max --quiet >/dev/null 2>&1",
                       &out),
            0);
  // The state file remembers #500 of a log that no longer exists.
  { std::ofstream(dir.file("watch.state")) << "500\n"; }
  out.clear();
  ASSERT_EQ(RunCommand(Floorwatch() + " watch --server " + addr + " --count 1 --give-up 10 --state-file " +
                           dir.file("watch.state") + " 2>" + dir.file("watch.err"),
                       &out),
            0);
  EXPECT_NE(out.find("#1 CONFIRMED"), std::string::npos) << out;
  std::ifstream err(dir.file("watch.err"));
  const std::string errors((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(errors.find("OUT_OF_RANGE"), std::string::npos) << errors;
  EXPECT_NE(errors.find("replaying its log from the start"), std::string::npos) << errors;
  std::ifstream state(dir.file("watch.state"));
  int saved = 0;
  state >> saved;
  EXPECT_EQ(saved, 1);
}

TEST(ServiceCommandsTest, WatchGiveUpCountsFromTheDropNotFromTheLastEvent) {
  // --give-up 6 on a watch that had been connected for 7 s without an
  // event: it gave up at once when the server restarted (the window was
  // counted from the last event), though the server was back in 2 s.
  TempDir dir;
  const std::string seq = WriteSequence(dir.file("seq"), 25, 10.0, 2000);
  auto first = std::make_unique<ServerProcess>(dir.path(), 0);
  const int port = first->WaitPort();
  ASSERT_GT(port, 0);
  const std::string addr = "127.0.0.1:" + std::to_string(port);
  const std::string watch_out = dir.file("watch.txt");
  int watch_rc = -1;
  std::thread watcher([&] {
    std::string ignored;
    watch_rc = RunCommand("timeout 60 " + Floorwatch() + " watch --server " + addr +
                              " --count 1 --give-up 6 > " + watch_out + " 2>" + dir.file("watch.err"),
                          &ignored);
  });
  std::this_thread::sleep_for(std::chrono::seconds(7));
  first->Stop(SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ServerProcess second(dir.path(), port);
  ASSERT_EQ(second.WaitPort(), port);
  std::string out;
  ASSERT_EQ(RunCommand(Floorwatch() + " stream " + seq + " --server " + addr +
                           " --rate max --quiet >/dev/null 2>&1",
                       &out),
            0);
  watcher.join();
  std::ifstream err(dir.file("watch.err"));
  const std::string errors((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_EQ(watch_rc, 0) << errors;
  std::ifstream in(watch_out);
  const std::string printed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(printed.find("#1 CONFIRMED"), std::string::npos) << printed << errors;
}

// A port that accepts TCP but never speaks gRPC held watch's call for
// gRPC's 20 s connect timeout, so `--give-up 2` gave up after 20 s; it now
// gives up within the 2 s, naming the address.
TEST(ServiceCommandsTest, WatchGiveUpHoldsAgainstAPortThatAcceptsButNeverAnswers) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  sa.sin_port = 0;
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof(sa)), 0);
  ASSERT_EQ(listen(fd, 16), 0);  // the kernel completes the handshakes; nothing reads
  socklen_t len = sizeof(sa);
  ASSERT_EQ(getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len), 0);
  const std::string addr = "127.0.0.1:" + std::to_string(ntohs(sa.sin_port));
  std::string out;
  const auto start = std::chrono::steady_clock::now();
  const int rc = RunCommand("timeout 60 " + Floorwatch() + " watch --server " + addr + " --give-up 2 2>&1", &out);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  close(fd);
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("giving up: no connection to " + addr + " within --give-up 2 s"), std::string::npos) << out;
  EXPECT_LT(secs, 12.0) << out;  // 20 s and more before
}

TEST(ServiceCommandsTest, AFrozenServerEndsStreamAndWatchReconnects) {
  // A server that stops answering but keeps its connections open (frozen,
  // or its host lost power or network): `stream` and `watch` waited on it
  // forever. Now the client's keepalive pings (15 s, 5 s to answer) drop
  // the connection: stream exits 1, watch reconnects.
  TempDir dir;
  const std::string seq = WriteSequence(dir.file("seq"), 400, 10.0, 2000);  // 40 s recorded
  ServerProcess server(dir.path(), 0);
  const int port = server.WaitPort();
  ASSERT_GT(port, 0);
  const std::string addr = "127.0.0.1:" + std::to_string(port);
  const std::string watch_err = dir.file("watch.err");
  int watch_rc = -1;
  std::thread watcher([&] {
    std::string ignored;
    watch_rc = RunCommand("timeout 60 " + Floorwatch() + " watch --server " + addr +
                              " --give-up 1 >/dev/null 2>" + watch_err,
                          &ignored);
  });
  int stream_rc = -1;
  std::string stream_out;
  const auto begin = std::chrono::steady_clock::now();
  std::thread streamer([&] {
    stream_rc = RunCommand("timeout 60 " + Floorwatch() + " stream " + seq + " --server " + addr +
                               " --quiet 2>&1",
                           &stream_out);
  });
  std::this_thread::sleep_for(std::chrono::seconds(2));
  server.Signal(SIGSTOP);
  streamer.join();
  const double stream_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  EXPECT_EQ(stream_rc, 1) << stream_out;
  EXPECT_LT(stream_s, 35) << stream_out;
  EXPECT_NE(stream_out.find("UNAVAILABLE"), std::string::npos) << stream_out;
  // The watch saw its connection drop while the server is still frozen
  // (killed, the server's sockets would close and tell it anyway).
  std::string errors;
  for (int i = 0; i < 150 && errors.find("reconnecting") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::ifstream err(watch_err);
    errors.assign(std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>());
  }
  EXPECT_NE(errors.find("reconnecting"), std::string::npos) << errors;
  server.Signal(SIGCONT);
  server.Stop(SIGKILL);
  watcher.join();
  EXPECT_EQ(watch_rc, 1);  // --give-up 1 with the server gone
}

}  // namespace
}  // namespace floorwatch::testing
