#include "lua_server.hpp"

#include "lua_isolation.hpp"
#include "lua_runner.hpp"

#include <lwm/error.hpp>
#include <lwm/text_limits.hpp>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <map>

#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

namespace lwm::lua {
namespace {

using Clock = std::chrono::steady_clock;

// Requests: a type byte, a 4-byte length, the body. Replies: a 4-byte length, the body.
constexpr char kCompile = 'C';  // config, rules, source -> program id, CallResult
constexpr char kCall = 'X';     // program id, State -> CallResult
constexpr char kRelease = 'F';  // program id -> no reply
constexpr std::uint32_t kMaxMessage = 1u << 30;
// Beyond the limits of the children it runs, how long the server may take to answer.
constexpr double kServerSlack_s = 5.0;

void put_u64(std::string& out, std::uint64_t v) {
  put_u32(out, static_cast<std::uint32_t>(v));
  put_u32(out, static_cast<std::uint32_t>(v >> 32));
}

std::uint64_t get_u64(WireReader& r) {
  const std::uint64_t lo = r.u32();
  return lo | static_cast<std::uint64_t>(r.u32()) << 32;
}

void put_setup(std::string& out, const SandboxConfig& c, const TrajectoryRules& rules) {
  put_u64(out, c.memory_bytes);
  put_u64(out, static_cast<std::uint64_t>(c.instruction_budget));
  put_f64(out, c.timeout_s);
  put_u64(out, static_cast<std::uint64_t>(c.seed));
  put_u64(out, c.log_bytes);
  put_u64(out, c.error_bytes);
  put_u64(out, rules.max_waypoints);
  put_u32(out, rules.check_workspace ? 1 : 0);
  for (const Vec3* v : {&rules.workspace.lo, &rules.workspace.hi})
    for (int i = 0; i < 3; ++i) put_f64(out, (*v)[i]);
  put_f64(out, rules.tolerance);
  put_u64(out, rules.max_listed);
}

void get_setup(WireReader& r, SandboxConfig& c, TrajectoryRules& rules) {
  c.memory_bytes = get_u64(r);
  c.instruction_budget = static_cast<long long>(get_u64(r));
  c.timeout_s = r.f64();
  c.seed = static_cast<long long>(get_u64(r));
  c.log_bytes = get_u64(r);
  c.error_bytes = get_u64(r);
  rules.max_waypoints = get_u64(r);
  rules.check_workspace = r.u32() != 0;
  for (Vec3* v : {&rules.workspace.lo, &rules.workspace.hi})
    for (int i = 0; i < 3; ++i) (*v)[i] = r.f64();
  rules.tolerance = r.f64();
  rules.max_listed = get_u64(r);
}

// The task's elements follow the four values: their count, then per element the name's length,
// the name and the two points.
void put_state(std::string& out, const State& s) {
  for (const Vec3* v : {&s.ee, &s.obj, &s.goal})
    for (int i = 0; i < 3; ++i) put_f64(out, (*v)[i]);
  put_f64(out, s.gripper);
  put_u32(out, static_cast<std::uint32_t>(s.elements.size()));
  for (const StateElement& e : s.elements) {
    put_u32(out, static_cast<std::uint32_t>(e.name.size()));
    out += e.name;
    for (const Vec3* v : {&e.obj, &e.goal})
      for (int i = 0; i < 3; ++i) put_f64(out, (*v)[i]);
  }
}

State get_state(WireReader& r) {
  State s;
  for (Vec3* v : {&s.ee, &s.obj, &s.goal})
    for (int i = 0; i < 3; ++i) (*v)[i] = r.f64();
  s.gripper = r.f64();
  const std::uint32_t n = r.u32();
  // Each element takes at least 52 bytes: a count beyond what is left is a damaged message.
  if (!r.ok || n > (r.s.size() - r.at) / 52) {
    r.ok = false;
    return s;
  }
  s.elements.resize(n);
  for (StateElement& e : s.elements) {
    e.name = r.bytes(r.u32());
    for (Vec3* v : {&e.obj, &e.goal})
      for (int i = 0; i < 3; ++i) (*v)[i] = r.f64();
  }
  return s;
}

std::string frame(char type, const std::string& body) {
  std::string out(1, type);
  put_u32(out, static_cast<std::uint32_t>(body.size()));
  return out + body;
}

bool read_all(int fd, char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

bool write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

CallResult internal_error(const std::string& what) {
  CallResult r;
  r.feedback = "internal error in codespace/lua: " + what;
  return r;
}

// The server's loop: one request at a time until the host closes the socket.
[[noreturn]] void serve(int fd) {
  std::map<std::uint32_t, std::unique_ptr<LoadedProgram>> programs;
  std::uint32_t next_id = 1;
  for (;;) {
    char head[5];
    if (!read_all(fd, head, sizeof head)) ::_exit(0);  // the host is gone
    std::string len_bytes(head + 1, 4);
    WireReader lr{len_bytes};
    const std::uint32_t len = lr.u32();
    if (len > kMaxMessage) ::_exit(2);
    std::string body(len, '\0');
    if (!read_all(fd, body.data(), len)) ::_exit(0);
    WireReader r{body};
    std::string reply;
    if (head[0] == kCompile) {
      SandboxConfig config;
      TrajectoryRules rules;
      get_setup(r, config, rules);
      const std::string source = r.bytes(r.u32());
      std::unique_ptr<LoadedProgram> loaded;
      const CallResult result = r.done() ? compile_program(source, config, rules, loaded)
                                         : internal_error("a malformed compile request");
      std::uint32_t id = 0;
      if (loaded) {
        id = next_id++;
        programs[id] = std::move(loaded);
      }
      put_u32(reply, id);
      reply += encode_call_result(result);
    } else if (head[0] == kCall) {
      const std::uint32_t id = r.u32();
      const State s = get_state(r);
      const auto it = programs.find(id);
      reply = encode_call_result(!r.done() || it == programs.end()
                                     ? internal_error("a call of an unknown program")
                                     : call_program(*it->second, s));
    } else if (head[0] == kRelease) {
      programs.erase(r.u32());
      continue;
    } else {
      ::_exit(2);
    }
    std::string out;
    put_u32(out, static_cast<std::uint32_t>(reply.size()));
    out += reply;
    if (!write_all(fd, out.data(), out.size())) ::_exit(0);
  }
}

// In the server, right after fork(): only its socket and the standard descriptors stay open,
// signals get their default handling (SIGPIPE ignored), none is blocked.
void enter_server(int fd) {
  if (fd > 3) ::close_range(3, static_cast<unsigned>(fd) - 1, 0);
  ::close_range(static_cast<unsigned>(fd) + 1, ~0u, 0);
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGCHLD, SIGALRM}) ::sigaction(s, &dfl, nullptr);
  ::alarm(0);
  struct sigaction ign {};
  ign.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ign, nullptr);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
}

}  // namespace

std::shared_ptr<LuaServer> LuaServer::start() {
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw Error(std::string("codespace/lua: cannot create the socket of its server process: ") +
                std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    ::close(sv[0]);
    ::close(sv[1]);
    throw Error(std::string("codespace/lua: cannot start its server process: ") + std::strerror(e));
  }
  if (pid == 0) {
    ::close(sv[0]);
    enter_server(sv[1]);
    try {
      serve(sv[1]);
    } catch (...) {
      ::_exit(1);  // never unwind into the host's frames
    }
  }
  ::close(sv[1]);
  std::shared_ptr<LuaServer> server(new LuaServer);
  server->pid_ = pid;
  server->fd_ = sv[0];
  return server;
}

LuaServer::~LuaServer() {
  if (fd_ >= 0) ::close(fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);  // it holds nothing worth a graceful end; its children die with it
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

bool LuaServer::exchange(const std::string& request, bool want_reply, double deadline_s,
                         std::string& reply, std::string& why) {
  if (dead_) {
    why = why_dead_;
    return false;
  }
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(deadline_s));
  // Waits until fd_ is ready for `events`, at most until the deadline.
  const auto ready = [&](short events) {
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (left.count() <= 0) return false;
      pollfd p{fd_, events, 0};
      const int n = ::poll(&p, 1, static_cast<int>(left.count()) + 1);
      if (n > 0) return true;
      if (n < 0 && errno != EINTR) return false;
    }
  };
  const auto fail = [&](const std::string& what) {
    why_dead_ = "its server process " + what;
    dead_ = true;
    ::kill(pid_, SIGKILL);
    why = why_dead_;
    return false;
  };
  for (std::size_t at = 0; at < request.size();) {
    if (!ready(POLLOUT)) return fail("did not take a request in time");
    const ssize_t w = ::send(fd_, request.data() + at, request.size() - at, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return fail(std::string("is gone (") + std::strerror(errno) + ")");
    at += static_cast<std::size_t>(w);
  }
  if (!want_reply) return true;
  std::string got;
  std::size_t need = 4;
  bool have_length = false;
  char chunk[65536];
  while (got.size() < need) {
    if (!ready(POLLIN)) return fail("did not answer in time");
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return fail("ended without an answer");
    got.append(chunk, static_cast<std::size_t>(n));
    if (!have_length && got.size() >= 4) {
      const std::string len_bytes = got.substr(0, 4);
      WireReader lr{len_bytes};
      const std::uint32_t len = lr.u32();
      if (len > kMaxMessage) return fail("sent a malformed answer");
      need = 4 + static_cast<std::size_t>(len);
      have_length = true;
    }
  }
  if (got.size() != need) return fail("sent more than it was asked for");
  reply = got.substr(4);
  return true;
}

LuaServer::Compiled LuaServer::compile(const std::string& source, const SandboxConfig& config,
                                       const TrajectoryRules& rules) {
  std::string body;
  put_setup(body, config, rules);
  put_u32(body, static_cast<std::uint32_t>(source.size()));
  body += source;
  Compiled out;
  std::string reply, why;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!exchange(frame(kCompile, body), true, config.timeout_s + kKillGrace_s + kServerSlack_s,
                reply, why)) {
    out.result = internal_error(why);
    return out;
  }
  WireReader r{reply};
  const std::uint32_t id = r.u32();
  if (!r.ok || !decode_call_result(reply.substr(4), 0, out.result)) {
    out.result = internal_error("its server process sent a malformed answer");
    return out;
  }
  cap_text(out.result.feedback, kMaxFeedbackBytes);
  out.id = out.result.ok ? id : 0;
  if (out.result.ok && id == 0) out.result = internal_error("its server process lost the program");
  return out;
}

CallResult LuaServer::call(std::uint32_t id, const State& initial, const SandboxConfig& config) {
  std::string body;
  put_u32(body, id);
  put_state(body, initial);
  std::string reply, why;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!exchange(frame(kCall, body), true, 2 * (config.timeout_s + kKillGrace_s) + kServerSlack_s,
                reply, why))
    return internal_error(why);
  CallResult result;
  if (!decode_call_result(reply, static_cast<std::size_t>(-1) / 2, result))
    return internal_error("its server process sent a malformed answer");
  cap_text(result.feedback, kMaxFeedbackBytes);
  if (result.ok) result.feedback.clear();
  else result.waypoints.clear();
  return result;
}

void LuaServer::release(std::uint32_t id) {
  std::string body;
  put_u32(body, id);
  std::string reply, why;
  std::lock_guard<std::mutex> lock(mutex_);
  exchange(frame(kRelease, body), false, kServerSlack_s, reply, why);
}

}  // namespace lwm::lua
