// codespace/lua: the allow-listed environment programs run in: the safe base functions, math,
// string, table, utf8 and coroutine, with wrappers where a library function could escape the
// limits or make a run irreproducible. The rule of lua_context.hpp applies to every function here.
#include "lua_context.hpp"

#include <cstring>

namespace lwm::lua {
namespace {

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

// --- environment ------------------------------------------------------------------------------

void log_append(Context* c, const char* s, std::size_t len) {
  const std::size_t room =
      c->config.log_bytes > c->log.size() ? c->config.log_bytes - c->log.size() : 0;
  const std::size_t take = len < room ? len : room;
  c->log.append(s, take);
  c->log_dropped += len - take;
}

// print(): into the run's log, at most log_bytes of it; the rest is only counted.
int capture_print(lua_State* L) {
  Context* c = static_cast<Context*>(lua_touserdata(L, lua_upvalueindex(1)));
  const int n = lua_gettop(L);
  for (int i = 1; i <= n; ++i) {
    std::size_t len = 0;
    const char* s = luaL_tolstring(L, i, &len);  // honours __tostring
    if (i > 1) log_append(c, "\t", 1);
    log_append(c, s, len);
    lua_pop(L, 1);
  }
  log_append(c, "\n", 1);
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

}  // namespace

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

}  // namespace lwm::lua
