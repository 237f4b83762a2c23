#pragma once
// Shared by the fuzz targets of tools/fuzz (docs/fuzzing.md): a scratch folder per process, the
// input written to a file there (the loaders read files), and a check that aborts with a message
// when a property of a parsed result does not hold, so libFuzzer records the input as a crash.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <unistd.h>

namespace lwm::fuzz {

/// A folder of this process under $TMPDIR (tools/fuzz/run points it at tmpfs), removed at exit.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string tmpl = std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/lwm-fuzz-XXXXXX";
    if (::mkdtemp(tmpl.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    std::filesystem::path p = tmpl;
    std::atexit([] { std::error_code ec; std::filesystem::remove_all(scratch(), ec); });
    return p;
  }();
  return dir;
}

/// Writes `data` to `file` (replacing it); aborts when it cannot.
inline void write_input(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (f == nullptr || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(file.c_str());
    std::abort();
  }
}

/// A property of the result that must hold for every input.
inline void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", what);
  std::abort();
}

}  // namespace lwm::fuzz
