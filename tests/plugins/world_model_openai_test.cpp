// world_model/openai against a scripted local chat-completions server (no network): programs in
// every reply form, every bad reply, retries and their limits, timeouts, the replanning call,
// prompt variants and few-shot choice, the API key's secrecy, and record/replay through the cache.
// Each case ends in its documented outcome: a program, a retry, or a clear error.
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

lwm::PluginHost& host() {
  static lwm::PluginHost h(lwm::PluginHost::default_search_path({LWM_PLUGIN_DIR}));
  return h;
}

/// The test's own folder under /tmp, emptied.
fs::path temp_dir(const std::string& name) {
  static const lwm_test::TempDir root("lwm-openai-test");
  fs::path d = root.path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::shared_ptr<lwm::WorldModel> model(const FakeChatServer& server,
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

std::shared_ptr<lwm::CodeSpace> codespace() {
  return host().create<lwm::CodeSpace>("codespace", "lua", {{"timeout_s", "0.5"}});
}

lwm::TaskSpec task() {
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

lwm::State state() {
  lwm::State s;
  s.ee = lwm::Vec3(0.0, 0.6, 0.2);
  s.obj = lwm::Vec3(0.1, 0.7, 0.06);
  s.goal = lwm::Vec3(-0.1, 0.8, 0.2);
  return s;
}

lwm::ProgramRequest request() {
  lwm::ProgramRequest r;
  r.task = task();
  r.example = state();
  return r;
}

const std::string kProgram =
    "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n"
    "  return { {init_ee, init_obj, goal, 0}, {{goal[1], goal[2], goal[3]}, init_obj, goal, 0} }\n"
    "end\n";

std::string fenced(const std::string& code, const std::string& tag = "lua") {
  return "```" + tag + "\n" + code + "```\n";
}

/// Compiles and calls the reply's program through codespace/lua: the feedback, or "" when good.
std::string run_through_codespace(const lwm::WorldModelReply& reply) {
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

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string slurp(const fs::path& p) {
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

// --- good programs -----------------------------------------------------------------------------

TEST(WorldModelOpenai, GoodProgramAndTheRequestItCameFrom) {
  FakeChatServer server;
  server.push(FakeChatServer::ok(kProgram));  // a bare program, no fences
  auto wm = model(server);
  lwm::WorldModelReply r = wm->propose(request());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.program.source, kProgram);
  EXPECT_EQ(r.program.language, "lua");
  EXPECT_EQ(r.llm_calls, 1);
  EXPECT_EQ(r.cache_hits, 0);
  EXPECT_HAS(r.program.origin, "openai:test-model exchange ");
  EXPECT_EQ(run_through_codespace(r), "");

  ASSERT_EQ(server.requests(), 1u);
  const FakeChatServer::Seen seen = server.seen()[0];
  EXPECT_EQ(seen.request_line, "POST /v1/chat/completions HTTP/1.1");
  EXPECT_EQ(seen.headers.at("content-type"), "application/json");
  EXPECT_EQ(seen.headers.at("authorization"), std::string("Bearer ") + kKey);
  const json body = json::parse(seen.body);
  EXPECT_EQ(body["model"], "test-model");
  EXPECT_EQ(body["temperature"], 0.0);
  EXPECT_EQ(body["max_tokens"], 2048);
  EXPECT_EQ(body["seed"], 0);
  ASSERT_EQ(body["messages"].size(), 2u);
  EXPECT_EQ(body["messages"][0]["role"], "system");
  EXPECT_EQ(body["messages"][1]["role"], "user");
  const std::string system = body["messages"][0]["content"];
  const std::string user = body["messages"][1]["content"];
  EXPECT_HAS(system, "function generate_trajectory(init_obj, goal, init_ee, init_gripper)");
  EXPECT_HAS(system, "{ {ee_x, ee_y, ee_z}, {obj_x, obj_y, obj_z}, {goal_x, goal_y, goal_z}, gripper }");
  EXPECT_HAS(user, "Task (metaworld/reach): Move the end effector to the goal position.");
  EXPECT_LACKS(user, "floats above");  // terse: no geometry
  EXPECT_HAS(user, task().state_space);
  EXPECT_HAS(user, "x [-0.5, 0.5], y [0.4, 0.9], z [0.05, 0.5]");
  EXPECT_HAS(user, "init_obj = {0.1000, 0.7000, 0.0600}");
  EXPECT_HAS(user, "goal = {-0.1000, 0.8000, 0.2000}");
  EXPECT_HAS(user, "init_ee = {0.0000, 0.6000, 0.2000}");
  EXPECT_LACKS(user, "{{");  // every placeholder filled
  EXPECT_LACKS(system, "{{");
}

TEST(WorldModelOpenai, ProgramInsideProseWithFencedBlocks) {
  FakeChatServer server;
  // A fenced block that does not define the function comes first; the defining one wins.
  server.push(FakeChatServer::ok("Sure! First the idea:\n```\nsteps = 2\n```\nHere is the program:\n" +
                                 fenced(kProgram) + "It moves straight to the goal."));
  server.push(FakeChatServer::ok("Bare fences this time:\n" + fenced(kProgram, "") + "Done."));
  auto wm = model(server);
  lwm::WorldModelReply a = wm->propose(request());
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(a.program.source, kProgram);
  EXPECT_EQ(run_through_codespace(a), "");
  lwm::WorldModelReply b = wm->propose(request());
  ASSERT_TRUE(b.ok) << b.error;
  EXPECT_EQ(b.program.source, kProgram);
}

TEST(WorldModelOpenai, NonLuaFenceTagReachesTheCodeSpaceAsItsLanguage) {
  FakeChatServer server;
  server.push(FakeChatServer::ok(fenced("def generate_trajectory(a, b, c, d):\n  return []\n"
                                        "function generate_trajectory(a, b, c, d) end\n", "python")));
  lwm::WorldModelReply r = model(server)->propose(request());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.program.language, "python");
  EXPECT_HAS(run_through_codespace(r), "runs Lua 5.4, but the program is written in 'python'");
}

TEST(WorldModelOpenai, PlainPythonReplyGetsTheLua54FeedbackDocsLlmPromises) {
  // docs/llm.md: a ```python reply gets the code space's "this code space runs Lua 5.4" feedback.
  FakeChatServer server;
  server.push(FakeChatServer::ok("Here you go:\n" +
                                 fenced("import numpy as np\n\ndef generate_trajectory(init_obj, goal, init_ee, "
                                        "init_gripper):\n    return [init_ee + [0.0]]\n",
                                        "python")));
  lwm::WorldModelReply r = model(server)->propose(request());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.program.language, "python");
  EXPECT_HAS(run_through_codespace(r), "this code space runs Lua 5.4, but the program is written in 'python'");
}

TEST(WorldModelOpenai, ABlockThatNeverNamesTheFunctionIsStillNoProgram) {
  FakeChatServer server;
  server.push(FakeChatServer::ok(fenced("print('hello')\n", "python")));
  lwm::WorldModelReply r = model(server)->propose(request());
  EXPECT_FALSE(r.ok);
  EXPECT_HAS(r.error, "none defines function generate_trajectory");
}

// --- bad programs: they come back, and the code space explains what is wrong --------------------

TEST(WorldModelOpenai, SyntaxErrorComesBackAndCompilingGivesFeedback) {
  FakeChatServer server;
  server.push(FakeChatServer::ok(fenced(
      "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n  return { {init_ee,\nend\n")));
  lwm::WorldModelReply r = model(server)->propose(request());
  ASSERT_TRUE(r.ok) << r.error;
  const std::string feedback = run_through_codespace(r);
  EXPECT_HAS(feedback, "compile: the program does not compile");
}

TEST(WorldModelOpenai, RuntimeErrorGivesCallFeedback) {
  FakeChatServer server;
  server.push(FakeChatServer::ok(fenced(
      "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n"
      "  local above = init_obj.top[3]\n  return {}\nend\n")));
  lwm::WorldModelReply r = model(server)->propose(request());
  ASSERT_TRUE(r.ok) << r.error;
  const std::string feedback = run_through_codespace(r);
  EXPECT_HAS(feedback, "call: generate_trajectory raised an error");
}

TEST(WorldModelOpenai, WrongOutputShapeGivesCallFeedback) {
  FakeChatServer server;
  server.push(FakeChatServer::ok(fenced(
      "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n"
      "  return { goal[1], goal[2], goal[3] }\nend\n")));
  lwm::WorldModelReply r = model(server)->propose(request());
  ASSERT_TRUE(r.ok) << r.error;
  const std::string feedback = run_through_codespace(r);
  EXPECT_HAS(feedback, "call: generate_trajectory returned an invalid trajectory");
  EXPECT_HAS(feedback, "waypoint 1 is a number");
}

TEST(WorldModelOpenai, NanWaypointsGiveCallFeedback) {
  FakeChatServer server;
  server.push(FakeChatServer::ok(fenced(
      "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n"
      "  local t = 0 / 0\n  return { { {t, goal[2], goal[3]}, init_obj, goal, 0 } }\nend\n")));
  lwm::WorldModelReply r = model(server)->propose(request());
  ASSERT_TRUE(r.ok) << r.error;
  const std::string feedback = run_through_codespace(r);
  EXPECT_HAS(feedback, "is not a finite number");
}

TEST(WorldModelOpenai, EndlessLoopIsStoppedByTheCodeSpace) {
  FakeChatServer server;
  server.push(FakeChatServer::ok(fenced(
      "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n"
      "  local n = 0\n  while true do n = n + 1 end\nend\n")));
  lwm::WorldModelReply r = model(server)->propose(request());
  ASSERT_TRUE(r.ok) << r.error;
  const std::string feedback = run_through_codespace(r);
  EXPECT_HAS(feedback, "call: generate_trajectory was stopped");
}

// --- bad replies: clear errors, never a crash --------------------------------------------------

TEST(WorldModelOpenai, ReplyWithoutCodeIsAnError) {
  FakeChatServer server;
  server.push(FakeChatServer::ok("I cannot help with robots today, sorry."));
  server.push(FakeChatServer::ok("```lua\nlocal x = 1\n```\n"));
  auto wm = model(server);
  lwm::WorldModelReply a = wm->propose(request());
  EXPECT_FALSE(a.ok);
  EXPECT_HAS(a.error, "the reply contains no program");
  EXPECT_HAS(a.error, "I cannot help with robots");
  lwm::WorldModelReply b = wm->propose(request());
  EXPECT_FALSE(b.ok);
  EXPECT_HAS(b.error, "1 code block but none defines function generate_trajectory");
}

TEST(WorldModelOpenai, EmptyContentNoChoicesAndErrorObjectAreErrors) {
  FakeChatServer server;
  server.push(FakeChatServer::ok("   \n"));
  server.push({200, R"({"id":"x","object":"chat.completion","choices":[]})", {}, 0.0, {}});
  server.push({200, R"({"error":{"message":"model overloaded","type":"server_error","code":null}})", {}, 0.0, {}});
  server.push({200, R"([1, 2, 3])", {}, 0.0, {}});
  auto wm = model(server);
  lwm::WorldModelReply a = wm->propose(request());
  EXPECT_FALSE(a.ok);
  EXPECT_HAS(a.error, "the model's reply is empty");
  lwm::WorldModelReply b = wm->propose(request());
  EXPECT_FALSE(b.ok);
  EXPECT_HAS(b.error, "has no choices");
  lwm::WorldModelReply c = wm->propose(request());
  EXPECT_FALSE(c.ok);
  EXPECT_HAS(c.error, "model overloaded");
  lwm::WorldModelReply d = wm->propose(request());
  EXPECT_FALSE(d.ok);
  EXPECT_HAS(d.error, "not an object");
}

TEST(WorldModelOpenai, TruncatedJsonIsAClearError) {
  FakeChatServer server;
  const std::string whole = FakeChatServer::chat(fenced(kProgram));
  server.push({200, whole.substr(0, whole.size() / 2), {}, 0.0, {}});
  lwm::WorldModelReply r = model(server)->propose(request());
  EXPECT_FALSE(r.ok);
  EXPECT_HAS(r.error, "not valid JSON (truncated?)");
  EXPECT_EQ(r.llm_calls, 1);
}

TEST(WorldModelOpenai, CutOffAtMaxTokensNamesMaxTokens) {
  FakeChatServer server;
  server.push({200, FakeChatServer::chat("```lua\nfunction generate_trajectory(a, b", "length"), {}, 0.0, {}});
  lwm::WorldModelReply r = model(server)->propose(request());
  EXPECT_FALSE(r.ok);
  EXPECT_HAS(r.error, "cut off (finish_reason 'length')");
  EXPECT_HAS(r.error, "max_tokens");
}

// --- retries -----------------------------------------------------------------------------------

TEST(WorldModelOpenai, RateLimitThenSuccessHonoursRetryAfter) {
  FakeChatServer server;
  server.push({429, FakeChatServer::error("Rate limit reached for requests", "requests", "rate_limit_exceeded"),
               {{"Retry-After", "1"}}, 0.0, {}});
  server.push({429, FakeChatServer::error("Rate limit reached for tokens", "tokens", "rate_limit_exceeded"),
               {{"retry-after-ms", "300"}}, 0.0, {}});
  server.push(FakeChatServer::ok(fenced(kProgram)));
  const auto t0 = Clock::now();
  lwm::WorldModelReply r = model(server)->propose(request());
  const double took = seconds_since(t0);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.llm_calls, 3);
  EXPECT_EQ(server.requests(), 3u);
  EXPECT_GE(took, 1.3);  // 1 s, then 300 ms, as the server asked (the back-off alone is ~0.03 s)
  EXPECT_LT(took, 4.0);
}

TEST(WorldModelOpenai, ServerErrorTwiceThenSuccess) {
  FakeChatServer server;
  server.push({500, FakeChatServer::error("The server had an error", "server_error", ""), {}, 0.0, {}});
  server.push({503, FakeChatServer::error("The engine is overloaded", "server_error", "server_is_overloaded"), {}, 0.0, {}});
  server.push(FakeChatServer::ok(fenced(kProgram)));
  lwm::WorldModelReply r = model(server)->propose(request());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.llm_calls, 3);
  EXPECT_EQ(r.program.source, kProgram);
}

TEST(WorldModelOpenai, BackOffDoublesFromTheBaseDelayUpToTheCap) {
  FakeChatServer server;
  for (int i = 0; i < 3; ++i)
    server.push({500, FakeChatServer::error("boom", "server_error", ""), {}, 0.0, {}});
  server.push(FakeChatServer::ok(fenced(kProgram)));
  const auto t0 = Clock::now();
  lwm::WorldModelReply r =
      model(server, {{"retry_base_s", "0.2"}, {"retry_max_s", "0.4"}})->propose(request());
  const double took = seconds_since(t0);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.llm_calls, 4);
  // 0.2, 0.4 and 0.4 (capped) s, each shortened by a jitter of at most 25 %: 0.75 .. 1.0 s.
  EXPECT_GE(took, 0.75);
  EXPECT_LT(took, 2.0);
}

TEST(WorldModelOpenai, PersistentServerErrorStopsAfterMaxRetries) {
  FakeChatServer server;
  for (int i = 0; i < 5; ++i)
    server.push({502, "<html>Bad Gateway</html>", {}, 0.0, {}});
  lwm::WorldModelReply r = model(server, {{"max_retries", "2"}})->propose(request());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.llm_calls, 3);
  EXPECT_EQ(server.requests(), 3u);
  EXPECT_HAS(r.error, "failed after 3 attempts: HTTP 502 (bad gateway)");
  EXPECT_HAS(r.error, "max_retries = 2");
}

TEST(WorldModelOpenai, UnauthorizedIsNotRetried) {
  FakeChatServer server;
  server.push({401, FakeChatServer::error("Incorrect API key provided.", "invalid_request_error", "invalid_api_key"), {}, 0.0, {}});
  server.push(FakeChatServer::ok(fenced(kProgram)));  // must not be asked for
  lwm::WorldModelReply r = model(server)->propose(request());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.llm_calls, 1);
  EXPECT_EQ(server.requests(), 1u);
  EXPECT_HAS(r.error, "HTTP 401 (unauthorized): invalid_api_key: Incorrect API key provided.");
  EXPECT_HAS(r.error, std::string("the key came from the environment variable ") + kKeyEnv);
}

TEST(WorldModelOpenai, UnauthorizedWithoutKeySaysTheVariableIsUnset) {
  FakeChatServer server;
  server.push({401, FakeChatServer::error("You didn't provide an API key.", "invalid_request_error", ""), {}, 0.0, {}});
  lwm::WorldModelReply r = model(server, {{"api_key_env", "LWM_TEST_UNSET_KEY_VARIABLE"}})->propose(request());
  EXPECT_FALSE(r.ok);
  EXPECT_HAS(r.error, "no key was sent: the environment variable LWM_TEST_UNSET_KEY_VARIABLE is not set");
  ASSERT_EQ(server.requests(), 1u);
  EXPECT_EQ(server.seen()[0].headers.count("authorization"), 0u);
}

TEST(WorldModelOpenai, OtherClientErrorsAreNotRetried) {
  FakeChatServer server;
  server.push({400, FakeChatServer::error("max_tokens is too large", "invalid_request_error", "invalid_value"), {}, 0.0, {}});
  server.push({404, FakeChatServer::error("The model 'x' does not exist", "invalid_request_error", "model_not_found"), {}, 0.0, {}});
  auto wm = model(server);
  lwm::WorldModelReply a = wm->propose(request());
  EXPECT_FALSE(a.ok);
  EXPECT_HAS(a.error, "HTTP 400 (bad request)");
  lwm::WorldModelReply b = wm->propose(request());
  EXPECT_FALSE(b.ok);
  EXPECT_HAS(b.error, "model_not_found");
  EXPECT_EQ(server.requests(), 2u);
}

TEST(WorldModelOpenai, InsufficientQuotaIsNotRetried) {
  FakeChatServer server;
  server.push({429, FakeChatServer::error("You exceeded your current quota, please check your plan and billing details.",
                                          "insufficient_quota", "insufficient_quota"),
               {{"Retry-After", "0"}}, 0.0, {}});
  server.push(FakeChatServer::ok(fenced(kProgram)));
  lwm::WorldModelReply r = model(server)->propose(request());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.llm_calls, 1);
  EXPECT_EQ(server.requests(), 1u);
  EXPECT_HAS(r.error, "HTTP 429");
  EXPECT_HAS(r.error, "insufficient_quota");
  EXPECT_HAS(r.error, "out of quota: not retried");
}

TEST(WorldModelOpenai, SlowReplyTimesOutAndIsRetried) {
  FakeChatServer server;
  server.push({200, FakeChatServer::chat(fenced(kProgram)), {}, 3.0, {}});  // slower than the timeout
  server.push(FakeChatServer::ok(fenced(kProgram)));
  const auto t0 = Clock::now();
  lwm::WorldModelReply r = model(server, {{"timeout_s", "0.4"}})->propose(request());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.llm_calls, 2);
  EXPECT_LT(seconds_since(t0), 2.5);
}

TEST(WorldModelOpenai, SlowReplyWithoutRetriesIsAClearTimeout) {
  FakeChatServer server;
  server.push({200, FakeChatServer::chat(fenced(kProgram)), {}, 3.0, {}});
  const auto t0 = Clock::now();
  lwm::WorldModelReply r = model(server, {{"timeout_s", "0.4"}, {"max_retries", "0"}})->propose(request());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.llm_calls, 1);
  EXPECT_HAS(r.error, "timed out");
  EXPECT_LT(seconds_since(t0), 2.5);
}

TEST(WorldModelOpenai, UnreachableEndpointIsRetriedThenAClearError) {
  int port = 0;
  {
    FakeChatServer gone;
    port = gone.port();
  }  // stopped: nothing listens on the port now
  const std::string url = "http://127.0.0.1:" + std::to_string(port) + "/v1";
  auto wm = host().create<lwm::WorldModel>(
      "world_model", "openai",
      {{"base_url", url}, {"cache", "off"}, {"max_retries", "1"}, {"retry_base_s", "0.01"}});
  lwm::WorldModelReply r = wm->propose(request());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.llm_calls, 2);
  EXPECT_HAS(r.error, "failed after 2 attempts: transport error");
  EXPECT_HAS(r.error, "POST " + url + "/chat/completions");
}

// --- the replanning call -----------------------------------------------------------------------

TEST(WorldModelOpenai, ReplanningSendsThePreviousProgramAndTheFeedback) {
  FakeChatServer server;
  server.push(FakeChatServer::ok(fenced(kProgram)));
  server.push(FakeChatServer::ok(fenced(kProgram)));
  auto wm = model(server);
  lwm::WorldModelReply first = wm->propose(request());
  ASSERT_TRUE(first.ok) << first.error;
  lwm::ProgramRequest again = request();
  again.previous = &first.program;
  again.feedback = "episode 3: the end effector stalled 0.12 m short of the goal";
  lwm::WorldModelReply second = wm->propose(again);
  ASSERT_TRUE(second.ok) << second.error;
  ASSERT_EQ(server.requests(), 2u);
  const json a = json::parse(server.seen()[0].body), b = json::parse(server.seen()[1].body);
  ASSERT_EQ(b["messages"].size(), 4u);
  EXPECT_EQ(b["messages"][0], a["messages"][0]);  // the same first turn
  EXPECT_EQ(b["messages"][1], a["messages"][1]);
  EXPECT_EQ(b["messages"][2]["role"], "assistant");
  EXPECT_HAS(b["messages"][2]["content"].get<std::string>(), "```lua\n" + kProgram + "```");
  EXPECT_EQ(b["messages"][3]["role"], "user");
  EXPECT_HAS(b["messages"][3]["content"].get<std::string>(), again.feedback);
  EXPECT_NE(first.program.origin, second.program.origin);  // a different exchange
}

// --- prompt variants and few-shot examples -----------------------------------------------------

TEST(WorldModelOpenai, DetailedPromptAddsTheGeometry) {
  FakeChatServer server;
  server.push(FakeChatServer::ok(fenced(kProgram)));
  ASSERT_TRUE(model(server, {{"prompt", "detailed"}})->propose(request()).ok);
  const std::string user = json::parse(server.seen()[0].body)["messages"][1]["content"];
  EXPECT_HAS(user, "The goal floats above the table.");
  EXPECT_HAS(user, "approach objects from above");
}

TEST(WorldModelOpenai, FewShotShowsOtherTasksProgramsNeverTheTasksOwn) {
  const fs::path programs = temp_dir("programs");
  fs::create_directories(programs / "metaworld");
  fs::create_directories(programs / "kitchen");
  std::ofstream(programs / "metaworld" / "reach.lua") << "-- OWN PROGRAM of reach\n";
  std::ofstream(programs / "metaworld" / "push.lua") << "-- program of push\n";
  std::ofstream(programs / "metaworld" / "drawer-open.lua") << "-- program of drawer-open\n";
  std::ofstream(programs / "kitchen" / "kettle.lua") << "-- program of kettle\n";
  FakeChatServer server;
  for (int i = 0; i < 4; ++i) server.push(FakeChatServer::ok(fenced(kProgram)));
  auto user_of = [&](int index) {
    return json::parse(server.seen()[index].body)["messages"][1]["content"].get<std::string>();
  };
  ASSERT_TRUE(model(server, {{"programs", programs.string()}, {"few_shot", "2"}})->propose(request()).ok);
  ASSERT_TRUE(model(server, {{"programs", programs.string()}, {"few_shot", "2"}})->propose(request()).ok);
  ASSERT_TRUE(model(server, {{"programs", programs.string()}, {"few_shot", "5"}})->propose(request()).ok);
  ASSERT_TRUE(model(server, {{"programs", programs.string()}, {"few_shot", "0"}})->propose(request()).ok);
  const std::string two = user_of(0);
  EXPECT_EQ(two, user_of(1));  // deterministic
  EXPECT_HAS(two, "another task, metaworld/drawer-open:\n```lua\n-- program of drawer-open");
  EXPECT_HAS(two, "another task, metaworld/push:");
  EXPECT_LT(two.find("drawer-open"), two.find("push"));
  EXPECT_LACKS(two, "kettle");
  EXPECT_LACKS(two, "OWN PROGRAM");
  const std::string all = user_of(2);
  EXPECT_HAS(all, "kitchen/kettle");  // other families after the task's own
  EXPECT_LT(all.find("metaworld/push"), all.find("kitchen/kettle"));
  EXPECT_LACKS(all, "OWN PROGRAM");
  EXPECT_LACKS(user_of(3), "another task");
}

TEST(WorldModelOpenai, FewShotForADynamicVariantNeverShowsItsBaseTasksProgram) {
  // metaworld/reach-dynamic is served reach.lua by world_model/reference (docs/dynamic.md): as an
  // example it would hand the model the answer.
  const fs::path programs = temp_dir("programs-dynamic");
  fs::create_directories(programs / "metaworld");
  std::ofstream(programs / "metaworld" / "reach.lua") << "-- BASE PROGRAM of reach\n";
  std::ofstream(programs / "metaworld" / "push.lua") << "-- program of push\n";
  std::ofstream(programs / "metaworld" / "push-dynamic.lua") << "-- program of push-dynamic\n";
  FakeChatServer server;
  for (int i = 0; i < 2; ++i) server.push(FakeChatServer::ok(fenced(kProgram)));
  auto user_of = [&](int index) {
    return json::parse(server.seen()[index].body)["messages"][1]["content"].get<std::string>();
  };
  lwm::ProgramRequest dynamic = request();
  dynamic.task.name = "reach-dynamic";
  ASSERT_TRUE(model(server, {{"programs", programs.string()}, {"few_shot", "5"}})->propose(dynamic).ok);
  const std::string shown = user_of(0);
  EXPECT_LACKS(shown, "BASE PROGRAM");
  EXPECT_LACKS(shown, "metaworld/reach:");
  EXPECT_HAS(shown, "another task, metaworld/push:\n```lua\n-- program of push");
  EXPECT_HAS(shown, "metaworld/push-dynamic:");  // another task's variant is another task
  // The base task itself still sees the variants of other tasks, and never its own program.
  ASSERT_TRUE(model(server, {{"programs", programs.string()}, {"few_shot", "5"}})->propose(request()).ok);
  EXPECT_LACKS(user_of(1), "BASE PROGRAM");
  EXPECT_HAS(user_of(1), "metaworld/push-dynamic:");
}

TEST(WorldModelOpenai, DirectPromptWrapsAJsonWaypointListIntoAProgram) {
  FakeChatServer server;
  server.push(FakeChatServer::ok("Here you go:\n```json\n[[[0.0, 0.6, 0.2], [0.1, 0.7, 0.06], [-0.1, 0.8, 0.2], 0],\n"
                                 " [[-0.1, 0.8, 0.2], [0.1, 0.7, 0.06], [-0.1, 0.8, 0.2], 0.5]]\n```"));
  server.push(FakeChatServer::ok("```lua\n{ {{0.0, 0.6, 0.2}, {0.1, 0.7, 0.06}, {-0.1, 0.8, 0.2}, 0},\n"
                                 "  {{-0.05, 0.7, 0.2}, {0.1, 0.7, 0.06}, {-0.1, 0.8, 0.2}, 0},\n"
                                 "  {{-0.1, 0.8, 0.2}, {0.1, 0.7, 0.06}, {-0.1, 0.8, 0.2}, 1} }\n```"));
  auto wm = model(server, {{"prompt", "direct"}});
  lwm::WorldModelReply a = wm->propose(request());
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_HAS(a.program.source, "function generate_trajectory(init_obj, goal, init_ee, init_gripper)");
  auto cs = codespace();
  lwm::CompileResult ca = cs->compile(a.program, task());
  ASSERT_TRUE(ca.ok()) << ca.feedback << "\n" << a.program.source;
  lwm::CallResult wa = ca.fn->call(state());
  ASSERT_TRUE(wa.ok) << wa.feedback;
  ASSERT_EQ(wa.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(wa.waypoints[1].ee.x(), -0.1);
  EXPECT_DOUBLE_EQ(wa.waypoints[1].gripper, 0.5);
  lwm::WorldModelReply b = wm->propose(request());
  ASSERT_TRUE(b.ok) << b.error;
  lwm::CompileResult cb = cs->compile(b.program, task());
  ASSERT_TRUE(cb.ok()) << cb.feedback;
  lwm::CallResult wb = cb.fn->call(state());
  ASSERT_TRUE(wb.ok) << wb.feedback;
  EXPECT_EQ(wb.waypoints.size(), 3u);
  // The direct prompt asks for the list, not for a program.
  const json body = json::parse(server.seen()[0].body);
  EXPECT_HAS(body["messages"][0]["content"].get<std::string>(), "Lua table literal or a JSON array");
  EXPECT_LACKS(body["messages"][1]["content"].get<std::string>(), "Write generate_trajectory");

  // Replanning in direct mode shows the list the model wrote, not the wrapper.
  server.push(FakeChatServer::ok("```lua\n{ {{0.0, 0.6, 0.2}, {0.1, 0.7, 0.06}, {-0.1, 0.8, 0.2}, 0} }\n```"));
  lwm::ProgramRequest again = request();
  again.previous = &b.program;
  again.feedback = "waypoint 3: gripper closed too early";
  ASSERT_TRUE(wm->propose(again).ok);
  const json replan = json::parse(server.seen()[2].body);
  const std::string shown = replan["messages"][2]["content"];
  EXPECT_HAS(shown, "{-0.05, 0.7, 0.2}");
  EXPECT_LACKS(shown, "function generate_trajectory");
  EXPECT_HAS(replan["messages"][3]["content"].get<std::string>(), "Your waypoint list failed");
}

TEST(WorldModelOpenai, DirectReplyWithoutAListIsAnError) {
  FakeChatServer server;
  server.push(FakeChatServer::ok("The robot should move to the goal."));
  lwm::WorldModelReply r = model(server, {{"prompt", "direct"}})->propose(request());
  EXPECT_FALSE(r.ok);
  EXPECT_HAS(r.error, "the reply contains no waypoint list");
}

// --- configuration errors at configure time ----------------------------------------------------

TEST(WorldModelOpenai, BadParametersFailAtCreationWithTheValidValues) {
  FakeChatServer server;
  try {
    model(server, {{"prompt", "fancy"}});
    ADD_FAILURE() << "no error";
  } catch (const lwm::Error& e) {
    EXPECT_HAS(e.what(), "prompt 'fancy' is not one of: terse, detailed, direct");
  }
  try {
    model(server, {{"cache", "sometimes"}});
    ADD_FAILURE() << "no error";
  } catch (const lwm::Error& e) {
    EXPECT_HAS(e.what(), "not one of: off, read-write, replay-only");
  }
  try {
    model(server, {{"base_url", "ftp://example.org/v1"}});
    ADD_FAILURE() << "no error";
  } catch (const lwm::Error& e) {
    EXPECT_HAS(e.what(), "must start with http:// or https://");
  }
  EXPECT_THROW(model(server, {{"max_retries", "-1"}}), lwm::Error);
  EXPECT_THROW(model(server, {{"temperature", "3"}}), lwm::Error);
  EXPECT_EQ(server.requests(), 0u);  // nothing is sent at configure time
}

TEST(WorldModelOpenai, UnknownPlaceholderInATemplateIsAConfigureError) {
  const fs::path prompts = temp_dir("prompts");
  for (const auto& e : fs::directory_iterator(fs::path(LWM_ASSET_DIR) / "prompts"))
    fs::copy_file(e.path(), prompts / e.path().filename());
  std::ofstream(prompts / "task_terse.txt") << "Task: {{descripton}}\n";
  FakeChatServer server;
  try {
    model(server, {{"prompts", prompts.string()}});
    ADD_FAILURE() << "no error";
  } catch (const lwm::Error& e) {
    EXPECT_HAS(e.what(), (prompts / "task_terse.txt").string());
    EXPECT_HAS(e.what(), "unknown placeholder {{descripton}}; did you mean {{description}}?");
  }
}

// --- the API key stays secret ------------------------------------------------------------------

TEST(WorldModelOpenai, ApiKeyAppearsNowhereButTheAuthorizationHeader) {
  const fs::path cache = temp_dir("secret-cache");
  FakeChatServer server;
  // A hostile or careless endpoint echoes the key back: in an error, then in the reply itself.
  auto echo_error = [](const FakeChatServer::Seen& s) {
    return FakeChatServer::error("Incorrect API key provided: " + s.headers.at("authorization"),
                                 "invalid_request_error", "invalid_api_key");
  };
  auto echo_program = [](const FakeChatServer::Seen& s) {
    return FakeChatServer::chat("```lua\n-- your key: " + s.headers.at("authorization") + "\n" +
                                kProgram + "```");
  };
  server.push({401, "", {}, 0.0, echo_error});
  server.push({500, "", {}, 0.0, echo_error});
  server.push({200, "", {}, 0.0, echo_program});
  auto wm = model(server, {{"cache", "read-write"}, {"cache_dir", cache.string()}});
  lwm::WorldModelReply denied = wm->propose(request());
  EXPECT_FALSE(denied.ok);
  EXPECT_HAS(denied.error, "Incorrect API key provided: Bearer [api key]");
  lwm::WorldModelReply good = wm->propose(request());
  ASSERT_TRUE(good.ok) << good.error;
  EXPECT_EQ(good.llm_calls, 2);
  EXPECT_HAS(good.program.source, "-- your key: Bearer [api key]");

  std::string everything = denied.error + good.error + good.program.source + good.program.origin +
                           wm->label();
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(cache)) {
    everything += e.path().string() + slurp(e.path());
    ++files;
  }
  EXPECT_EQ(files, 1);
  EXPECT_LACKS(everything, kKey);
  EXPECT_LACKS(everything, "SECRET");

  // The server saw the key only in the Authorization header, once per request.
  const std::string log = server.log();
  std::size_t count = 0;
  for (std::size_t at = log.find(kKey); at != std::string::npos; at = log.find(kKey, at + 1)) {
    ++count;
    const std::size_t line = log.rfind("\r\n", at) + 2;
    EXPECT_EQ(log.compare(line, 22, "Authorization: Bearer "), 0) << log.substr(line, 60);
  }
  EXPECT_EQ(count, server.requests());
  EXPECT_EQ(server.requests(), 3u);
}

TEST(WorldModelOpenai, LabelNamesEndpointAndModelButNoKey) {
  FakeChatServer server;
  auto wm = model(server, {{"prompt", "detailed"}, {"few_shot", "1"}});
  const std::string label = wm->label();
  EXPECT_HAS(label, "model 'test-model'");
  EXPECT_HAS(label, server.base_url());
  EXPECT_HAS(label, "prompt detailed, few-shot 1");
  EXPECT_LACKS(label, kKey);
  auto with_user = host().create<lwm::WorldModel>(
      "world_model", "openai", {{"base_url", "https://user:hunter2@llm.example.org/v1/"}, {"cache", "off"}});
  EXPECT_HAS(with_user->label(), "at https://llm.example.org/v1 ");
  EXPECT_LACKS(with_user->label(), "hunter2");
}

// --- the cache: record, replay, misses ---------------------------------------------------------

TEST(WorldModelOpenai, ATruncatedOrNonJsonCacheFileIsNamedInReplayAndReplacedInReadWrite) {
  const fs::path cache = temp_dir("damaged-cache");
  FakeChatServer server;
  server.push(FakeChatServer::ok(fenced(kProgram)));
  auto rw = model(server, {{"cache", "read-write"}, {"cache_dir", cache.string()}});
  ASSERT_TRUE(rw->propose(request()).ok);
  const fs::path file = fs::directory_iterator(cache)->path();
  const std::string whole = slurp(file);
  auto replay = model(server, {{"cache", "replay-only"}, {"cache_dir", cache.string()}});
  for (const std::string& damage : {whole.substr(0, whole.size() / 2), std::string("not json at all")}) {
    std::ofstream(file, std::ios::trunc) << damage;
    lwm::WorldModelReply r = replay->propose(request());
    EXPECT_FALSE(r.ok);
    EXPECT_HAS(r.error, "replay-only cache: the cache file " + file.string() + " is not JSON (truncated or damaged)");
    EXPECT_LACKS(r.error, "cache miss");
  }
  EXPECT_EQ(server.requests(), 1u);  // replay-only never asks
  // Read-write: the damaged entry is a miss; the endpoint answers and its reply replaces the file.
  server.push(FakeChatServer::ok(fenced(kProgram)));
  lwm::WorldModelReply again = rw->propose(request());
  ASSERT_TRUE(again.ok) << again.error;
  EXPECT_EQ(again.llm_calls, 1);
  EXPECT_EQ(slurp(file), whole);
  EXPECT_TRUE(replay->propose(request()).ok);
}

TEST(WorldModelOpenai, ReadWriteThenReplayOnlyWithTheServerStoppedGiveTheSameProgram) {
  const fs::path cache = temp_dir("replay-cache");
  std::string url;
  lwm::WorldModelReply recorded;
  {
    FakeChatServer server;
    url = server.base_url();
    server.push(FakeChatServer::ok("Program:\n" + fenced(kProgram)));
    auto wm = model(server, {{"cache", "read-write"}, {"cache_dir", cache.string()}});
    recorded = wm->propose(request());
    ASSERT_TRUE(recorded.ok) << recorded.error;
    EXPECT_EQ(recorded.llm_calls, 1);
    EXPECT_EQ(recorded.cache_hits, 0);
    // Asked again in read-write mode: answered by the cache, the server is not asked.
    lwm::WorldModelReply again = wm->propose(request());
    ASSERT_TRUE(again.ok) << again.error;
    EXPECT_EQ(again.cache_hits, 1);
    EXPECT_EQ(again.llm_calls, 0);
    EXPECT_EQ(server.requests(), 1u);
  }  // the server stops here

  // One file per exchange, named by its key, holding the request (no key) and the response.
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(cache)) entries.push_back(e.path());
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_TRUE(std::regex_match(entries[0].filename().string(), std::regex("[0-9a-f]{64}\\.json")));
  const json entry = json::parse(slurp(entries[0]));
  EXPECT_EQ(entry["key"].get<std::string>() + ".json", entries[0].filename().string());
  EXPECT_EQ(entry["request"]["base_url"], url);
  EXPECT_EQ(entry["request"]["model"], "test-model");
  EXPECT_EQ(entry["request"]["messages"].size(), 2u);
  EXPECT_EQ(entry["response"]["choices"][0]["message"]["content"], "Program:\n" + fenced(kProgram));
  EXPECT_HAS(recorded.program.origin, entry["key"].get<std::string>().substr(0, 16));

  auto replay = host().create<lwm::WorldModel>(
      "world_model", "openai",
      {{"base_url", url}, {"model", "test-model"}, {"api_key_env", kKeyEnv},
       {"cache", "replay-only"}, {"cache_dir", cache.string()}});
  lwm::WorldModelReply replayed = replay->propose(request());
  ASSERT_TRUE(replayed.ok) << replayed.error;
  EXPECT_EQ(replayed.program.source, recorded.program.source);
  EXPECT_EQ(replayed.program.origin, recorded.program.origin);
  EXPECT_EQ(replayed.llm_calls, 0);
  EXPECT_EQ(replayed.cache_hits, 1);

  // A request that was never recorded: a miss names the key and the start of the user message.
  lwm::ProgramRequest other = request();
  other.task.description = "Push the puck to the goal along the table.";
  lwm::WorldModelReply miss = replay->propose(other);
  EXPECT_FALSE(miss.ok);
  EXPECT_EQ(miss.llm_calls, 0);
  EXPECT_HAS(miss.error, "replay-only cache miss: no exchange ");
  EXPECT_TRUE(std::regex_search(miss.error, std::regex("exchange [0-9a-f]{64} in ")));
  EXPECT_HAS(miss.error, "the last user message begins \"Task (metaworld/reach): Push the puck to the goal");
  EXPECT_HAS(miss.error, cache.string());
  // Sampling parameters are part of the key too.
  auto warmer = host().create<lwm::WorldModel>(
      "world_model", "openai",
      {{"base_url", url}, {"model", "test-model"}, {"temperature", "0.7"},
       {"cache", "replay-only"}, {"cache_dir", cache.string()}});
  EXPECT_FALSE(warmer->propose(request()).ok);
}

TEST(WorldModelOpenai, FailedExchangesAreNotCachedAndOffStoresNothing) {
  const fs::path cache = temp_dir("failed-cache");
  FakeChatServer server;
  server.push({401, FakeChatServer::error("no", "invalid_request_error", "invalid_api_key"), {}, 0.0, {}});
  server.push(FakeChatServer::ok(fenced(kProgram)));
  ASSERT_FALSE(model(server, {{"cache", "read-write"}, {"cache_dir", cache.string()}})->propose(request()).ok);
  EXPECT_TRUE(fs::is_empty(cache));
  ASSERT_TRUE(model(server, {{"cache", "off"}, {"cache_dir", cache.string()}})->propose(request()).ok);
  EXPECT_TRUE(fs::is_empty(cache));
}
