#pragma once
// Internal to codespace/lua: the state one Sandbox shares with the C functions Lua calls (the
// allocator, the count hook, the message handler, the library wrappers of lua_environment.cpp).
//

// Rule for every function below that Lua calls (hook, allocator, library wrappers, trampolines):
// no automatic C++ object with a destructor may be alive when a Lua error can be raised, because
#include "lua_sandbox.hpp"

#include <lua.hpp>

#include <chrono>
#include <cstddef>
#include <string>

namespace lwm::lua {

using Clock = std::chrono::steady_clock;

constexpr lua_Integer kMaxRepeat = lua_Integer{1} << 24;  // string.rep and table.move/insert loops
constexpr lua_Integer kMaxSort = lua_Integer{1} << 17;    // table.sort runs in C: ~0.1 s at most

struct Sandbox::Context {
  SandboxConfig config;
  // Memory accounting (bytes currently allocated by this state).
  std::size_t used = 0;
  std::size_t peak = 0;
  struct {
    bool pending;
    void* ptr;
    std::size_t osize, nsize;
  } refused = {false, nullptr, 0, 0};  // the last request refused, to recognise Lua's retry
  // Run state.
  bool armed = false;
  bool headroom = false;  // set by the message handler so it can build its text
  Limit tripped = Limit::none;
  long long instructions = 0;
  Clock::time_point start, deadline, last_hook;
  double last_seconds = 0.0;
  // Buffers.
  std::string log;             // reserved at creation, so appending never reallocates
  std::size_t log_dropped = 0;  // bytes printed beyond config.log_bytes
  std::string scratch;
  std::string messages[5];  // indexed by Limit
  // Registry references and call arguments.
  lua_State* main = nullptr;  // the main thread (coroutines are other lua_States)
  int randomseed_ref = LUA_NOREF;
  int fn_ref = LUA_NOREF;
  const State* call_state = nullptr;
  const char* bind_name = nullptr;
  int bind_type = LUA_TNONE;
  std::string entry_name;  // the bound function, named in tracebacks (Lua cannot name a
  int entry_line = -1;     // function called from C)
};

using Context = Sandbox::Context;

inline Context* context_of(lua_State* L) {
  void* ud = nullptr;
  lua_getallocf(L, &ud);
  return static_cast<Context*>(ud);
}

/// Protected (lua_pcall it with the Context as light userdata): builds the allow-listed
/// environment and makes it the state's global table. Defined in lua_environment.cpp.
int open_environment(lua_State* L);

}  // namespace lwm::lua
