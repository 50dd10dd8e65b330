// Shared by the fuzz targets: the loaders under test read files, so each input is written to one
// private temporary file first (its directory is removed when the process ends normally).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace railsim::fuzz {

class InputFile {
 public:
  explicit InputFile(const std::string& name) {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/railsim_fuzz.XXXXXX";
    if (!::mkdtemp(pattern.data())) std::abort();
    dir_ = pattern;
    path_ = dir_ + "/" + name;
  }
  ~InputFile() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  // Replaces the file's contents with the input.
  const std::string& write(const uint8_t* data, size_t size) {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (!f || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) std::abort();
    return path_;
  }

 private:
  std::string dir_, path_;
};

// A violated postcondition of a loader: a crash the fuzzer reports and keeps.
inline void require(bool holds) {
  if (!holds) __builtin_trap();
}

}  // namespace railsim::fuzz
