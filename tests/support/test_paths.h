// Paths the tests need, fixed at configure time.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace railsim::test {

inline std::string sourcePath(const std::string& relative) {
  return std::string(RAILSIM_SOURCE_DIR) + "/" + relative;
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace railsim::test
