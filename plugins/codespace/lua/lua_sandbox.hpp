#pragma once
// One sandboxed Lua 5.4 state: an allow-listed environment, a memory cap in the allocator, an
// instruction budget and a wall-clock deadline checked by a count hook. Every entry point runs
// under lua_pcall, so nothing the program does can raise past this class. Not thread-safe; one
// Sandbox per compiled program. These limits cannot interrupt a single library call that runs
// long without executing Lua instructions or allocating; the code space therefore runs program
// code only in child processes that it can kill (lua_isolation.hpp), with this class inside.
#include <lwm/state.hpp>

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>

struct lua_State;

namespace lwm::lua {

/// Which limit stopped a run (sticky until the run unwinds).
enum class Limit { none, memory, instructions, time, outside_run };

struct SandboxConfig {
  std::size_t memory_bytes = 64u << 20;
  long long instruction_budget = 30'000'000;
  double timeout_s = 1.0;
  long long seed = 0;              ///< math.random seed, applied at creation and before each call
  std::size_t log_bytes = 8192;    ///< print() output kept per run
  std::size_t error_bytes = 2048;  ///< most bytes of an error value kept in a run's message
};

/// How one protected run ended.
struct RunOutcome {
  enum class Kind { ok, syntax, runtime, limit };
  Kind kind = Kind::ok;
  Limit limit = Limit::none;
  std::string message;  ///< error text with program locations (empty when ok), capped
  bool ok() const { return kind == Kind::ok; }
};

/// Counters of the last run, for diagnostics.
struct RunStats {
  long long instructions = 0;  ///< counted in steps of the hook period
  double seconds = 0.0;
  std::size_t memory_bytes = 0;  ///< in use when the run ended
  std::size_t peak_bytes = 0;    ///< highest use since the state was created
};

class Sandbox {
 public:
  /// Creates the state and its environment. Returns null and sets `why` when the state cannot be
  /// built (e.g. the memory cap is smaller than the bare environment).
  static std::unique_ptr<Sandbox> open(const SandboxConfig& config, std::string* why);
  ~Sandbox();
  Sandbox(const Sandbox&) = delete;
  Sandbox& operator=(const Sandbox&) = delete;

  /// Loads `source` as a text chunk named `chunk_name` (as in "program:12: ...") and keeps it,
  /// without running any of it. Binary chunks are refused. A later load replaces the chunk.
  RunOutcome load_chunk(const std::string& source, const std::string& chunk_name);
  /// Runs the top-level code of the loaded chunk under the limits.
  RunOutcome run_loaded();
  /// load_chunk() then run_loaded().
  RunOutcome run_chunk(const std::string& source, const std::string& chunk_name);

  /// Looks up the global `name`; when it is a function, keeps a reference for call() and returns
  /// "" — otherwise returns the Lua type name of what was found ("nil", "table", ...).
  std::string bind_function(const std::string& name);

  /// Calls the bound function with (obj, goal, ee, gripper) as {x,y,z} arrays and a number,
  /// after reseeding math.random. On success the first result stays on the stack at
  /// result_index() until release_results().
  RunOutcome call(const State& initial);
  int result_index() const;
  void release_results();

  lua_State* state() const { return L_; }
  /// Text printed by the program during the last run (capped at log_bytes).
  const std::string& log() const;
  /// Bytes of print output the last run dropped beyond log_bytes.
  std::size_t log_dropped() const;
  RunStats stats() const;

  struct Context;  // allocator user data: accounting, limits, buffers

 private:
  Sandbox() = default;
  RunOutcome protected_run(int nargs, int nresults, RunOutcome::Kind error_kind);
  void arm();
  void disarm(bool failed);

  std::unique_ptr<Context> ctx_;
  lua_State* L_ = nullptr;
  int base_top_ = 0;    // stack height when idle: the message handler, then the loaded chunk
  int chunk_index_ = 0;  // where the loaded chunk sits on the stack (0: none)
  int fn_ref_ = -2;     // LUA_NOREF
};

/// Text used in feedback for a limit, naming the parameter that sets it.
std::string limit_text(Limit limit, const SandboxConfig& config);

}  // namespace lwm::lua
