#pragma once
// What the code space's tests share (codespace_lua_test.cpp, codespace_lua_isolation_test.cpp):
// the plugin, a task, a state and a program.
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>

#include <map>
#include <memory>
#include <string>

namespace lwm::test {

inline PluginHost& lua_host() {
  static PluginHost h(PluginHost::default_search_path({LWM_PLUGIN_DIR}));
  return h;
}

inline std::shared_ptr<CodeSpace> codespace(const std::map<std::string, std::string>& params = {}) {
  return lua_host().create<CodeSpace>("codespace", "lua", params);
}

/// A task spec with a workspace of x [-0.5, 0.5], y [0.4, 0.9], z [0.05, 0.5].
inline TaskSpec task() {
  TaskSpec t;
  t.family = "test";
  t.name = "reach";
  t.workspace.lo = Vec3(-0.5, 0.4, 0.05);
  t.workspace.hi = Vec3(0.5, 0.9, 0.5);
  return t;
}

inline State state(double goal_x = -0.1) {
  State s;
  s.ee = Vec3(0.0, 0.6, 0.2);
  s.obj = Vec3(0.1, 0.7, 0.06);
  s.goal = Vec3(goal_x, 0.8, 0.2);
  s.gripper = 0.0;
  return s;
}

inline Program lua(std::string source) {
  Program p;
  p.source = std::move(source);
  p.origin = "test";
  return p;
}

/// A program whose body `bad` runs only when goal x > 0; other states get two good waypoints.
inline std::string sometimes(const std::string& bad) {
  return "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n"
         "  if goal[1] > 0 then\n" + bad + "\n  end\n"
         "  return { {init_ee, init_obj, goal, 0}, {{goal[1], goal[2], goal[3]}, init_obj, goal, 0.5} }\n"
         "end\n";
}

}  // namespace lwm::test
