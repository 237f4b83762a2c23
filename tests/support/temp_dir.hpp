#pragma once
// A per-process scratch folder for tests that write files: <tmp>/<prefix>-<pid>, created on first
// use and removed when the test program exits (ctest runs each test in a process of its own).
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace lwm_test {

class TempDir {
 public:
  explicit TempDir(const std::string& prefix)
      : path_(std::filesystem::temp_directory_path() / (prefix + "-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace lwm_test
