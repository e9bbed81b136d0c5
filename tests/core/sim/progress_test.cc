// The simulator's progress output: one line redrawn on a terminal, a line per
// tenth otherwise (logs of long runs stay short).
#include <algorithm>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/sim/generator.h"

namespace floorwatch::sim {
namespace {

TEST(ProgressTest, WithoutATerminalWritesOneLinePerTenth) {
  std::ostringstream out;
  Progress p(&out, 1000, /*tty=*/false);
  for (int i = 0; i < 1000; ++i) p.Step();
  p.Done();
  const std::string s = out.str();
  EXPECT_EQ(s.find('\r'), std::string::npos) << s;
  // Tenths 0 (the first frame) to 10, then the summary.
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 12) << s;
  EXPECT_NE(s.find("1000/1000 frames"), std::string::npos) << s;
  EXPECT_NE(s.find("done: 1000 frames in"), std::string::npos) << s;
}

TEST(ProgressTest, OnATerminalRedrawsOneLine) {
  std::ostringstream out;
  Progress p(&out, 1000, /*tty=*/true);
  for (int i = 0; i < 1000; ++i) p.Step();
  p.Done();
  const std::string s = out.str();
  EXPECT_NE(s.find('\r'), std::string::npos) << s;
  // Only the summary ends a line.
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 2) << s;
  EXPECT_NE(s.find("done: 1000 frames in"), std::string::npos) << s;
}

}  // namespace
}  // namespace floorwatch::sim
