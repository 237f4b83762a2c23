#include "lua_isolation.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace lwm::lua {
namespace {

using Clock = std::chrono::steady_clock;

// Frames on the pipe: kPhase alone, or kReport, a 4-byte little-endian length and the bytes.
constexpr char kPhase = 'P';
constexpr char kReport = 'R';

bool write_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// The child's virtual memory size from /proc/self/statm, without stdio (0 when unreadable).
std::size_t own_address_space() {
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char buf[64];
  const ssize_t n = ::read(fd, buf, sizeof buf - 1);
  ::close(fd);
  if (n <= 0) return 0;
  std::size_t pages = 0;
  for (ssize_t i = 0; i < n && buf[i] >= '0' && buf[i] <= '9'; ++i)
    pages = pages * 10 + static_cast<std::size_t>(buf[i] - '0');
  return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

// In the child, right after fork(): die with the forking thread, drop every inherited
// descriptor but the pipe and the standard ones, default signal handling, lower the limits.
void enter_child(int fd, pid_t parent, const ChildLimits& limits) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(125);  // the parent died before prctl took effect
  if (fd > 3) ::close_range(3, static_cast<unsigned>(fd) - 1, 0);
  ::close_range(static_cast<unsigned>(fd) + 1, ~0u, 0);
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGXCPU, SIGSEGV, SIGBUS, SIGABRT})
    ::sigaction(s, &dfl, nullptr);
  struct sigaction ign {};
  ign.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ign, nullptr);  // a write to a gone parent fails instead of killing
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  const auto cpu = static_cast<rlim_t>(std::ceil(limits.cpu_s));
  const rlimit cpu_limit{cpu, cpu + 1};  // SIGXCPU at the soft limit, SIGKILL at the hard one
  ::setrlimit(RLIMIT_CPU, &cpu_limit);
  if (limits.extra_bytes > 0) {
    const std::size_t now = own_address_space();
    if (now > 0) {
      const rlimit as{now + limits.extra_bytes, now + limits.extra_bytes};
      ::setrlimit(RLIMIT_AS, &as);
    }
  }
}

std::string describe_status(int status) {
  if (WIFSIGNALED(status)) {
    const int s = WTERMSIG(status);
    const char* name = ::strsignal(s);
    std::string text = "killed by signal " + std::to_string(s) + " (" + (name ? name : "?") + ")";
    if (s == SIGXCPU) text += ": its CPU time limit was reached";
    return text;
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended with wait status " + std::to_string(status);
}

// Reaps `pid` (already killed or exiting). ECHILD (someone else reaped it, or SIGCHLD is
// ignored) is not an error here: the pipe already told what happened.
int reap(pid_t pid) {
  int status = 0;
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, 0);
    if (r == pid) return status;
    if (r < 0 && errno == EINTR) continue;
    return -1;
  }
}

}  // namespace

void ChildChannel::next_phase() { write_all(fd_, &kPhase, 1); }

void ChildChannel::report(const std::string& bytes) {
  char head[5] = {kReport};
  const auto n = static_cast<std::uint32_t>(bytes.size());
  for (int i = 0; i < 4; ++i) head[1 + i] = static_cast<char>((n >> (8 * i)) & 0xff);
  if (write_all(fd_, head, sizeof head)) write_all(fd_, bytes.data(), bytes.size());
}

ChildRun run_in_child(const ChildLimits& limits, const std::function<void(ChildChannel&)>& body) {
  ChildRun run;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    run.detail = std::string("pipe: ") + std::strerror(errno);
    return run;
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    run.detail = std::string("fork: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return run;
  }
  if (pid == 0) {
    ::close(fds[0]);
    enter_child(fds[1], parent, limits);
    ChildChannel channel(fds[1]);
    try {
      body(channel);
    } catch (...) {
      ::_exit(1);  // never unwind into the caller's frames: they belong to the parent
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  const int fd = fds[0];
  const auto phase = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(limits.phase_s));
  Clock::time_point deadline = Clock::now() + phase;
  std::string buf;  // bytes received and not yet parsed
  bool eof = false, done = false;
  char chunk[65536];
  while (!done && !eof) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      run.end = ChildEnd::deadline;
      break;
    }
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count() + 1, 1 << 30)));
    if (ready < 0 && errno != EINTR) {
      run.detail = std::string("poll: ") + std::strerror(errno);
      run.end = ChildEnd::died;
      break;
    }
    if (ready <= 0) continue;
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      run.detail = std::string("read: ") + std::strerror(errno);
      run.end = ChildEnd::died;
      break;
    }
    if (n == 0) {
      eof = true;
      break;
    }
    buf.append(chunk, static_cast<std::size_t>(n));
    // Parse what is complete.
    std::size_t at = 0;
    while (at < buf.size() && !done) {
      if (buf[at] == kPhase) {
        ++run.phases_done;
        deadline = Clock::now() + phase;
        ++at;
      } else if (buf[at] == kReport) {
        if (buf.size() - at < 5) break;
        std::uint32_t len = 0;
        for (int i = 0; i < 4; ++i)
          len |= static_cast<std::uint32_t>(static_cast<unsigned char>(buf[at + 1 + i])) << (8 * i);
        if (len > limits.max_report_bytes) {
          run.end = ChildEnd::bad_report;
          run.detail = "a report of " + std::to_string(len) + " bytes (at most " +
                       std::to_string(limits.max_report_bytes) + " are accepted)";
          done = true;
          break;
        }
        if (buf.size() - at - 5 < len) break;
        run.report = buf.substr(at + 5, len);
        run.end = ChildEnd::reported;
        done = true;
      } else {
        run.end = ChildEnd::bad_report;
        run.detail = "an unknown frame";
        done = true;
      }
    }
    if (!done) buf.erase(0, at);
  }
  ::close(fd);
  if (done || run.end == ChildEnd::deadline || !eof) {
    // Nothing more is wanted from the child: a complete report, a deadline, a broken pipe.
    ::kill(pid, SIGKILL);
    reap(pid);
    if (!done && run.end != ChildEnd::deadline) run.end = ChildEnd::died;
    return run;
  }
  // The pipe closed before a complete report: the child is ending; wait for it, though no longer
  // than its deadline.
  int status = -1;
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) {
      status = -1;
      break;
    }
    if (Clock::now() >= deadline) {
      ::kill(pid, SIGKILL);
      status = reap(pid);
      break;
    }
    ::usleep(1000);
  }
  run.end = ChildEnd::died;
  run.detail = status == -1 ? "ended without a complete report" : describe_status(status);
  return run;
}

// --- the wire form of a CallResult ------------------------------------------------------------

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}

void put_f64(std::string& out, double v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  out.append(b, sizeof v);
}

std::uint32_t WireReader::u32() {
  if (!ok || s.size() - at < 4) return ok = false, 0;
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v |= static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  at += 4;
  return v;
}

double WireReader::f64() {
  double v = 0;
  if (!ok || s.size() - at < sizeof v) return ok = false, 0.0;
  std::memcpy(&v, s.data() + at, sizeof v);
  at += sizeof v;
  return v;
}

std::string WireReader::bytes(std::size_t n) {
  if (!ok || s.size() - at < n) return ok = false, std::string();
  std::string v = s.substr(at, n);
  at += n;
  return v;
}

namespace {

constexpr int kDoublesPerWaypoint = 10;

}  // namespace

std::string encode_call_result(const CallResult& r) {
  std::string out;
  out.reserve(9 + r.feedback.size() + r.waypoints.size() * kDoublesPerWaypoint * 8);
  out += r.ok ? '\1' : '\0';
  put_u32(out, static_cast<std::uint32_t>(r.feedback.size()));
  out += r.feedback;
  put_u32(out, static_cast<std::uint32_t>(r.waypoints.size()));
  for (const Waypoint& w : r.waypoints) {
    for (const Vec3* v : {&w.ee, &w.obj, &w.goal})
      for (int i = 0; i < 3; ++i) put_f64(out, (*v)[i]);
    put_f64(out, w.gripper);
  }
  return out;
}

bool decode_call_result(const std::string& bytes, std::size_t max_waypoints, CallResult& out) {
  out = CallResult{};
  if (bytes.empty() || (bytes[0] != '\0' && bytes[0] != '\1')) return false;
  WireReader r{bytes, 1};
  const std::uint32_t text = r.u32();
  out.feedback = r.bytes(text);
  const std::uint32_t n = r.u32();
  if (!r.ok || n > max_waypoints ||
      bytes.size() - r.at != static_cast<std::size_t>(n) * kDoublesPerWaypoint * 8)
    return false;
  out.waypoints.resize(n);
  for (Waypoint& w : out.waypoints) {
    for (Vec3* v : {&w.ee, &w.obj, &w.goal})
      for (int i = 0; i < 3; ++i) (*v)[i] = r.f64();
    w.gripper = r.f64();
  }
  out.ok = bytes[0] == '\1';
  return r.ok;
}

}  // namespace lwm::lua
