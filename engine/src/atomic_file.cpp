#include <lwm/atomic_file.hpp>
#include <lwm/error.hpp>
#include <lwm/llm_cache.hpp>  // sha256_hex

#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <sys/types.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace lwm {

namespace {

constexpr std::string_view kTmp = ".tmp.";

/// Whether process `pid` still runs (or exists but is not ours to signal).
bool alive(pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

/// "<host>." : temporaries name their writer's host, so that on a folder shared between machines
/// (MPI ranks on several nodes) a writer only ever sweeps temporaries of its own host's processes.
std::string host_tag() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "host.";
  std::string h(name);
  for (char& c : h)
    if (c == '/' || c == '.') c = '_';
  return h + ".";
}

}  // namespace

std::size_t remove_stale_temporaries(const fs::path& file) {
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const std::string prefix = file.filename().string() + std::string(kTmp) + host_tag();
  std::size_t removed = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    long pid = 0;
    const char* first = name.data() + prefix.size();
    const char* last = name.data() + name.size();
    auto [p, err] = std::from_chars(first, last, pid);
    if (err != std::errc() || p != last || pid <= 0 || pid == ::getpid() || alive(static_cast<pid_t>(pid))) continue;
    std::error_code ignored;
    if (fs::remove(e.path(), ignored)) ++removed;
  }
  return removed;
}

void write_file_atomically(const fs::path& file, std::string_view text) {
  std::error_code ec;
  if (file.has_parent_path()) {
    fs::create_directories(file.parent_path(), ec);
    if (ec) throw Error("cannot write " + file.string() + ": cannot create its folder: " + ec.message());
  }
  remove_stale_temporaries(file);
  fs::path tmp = file;
  tmp += std::string(kTmp) + host_tag() + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("cannot write " + file.string() + ": " + std::strerror(errno));
  // On any failure: no temporary stays, the target is untouched, the message says why.
  auto fail = [&](const char* step, int err) {
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    throw Error("cannot write " + file.string() + ": " + step + ": " + std::strerror(err) +
                " (the file is unchanged: " + (fs::exists(file, ec) ? "the previous version" : "still absent") + ")");
  };
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write", n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("fsync", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw Error("cannot write " + file.string() + ": close: " + std::strerror(err));
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw Error("cannot write " + file.string() + ": rename: " + std::strerror(err));
  }
}

std::string seal(std::string_view payload, std::string_view kind) {
  std::string out(kind);
  out += " sha256=" + sha256_hex(payload) + " size=" + std::to_string(payload.size()) + "\n";
  out += payload;
  return out;
}

std::string unseal(const fs::path& file, std::string_view kind) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string() + ": " + std::strerror(errno));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string head = std::string(kind) + " sha256=";
  const std::size_t eol = text.find('\n');
  constexpr std::size_t kHex = 64;
  if (text.compare(0, head.size(), head) != 0 || eol == std::string::npos || eol < head.size() + kHex ||
      text.compare(head.size() + kHex, 6, " size=") != 0)
    throw Error(file.string() + " is not a " + std::string(kind) + " file" +
                (text.empty() ? " (it is empty)" : " (its header is missing or damaged)"));
  const std::string digest = text.substr(head.size(), kHex);
  std::size_t size = 0;
  const char* first = text.data() + head.size() + kHex + 6;
  auto [p, err] = std::from_chars(first, text.data() + eol, size);
  if (err != std::errc() || p != text.data() + eol)
    throw Error(file.string() + " is not a " + std::string(kind) + " file (its header is damaged)");
  const std::string_view payload(text.data() + eol + 1, text.size() - eol - 1);
  if (payload.size() < size)
    throw Error(file.string() + " is truncated: " + std::to_string(payload.size()) + " of its " +
                std::to_string(size) + " bytes are there");
  if (payload.size() > size)
    throw Error(file.string() + " is corrupted: " + std::to_string(payload.size()) + " bytes where its header says " +
                std::to_string(size));
  if (sha256_hex(payload) != digest) throw Error(file.string() + " is corrupted: its SHA-256 digest does not match");
  return std::string(payload);
}

}  // namespace lwm
