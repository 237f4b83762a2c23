// The `lwm` command as a user runs it: listing, a full run, determinism of result files, and
// config errors that name the file, the line and the closest correct name.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;
using namespace lwm_test;

namespace {

std::string pipeline_with(const std::string& from, const std::string& to) {
  std::ifstream in(std::string(LWM_CONFIG_DIR) + "/pipelines/lwm.xml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  auto at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, from.size(), to);
  return text;
}

int line_of(const std::string& text, const std::string& needle) {
  auto at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

}  // namespace

TEST(Cli, PluginsListsKindNameVersionPathAndParameters) {
  Cmd c = run_lwm("plugins");
  ASSERT_EQ(c.rc, 0) << c.out;
  for (const char* s : {"world_model:", "reference 1.0.0", "codespace:", "lua", "upsample:",
                        "max_step (double, default \"0.01\")", "action:", "newton", "family:",
                        "metaworld", "lib/lwm/plugins/lwm_action_newton.so"})
    EXPECT_NE(c.out.find(s), std::string::npos) << s << "\n" << c.out;
  Cmd v = run_lwm("plugins --verbose");
  EXPECT_NE(v.out.find("plugin search path (in order)"), std::string::npos) << v.out;
}

TEST(Cli, TasksListsReach) {
  Cmd c = run_lwm("tasks");
  ASSERT_EQ(c.rc, 0) << c.out;
  EXPECT_NE(c.out.find("metaworld/reach\n"), std::string::npos) << c.out;
}

TEST(Cli, SameSeedGivesIdenticalResultFiles) {
  fs::path a = scratch_dir("cli", "a"), b = scratch_dir("cli", "b");
  Cmd ra = run_lwm("run --task metaworld/reach --episodes 3 --seed 5 --out " + a.string());
  Cmd rb = run_lwm("run --task metaworld/reach --episodes 3 --seed 5 --out " + b.string());
  ASSERT_EQ(ra.rc, 0) << ra.out;
  ASSERT_EQ(rb.rc, 0) << rb.out;
  EXPECT_NE(ra.out.find("| metaworld/reach | lwm | 3 |"), std::string::npos) << ra.out;
  json ja = read_json(a / "result.json"), jb = read_json(b / "result.json");
  EXPECT_EQ(ja["unit"]["seed"], 5);
  EXPECT_EQ(ja["episodes"].size(), 3u);
  EXPECT_FALSE(ja["episodes"][0]["executed"].empty());
  strip_times(ja);
  strip_times(jb);
  EXPECT_EQ(ja.dump(), jb.dump());
  // A different seed gives different episodes.
  fs::path c = scratch_dir("cli", "c");
  ASSERT_EQ(run_lwm("run --task metaworld/reach --episodes 3 --seed 6 --out " + c.string()).rc, 0);
  json jc = read_json(c / "result.json");
  EXPECT_NE(jc["episodes"][0]["goal"], read_json(a / "result.json")["episodes"][0]["goal"]);
  // The effective, merged config is written next to the result and loads again.
  EXPECT_TRUE(fs::exists(a / "pipeline.xml"));
  fs::path d = scratch_dir("cli", "d");
  Cmd again = run_lwm("run --pipeline " + (a / "pipeline.xml").string() + " --out " + d.string());
  ASSERT_EQ(again.rc, 0) << again.out;
  json jd = read_json(d / "result.json");
  strip_times(jd);
  EXPECT_EQ(jd["episodes"].dump(), ja["episodes"].dump());
}

TEST(Cli, MisspeltPluginExitsNonZeroWithFileLineAndClosest) {
  std::string text = pipeline_with("plugin=\"newton\"", "plugin=\"newtonn\"");
  fs::path p = scratch_dir("cli", "bad") / "bad.xml";
  std::ofstream(p) << text;
  Cmd c = run_lwm("run --task metaworld/reach --pipeline " + p.string());
  EXPECT_NE(c.rc, 0);
  const std::string where = p.string() + ":" + std::to_string(line_of(text, "newtonn")) + ": action.plugin";
  EXPECT_NE(c.out.find(where), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("did you mean 'newton'?"), std::string::npos) << c.out;
}

TEST(Cli, UnknownParameterExitsNonZeroWithFileLineAndClosest) {
  std::string text = pipeline_with("max_step=", "max_setp=");
  fs::path p = scratch_dir("cli", "badkey") / "badkey.xml";
  std::ofstream(p) << text;
  Cmd c = run_lwm("run --task metaworld/reach --pipeline " + p.string());
  EXPECT_NE(c.rc, 0);
  const std::string where = p.string() + ":" + std::to_string(line_of(text, "max_setp")) + ": upsample.max_setp";
  EXPECT_NE(c.out.find(where), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("did you mean 'max_step'?"), std::string::npos) << c.out;
}

TEST(Cli, UnknownTaskAndFamilyAreClearErrors) {
  Cmd c = run_lwm("run --task metaworld/reahc --episodes 1");
  EXPECT_NE(c.rc, 0);
  EXPECT_NE(c.out.find("reach"), std::string::npos) << c.out;
  Cmd f = run_lwm("run --task metawrold/reach --episodes 1");
  EXPECT_NE(f.rc, 0);
  EXPECT_NE(f.out.find("did you mean 'metaworld'"), std::string::npos) << f.out;
}
