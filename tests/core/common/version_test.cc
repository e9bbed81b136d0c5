// GitRevision() is the revision of the tree the test binary was built from.
#include "core/common/version.h"

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

namespace floorwatch {
namespace {

std::string RunCommand(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return out;
  char buf[256];
  while (fgets(buf, sizeof(buf), p) != nullptr) out += buf;
  pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

TEST(VersionTest, GitRevisionIsTheCheckoutsHead) {
  const std::string rev = GitRevision();
  ASSERT_FALSE(rev.empty());
  const std::string head =
      RunCommand(std::string("git -C '") + FLOORWATCH_SOURCE_DIR + "' rev-parse --short HEAD 2>/dev/null");
  if (head.empty()) {
    EXPECT_EQ(rev, "unknown");  // not a git checkout
    return;
  }
  // The revision at build time: HEAD, or HEAD plus "-dirty" when tracked
  // files were changed. (A commit made after the build would differ: the
  // next build regenerates it.)
  EXPECT_EQ(rev.substr(0, head.size()), head);
  EXPECT_TRUE(rev.size() == head.size() || rev.substr(head.size()) == "-dirty") << rev;
}

}  // namespace
}  // namespace floorwatch
