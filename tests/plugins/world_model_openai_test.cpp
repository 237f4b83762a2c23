// world_model/openai against a scripted local chat-completions server (no network): programs in
// every reply form, every bad reply, retries and their limits, timeouts, and bad parameters.
// Each case ends in its documented outcome: a program, a retry, or a clear error. The prompts are
// in world_model_openai_prompt_test.cpp, the key and the cache in world_model_openai_key_cache_test.cpp.
#include "world_model_openai_support.hpp"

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
  lwm::WorldModelReply r = model(server, {{"timeout_s", "0.4"}})->propose(request());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.llm_calls, 2) << "the first reply, a good one, came after the timeout";
}

TEST(WorldModelOpenai, SlowReplyWithoutRetriesIsAClearTimeout) {
  FakeChatServer server;
  server.push({200, FakeChatServer::chat(fenced(kProgram)), {}, 3.0, {}});
  lwm::WorldModelReply r = model(server, {{"timeout_s", "0.4"}, {"max_retries", "0"}})->propose(request());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.llm_calls, 1);
  EXPECT_HAS(r.error, "timed out");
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

// --- configuration errors at configure time ----------------------------------------------------

TEST(WorldModelOpenai, BadParametersFailAtCreationWithTheValidValues) {
  FakeChatServer server;
  try {
    model(server, {{"prompt", "fancy"}});
    ADD_FAILURE() << "no error";
  } catch (const lwm::Error& e) {
    EXPECT_HAS(e.what(), "parameter 'prompt' (string): 'fancy' is not one of terse, detailed, direct");
  }
  try {
    model(server, {{"cache", "sometimes"}});
    ADD_FAILURE() << "no error";
  } catch (const lwm::Error& e) {
    EXPECT_HAS(e.what(), "'sometimes' is not one of off, read-write, replay-only");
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