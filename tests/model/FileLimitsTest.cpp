// Model and include files must be regular files of at most
// kMaxModelFileBytes. Before the check, /dev/zero as a model grew memory
// without end and a FIFO blocked the reader forever; these tests run the
// reader in a forked child with a memory limit and an alarm, so that a
// regression fails the test instead of hanging or exhausting the machine.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "common/TestDirectory.h"
#include "rotordrop/model/ModelReader.h"
#include "rotordrop/model/ModelSchema.h"

namespace rotordrop {
namespace {

namespace fs = std::filesystem;

constexpr unsigned kChildSeconds = 10;
constexpr rlim_t kChildAddressSpaceBytes = 1024ull * 1024 * 1024;

/// In a child process limited in time and memory: reads `path` and exits 0
/// if the reader refused it with a ModelError at `file`:`line` whose message
/// contains `part`; otherwise prints what happened and exits 1. A hang ends
/// in SIGALRM, endless growth in bad_alloc (exit 1).
void readInLimitedChildAndExpect(const std::string& path, const std::string& file, int line,
                                 const std::string& part) {
  alarm(kChildSeconds);
#ifndef __SANITIZE_ADDRESS__
  // AddressSanitizer reserves terabytes of address space for its shadow
  // memory, so under it the cap would fail every child; the alarm and the
  // normal build's run of these tests still catch endless reading.
  const rlimit limit{kChildAddressSpaceBytes, kChildAddressSpaceBytes};
  setrlimit(RLIMIT_AS, &limit);
#endif
  try {
    readModelFile(path);
    std::cerr << "accepted " << path;
  } catch (const ModelError& error) {
    const bool ok = error.file() == file && error.line() == line &&
                    error.message().find(part) != std::string::npos;
    if (ok) std::_Exit(0);
    std::cerr << "wrong error: " << error.what();
  } catch (const std::exception& error) {
    std::cerr << "not a ModelError: " << error.what();
  }
  std::_Exit(1);
}

class FileLimits : public ::testing::Test {
 protected:
  void SetUp() override { directory_ = test::freshTestDirectory("rotordrop_file_limits"); }
  void TearDown() override { fs::remove_all(directory_); }

  std::string path(const std::string& relative) const { return (directory_ / relative).string(); }

  std::string write(const std::string& relative, const std::string& text) const {
    std::ofstream(path(relative)) << text;
    return path(relative);
  }

  /// A case that includes `target` on its line 2.
  std::string includer(const std::string& target) const {
    return write("case.xml", "<rotordrop format=\"1\">\n<include file=\"" + target +
                                 "\"/>\n</rotordrop>\n");
  }

  std::string fifo() const {
    const std::string fifo_path = path("pipe.xml");
    EXPECT_EQ(::mkfifo(fifo_path.c_str(), 0600), 0) << "mkfifo " << fifo_path;
    return fifo_path;
  }

  /// Sparse, so the test does not write megabytes.
  std::string oversized() const {
    const std::string big = write("big.xml", "<rotordrop format=\"1\">\n");
    fs::resize_file(big, kMaxModelFileBytes + 1);
    return big;
  }

  fs::path directory_;
};

const std::string kExpectedRegularFile = "expected a regular XML file of at most 4194304 bytes";

TEST_F(FileLimits, DevZeroAsTheModelIsRefusedWithoutReadingIt) {
  EXPECT_EXIT(readInLimitedChildAndExpect("/dev/zero", "/dev/zero", 0,
                                          "the model file is a character device; " +
                                              kExpectedRegularFile),
              ::testing::ExitedWithCode(0), "");
}

TEST_F(FileLimits, DevZeroAsAnIncludeIsRefusedAtTheInclude) {
  const std::string case_file = includer("/dev/zero");
  EXPECT_EXIT(readInLimitedChildAndExpect(case_file, case_file, 2,
                                          "<include> file '/dev/zero' is a character device; " +
                                              kExpectedRegularFile),
              ::testing::ExitedWithCode(0), "");
}

TEST_F(FileLimits, FifoAsTheModelDoesNotBlock) {
  const std::string pipe = fifo();
  EXPECT_EXIT(readInLimitedChildAndExpect(pipe, pipe, 0, "the model file is a FIFO (named pipe); " +
                                                             kExpectedRegularFile),
              ::testing::ExitedWithCode(0), "");
}

TEST_F(FileLimits, FifoAsAnIncludeDoesNotBlock) {
  fifo();
  const std::string case_file = includer("pipe.xml");
  EXPECT_EXIT(readInLimitedChildAndExpect(case_file, case_file, 2,
                                          "<include> file '" + path("pipe.xml") +
                                              "' is a FIFO (named pipe); " + kExpectedRegularFile),
              ::testing::ExitedWithCode(0), "");
}

TEST_F(FileLimits, DirectoryAsTheModelOrAnInclude) {
  fs::create_directories(path("models.xml"));
  EXPECT_EXIT(readInLimitedChildAndExpect(path("models.xml"), path("models.xml"), 0,
                                          "the model file is a directory; " + kExpectedRegularFile),
              ::testing::ExitedWithCode(0), "");
  const std::string case_file = includer(".");
  EXPECT_EXIT(readInLimitedChildAndExpect(case_file, case_file, 2, "is a directory; " + kExpectedRegularFile),
              ::testing::ExitedWithCode(0), "");
}

TEST_F(FileLimits, OversizedModelOrInclude) {
  const std::string big = oversized();
  EXPECT_EXIT(readInLimitedChildAndExpect(big, big, 0,
                                          "the model file is 4194305 bytes; " + kExpectedRegularFile),
              ::testing::ExitedWithCode(0), "");
  const std::string case_file = includer("big.xml");
  EXPECT_EXIT(readInLimitedChildAndExpect(case_file, case_file, 2,
                                          "<include> file '" + big + "' is 4194305 bytes; " +
                                              kExpectedRegularFile),
              ::testing::ExitedWithCode(0), "");
}

TEST_F(FileLimits, AFileAtTheLimitIsRead) {
  // Padding with a comment keeps the model valid: the limit is inclusive.
  const std::string head =
      "<rotordrop format=\"1\">\n<station name=\"A\" mass=\"1\" polar_inertia=\"1\" shaft_radius=\"0.05\"/>\n<!--";
  const std::string tail = "-->\n</rotordrop>\n";
  std::string text = head + std::string(kMaxModelFileBytes - head.size() - tail.size(), ' ') + tail;
  ASSERT_EQ(text.size(), kMaxModelFileBytes);
  const std::string file = write("limit.xml", text);
  EXPECT_NO_THROW(readModelFile(file));
  EXPECT_NO_THROW(readModelString(text, "limit.xml"));
}

TEST_F(FileLimits, OversizedModelText) {
  const std::string text(kMaxModelFileBytes + 1, ' ');
  try {
    readModelString(text, "huge text");
    FAIL() << "a text above the limit was accepted";
  } catch (const ModelError& error) {
    EXPECT_EQ(std::string(error.what()),
              "huge text: the model text is 4194305 bytes; expected at most 4194304 bytes (4 MiB)");
  }
}

}  // namespace
}  // namespace rotordrop
