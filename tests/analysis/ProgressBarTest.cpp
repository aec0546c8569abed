// The run command's progress bar (apps/rotordrop/ProgressBar.cpp, compiled
// into this test because the app's sources are not a library): silent for
// short runs and non-terminals, drawn and erased otherwise.
#include <gtest/gtest.h>

#include <sstream>

#include "../../apps/rotordrop/ProgressBar.cpp"

namespace rotordrop::app {
namespace {

TEST(ProgressBar, SilentDuringTheFirstSecond) {
  std::ostringstream out;
  double now = 100.0;
  ProgressBar bar("run", out, true, [&] { return now; });
  now = 100.9;
  bar.update(0.15, 0.3);
  bar.finish();
  EXPECT_FALSE(bar.drawn());
  EXPECT_EQ(out.str(), "");
}

TEST(ProgressBar, DrawsAfterASecondAndErasesItself) {
  std::ostringstream out;
  double now = 0.0;
  ProgressBar bar("simulating case C", out, true, [&] { return now; });
  now = 2.0;
  bar.callback()(0.15, 0.3);
  EXPECT_TRUE(bar.drawn());
  const std::string drawn = out.str();
  EXPECT_NE(drawn.find("simulating case C ["), std::string::npos) << drawn;
  EXPECT_NE(drawn.find(std::string(15, '#') + std::string(15, '.') + "]"), std::string::npos)
      << drawn;
  EXPECT_NE(drawn.find(" 50%"), std::string::npos) << drawn;
  EXPECT_NE(drawn.find("~2 s left"), std::string::npos) << drawn;  // 2 s for the first half
  // Throttled: an update 50 ms later draws nothing new.
  now = 2.05;
  bar.update(0.16, 0.3);
  EXPECT_EQ(out.str(), drawn);
  bar.finish();
  EXPECT_EQ(out.str().substr(drawn.size()), "\r\033[K");
  bar.update(0.2, 0.3);  // after finish: nothing
  EXPECT_EQ(out.str().substr(drawn.size()), "\r\033[K");
}

TEST(ProgressBar, NeverDrawsWhenNotATerminalOrQuiet) {
  std::ostringstream pipe, quiet;
  double now = 0.0;
  ProgressBar to_pipe("run", pipe, false, [&] { return now; });
  ProgressBar silent("", quiet, true, [&] { return now; });
  now = 5.0;
  to_pipe.update(0.1, 0.3);
  silent.update(0.1, 0.3);
  EXPECT_EQ(pipe.str(), "");
  EXPECT_EQ(quiet.str(), "");
}

}  // namespace
}  // namespace rotordrop::app
