#pragma once
// codespace/lua: the code space's server, a process forked when the code space is created. It
// holds the loaded programs (lua_runner.hpp) and forks one child per compile check and per call.
// fork() copies the page tables of the process that calls it, so its cost grows with that
// process's resident memory: forking from the host process, once libtorch and replay buffers
// have filled it, would cost tens of milliseconds per call. The server stays as small as the
// host was when the code space was created, so each call costs what forking a small process
// costs (tools/bench/codespace). The server is single-threaded, so its own forks are safe in
// every respect; it was itself forked from a possibly multi-threaded host, under the rules of
// lua_isolation.hpp. It exits when the host closes its end of the socket (or dies).
#include "lua_sandbox.hpp"
#include "trajectory_reader.hpp"

#include <lwm/stage.hpp>

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include <sys/types.h>

namespace lwm::lua {

class LuaServer {
 public:
  /// Forks the server. Throws lwm::Error when it cannot.
  static std::shared_ptr<LuaServer> start();
  ~LuaServer();  ///< closes the socket, which ends the server; reaps it
  LuaServer(const LuaServer&) = delete;
  LuaServer& operator=(const LuaServer&) = delete;

  struct Compiled {
    std::uint32_t id = 0;  ///< the server's handle of the loaded program (0: none)
    CallResult result;     ///< ok, or the feedback
  };
  /// Loads and checks a program in the server. Thread-safe (requests are serialised).
  Compiled compile(const std::string& source, const SandboxConfig& config,
                   const TrajectoryRules& rules);
  /// Calls loaded program `id`. `config` bounds how long the server may take to answer.
  CallResult call(std::uint32_t id, const State& initial, const SandboxConfig& config);
  /// Forgets loaded program `id`.
  void release(std::uint32_t id);
  /// The server's process id, for diagnostics.
  pid_t pid() const { return pid_; }

 private:
  LuaServer() = default;
  /// Sends `request`; with `want_reply`, returns the reply, or sets `why` and returns false
  /// when the server did not answer within `deadline_s` (it is then killed for good).
  bool exchange(const std::string& request, bool want_reply, double deadline_s, std::string& reply,
                std::string& why);

  std::mutex mutex_;
  pid_t pid_ = -1;
  int fd_ = -1;
  bool dead_ = false;
  std::string why_dead_;
};

}  // namespace lwm::lua
