#pragma once
// What the tests of world_model/openai share (world_model_openai_test.cpp,
// world_model_openai_prompt_test.cpp, world_model_openai_key_cache_test.cpp): the plugin made
// against a scripted local server, a code space to run its programs, and the environment every
// case needs (the test key set, no proxy). Each test file is its own executable, so the
// anonymous namespace gives each its own copy and its own registered environment.
#include <lwm/error.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/fake_chat_server.hpp"
#include "support/temp_dir.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using nlohmann::json;
using lwm_test::FakeChatServer;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* kKeyEnv = "LWM_TEST_OPENAI_KEY";
constexpr const char* kKey = "sk-test-SECRET-4f9a2c7e1b";

inline lwm::PluginHost& host() {
  static lwm::PluginHost h(lwm::PluginHost::default_search_path({LWM_PLUGIN_DIR}));
  return h;
}

/// The test's own folder under /tmp, emptied.
inline fs::path temp_dir(const std::string& name) {
  static const lwm_test::TempDir root("lwm-openai-test");
  fs::path d = root.path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline std::shared_ptr<lwm::WorldModel> model(const FakeChatServer& server,
                                       std::map<std::string, std::string> params = {}) {
  std::map<std::string, std::string> p = {{"base_url", server.base_url()},
                                          {"model", "test-model"},
                                          {"api_key_env", kKeyEnv},
                                          {"cache", "off"},
                                          {"timeout_s", "5"},
                                          {"retry_base_s", "0.01"},
                                          {"retry_max_s", "0.05"}};
  for (auto& [k, v] : params) p[k] = v;
  return host().create<lwm::WorldModel>("world_model", "openai", p);
}

inline std::shared_ptr<lwm::CodeSpace> codespace() {
  return host().create<lwm::CodeSpace>("codespace", "lua", {{"timeout_s", "0.5"}});
}

inline lwm::TaskSpec task() {
  lwm::TaskSpec t;
  t.family = "metaworld";
  t.name = "reach";
  t.description = "Move the end effector to the goal position.";
  t.description_detailed = "Move the end effector to the goal position. The goal floats above "
                           "the table.";
  t.state_space = "ee, obj, goal are (x, y, z) in metres; gripper is a closure in [0, 1].";
  t.workspace.lo = lwm::Vec3(-0.5, 0.4, 0.05);
  t.workspace.hi = lwm::Vec3(0.5, 0.9, 0.5);
  return t;
}

inline lwm::State state() {
  lwm::State s;
  s.ee = lwm::Vec3(0.0, 0.6, 0.2);
  s.obj = lwm::Vec3(0.1, 0.7, 0.06);
  s.goal = lwm::Vec3(-0.1, 0.8, 0.2);
  return s;
}

inline lwm::ProgramRequest request() {
  lwm::ProgramRequest r;
  r.task = task();
  r.example = state();
  return r;
}

const std::string kProgram =
    "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n"
    "  return { {init_ee, init_obj, goal, 0}, {{goal[1], goal[2], goal[3]}, init_obj, goal, 0} }\n"
    "end\n";

inline std::string fenced(const std::string& code, const std::string& tag = "lua") {
  return "```" + tag + "\n" + code + "```\n";
}

/// Compiles and calls the reply's program through codespace/lua: the feedback, or "" when good.
inline std::string run_through_codespace(const lwm::WorldModelReply& reply) {
  auto cs = codespace();
  lwm::CompileResult c = cs->compile(reply.program, task());
  if (!c.ok()) return "compile: " + c.feedback;
  lwm::CallResult r = c.fn->call(state());
  if (!r.ok) return "call: " + r.feedback;
  return "";
}

#define EXPECT_HAS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "expected \"" << (part) << "\" in:\n" << (text)
#define EXPECT_LACKS(text, part) \
  EXPECT_EQ(std::string(text).find(part), std::string::npos) << "did not expect \"" << (part) << "\" in:\n" << (text)

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Environment : public ::testing::Environment {
 public:
  void SetUp() override {
    ::setenv(kKeyEnv, kKey, 1);
    // The scripted server is on loopback; no proxy may stand in between.
    for (const char* v : {"http_proxy", "https_proxy", "HTTP_PROXY", "HTTPS_PROXY", "ALL_PROXY", "all_proxy"})
      ::unsetenv(v);
  }
};
const auto* const kEnvironment = ::testing::AddGlobalTestEnvironment(new Environment);

}  // namespace
