#pragma once
// Helpers for tests that run the `lwm` command as a user does and read what it writes.
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "temp_dir.hpp"

namespace lwm_test {

namespace fs = std::filesystem;

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(read_text(p)); }

/// Runs `<build>/bin/lwm ARGS` with stdout and stderr into `log`; the exit code (-1: a signal).
inline int run_lwm(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(LWM_BIN_DIR) + "/lwm " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Cmd {
  int rc;
  std::string out;  ///< stdout and stderr
};

inline Cmd run_lwm(const std::string& args) {
  const fs::path log = fs::temp_directory_path() / ("lwm-test-" + std::to_string(::getpid()) + ".log");
  const int rc = run_lwm(args, log);
  Cmd c{rc, read_text(log)};
  fs::remove(log);
  return c;
}

/// A fresh, empty folder <tmp>/lwm-<suite>-<pid>/<name>; <tmp>/lwm-<suite>-<pid> is removed when
/// the test program exits.
inline fs::path scratch_dir(const std::string& suite, const std::string& name) {
  static std::map<std::string, TempDir> roots;
  const fs::path d = roots.try_emplace(suite, "lwm-" + suite).first->second.path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Drops what differs between two runs of the same seed: timestamps and wall times.
inline void strip_times(nlohmann::json& j) {
  if (j.is_object()) {
    j.erase("wall_s");
    j.erase("started_at");
    for (auto& [k, v] : j.items()) strip_times(v);
  } else if (j.is_array()) {
    for (auto& v : j) strip_times(v);
  }
}

}  // namespace lwm_test
