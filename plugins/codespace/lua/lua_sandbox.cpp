#include "lua_sandbox.hpp"

#include <lua.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

// Rule for every function below that Lua calls (hook, allocator, library wrappers, trampolines):
// no automatic C++ object with a destructor may be alive when a Lua error can be raised, because
// Lua (a C library) unwinds with longjmp. Text is built in buffers owned by the Context instead.

namespace lwm::lua {

using Clock = std::chrono::steady_clock;

namespace {

constexpr int kHookPeriod = 1000;        // instructions between two hook calls
constexpr int kSlowHookPeriod = 16;      // used after a period of expensive instructions
constexpr auto kSlowPeriod = std::chrono::milliseconds(2);
constexpr std::size_t kHeadroom = 1u << 20;        // for error messages once a limit is hit
constexpr std::size_t kClockCheckBytes = 256u << 10;  // large allocations also check the clock
constexpr lua_Integer kMaxRepeat = lua_Integer{1} << 24;  // string.rep and table.move/insert loops
constexpr lua_Integer kMaxSort = lua_Integer{1} << 17;    // table.sort runs in C: ~0.1 s at most
constexpr int kMaxTracebackFrames = 8;

// Globals that LLM-written code commonly reaches for and that this sandbox withholds; reading
// one raises an error that says so, instead of "attempt to index a nil value".
const char* const kDenied[] = {"io",      "os",       "debug",   "load",   "loadstring",
                               "dofile",  "loadfile", "require", "package", "collectgarbage",
                               "module",  "setfenv",  "getfenv", "newproxy", "jit", "ffi"};

// Safe functions of the base library copied into the environment (print, pairs, setmetatable and
// xpcall are replaced separately).
const char* const kBaseAllowed[] = {"assert",   "error",    "ipairs",   "next",     "select",
                                    "tonumber", "tostring", "type",     "pcall",    "rawequal",
                                    "rawget",   "rawset",   "rawlen",   "getmetatable"};

// Pattern matching runs as one C call that no hook can interrupt, and crafted patterns take
// exponential time, so these are replaced by functions that explain why they are missing.
const char* const kStringWithheld[] = {"find", "match", "gmatch", "gsub"};

}  // namespace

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
  std::string log;
  bool log_truncated = false;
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

namespace {

using Context = Sandbox::Context;

Context* context_of(lua_State* L) {
  void* ud = nullptr;
  lua_getallocf(L, &ud);
  return static_cast<Context*>(ud);
}

// --- limits -----------------------------------------------------------------------------------

void count_hook(lua_State* L, lua_Debug*);

void* sandbox_alloc(void* ud, void* ptr, std::size_t osize, std::size_t nsize) {
  auto* c = static_cast<Context*>(ud);
  const std::size_t old = ptr != nullptr ? osize : 0;  // with ptr == NULL, osize is a type tag
  if (nsize == 0) {
    std::free(ptr);
    c->used -= old;
    return nullptr;
  }
  if (nsize > old) {
    // Instructions that handle megabytes (concatenation, string.rep, table growth) can be slow
    // enough that the hook comes late; their big allocations are a second place to look, and
    // once any limit is hit they are refused, so such a loop cannot go on until the next hook.
    if (c->armed && !c->headroom && nsize - old >= kClockCheckBytes) {
      if (c->tripped == Limit::none && Clock::now() >= c->deadline) {
        c->tripped = Limit::time;
        lua_sethook(c->main, count_hook, LUA_MASKCOUNT, 1);  // signal-safe, so safe here
      }
      if (c->tripped != Limit::none) return nullptr;
    }
    const bool lenient = c->headroom || c->tripped != Limit::none;
    const std::size_t cap = c->config.memory_bytes + (lenient ? kHeadroom : 0);
    if (c->used - old + nsize > cap) {
      // Lua answers a refusal with an emergency collection and one retry of the same request;
      // only when that fails too is the program really over the cap (and Lua raises).
      const bool retry = c->refused.pending && c->refused.ptr == ptr &&
                         c->refused.osize == osize && c->refused.nsize == nsize;
      c->refused = {true, ptr, osize, nsize};
      if (retry && c->armed && c->tripped == Limit::none) c->tripped = Limit::memory;
      return nullptr;
    }
  }
  void* p = std::realloc(ptr, nsize);
  if (p == nullptr) return nsize <= old ? ptr : nullptr;  // a shrink must never fail
  c->used = c->used - old + nsize;
  if (c->used > c->peak) c->peak = c->used;
  if (nsize > old) c->refused.pending = false;
  return p;
}

void count_hook(lua_State* L, lua_Debug*) {
  Context* c = context_of(L);
  if (c->tripped == Limit::none) {
    if (!c->armed) {
      c->tripped = Limit::outside_run;
    } else {
      const int period = lua_gethookcount(L);
      c->instructions += period;
      const Clock::time_point now = Clock::now();
      if (c->instructions > c->config.instruction_budget) {
        c->tripped = Limit::instructions;
      } else if (now >= c->deadline) {
        c->tripped = Limit::time;
      } else {
        // Expensive instructions (huge string comparisons, big copies) make a period of 1000
        // long; check more often while that lasts.
        const int wanted = now - c->last_hook > kSlowPeriod ? kSlowHookPeriod : kHookPeriod;
        c->last_hook = now;
        if (wanted != period) lua_sethook(L, count_hook, LUA_MASKCOUNT, wanted);
        return;
      }
    }
  }
  // Once a limit is hit, every instruction raises again, so a pcall in the program cannot
  // swallow the error and carry on.
  lua_sethook(L, count_hook, LUA_MASKCOUNT, 1);
  if (L != c->main) lua_sethook(c->main, count_hook, LUA_MASKCOUNT, 1);  // stop the resumer too
  const std::string& m = c->messages[static_cast<int>(c->tripped)];
  lua_pushlstring(L, m.data(), m.size());
  lua_error(L);
}

int on_panic(lua_State* L) {
  const char* m = lua_tostring(L, -1);
  std::fprintf(stderr, "lwm codespace/lua: unprotected Lua error (a bug in the sandbox): %s\n",
               m != nullptr ? m : "?");
  std::abort();
}

// Message handler of every protected run: the error text plus the program's stack frames.
int message_handler(lua_State* L) {
  Context* c = context_of(L);
  c->headroom = true;
  c->scratch.clear();
  if (c->tripped != Limit::none) {
    c->scratch = c->messages[static_cast<int>(c->tripped)];
  } else if (lua_type(L, 1) == LUA_TSTRING || lua_type(L, 1) == LUA_TNUMBER) {
    std::size_t n = 0;
    const char* m = lua_tolstring(L, 1, &n);
    c->scratch.append(m, n);
  } else {
    c->scratch += "error object is a ";
    c->scratch += luaL_typename(L, 1);
    c->scratch += " value";
  }
  lua_Debug ar;
  int frames = 0;
  char line[256];
  for (int level = 1; frames < kMaxTracebackFrames && lua_getstack(L, level, &ar) != 0; ++level) {
    if (lua_getinfo(L, "Sln", &ar) == 0 || std::strcmp(ar.what, "C") == 0) continue;
    if (std::strcmp(ar.what, "main") == 0) {
      std::snprintf(line, sizeof line, "\n  at %s:%d in the top-level code", ar.short_src,
                    ar.currentline);
    } else if (ar.name != nullptr || ar.linedefined == c->entry_line) {
      std::snprintf(line, sizeof line, "\n  at %s:%d in function '%s'", ar.short_src,
                    ar.currentline, ar.name != nullptr ? ar.name : c->entry_name.c_str());
    } else {
      std::snprintf(line, sizeof line, "\n  at %s:%d in the function defined at line %d",
                    ar.short_src, ar.currentline, ar.linedefined);
    }
    c->scratch += line;
    ++frames;
  }
  lua_pushlstring(L, c->scratch.data(), c->scratch.size());
  return 1;
}

// --- environment ------------------------------------------------------------------------------

int capture_print(lua_State* L) {
  Context* c = static_cast<Context*>(lua_touserdata(L, lua_upvalueindex(1)));
  const int n = lua_gettop(L);
  for (int i = 1; i <= n; ++i) {
    std::size_t len = 0;
    const char* s = luaL_tolstring(L, i, &len);  // honours __tostring
    if (!c->log_truncated) {
      if (i > 1) c->log += '\t';
      const std::size_t room =
          c->config.log_bytes > c->log.size() ? c->config.log_bytes - c->log.size() : 0;
      c->log.append(s, len < room ? len : room);
      if (len > room) c->log_truncated = true;
    }
    lua_pop(L, 1);
  }
  if (!c->log_truncated) c->log += '\n';
  return 0;
}

// setmetatable without __gc: finalizers would run inside the garbage collector, where the
// limits of a run do not apply (and at lua_close).
int safe_setmetatable(lua_State* L) {
  lua_settop(L, 2);
  if (lua_type(L, 2) == LUA_TTABLE) {
    lua_pushliteral(L, "__gc");
    if (lua_rawget(L, 2) != LUA_TNIL)
      return luaL_error(L, "setmetatable: __gc metamethods are not allowed in this sandbox");
    lua_pop(L, 1);
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, 2, 1);
  return 1;
}

int env_index(lua_State* L) {
  if (lua_type(L, 2) == LUA_TSTRING) {
    const char* key = lua_tostring(L, 2);
    for (const char* d : kDenied) {
      if (std::strcmp(key, d) == 0) {
        return luaL_error(L,
                          "'%s' is not available in this sandbox: programs may use math, string, "
                          "table, utf8, coroutine and the safe base functions only (print output "
                          "goes to the feedback log)",
                          key);
      }
    }
  }
  return 0;
}

int withheld_string_function(lua_State* L) {
  return luaL_error(L,
                    "string.%s is not available in this sandbox (pattern matching cannot be "
                    "interrupted by the time limit); compute with numbers and tables instead",
                    lua_tostring(L, lua_upvalueindex(1)));
}

// Calls the wrapped library function (upvalue 1) with all arguments.
int forward(lua_State* L) {
  const int n = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, n, LUA_MULTRET);
  return lua_gettop(L);
}

// Hooks are disabled while a hook runs, and an error raised by the count hook leaves them
// disabled until a pcall boundary restores them. Lua code that Lua would run at that moment (a
// message handler, or the __close handlers of a coroutine killed by the hook) would run with no
// limits at all, so none may run once a limit is hit:
//  - xpcall's handler is guarded: after a limit it returns the error unchanged;
//  - coroutine.wrap and coroutine.close never run the __close handlers of a coroutine that died
//    with an error (the library versions do, through lua_resetthread).
int guarded_handler(lua_State* L) {
  if (context_of(L)->tripped != Limit::none) return 1;
  const int n = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, n, 1);
  return 1;
}

int return_all(lua_State* L, int, lua_KContext) { return lua_gettop(L); }

int safe_xpcall(lua_State* L) {
  luaL_checktype(L, 2, LUA_TFUNCTION);
  lua_pushvalue(L, 2);
  lua_pushcclosure(L, guarded_handler, 1);
  lua_replace(L, 2);
  const int n = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_callk(L, n, LUA_MULTRET, 0, return_all);  // xpcall may yield inside a coroutine
  return lua_gettop(L);
}

// The function returned by coroutine.wrap: upvalue 1 is the coroutine, 2 coroutine.resume.
int wrapped_coroutine(lua_State* L) {
  const int n = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(2));
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_rotate(L, 1, 2);
  lua_call(L, n + 1, LUA_MULTRET);
  if (lua_toboolean(L, 1)) {
    lua_remove(L, 1);
    return lua_gettop(L);
  }
  lua_settop(L, 2);
  if (lua_type(L, 2) == LUA_TSTRING) {  // add the caller's position, as the library does
    luaL_where(L, 1);
    lua_insert(L, 2);
    lua_concat(L, 2);
  }
  return lua_error(L);
}

int safe_wrap(lua_State* L) {  // upvalue 1: coroutine.create, 2: coroutine.resume
  luaL_checktype(L, 1, LUA_TFUNCTION);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_pushvalue(L, 1);
  lua_call(L, 1, 1);
  lua_pushvalue(L, lua_upvalueindex(2));
  lua_pushcclosure(L, wrapped_coroutine, 2);
  return 1;
}

int safe_close(lua_State* L) {
  lua_State* co = lua_tothread(L, 1);
  luaL_argexpected(L, co != nullptr, 1, "coroutine");
  const int status = lua_status(co);
  if (status != LUA_OK && status != LUA_YIELD) {  // died with an error: report it, run nothing
    lua_pushboolean(L, 0);
    if (lua_checkstack(co, 1) != 0 && lua_gettop(co) > 0) {
      lua_pushvalue(co, -1);
      lua_xmove(co, L, 1);
    } else {
      lua_pushliteral(L, "coroutine died with an error");
    }
    return 2;
  }
  return forward(L);
}

// --- deterministic pairs ---
// Lua seeds its string hash from the clock and addresses, so the order in which pairs() visits
// string keys changes from run to run, and so would a program's output. This pairs() visits keys
// in a canonical order instead: numbers ascending, then strings bytewise, then booleans, then
// anything else (by address, which is not reproducible). Keys removed during the traversal are
// skipped; `next` keeps Lua's own order.

int type_rank(int type) {
  switch (type) {
    case LUA_TNUMBER: return 0;
    case LUA_TSTRING: return 1;
    case LUA_TBOOLEAN: return 2;
    default: return 3;
  }
}

int canonical_less(lua_State* L) {
  const int ta = lua_type(L, 1), tb = lua_type(L, 2);
  bool less = false;
  if (type_rank(ta) != type_rank(tb)) {
    less = type_rank(ta) < type_rank(tb);
  } else if (ta == LUA_TNUMBER) {
    less = lua_compare(L, 1, 2, LUA_OPLT) != 0;  // numbers: exact, no metamethods
  } else if (ta == LUA_TSTRING) {
    std::size_t na = 0, nb = 0;
    const char* a = lua_tolstring(L, 1, &na);
    const char* b = lua_tolstring(L, 2, &nb);
    const int c = std::memcmp(a, b, na < nb ? na : nb);  // not strcoll: locale-independent
    less = c < 0 || (c == 0 && na < nb);
  } else if (ta == LUA_TBOOLEAN) {
    less = !lua_toboolean(L, 1) && lua_toboolean(L, 2);
  } else {
    less = lua_topointer(L, 1) < lua_topointer(L, 2);
  }
  lua_pushboolean(L, less);
  return 1;
}

// Iterator: upvalue 1 the table, 2 its sorted keys, 3 the position reached.
int sorted_next(lua_State* L) {
  lua_Integer i = lua_tointeger(L, lua_upvalueindex(3));
  for (;;) {
    ++i;
    if (lua_rawgeti(L, lua_upvalueindex(2), i) == LUA_TNIL) break;
    lua_pushvalue(L, -1);
    if (lua_rawget(L, lua_upvalueindex(1)) != LUA_TNIL) {
      lua_pushinteger(L, i);
      lua_replace(L, lua_upvalueindex(3));
      return 2;  // key, value
    }
    lua_pop(L, 2);
  }
  lua_pushinteger(L, i - 1);
  lua_replace(L, lua_upvalueindex(3));
  return 1;  // nil: the end
}

// Upvalues: 1 the library's table.sort, 2 canonical_less, 3 the library's next.
int deterministic_pairs(lua_State* L) {
  if (luaL_getmetafield(L, 1, "__pairs") != LUA_TNIL) {
    lua_pushvalue(L, 1);
    lua_call(L, 1, 3);
    return 3;
  }
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_settop(L, 1);
  lua_newtable(L);
  lua_Integer n = 0;
  lua_pushnil(L);
  while (lua_next(L, 1) != 0) {
    lua_pop(L, 1);
    if (n >= kMaxSort) {  // too many keys to sort within the limits: Lua's own order
      lua_settop(L, 1);
      lua_pushvalue(L, lua_upvalueindex(3));
      lua_insert(L, 1);
      lua_pushnil(L);
      return 3;
    }
    lua_pushvalue(L, -1);
    lua_rawseti(L, 2, ++n);
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_pushvalue(L, 2);
  lua_pushvalue(L, lua_upvalueindex(2));
  lua_call(L, 2, 0);
  lua_pushvalue(L, 1);
  lua_pushvalue(L, 2);
  lua_pushinteger(L, 0);
  lua_pushcclosure(L, sorted_next, 3);
  lua_pushvalue(L, 1);
  lua_pushnil(L);
  return 3;
}

int safe_randomseed(lua_State* L) {
  if (lua_isnoneornil(L, 1))
    return luaL_error(L, "math.randomseed needs an explicit seed in this sandbox (runs must be "
                         "reproducible)");
  const int n = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, n, LUA_MULTRET);
  return lua_gettop(L);
}

// string.rep("", 2^60) loops in C without allocating; cap the repetition count.
int safe_rep(lua_State* L) {
  const lua_Integer n = luaL_checkinteger(L, 2);
  if (n > kMaxRepeat)
    return luaL_error(L, "string.rep: %I repetitions exceed the sandbox limit of %I",
                      static_cast<LUAI_UACINT>(n), static_cast<LUAI_UACINT>(kMaxRepeat));
  return forward(L);
}

// table.move over a huge empty range loops in C without allocating.
int safe_move(lua_State* L) {
  const lua_Integer f = luaL_checkinteger(L, 2);
  const lua_Integer e = luaL_checkinteger(L, 3);
  if (e >= f && static_cast<lua_Unsigned>(e) - static_cast<lua_Unsigned>(f) >=
                    static_cast<lua_Unsigned>(kMaxRepeat))
    return luaL_error(L, "table.move: a range of more than %I elements exceeds the sandbox limit",
                      static_cast<LUAI_UACINT>(kMaxRepeat));
  return forward(L);
}

// table.insert/remove shift #t elements in C; a __len metamethod can claim any length.
int length_capped(lua_State* L, lua_Integer cap, const char* what) {
  luaL_checktype(L, 1, LUA_TTABLE);
  const lua_Integer n = luaL_len(L, 1);
  if (n > cap)
    return luaL_error(L, "%s: a table of length %I exceeds the sandbox limit of %I", what,
                      static_cast<LUAI_UACINT>(n), static_cast<LUAI_UACINT>(cap));
  return forward(L);
}
int safe_insert(lua_State* L) { return length_capped(L, kMaxRepeat, "table.insert"); }
int safe_remove(lua_State* L) { return length_capped(L, kMaxRepeat, "table.remove"); }
int safe_sort(lua_State* L) { return length_capped(L, kMaxSort, "table.sort"); }

void wrap_field(lua_State* L, int table, const char* name, lua_CFunction wrapper) {
  lua_getfield(L, table, name);
  lua_pushcclosure(L, wrapper, 1);
  lua_setfield(L, table, name);
}

// Opens a standard library without touching the globals and stores it in env[name].
int open_library(lua_State* L, int env, const char* name, lua_CFunction opener) {
  luaL_requiref(L, name, opener, 0);
  lua_pushvalue(L, -1);
  lua_setfield(L, env, name);
  return lua_gettop(L);
}

// Protected: builds the environment and makes it the state's global table.
int open_environment(lua_State* L) {
  Context* c = static_cast<Context*>(lua_touserdata(L, 1));

  luaL_requiref(L, LUA_GNAME, luaopen_base, 1);  // fills the original globals table
  const int base = lua_gettop(L);
  lua_createtable(L, 0, 40);
  const int env = lua_gettop(L);

  for (const char* name : kBaseAllowed) {
    lua_getfield(L, base, name);
    lua_setfield(L, env, name);
  }
  lua_getfield(L, base, "setmetatable");
  lua_pushcclosure(L, safe_setmetatable, 1);
  lua_setfield(L, env, "setmetatable");
  lua_getfield(L, base, "xpcall");
  lua_pushcclosure(L, safe_xpcall, 1);
  lua_setfield(L, env, "xpcall");
  lua_pushlightuserdata(L, c);
  lua_pushcclosure(L, capture_print, 1);
  lua_setfield(L, env, "print");
  lua_getfield(L, base, "_VERSION");
  lua_setfield(L, env, "_VERSION");
  lua_pushvalue(L, env);
  lua_setfield(L, env, LUA_GNAME);

  // math: deterministic random numbers.
  const int math = open_library(L, env, LUA_MATHLIBNAME, luaopen_math);
  lua_getfield(L, math, "randomseed");
  lua_pushvalue(L, -1);
  c->randomseed_ref = luaL_ref(L, LUA_REGISTRYINDEX);
  lua_pushinteger(L, static_cast<lua_Integer>(c->config.seed));
  lua_call(L, 1, 0);
  wrap_field(L, math, "randomseed", safe_randomseed);

  // string: the library table is also the __index of every string's metatable, so it is edited
  // in place; the metatable itself is hidden from getmetatable("").
  const int str = open_library(L, env, LUA_STRLIBNAME, luaopen_string);
  lua_pushnil(L);
  lua_setfield(L, str, "dump");
  for (const char* name : kStringWithheld) {
    lua_pushstring(L, name);
    lua_pushcclosure(L, withheld_string_function, 1);
    lua_setfield(L, str, name);
  }
  wrap_field(L, str, "rep", safe_rep);
  lua_pushliteral(L, "");
  if (lua_getmetatable(L, -1) != 0) {
    lua_pushliteral(L, "string metatable is locked");
    lua_setfield(L, -2, "__metatable");
    lua_pop(L, 1);
  }
  lua_pop(L, 1);

  const int table = open_library(L, env, LUA_TABLIBNAME, luaopen_table);
  lua_getfield(L, table, "sort");
  lua_pushcfunction(L, canonical_less);
  lua_getfield(L, base, "next");
  lua_pushcclosure(L, deterministic_pairs, 3);
  lua_setfield(L, env, "pairs");
  wrap_field(L, table, "move", safe_move);
  wrap_field(L, table, "insert", safe_insert);
  wrap_field(L, table, "remove", safe_remove);
  wrap_field(L, table, "sort", safe_sort);
  lua_getfield(L, table, "unpack");
  lua_setfield(L, env, "unpack");  // Lua 5.1 spelling, common in generated code

  open_library(L, env, LUA_UTF8LIBNAME, luaopen_utf8);
  const int co = open_library(L, env, LUA_COLIBNAME, luaopen_coroutine);
  lua_getfield(L, co, "create");
  lua_getfield(L, co, "resume");
  lua_pushcclosure(L, safe_wrap, 2);
  lua_setfield(L, co, "wrap");
  wrap_field(L, co, "close", safe_close);

  // Reading a withheld global raises an explanatory error; the metatable is protected.
  lua_createtable(L, 0, 2);
  lua_pushcfunction(L, env_index);
  lua_setfield(L, -2, "__index");
  lua_pushboolean(L, 0);
  lua_setfield(L, -2, "__metatable");
  lua_setmetatable(L, env);

  // From here on every chunk loaded gets env as _ENV; the original globals (with load, dofile,
  // collectgarbage) are no longer reachable from Lua.
  lua_pushvalue(L, env);
  lua_rawseti(L, LUA_REGISTRYINDEX, LUA_RIDX_GLOBALS);
  return 0;
}

// --- trampolines for runs ---------------------------------------------------------------------

void push_vec3(lua_State* L, const Vec3& v) {
  lua_createtable(L, 3, 0);
  for (int i = 0; i < 3; ++i) {
    lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
}

// Protected: reseeds math.random, then calls generate_trajectory(obj, goal, ee, gripper).
int call_trampoline(lua_State* L) {
  Context* c = static_cast<Context*>(lua_touserdata(L, 1));
  lua_rawgeti(L, LUA_REGISTRYINDEX, c->randomseed_ref);
  lua_pushinteger(L, static_cast<lua_Integer>(c->config.seed));
  lua_call(L, 1, 0);
  const State& s = *c->call_state;
  lua_rawgeti(L, LUA_REGISTRYINDEX, c->fn_ref);
  push_vec3(L, s.obj);
  push_vec3(L, s.goal);
  push_vec3(L, s.ee);
  lua_pushnumber(L, s.gripper);
  lua_call(L, 4, 1);
  return 1;
}

// Protected: looks up a global (raw, so the env's __index is not involved) and keeps a
// reference when it is a function.
int bind_trampoline(lua_State* L) {
  Context* c = static_cast<Context*>(lua_touserdata(L, 1));
  lua_pushglobaltable(L);
  lua_pushstring(L, c->bind_name);
  c->bind_type = lua_rawget(L, -2);
  if (c->bind_type == LUA_TFUNCTION) {
    lua_Debug ar;
    lua_pushvalue(L, -1);
    lua_getinfo(L, ">S", &ar);
    c->entry_line = ar.linedefined;
    if (c->fn_ref != LUA_NOREF) luaL_unref(L, LUA_REGISTRYINDEX, c->fn_ref);
    c->fn_ref = luaL_ref(L, LUA_REGISTRYINDEX);
  }
  return 0;
}

std::string format_bytes(std::size_t b) {
  char buf[64];
  if (b % (1u << 20) == 0)
    std::snprintf(buf, sizeof buf, "%zu MB", b >> 20);
  else
    std::snprintf(buf, sizeof buf, "%.2f MB", static_cast<double>(b) / (1u << 20));
  return buf;
}

}  // namespace

// --- Sandbox ----------------------------------------------------------------------------------

std::string limit_text(Limit limit, const SandboxConfig& config) {
  char buf[512];
  switch (limit) {
    case Limit::memory:
      std::snprintf(buf, sizeof buf,
                    "memory limit exceeded: the program tried to use more than %s (parameter "
                    "memory_mb); look for tables or strings that grow without bound",
                    format_bytes(config.memory_bytes).c_str());
      break;
    case Limit::instructions:
      std::snprintf(buf, sizeof buf,
                    "instruction budget exceeded: the program ran more than %lld Lua VM "
                    "instructions (parameter instruction_budget); it is probably stuck in an "
                    "endless or very long loop (its running time is limited too, timeout_s = "
                    "%g s)",
                    config.instruction_budget, config.timeout_s);
      break;
    case Limit::time:
      std::snprintf(buf, sizeof buf,
                    "time limit exceeded: the program ran longer than %g s of wall-clock time "
                    "(parameter timeout_s); look for an endless or very long loop",
                    config.timeout_s);
      break;
    case Limit::outside_run:
      std::snprintf(buf, sizeof buf, "program code ran outside a compile or call");
      break;
    case Limit::none:
      buf[0] = '\0';
      break;
  }
  return buf;
}

std::unique_ptr<Sandbox> Sandbox::open(const SandboxConfig& config, std::string* why) {
  std::unique_ptr<Sandbox> sb(new Sandbox);
  sb->ctx_ = std::make_unique<Context>();
  Context* c = sb->ctx_.get();
  c->config = config;
  for (Limit l : {Limit::memory, Limit::instructions, Limit::time, Limit::outside_run})
    c->messages[static_cast<int>(l)] = limit_text(l, config);

  sb->L_ = lua_newstate(sandbox_alloc, c);
  if (sb->L_ == nullptr) {
    if (why != nullptr)
      *why = "could not create a Lua state within the memory limit of " +
             format_bytes(config.memory_bytes) + " (parameter memory_mb)";
    return nullptr;
  }
  lua_State* L = sb->L_;
  c->main = L;
  lua_atpanic(L, on_panic);
  lua_pushcfunction(L, message_handler);  // light C function: no allocation
  sb->base_top_ = lua_gettop(L);
  lua_sethook(L, count_hook, LUA_MASKCOUNT, kHookPeriod);

  sb->arm();
  lua_pushcfunction(L, open_environment);
  lua_pushlightuserdata(L, c);
  RunOutcome r = sb->protected_run(1, 0, RunOutcome::Kind::runtime);
  if (!r.ok()) {
    if (why != nullptr) *why = "could not build the Lua sandbox environment: " + r.message;
    return nullptr;
  }
  return sb;
}

Sandbox::~Sandbox() {
  if (L_ != nullptr) {
    ctx_->armed = false;  // any Lua code that lua_close might run stops at once
    lua_close(L_);
  }
}

void Sandbox::arm() {
  Context* c = ctx_.get();
  c->armed = true;
  c->tripped = Limit::none;
  c->headroom = false;
  c->instructions = 0;
  c->log.clear();
  c->log_truncated = false;
  c->start = Clock::now();
  c->last_hook = c->start;
  c->deadline = c->start + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(c->config.timeout_s));
  lua_sethook(L_, count_hook, LUA_MASKCOUNT, kHookPeriod);
}

void Sandbox::disarm(bool failed) {
  Context* c = ctx_.get();
  c->last_seconds = std::chrono::duration<double>(Clock::now() - c->start).count();
  c->armed = false;
  c->tripped = Limit::none;
  c->headroom = false;
  lua_sethook(L_, count_hook, LUA_MASKCOUNT, kHookPeriod);
  if (failed) {
    lua_settop(L_, base_top_);
    lua_gc(L_, LUA_GCCOLLECT);  // no finalizers exist, so no Lua code runs here
  }
}

RunOutcome Sandbox::protected_run(int nargs, int nresults, RunOutcome::Kind error_kind) {
  Context* c = ctx_.get();
  const int status = lua_pcall(L_, nargs, nresults, base_top_);
  RunOutcome out;
  if (status == LUA_OK && c->tripped == Limit::none) {
    disarm(false);
    return out;
  }
  if (status == LUA_OK) {
    // A limit was hit (e.g. inside a coroutine) and the program still returned: that is a
    // failure all the same.
    out.kind = RunOutcome::Kind::limit;
    out.limit = c->tripped;
    out.message = c->messages[static_cast<int>(c->tripped)];
    disarm(true);
    return out;
  }
  Limit limit = c->tripped;
  if (status == LUA_ERRMEM && limit == Limit::none) limit = Limit::memory;
  if (lua_type(L_, -1) == LUA_TSTRING) {
    std::size_t n = 0;
    const char* m = lua_tolstring(L_, -1, &n);
    out.message.assign(m, n);
  }
  if (limit != Limit::none) {
    out.kind = RunOutcome::Kind::limit;
    out.limit = limit;
    const std::string& text = c->messages[static_cast<int>(limit)];
    if (out.message.compare(0, text.size(), text) != 0) out.message = text;
  } else {
    out.kind = error_kind;
    if (out.message.empty()) out.message = "unknown error";
  }
  disarm(true);
  return out;
}

RunOutcome Sandbox::run_chunk(const std::string& source, const std::string& chunk_name) {
  RunOutcome out;
  if (!source.empty() && source[0] == LUA_SIGNATURE[0]) {
    out.kind = RunOutcome::Kind::syntax;
    out.message = "binary (precompiled) Lua chunks are rejected; send the program as Lua source "
                  "text";
    return out;
  }
  arm();
  const std::string name = "=" + chunk_name;
  // lua_load protects itself; mode "t" refuses binary chunks a second time.
  const int status = luaL_loadbufferx(L_, source.data(), source.size(), name.c_str(), "t");
  if (status != LUA_OK) {
    const bool memory = status == LUA_ERRMEM;
    if (lua_type(L_, -1) == LUA_TSTRING) out.message = lua_tostring(L_, -1);
    out.kind = memory ? RunOutcome::Kind::limit : RunOutcome::Kind::syntax;
    if (memory) {
      out.limit = Limit::memory;
      out.message = ctx_->messages[static_cast<int>(Limit::memory)];
    }
    disarm(true);
    return out;
  }
  return protected_run(0, 0, RunOutcome::Kind::runtime);
}

std::string Sandbox::bind_function(const std::string& name) {
  Context* c = ctx_.get();
  c->bind_name = name.c_str();
  c->bind_type = LUA_TNONE;
  c->entry_name = name;
  arm();
  lua_pushcfunction(L_, bind_trampoline);
  lua_pushlightuserdata(L_, c);
  RunOutcome r = protected_run(1, 0, RunOutcome::Kind::runtime);
  c->bind_name = nullptr;
  if (!r.ok()) return "nil (lookup failed: " + r.message + ")";
  if (c->bind_type == LUA_TFUNCTION) return "";
  return lua_typename(L_, c->bind_type);
}

RunOutcome Sandbox::call(const State& initial) {
  Context* c = ctx_.get();
  if (c->fn_ref == LUA_NOREF) {
    RunOutcome out;
    out.kind = RunOutcome::Kind::runtime;
    out.message = "no function is bound";
    return out;
  }
  c->call_state = &initial;
  arm();
  lua_pushcfunction(L_, call_trampoline);
  lua_pushlightuserdata(L_, c);
  RunOutcome out = protected_run(1, 1, RunOutcome::Kind::runtime);
  c->call_state = nullptr;
  return out;
}

int Sandbox::result_index() const { return base_top_ + 1; }

void Sandbox::release_results() { lua_settop(L_, base_top_); }

const std::string& Sandbox::log() const { return ctx_->log; }

RunStats Sandbox::stats() const {
  RunStats s;
  s.instructions = ctx_->instructions;
  s.seconds = ctx_->last_seconds;
  s.memory_bytes = ctx_->used;
  s.peak_bytes = ctx_->peak;
  return s;
}

}  // namespace lwm::lua
