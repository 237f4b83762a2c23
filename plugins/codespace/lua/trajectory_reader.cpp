#include "trajectory_reader.hpp"

#include <lwm/text_limits.hpp>

#include <lua.hpp>

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace lwm::lua {

namespace {

constexpr const char* kFormat =
    "{ {ee_x, ee_y, ee_z}, {obj_x, obj_y, obj_z}, {goal_x, goal_y, goal_z}, gripper }";
const char* const kAxis[3] = {"x", "y", "z"};
const char* const kVectorName[3] = {"ee", "obj", "goal"};

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

class Problems {
 public:
  Problems(TrajectoryReading& r, std::size_t max_listed) : r_(r), max_listed_(max_listed) {}
  __attribute__((format(printf, 2, 3))) void add(const char* fmt, ...) {
    ++r_.problem_count;
    if (r_.problems.size() >= max_listed_) return;
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    const int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    r_.problems.emplace_back(buf);
    if (n >= static_cast<int>(sizeof buf)) {  // cut by the buffer: say so
      cap_text(r_.problems.back(), sizeof buf);  // only cleans: a character may have been split
      r_.problems.back() += " [... cut]";
    }
  }

 private:
  TrajectoryReading& r_;
  std::size_t max_listed_;
};

// Number of keys of the table at `index`, counting at most `cap`.
std::size_t count_keys(lua_State* L, int index, std::size_t cap) {
  std::size_t n = 0;
  lua_pushnil(L);
  while (lua_next(L, index) != 0) {
    lua_pop(L, 1);
    if (++n >= cap) {
      lua_pop(L, 1);
      break;
    }
  }
  return n;
}

// A string key of the table at `index` that is not a list index, for messages ("ee", "x").
std::string some_named_key(lua_State* L, int index) {
  std::string name;
  lua_pushnil(L);
  while (lua_next(L, index) != 0) {
    lua_pop(L, 1);
    if (lua_type(L, -1) == LUA_TSTRING) {
      std::size_t n = 0;
      const char* s = lua_tolstring(L, -1, &n);  // a string key: no conversion, safe here
      name = capped_text(std::string_view(s, n), 120);
      lua_pop(L, 1);
      break;
    }
  }
  return name;
}

// Reads {x, y, z} at `index`; returns false (after recording why) when it is not one.
bool read_vec3(lua_State* L, int index, int wp, const char* what, Vec3& out, Problems& p) {
  const int type = lua_type(L, index);
  if (type != LUA_TTABLE) {
    p.add("waypoint %d: %s is a %s, expected an array {x, y, z}", wp, what,
          lua_typename(L, type));
    return false;
  }
  const std::size_t len = lua_rawlen(L, index);
  const std::size_t keys = count_keys(L, index, 8);
  if (len != 3 || keys != 3) {
    const std::string named = some_named_key(L, index);
    if (!named.empty())
      p.add("waypoint %d: %s has a named field '%s'; expected a plain array {x, y, z}", wp, what,
            named.c_str());
    else
      p.add("waypoint %d: %s has %zu entries, expected exactly 3 {x, y, z}", wp, what, keys);
    return false;
  }
  bool ok = true;
  for (int i = 0; i < 3; ++i) {
    const int t = lua_rawgeti(L, index, i + 1);
    if (t != LUA_TNUMBER) {
      p.add("waypoint %d: %s %s is a %s, expected a number", wp, what, kAxis[i],
            lua_typename(L, t));
      ok = false;
    } else {
      const double v = lua_tonumber(L, -1);
      if (!std::isfinite(v)) {
        p.add("waypoint %d: %s %s = %s is not a finite number", wp, what, kAxis[i],
              number_text(v).c_str());
        ok = false;
      }
      out[i] = v;
    }
    lua_pop(L, 1);
  }
  return ok;
}

// The gripper closure: a number in [0, 1] (0 open, 1 closed) or a boolean (true = closed).
bool read_gripper(lua_State* L, int index, int wp, double& out, Problems& p) {
  const int type = lua_type(L, index);
  if (type == LUA_TBOOLEAN) {
    out = lua_toboolean(L, index) ? 1.0 : 0.0;
    return true;
  }
  if (type != LUA_TNUMBER) {
    p.add("waypoint %d: gripper is a %s, expected a number in [0, 1] (0 open, 1 closed)", wp,
          lua_typename(L, type));
    return false;
  }
  const double v = lua_tonumber(L, index);
  if (!std::isfinite(v)) {
    p.add("waypoint %d: gripper = %s is not a finite number", wp, number_text(v).c_str());
    return false;
  }
  if (v < 0.0 || v > 1.0) {
    p.add("waypoint %d: gripper = %s is outside [0, 1] (0 open, 1 closed)", wp,
          number_text(v).c_str());
    return false;
  }
  out = v;
  return true;
}

void read_waypoint(lua_State* L, int index, int wp, const TrajectoryRules& rules, Waypoint& out,
                   Problems& p) {
  const int type = lua_type(L, index);
  if (type != LUA_TTABLE) {
    p.add("waypoint %d is a %s, expected %s", wp, lua_typename(L, type), kFormat);
    return;
  }
  const std::size_t len = lua_rawlen(L, index);
  const std::size_t keys = count_keys(L, index, 16);
  if (len != 4 || keys != 4) {
    const std::string named = some_named_key(L, index);
    if (!named.empty())
      p.add("waypoint %d has a named field '%s'; expected the array form %s", wp, named.c_str(),
            kFormat);
    else
      p.add("waypoint %d has %zu entries, expected exactly 4: %s", wp, keys, kFormat);
    return;
  }
  Vec3* vectors[3] = {&out.ee, &out.obj, &out.goal};
  bool vec_ok[3] = {false, false, false};
  for (int k = 0; k < 3; ++k) {
    lua_rawgeti(L, index, k + 1);
    vec_ok[k] = read_vec3(L, lua_absindex(L, -1), wp, kVectorName[k], *vectors[k], p);
    lua_pop(L, 1);
  }
  lua_rawgeti(L, index, 4);
  read_gripper(L, lua_absindex(L, -1), wp, out.gripper, p);
  lua_pop(L, 1);

  if (vec_ok[0] && rules.check_workspace) {
    for (int i = 0; i < 3; ++i) {
      const double v = out.ee[i];
      const double lo = rules.workspace.lo[i], hi = rules.workspace.hi[i];
      if (v < lo - rules.tolerance || v > hi + rules.tolerance) {
        p.add("waypoint %d: ee %s = %s is outside the workspace [%s, %s]", wp, kAxis[i],
              number_text(v).c_str(), number_text(lo).c_str(), number_text(hi).c_str());
      }
    }
  }
}

}  // namespace

std::string TrajectoryReading::feedback() const {
  if (ok()) return {};
  std::string text = "generate_trajectory returned an invalid trajectory";
  text += problem_count == 1 ? ":" : " (" + std::to_string(problem_count) + " problems):";
  for (const std::string& s : problems) text += "\n- " + s;
  if (problem_count > problems.size())
    text += "\n- ... and " + std::to_string(problem_count - problems.size()) + " more";
  text += "\nExpected a list of waypoints, each ";
  text += kFormat;
  text += ", with finite numbers and gripper in [0, 1] (0 open, 1 closed).";
  return text;
}

TrajectoryReading read_trajectory(lua_State* L, int index, const TrajectoryRules& rules) {
  TrajectoryReading r;
  Problems p(r, rules.max_listed);
  index = lua_absindex(L, index);
  if (lua_checkstack(L, 8) == 0) {
    p.add("the Lua stack cannot grow (out of memory)");
    return r;
  }
  const int type = lua_type(L, index);
  if (type == LUA_TNIL || type == LUA_TNONE) {
    p.add("generate_trajectory returned nothing (nil); it must return a list of waypoints");
    return r;
  }
  if (type != LUA_TTABLE) {
    p.add("generate_trajectory returned a %s; it must return a list of waypoints",
          lua_typename(L, type));
    return r;
  }
  const std::size_t n = lua_rawlen(L, index);
  if (n == 0) {
    const std::string named = some_named_key(L, index);
    if (!named.empty())
      p.add("generate_trajectory returned a table with a named field '%s' and no list entries; "
            "it must return a list {waypoint_1, waypoint_2, ...}",
            named.c_str());
    else
      p.add("generate_trajectory returned an empty list; at least one waypoint is needed");
    return r;
  }
  if (n > rules.max_waypoints) {
    p.add("generate_trajectory returned %zu waypoints; at most %zu are allowed (parameter "
          "max_waypoints): return fewer, sparser waypoints, the engine interpolates between them",
          n, rules.max_waypoints);
    return r;
  }
  const std::size_t keys = count_keys(L, index, rules.max_waypoints + 2);
  if (keys > n) {
    p.add("the returned list has entries 1..%zu but also other keys (holes or named fields); "
          "build it with t[#t + 1] = waypoint",
          n);
    return r;
  }
  r.waypoints.resize(n);
  for (std::size_t i = 1; i <= n; ++i) {
    lua_rawgeti(L, index, static_cast<lua_Integer>(i));
    if (lua_isnil(L, -1))
      p.add("waypoint %zu is nil (the list has holes); build it with t[#t + 1] = waypoint", i);
    else
      read_waypoint(L, lua_absindex(L, -1), static_cast<int>(i), rules, r.waypoints[i - 1], p);
    lua_pop(L, 1);
  }
  if (!r.ok()) r.waypoints.clear();
  return r;
}

}  // namespace lwm::lua
