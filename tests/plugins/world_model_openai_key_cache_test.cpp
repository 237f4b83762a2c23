// world_model/openai against a scripted local server: the API key's secrecy, and record and
// replay through the cache (damaged cache files, failed exchanges, cache off).
#include "world_model_openai_support.hpp"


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
