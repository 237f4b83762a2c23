// The server of codespace/lua (plugins/codespace/lua/lua_server.hpp), compiled into this test:
// programs are loaded and called in it, calls from several threads are served one at a time,
// released programs are gone, and a server that dies turns every later request into a clear
// error instead of a hang or a crash.
#include "lua_server.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace {

using lwm::lua::LuaServer;

const char* const kProgram =
    "local scale = 2\n"
    "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n"
    "  return { {init_ee, init_obj, goal, goal[1] * scale} }\n"
    "end\n";

lwm::lua::TrajectoryRules rules() {
  lwm::lua::TrajectoryRules r;
  r.check_workspace = false;
  return r;
}

lwm::State state(double goal_x) {
  lwm::State s;
  s.goal = lwm::Vec3(goal_x, 0.8, 0.2);
  return s;
}

struct Watchdog {
  Watchdog() { ::alarm(120); }
  ~Watchdog() { ::alarm(0); }
};

}  // namespace

TEST(LuaServer, LoadsAndCallsPrograms) {
  Watchdog w;
  auto server = LuaServer::start();
  const lwm::lua::SandboxConfig config;
  const LuaServer::Compiled a = server->compile(kProgram, config, rules());
  ASSERT_TRUE(a.result.ok) << a.result.feedback;
  EXPECT_NE(a.id, 0u);
  const lwm::CallResult r = server->call(a.id, state(0.25), config);
  ASSERT_TRUE(r.ok) << r.feedback;
  ASSERT_EQ(r.waypoints.size(), 1u);
  EXPECT_DOUBLE_EQ(r.waypoints[0].gripper, 0.5);
  // A program that does not compile gets no id, and its feedback says why.
  const LuaServer::Compiled bad = server->compile("function generate_trajectory(", config, rules());
  EXPECT_FALSE(bad.result.ok);
  EXPECT_EQ(bad.id, 0u);
  EXPECT_NE(bad.result.feedback.find("the program does not compile"), std::string::npos);
  // A released program is gone; the others stay.
  const LuaServer::Compiled b = server->compile(kProgram, config, rules());
  server->release(a.id);
  const lwm::CallResult gone = server->call(a.id, state(0.25), config);
  EXPECT_FALSE(gone.ok);
  EXPECT_NE(gone.feedback.find("unknown program"), std::string::npos) << gone.feedback;
  EXPECT_TRUE(server->call(b.id, state(0.25), config).ok);
}

TEST(LuaServer, CallsFromSeveralThreads) {
  Watchdog w;
  auto server = LuaServer::start();
  const lwm::lua::SandboxConfig config;
  const LuaServer::Compiled c = server->compile(kProgram, config, rules());
  ASSERT_TRUE(c.result.ok) << c.result.feedback;
  std::vector<int> right(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 25; ++i) {
        const double x = 0.005 * (t * 25 + i);  // gripper 2x stays in [0, 1]
        const lwm::CallResult r = server->call(c.id, state(x), config);
        right[t] += r.ok && r.waypoints.size() == 1 && r.waypoints[0].gripper == x * 2 ? 1 : 0;
      }
    });
  for (auto& t : threads) t.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(right[t], 25) << "thread " << t;
}

TEST(LuaServer, ADeadServerGivesClearErrors) {
  Watchdog w;
  auto server = LuaServer::start();
  const lwm::lua::SandboxConfig config;
  const LuaServer::Compiled c = server->compile(kProgram, config, rules());
  ASSERT_TRUE(c.result.ok) << c.result.feedback;
  ASSERT_EQ(::kill(server->pid(), SIGKILL), 0);
  const lwm::CallResult r = server->call(c.id, state(0.1), config);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.feedback.find("internal error in codespace/lua: its server process"), std::string::npos)
      << r.feedback;
  const LuaServer::Compiled again = server->compile(kProgram, config, rules());
  EXPECT_FALSE(again.result.ok);
  EXPECT_NE(again.result.feedback.find("its server process"), std::string::npos);
}

TEST(LuaServer, TheServerEndsWithItsHandle) {
  Watchdog w;
  pid_t pid = 0;
  {
    auto server = LuaServer::start();
    pid = server->pid();
    ASSERT_GT(pid, 0);
  }
  // Reaped by the destructor: no such child any more.
  EXPECT_EQ(::waitpid(pid, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}
