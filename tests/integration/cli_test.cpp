// The `lwm` command as a user runs it: listing, a full run, determinism of result files, and
// config errors that name the file, the line and the closest correct name.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <sys/resource.h>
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
                        "max_step (double (0, inf), default \"0.01\")", "action:", "newton", "family:",
                        "metaworld", "lib/lwm/plugins/lwm_action_newton.so"})
    EXPECT_NE(c.out.find(s), std::string::npos) << s << "\n" << c.out;
  Cmd v = run_lwm("plugins --verbose");
  EXPECT_NE(v.out.find("plugin search path (in order)"), std::string::npos) << v.out;
}

TEST(Cli, TasksListsReach) {
  Cmd c = run_lwm("tasks");
  ASSERT_EQ(c.rc, 0) << c.out;
  EXPECT_NE(c.out.find("metaworld/reach\n"), std::string::npos) << c.out;
  // and, after the tasks, the families' task sets with their tasks
  const std::size_t sets = c.out.find("task sets (");
  ASSERT_NE(sets, std::string::npos) << c.out;
  EXPECT_NE(c.out.find("  metaworld/mt10: ", sets), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("peg-insert-side window-open window-close\n", sets), std::string::npos) << c.out;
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

TEST(Cli, NumericOptionsOutOfRangeAreClearErrorsAndWriteNothing) {
  const fs::path out = scratch_dir("cli", "ranges") / "out";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run --task metaworld/reach --episodes -1", "--episodes: '-1' is not a number of episodes"},
      {"run --task metaworld/reach --episodes 0", "--episodes: '0' is not a number of episodes (a whole number from 1"},
      {"run --task metaworld/reach --episodes 2.5", "--episodes: '2.5' is not a number of episodes"},
      {"run --task metaworld/reach --episodes 3000000000", "--episodes: '3000000000' is not a number of episodes"},
      {"run --task metaworld/reach --seed -1", "--seed: '-1' is not a seed (a whole number from 0"},
      {"run --task metaworld/reach --set run.episodes=0", "--set: run.episodes: '0' is out of range: must be at least 1"},
      {"batch quick --jobs 0", "--jobs: '0' is not a number of worker processes"},
      {"batch quick --jobs -2 --list", "--jobs: '-2' is not a number of worker processes"}};
  for (const auto& [args, message] : cases) {
    Cmd c = run_lwm(args + " --out " + out.string());
    EXPECT_EQ(c.rc, 1) << args << "\n" << c.out;
    EXPECT_NE(c.out.find("lwm: error: " + message), std::string::npos) << args << "\n" << c.out;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

TEST(Cli, AValueAPluginRefusesNamesTheFileLineAndKey) {
  // Range errors (the host checks the declared ranges) and values a factory refuses carry the
  // same location as the other configuration errors.
  const fs::path dir = scratch_dir("cli", "refused");
  const std::string step = pipeline_with("max_step=\"0.01\"", "max_step=\"-0.01\"");
  std::ofstream(dir / "step.xml") << step;
  Cmd a = run_lwm("run --task metaworld/reach --pipeline " + (dir / "step.xml").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(a.rc, 1);
  EXPECT_NE(a.out.find((dir / "step.xml").string() + ":" + std::to_string(line_of(step, "max_step")) +
                       ": upsample.max_step: plugin upsample/linear parameter 'max_step' (double): -0.01 is "
                       "outside (0, inf)"),
            std::string::npos)
      << a.out;
  const std::string memory = pipeline_with("plugin=\"lua\"", "plugin=\"lua\" memory_mb=\"-5\"");
  std::ofstream(dir / "memory.xml") << memory;
  Cmd b = run_lwm("run --task metaworld/reach --pipeline " + (dir / "memory.xml").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(b.rc, 1);
  EXPECT_NE(b.out.find((dir / "memory.xml").string() + ":" + std::to_string(line_of(memory, "memory_mb")) +
                       ": codespace.memory_mb: plugin codespace/lua parameter 'memory_mb' (int): -5 is outside "
                       "[1, 4096]"),
            std::string::npos)
      << b.out;
  Cmd c = run_lwm("run --task metaworld/reach --set action.iterations=0 --out " + (dir / "o").string());
  EXPECT_EQ(c.rc, 1);
  EXPECT_NE(c.out.find("--set: action.iterations: plugin action/newton parameter 'iterations' (int): 0 is outside "
                       "[1, 1000]"),
            std::string::npos)
      << c.out;
  // A rule no range can state, checked by the factory: the OMPL planner's name.
  Cmd d = run_lwm("run --task metaworld/reach-wall --pipeline lwm-feedback --set replan.planner=PRN --out " +
                  (dir / "o").string());
  EXPECT_EQ(d.rc, 1);
  EXPECT_NE(d.out.find("--set: replan.planner: plugin replan/ompl refused the value: unknown OMPL planner 'PRN'"),
            std::string::npos)
      << d.out;
  EXPECT_FALSE(fs::exists(dir / "o" / "result.json"));
}

TEST(Cli, AFeedbackStageThatCannotWatchTheTaskStopsTheRunBeforeAnyEpisode) {
  // feedback/fcl's prepare() (configure time) refuses what begin_episode used to throw in every
  // episode: a sweep through a task without physics (family/bare, a test plugin), a gripper body
  // the scene lacks.
  const fs::path dir = scratch_dir("cli", "feedback");
  const std::string pipeline = std::string(LWM_CONFIG_DIR) + "/pipelines/lwm-feedback.xml";
  Cmd bare = run_lwm("--plugin-path " LWM_TEST_PLUGIN_DIR " run --task bare/point --pipeline " + pipeline +
                     " --out " + (dir / "bare").string());
  EXPECT_EQ(bare.rc, 1) << bare.out;
  EXPECT_NE(bare.out.find("lwm: error: " + pipeline + ":" + std::to_string(line_of(read_text(pipeline), "\"fcl\"")) +
                          ": feedback.sweep: plugin feedback/fcl: task bare/point has no physics world to sweep the "
                          "gripper through (set feedback.sweep=false to watch execution only)"),
            std::string::npos)
      << bare.out;
  EXPECT_FALSE(fs::exists(dir / "bare" / "result.json"));
  Cmd body = run_lwm("run --task metaworld/reach --pipeline lwm-feedback --set feedback.gripper_bodies=rightclaw,claw "
                     "--out " + (dir / "body").string());
  EXPECT_EQ(body.rc, 1) << body.out;
  EXPECT_NE(body.out.find("feedback/fcl: task metaworld/reach: gripper body 'claw' is not a body of scene"),
            std::string::npos)
      << body.out;
  EXPECT_FALSE(fs::exists(dir / "body" / "result.json"));
  // Watching execution only needs no physics: the run goes ahead (the program is another matter).
  Cmd watch = run_lwm("--plugin-path " LWM_TEST_PLUGIN_DIR " run --task bare/point --pipeline " + pipeline +
                      " --set feedback.sweep=false --episodes 1 --out " + (dir / "watch").string());
  EXPECT_TRUE(fs::exists(dir / "watch" / "result.json")) << watch.out;
}

TEST(Cli, AnUpsamplerThatBreaksItsContractFailsItsEpisodesNamingIt) {
  const fs::path out = scratch_dir("cli", "off-waypoints");
  Cmd c = run_lwm("--plugin-path " LWM_TEST_PLUGIN_DIR " run --task metaworld/reach --stage upsample=off_waypoints "
                  "--episodes 2 --out " + out.string());
  ASSERT_TRUE(fs::exists(out / "result.json")) << c.out;
  const json r = read_json(out / "result.json");
  ASSERT_EQ(r["episodes"].size(), 2u);
  for (const json& e : r["episodes"]) {
    EXPECT_EQ(e["status"], "stage_error");
    const std::string why = e["feedback"];
    EXPECT_NE(why.find("plugin upsample/off_waypoints ("), std::string::npos) << why;
    EXPECT_NE(why.find("broke the upsampler's contract"), std::string::npos) << why;
  }
}

TEST(Cli, AResultThatDoesNotFitIsAClearErrorWithNothingHalfWritten) {
  // RLIMIT_FSIZE stands in for a full disk (no root, no mount): the 0.8 kB pipeline.xml fits,
  // result.json does not. lwm ignores SIGXFSZ, so the write fails and says so.
  const fs::path out = scratch_dir("cli", "full") / "out";
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 2048;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::signal(SIGXFSZ, SIG_IGN);  // this process's log file is small, but to be sure
  const int rc = run_lwm("run --task metaworld/reach --episodes 2 --out " + out.string(), out.parent_path() / "log");
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &saved), 0);
  const std::string log = read_text(out.parent_path() / "log");
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("lwm: error: cannot write " + (out / "result.json").string() + ": write: File too large"),
            std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(out / "result.json"));
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(out)) files.push_back(e.path().filename().string());
  EXPECT_EQ(files, std::vector<std::string>{"pipeline.xml"}) << "a temporary was left behind";
}
