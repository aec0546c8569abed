#pragma once
// A fresh, empty folder per test under the system's temporary directory,
// named after the test and the process so parallel ctest runs never share one.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace rotordrop::test {

inline std::filesystem::path freshTestDirectory(const std::string& prefix) {
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() /
      (prefix + "_" + std::to_string(::getpid()) + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  return directory;
}

}  // namespace rotordrop::test
