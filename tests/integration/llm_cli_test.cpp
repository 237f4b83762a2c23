// `lwm run --stage world_model=openai` as a user runs it, against a scripted local
// chat-completions server: recorded in read-write mode, then replayed in replay-only mode with the
// server stopped. The two result files agree except for timestamps, wall times, the cache mode in
// the effective configuration and the call/hit counters.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"
#include "support/fake_chat_server.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;
using lwm_test::FakeChatServer;
using namespace lwm_test;

namespace {

constexpr const char* kKeyEnv = "LWM_TEST_OPENAI_KEY";
constexpr const char* kKey = "sk-test-CLI-SECRET-77c1d0";

/// Replaces every occurrence of `from` in every string of `j`.
void replace_text(json& j, const std::string& from, const std::string& to) {
  if (j.is_string()) {
    std::string s = j.get<std::string>();
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
    j = s;
  } else if (j.is_object() || j.is_array()) {
    for (auto& v : j) replace_text(v, from, to);
  }
}

std::string run_args(const std::string& url, const fs::path& cache, const std::string& mode,
                     const fs::path& out) {
  return "run --task metaworld/reach --episodes 2 --seed 3 --stage world_model=openai"
         " --set world_model.base_url=" + url + " --set world_model.model=test-model"
         " --set world_model.api_key_env=" + kKeyEnv + " --set world_model.cache=" + mode +
         " --set world_model.cache_dir=" + cache.string() + " --out " + out.string();
}

}  // namespace

TEST(LlmCli, RecordThenReplayWithTheServerStoppedGivesTheSameResult) {
  ::setenv(kKeyEnv, kKey, 1);
  for (const char* v : {"http_proxy", "https_proxy", "HTTP_PROXY", "HTTPS_PROXY", "ALL_PROXY", "all_proxy"})
    ::unsetenv(v);
  const std::string program = read_text(fs::path(LWM_ASSET_DIR) / "programs" / "metaworld" / "reach.lua");
  ASSERT_FALSE(program.empty());
  const fs::path cache = scratch_dir("llm-cli", "cache"), a = scratch_dir("llm-cli", "record"), b = scratch_dir("llm-cli", "replay"),
                 c = scratch_dir("llm-cli", "miss");

  std::string url;
  Cmd record;
  {
    FakeChatServer server;
    url = server.base_url();
    server.push(FakeChatServer::ok("Here is a program that moves straight to the goal:\n```lua\n" +
                                   program + "```\n"));
    record = run_lwm(run_args(url, cache, "read-write", a));
    ASSERT_EQ(record.rc, 0) << record.out;
    EXPECT_EQ(server.requests(), 1u);
    ASSERT_GE(server.requests(), 1u);
    const json sent = json::parse(server.seen()[0].body);
    EXPECT_NE(sent["messages"][1]["content"].get<std::string>().find("Task (metaworld/reach)"),
              std::string::npos);
  }  // the server stops: nothing listens on its port any more
  EXPECT_NE(record.out.find("world model: openai-compatible LLM: model 'test-model' at " + url),
            std::string::npos) << record.out;

  Cmd replay = run_lwm(run_args(url, cache, "replay-only", b));
  ASSERT_EQ(replay.rc, 0) << replay.out;

  json ja = json::parse(read_text(a / "result.json")), jb = json::parse(read_text(b / "result.json"));
  ASSERT_TRUE(ja["program"]["ok"].get<bool>()) << ja["program"].dump(1);
  EXPECT_EQ(ja["program"]["source"], program);
  EXPECT_EQ(ja["program"]["llm_calls"], 1);
  EXPECT_EQ(ja["program"]["cache_hits"], 0);
  EXPECT_EQ(jb["program"]["llm_calls"], 0);
  EXPECT_EQ(jb["program"]["cache_hits"], 1);
  EXPECT_EQ(ja["episodes"].size(), 2u);
  EXPECT_FALSE(ja["episodes"][0]["executed"].empty());

  strip_times(ja);
  strip_times(jb);
  for (json* j : {&ja, &jb}) {
    (*j)["program"].erase("llm_calls");
    (*j)["program"].erase("cache_hits");
    replace_text(*j, "replay-only", "read-write");  // the one configuration difference
  }
  EXPECT_EQ(ja.dump(1), jb.dump(1));

  // The key is in no output: console, result files, cache.
  std::string everything = record.out + replay.out + read_text(a / "result.json") +
                           read_text(a / "pipeline.xml") + read_text(b / "result.json");
  for (const auto& e : fs::recursive_directory_iterator(cache)) everything += read_text(e.path());
  EXPECT_EQ(everything.find(kKey), std::string::npos);

  // Replay-only with something never recorded: the run reports the miss, it does not crash.
  Cmd miss = run_lwm(run_args(url, cache, "replay-only", c) + " --set world_model.prompt=detailed");
  EXPECT_NE(miss.out.find("replay-only cache miss"), std::string::npos) << miss.out;
  const json jc = json::parse(read_text(c / "result.json"));
  EXPECT_FALSE(jc["program"]["ok"].get<bool>());
  EXPECT_NE(jc["program"]["error"].get<std::string>().find("the last user message begins \"Task (metaworld/reach)"),
            std::string::npos) << jc["program"]["error"];
}
