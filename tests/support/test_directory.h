// A fresh directory per test: <tmp>/railsim_<suite>_<pid>_<test name>, emptied if it exists.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace railsim::test {

inline std::filesystem::path makeTestDirectory(const std::string& suite) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("railsim_" + suite + "_" + std::to_string(::getpid()) + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace railsim::test
