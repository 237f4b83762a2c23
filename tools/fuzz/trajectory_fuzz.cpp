// Fuzz target: the trajectory reader and validator of codespace/lua
// (plugins/codespace/lua/trajectory_reader.cpp) and the wire form in which a child sends its
// result back (decode_call_result, lua_isolation.cpp).
//
// The input is a little program that builds a Lua value, as generate_trajectory could return it:
// numbers (any bit pattern), integers, booleans, strings, nil, light userdata, tables with list
// entries, holes, named and negative keys, metatables and cycles. read_trajectory validates it;
// what it accepts must be finite, in [0, 1] for the gripper and inside the workspace. The same
// bytes are also a wire message: what decode_call_result accepts must encode back to them.
#include "fuzz_support.hpp"

#include "lua_isolation.hpp"
#include "trajectory_reader.hpp"

#include <lua.hpp>

#include <cmath>
#include <cstring>
#include <limits>

using namespace lwm;
using namespace lwm::lua;

namespace {

struct Bytes {
  const std::uint8_t* p;
  std::size_t n;
  bool empty() const { return n == 0; }
  std::uint8_t next() {
    if (n == 0) return 0;
    --n;
    return *p++;
  }
  double f64() {
    std::uint8_t b[8] = {};
    for (auto& x : b) x = next();
    double v;
    std::memcpy(&v, b, sizeof v);
    return v;
  }
};

const double kValues[] = {0.0, 0.5, 1.0, -1.0, 0.3, -0.0, 2.0, 1e308, -1e308, 1e-320,
                          std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity(), 0.6, 0.05, 1.0000001};

// Drops the value on top, if there is one.
void drop(lua_State* L) {
  if (lua_gettop(L) >= 1) lua_pop(L, 1);
}

// Appends the value on top to the table below it (t[#t + 1] = v), or drops it.
void append(lua_State* L) {
  if (lua_gettop(L) >= 2 && lua_type(L, -2) == LUA_TTABLE) {
    lua_rawseti(L, -2, static_cast<lua_Integer>(lua_rawlen(L, -2)) + 1);
  } else {
    drop(L);
  }
}

void build(lua_State* L, Bytes& in) {
  while (!in.empty()) {
    if (lua_gettop(L) > 200 || !lua_checkstack(L, 4)) break;
    switch (in.next() % 16) {
      case 0: lua_pushnumber(L, in.f64()); break;
      case 1: lua_pushinteger(L, static_cast<int>(in.next()) - 128); break;
      case 2: lua_pushnumber(L, kValues[in.next() % (sizeof kValues / sizeof kValues[0])]); break;
      case 3: lua_pushboolean(L, in.next() & 1); break;
      case 4: {
        std::size_t len = in.next() % 32;
        std::string s;
        while (len-- > 0 && !in.empty()) s += static_cast<char>(in.next());
        lua_pushlstring(L, s.data(), s.size());
        break;
      }
      case 5: lua_pushnil(L); break;
      case 6: lua_newtable(L); break;
      case 7: case 8: case 9: append(L); break;  // the common case: build lists
      case 10: {  // t[k] = v, an integer key around the list's range (holes, 0, negatives)
        const lua_Integer k = static_cast<int>(in.next()) - 16;
        if (lua_gettop(L) >= 2 && lua_type(L, -2) == LUA_TTABLE) lua_rawseti(L, -2, k);
        else drop(L);
        break;
      }
      case 11: {  // t[name] = v
        const char name[2] = {static_cast<char>('a' + in.next() % 26), '\0'};
        if (lua_gettop(L) >= 2 && lua_type(L, -2) == LUA_TTABLE) lua_setfield(L, -2, name);
        else drop(L);
        break;
      }
      case 12:  // the table on top as the metatable of the table below
        if (lua_gettop(L) >= 2 && lua_type(L, -1) == LUA_TTABLE && lua_type(L, -2) == LUA_TTABLE)
          lua_setmetatable(L, -2);
        break;
      case 13:  // a table inside itself
        if (lua_gettop(L) >= 1 && lua_type(L, -1) == LUA_TTABLE) {
          lua_pushvalue(L, -1);
          append(L);
        }
        break;
      case 14: lua_pushlightuserdata(L, L); break;
      case 15: lua_pushinteger(L, in.next() & 1 ? LUA_MAXINTEGER : LUA_MININTEGER); break;
    }
  }
  while (lua_gettop(L) > 1) append(L);  // fold what is left into the value at the bottom
}

lua_State* state() {
  static lua_State* L = luaL_newstate();
  return L;
}

bool same(const Trajectory& a, const Trajectory& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double x[10] = {a[i].ee.x(), a[i].ee.y(), a[i].ee.z(), a[i].obj.x(), a[i].obj.y(),
                          a[i].obj.z(), a[i].goal.x(), a[i].goal.y(), a[i].goal.z(), a[i].gripper};
    const double y[10] = {b[i].ee.x(), b[i].ee.y(), b[i].ee.z(), b[i].obj.x(), b[i].obj.y(),
                          b[i].obj.z(), b[i].goal.x(), b[i].goal.y(), b[i].goal.z(), b[i].gripper};
    if (std::memcmp(x, y, sizeof x) != 0) return false;
  }
  return true;
}

void check_reading(const Bytes& input) {
  Bytes in = input;
  TrajectoryRules rules;
  const std::uint8_t r = in.next();
  rules.max_waypoints = r & 0x80 ? 1000 : 1 + (r & 7);
  rules.check_workspace = (r & 0x40) != 0;
  rules.workspace.lo = Vec3(-0.5, 0.3, 0.0);
  rules.workspace.hi = Vec3(0.5, 0.9, 0.3);
  rules.tolerance = (r & 0x20) ? 0.02 : 0.0;
  rules.max_listed = (r >> 3) & 3;

  lua_State* L = state();
  lua_settop(L, 0);
  build(L, in);
  const int top = lua_gettop(L);
  const TrajectoryReading reading = read_trajectory(L, 1, rules);
  fuzz::require(lua_gettop(L) == top, "read_trajectory leaves the stack as it was");
  fuzz::require(reading.problems.size() <= rules.max_listed, "at most max_listed problems");
  fuzz::require(reading.problems.size() <= reading.problem_count, "problems counted");
  fuzz::require(reading.ok() == !reading.waypoints.empty(), "waypoints exactly when valid");
  fuzz::require(reading.waypoints.size() <= rules.max_waypoints, "at most max_waypoints");
  fuzz::require(reading.feedback().size() < 4096, "bounded feedback");
  for (const Waypoint& w : reading.waypoints) {
    fuzz::require(w.ee.allFinite() && w.obj.allFinite() && w.goal.allFinite(), "finite waypoints");
    fuzz::require(w.gripper >= 0 && w.gripper <= 1, "gripper in [0, 1]");
    if (rules.check_workspace)
      fuzz::require(rules.workspace.contains(w.ee, rules.tolerance), "ee inside the workspace");
  }
  lua_settop(L, 0);

  CallResult result;
  result.ok = reading.ok();
  result.waypoints = reading.waypoints;
  result.feedback = reading.feedback();
  CallResult back;
  fuzz::require(decode_call_result(encode_call_result(result), rules.max_waypoints, back) &&
                    back.ok == result.ok && back.feedback == result.feedback &&
                    same(back.waypoints, result.waypoints),
                "a result survives the wire");
}

void check_wire(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  CallResult r;
  if (decode_call_result(bytes, 1000, r))
    fuzz::require(encode_call_result(r) == bytes, "a decoded message encodes back to itself");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  check_reading(Bytes{data, size});
  check_wire(data, size);
  return 0;
}
