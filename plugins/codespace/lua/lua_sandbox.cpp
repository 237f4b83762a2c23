// codespace/lua: one sandboxed Lua state and its limits (the allocator's memory cap, the count
// hook's instruction budget and clock), and the protected runs every entry point goes through.
// The rule of lua_context.hpp applies to every function here that Lua calls.
#include "lua_context.hpp"

#include <lwm/text_limits.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace lwm::lua {
namespace {

constexpr int kHookPeriod = 1000;        // instructions between two hook calls
constexpr int kSlowHookPeriod = 16;      // used after a period of expensive instructions
constexpr auto kSlowPeriod = std::chrono::milliseconds(2);
constexpr std::size_t kHeadroom = 1u << 20;        // for error messages once a limit is hit
constexpr std::size_t kClockCheckBytes = 256u << 10;  // large allocations also check the clock
constexpr int kMaxTracebackFrames = 8;
constexpr int kHandlerIndex = 1;  // the message handler sits at the bottom of the stack
constexpr std::size_t kMaxMessageBytes = 8u << 10;  // a whole message: error value and traceback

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
    const std::size_t keep = n < c->config.error_bytes ? n : c->config.error_bytes;
    c->scratch.append(m, keep);
    if (keep < n) c->scratch += truncation_marker(n - keep);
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


// --- trampolines for runs ---------------------------------------------------------------------

void push_vec3(lua_State* L, const Vec3& v) {
  lua_createtable(L, 3, 0);
  for (int i = 0; i < 3; ++i) {
    lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
}

// Protected: reseeds math.random, then calls generate_trajectory(obj, goal, ee, gripper[,
// elements]).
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
  if (s.elements.empty()) {
    lua_call(L, 4, 1);
    return 1;
  }
  // A task with several elements: a fifth argument, { {name=, obj={x,y,z}, goal={x,y,z}}, ... }.
  lua_createtable(L, static_cast<int>(s.elements.size()), 0);
  for (std::size_t i = 0; i < s.elements.size(); ++i) {
    lua_createtable(L, 0, 3);
    lua_pushlstring(L, s.elements[i].name.data(), s.elements[i].name.size());
    lua_setfield(L, -2, "name");
    push_vec3(L, s.elements[i].obj);
    lua_setfield(L, -2, "obj");
    push_vec3(L, s.elements[i].goal);
    lua_setfield(L, -2, "goal");
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  lua_call(L, 5, 1);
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
  c->log.reserve(config.log_bytes);
  c->scratch.reserve(config.error_bytes + 4096);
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
  sb->base_top_ = lua_gettop(L);  // == kHandlerIndex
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
  c->log_dropped = 0;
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
  const int status = lua_pcall(L_, nargs, nresults, kHandlerIndex);
  // One library call can outlast the deadline with no check firing (no instruction ran, nothing
  // was allocated); a run that ends after its deadline is over the limit all the same.
  if (status == LUA_OK && c->tripped == Limit::none && Clock::now() >= c->deadline)
    c->tripped = Limit::time;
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
    out.message = capped_text(std::string_view(m, n), kMaxMessageBytes);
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

RunOutcome Sandbox::load_chunk(const std::string& source, const std::string& chunk_name) {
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
    if (lua_type(L_, -1) == LUA_TSTRING) {
      std::size_t n = 0;
      const char* m = lua_tolstring(L_, -1, &n);
      out.message = capped_text(std::string_view(m, n), kMaxMessageBytes);  // quotes the source
    }
    out.kind = memory ? RunOutcome::Kind::limit : RunOutcome::Kind::syntax;
    if (memory) {
      out.limit = Limit::memory;
      out.message = ctx_->messages[static_cast<int>(Limit::memory)];
    }
    disarm(true);
    return out;
  }
  // The chunk stays on the stack, just above the message handler.
  if (chunk_index_ != 0) {
    lua_replace(L_, chunk_index_);
  } else {
    chunk_index_ = lua_gettop(L_);
    base_top_ = chunk_index_;
  }
  disarm(false);
  return out;
}

RunOutcome Sandbox::run_loaded() {
  if (chunk_index_ == 0) {
    RunOutcome out;
    out.kind = RunOutcome::Kind::runtime;
    out.message = "no chunk is loaded";
    return out;
  }
  arm();
  lua_pushvalue(L_, chunk_index_);
  return protected_run(0, 0, RunOutcome::Kind::runtime);
}

RunOutcome Sandbox::run_chunk(const std::string& source, const std::string& chunk_name) {
  RunOutcome out = load_chunk(source, chunk_name);
  return out.ok() ? run_loaded() : out;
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

std::size_t Sandbox::log_dropped() const { return ctx_->log_dropped; }

RunStats Sandbox::stats() const {
  RunStats s;
  s.instructions = ctx_->instructions;
  s.seconds = ctx_->last_seconds;
  s.memory_bytes = ctx_->used;
  s.peak_bytes = ctx_->peak;
  return s;
}

}  // namespace lwm::lua
