// cmake/GenerateVersionHeader.cmake, which every build runs: the revision in
// rotordrop/Version.h follows the checkout (commits, uncommitted edits), is
// "unknown" outside one, and the header is not rewritten when nothing moved
// (so that a build recompiles nothing).
#include <gtest/gtest.h>

#include "AppTestSupport.h"

namespace {

using namespace rotordrop::app_test;

class VersionHeaderScript : public ::testing::Test {
 protected:
  void SetUp() override {
    if (runShell("git --version").exit_code != 0) GTEST_SKIP() << "git is not installed";
    // One folder per test: ctest runs them in parallel.
    root_ = scratch(std::string("version_header_") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(root_ / "src");
    header_ = root_ / "generated" / "rotordrop" / "Version.h";
  }

  Outcome git(const std::string& arguments) {
    return runShell("git -C " + (root_ / "src").string() +
                    " -c user.name=test -c user.email=test@example.com -c commit.gpgsign=false " + arguments);
  }

  std::string generate() {
    const Outcome run = runShell(std::string(ROTORDROP_CMAKE_COMMAND) + " -DSOURCE_DIR=" + (root_ / "src").string() +
                                 " -DVERSION=9.8.7 -DTEMPLATE=" + ROTORDROP_VERSION_TEMPLATE +
                                 " -DOUTPUT=" + header_.string() + " -P " + ROTORDROP_VERSION_SCRIPT);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return readText(header_);
  }

  std::string head() {
    const Outcome rev = git("rev-parse --short HEAD");
    return rev.output.substr(0, rev.output.find('\n'));
  }

  fs::path root_, header_;
};

TEST_F(VersionHeaderScript, FollowsTheCheckoutAndIsUnknownOutsideOne) {
  EXPECT_NE(generate().find("return \"unknown\";"), std::string::npos) << "not a checkout yet";
  EXPECT_NE(readText(header_).find("versionString() { return \"9.8.7\"; }"), std::string::npos);

  ASSERT_EQ(git("init -q").exit_code, 0);
  writeText(root_ / "src" / "file.txt", "one\n");
  ASSERT_EQ(git("add file.txt").exit_code, 0);
  ASSERT_EQ(git("commit -q -m one").exit_code, 0);
  const std::string first = head();
  EXPECT_NE(generate().find("gitRevision() { return \"" + first + "\"; }"), std::string::npos)
      << readText(header_);

  writeText(root_ / "src" / "file.txt", "two\n");
  EXPECT_NE(generate().find("return \"" + first + "-dirty\";"), std::string::npos) << readText(header_);

  ASSERT_EQ(git("commit -q -a -m two").exit_code, 0);
  const std::string second = head();
  ASSERT_NE(second, first);
  EXPECT_NE(generate().find("return \"" + second + "\";"), std::string::npos) << "never stale: "
                                                                                << readText(header_);
}

TEST_F(VersionHeaderScript, LeavesTheHeaderAloneWhenTheRevisionDidNotMove) {
  generate();
  const auto written = fs::last_write_time(header_);
  fs::last_write_time(header_, written - std::chrono::hours(1));
  const auto backdated = fs::last_write_time(header_);
  generate();
  EXPECT_EQ(fs::last_write_time(header_), backdated) << "rewritten although nothing changed";
}

TEST_F(VersionHeaderScript, IgnoresAnEnclosingRepositoryOfAnotherProject) {
  // A source archive unpacked inside someone's checkout is not that checkout.
  ASSERT_EQ(runShell("git -C " + root_.string() + " init -q").exit_code, 0);
  EXPECT_NE(generate().find("gitRevision() { return \"unknown\"; }"), std::string::npos) << readText(header_);
}

}  // namespace
