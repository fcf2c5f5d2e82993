// Progress in logs: when standard error is not a terminal (as under CTest), a long job writes
// a line at each tenth of its work.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "apps/flags.h"

namespace semloc::cli {
namespace {

TEST(ProgressBar, WritesALineAtEachTenthWhenNotATerminal) {
  if (StderrIsTerminal()) GTEST_SKIP() << "standard error is a terminal: the bar is drawn";
  std::ostringstream err;
  const auto progress = ProgressBar(err, "frames");
  ASSERT_TRUE(progress);
  for (int done = 1; done <= 200; ++done) progress(done, 200);
  const std::string text = err.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 11) << text;
  EXPECT_EQ(text.substr(0, 11), "1/200 frame");
  EXPECT_NE(text.find("\n200/200 frames\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace semloc::cli
