// `lwm batch` as a job runner: crash isolation, resumption after SIGKILL, and sharding, each
// compared against an unbroken, unsharded run of the same experiment.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;
using namespace lwm_test;

namespace {

/// Every unit's result below a batch folder, keyed by its folder, without timestamps and times.
std::map<std::string, std::string> results(const fs::path& batch) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(batch))
    if (e.path().filename() == "result.json") {
      json j = json::parse(read_text(e.path()));
      strip_times(j);
      j.erase("effective_pipeline");  // names the pipeline file's folder
      j.erase("pipeline_file");
      out[fs::relative(e.path().parent_path(), batch).string()] = j.dump();
    }
  return out;
}

fs::path experiment(const fs::path& dir, int seeds, int episodes, const std::string& extra = "") {
  fs::path p = dir / "exp.xml";
  std::ofstream(p) << "<experiment name=\"t\">\n  <task name=\"metaworld/reach\"/>\n  <pipeline name=\"lwm\"/>\n" << extra
                   << "  <seeds first=\"0\" count=\"" << seeds << "\"/>\n  <set key=\"run.episodes\" value=\""
                   << episodes << "\"/>\n</experiment>\n";
  return p;
}

}  // namespace

TEST(Batch, CrashingUnitIsRecordedAndTheOthersFinish) {
  fs::path dir = scratch_dir("batch", "crash");
  std::ofstream(dir / "crash.xml") << "<pipeline name=\"crash\">\n  <world_model plugin=\"crashing\"/>\n"
                                      "  <codespace plugin=\"lua\"/>\n  <upsample plugin=\"linear\"/>\n"
                                      "  <action plugin=\"newton\"/>\n</pipeline>\n";
  fs::path exp = experiment(dir, 2, 2, "  <pipeline name=\"crash.xml\"/>\n");
  int rc = run_lwm("--plugin-path " LWM_PLUGIN_DIR " --plugin-path " LWM_TEST_PLUGIN_DIR " batch " + exp.string() +
                   " -j 2 --out " + (dir / "out").string(), dir / "log");
  EXPECT_EQ(rc, 3) << read_text(dir / "log");  // finished, but not every unit succeeded
  json st = json::parse(read_text(dir / "out/metaworld-reach/crash/seed-0/status.json"));
  EXPECT_EQ(st["status"], "crashed");
  EXPECT_NE(st["detail"].get<std::string>().find("signal 11"), std::string::npos) << st.dump();
  EXPECT_FALSE(fs::exists(dir / "out/metaworld-reach/crash/seed-0/result.json"));
  EXPECT_TRUE(fs::exists(dir / "out/metaworld-reach/lwm/seed-0/result.json"));
  EXPECT_TRUE(fs::exists(dir / "out/metaworld-reach/lwm/seed-1/result.json"));
  std::string report = read_text(dir / "out/report.md");
  EXPECT_NE(report.find("| metaworld/reach | crash | 0 (+2 failed)"), std::string::npos) << report;
}

TEST(Batch, SigkillMidwayThenRerunRedoesNothingAndMatchesAnUnbrokenRun) {
  fs::path dir = scratch_dir("batch", "kill");
  fs::path exp = experiment(dir, 6, 12);
  fs::path out = dir / "out";
  // Start the batch, kill it hard once two units are complete.
  pid_t pid = ::fork();
  if (pid == 0) {
    std::string o = out.string(), e = exp.string();
    ::execl(LWM_BIN_DIR "/lwm", "lwm", "batch", e.c_str(), "-j", "1", "--out", o.c_str(), (char*)nullptr);
    ::_exit(127);
  }
  auto complete = [&] {
    int n = 0;
    if (fs::exists(out))
      for (const auto& e : fs::recursive_directory_iterator(out)) n += e.path().filename() == "result.json";
    return n;
  };
  // Poll for up to 5 minutes: a loaded machine (ctest -j, other builds) makes units slow.
  for (int i = 0; i < 15000 && complete() < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a worker would still be writing now
  const int before = complete();
  ASSERT_GE(before, 2);
  ASSERT_LT(before, 6) << "the batch finished before it could be killed; make units longer";
  std::map<std::string, fs::file_time_type> stamps;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().filename() == "result.json") stamps[e.path().string()] = fs::last_write_time(e.path());
  EXPECT_EQ(complete(), before) << "a worker outlived its batch";

  ASSERT_EQ(run_lwm("batch " + exp.string() + " -j 2 --out " + out.string(), dir / "log2"), 0) << read_text(dir / "log2");
  for (const auto& [file, t] : stamps) EXPECT_EQ(fs::last_write_time(file), t) << file << " was redone";
  ASSERT_EQ(run_lwm("batch " + exp.string() + " -j 2 --out " + (dir / "unbroken").string(), dir / "log3"), 0);
  auto resumed = results(out), unbroken = results(dir / "unbroken");
  EXPECT_EQ(resumed.size(), 6u);
  EXPECT_EQ(resumed, unbroken);
}

TEST(Batch, ShardsTogetherEqualTheUnshardedBatch) {
  fs::path dir = scratch_dir("batch", "shard");
  fs::path exp = experiment(dir, 5, 3);
  ASSERT_EQ(run_lwm("batch " + exp.string() + " --shard 0/2 --out " + (dir / "sharded").string(), dir / "a"), 0);
  auto first = results(dir / "sharded");
  EXPECT_EQ(first.size(), 3u);  // units 0, 2, 4
  ASSERT_EQ(run_lwm("batch " + exp.string() + " --shard 1/2 --out " + (dir / "sharded").string(), dir / "b"), 0);
  ASSERT_EQ(run_lwm("batch " + exp.string() + " --out " + (dir / "whole").string(), dir / "c"), 0);
  EXPECT_EQ(results(dir / "sharded"), results(dir / "whole"));
  EXPECT_EQ(read_text(dir / "sharded/report.csv").substr(0, 200).find("metaworld/reach,lwm,5,0"),
            read_text(dir / "whole/report.csv").substr(0, 200).find("metaworld/reach,lwm,5,0"));
}

TEST(Batch, MpiRanksTogetherEqualTheUnshardedBatch) {
#ifndef LWM_HAVE_MPI
  GTEST_SKIP() << "built without MPI";
#else
  fs::path dir = scratch_dir("batch", "mpi");
  fs::path exp = experiment(dir, 5, 3);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);  // CI runs as root
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  std::string cmd = "mpirun -np 2 --oversubscribe " LWM_BIN_DIR "/lwm batch " + exp.string() + " --mpi --out " +
                    (dir / "mpi").string() + " > " + (dir / "log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_text(dir / "log");
  EXPECT_NE(read_text(dir / "log").find("rank 1 of 2"), std::string::npos) << read_text(dir / "log");
  ASSERT_EQ(run_lwm("batch " + exp.string() + " --out " + (dir / "whole").string(), dir / "c"), 0);
  EXPECT_EQ(results(dir / "mpi"), results(dir / "whole"));
  EXPECT_TRUE(fs::exists(dir / "mpi" / "report.md"));
#endif
}

TEST(Batch, TaskPatternsExpandToEveryMatchingTask) {
  fs::path dir = scratch_dir("batch", "pattern");
  std::ofstream(dir / "p.xml") << "<experiment>\n  <task name=\"*/*\"/>\n  <task name=\"metaworld/reach\"/>\n"
                                  "  <pipeline name=\"lwm\"/>\n  <seeds list=\"3 9\"/>\n</experiment>\n";
  ASSERT_EQ(run_lwm("batch " + (dir / "p.xml").string() + " --list --out " + (dir / "out").string(), dir / "log"), 0);
  std::string list = read_text(dir / "log");
  EXPECT_NE(list.find("metaworld/reach"), std::string::npos) << list;
  EXPECT_NE(list.find("seed 9"), std::string::npos) << list;
  // Matched by both patterns, listed once per seed; nothing ran.
  std::size_t n = 0;
  for (auto at = list.find("metaworld/reach "); at != std::string::npos; at = list.find("metaworld/reach ", at + 1)) ++n;
  EXPECT_EQ(n, 2u) << list;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Batch, ATaskSetExpandsToItsTasksInOrder) {
  // <task set="metaworld/mt10"/> (or the set's bare name, which one family has) is Meta-World's
  // MT10 in the set's order; a task it already holds is listed once.
  fs::path dir = scratch_dir("batch", "taskset");
  const std::string mt10[] = {"reach", "push", "pick-place", "door-open", "drawer-open", "drawer-close",
                              "button-press-topdown", "peg-insert-side", "window-open", "window-close"};
  for (const char* set : {"metaworld/mt10", "mt10"}) {
    std::ofstream(dir / "s.xml") << "<experiment>\n  <task set=\"" << set << "\"/>\n  <task name=\"metaworld/push\"/>\n"
                                    "  <pipeline name=\"lwm\"/>\n</experiment>\n";
    ASSERT_EQ(run_lwm("batch " + (dir / "s.xml").string() + " --list --out " + (dir / "out").string(), dir / "log"), 0);
    const std::string list = read_text(dir / "log");
    std::size_t at = 0;
    for (const auto& t : mt10) {
      const std::size_t next = list.find("metaworld/" + t + " ", at);
      ASSERT_NE(next, std::string::npos) << t << " in order\n" << list;
      at = next;
    }
    std::size_t n = 0;
    for (auto p = list.find("metaworld/"); p != std::string::npos; p = list.find("metaworld/", p + 1)) ++n;
    EXPECT_EQ(n, 10u) << list;
  }
  // An unknown set and a <task> with both or neither attribute are errors naming file, line and key.
  std::ofstream(dir / "bad.xml") << "<experiment>\n  <pipeline name=\"lwm\"/>\n  <task set=\"metaworld/mt01\"/>\n</experiment>\n";
  EXPECT_NE(run_lwm("batch " + (dir / "bad.xml").string(), dir / "log2"), 0);
  const std::string bad = read_text(dir / "log2");
  EXPECT_NE(bad.find("bad.xml:3: task.set: no family has the task set 'metaworld/mt01'; did you mean 'metaworld/mt10'?"),
            std::string::npos) << bad;
  std::ofstream(dir / "both.xml") << "<experiment>\n  <task name=\"metaworld/reach\" set=\"mt10\"/>\n"
                                     "  <pipeline name=\"lwm\"/>\n</experiment>\n";
  EXPECT_NE(run_lwm("batch " + (dir / "both.xml").string(), dir / "log3"), 0);
  EXPECT_NE(read_text(dir / "log3").find("both.xml:2: task.set: <task> needs one of name="), std::string::npos)
      << read_text(dir / "log3");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Batch, ASetNamingPipelinesOrTasksAppliesToTheirUnitsOnly) {
  fs::path dir = scratch_dir("batch", "scoped-set");
  fs::copy_file(fs::path(LWM_CONFIG_DIR) / "pipelines/lwm.xml", dir / "lwm-copy.xml", fs::copy_options::overwrite_existing);
  const fs::path exp = dir / "exp.xml";
  std::ofstream(exp) << "<experiment>\n  <task name=\"metaworld/reach\"/>\n  <task name=\"metaworld/push\"/>\n"
                        "  <pipeline name=\"lwm\"/>\n  <pipeline name=\"lwm-copy.xml\"/>\n"
                        "  <set key=\"run.episodes\" value=\"2\"/>\n"
                        "  <set key=\"run.episodes\" value=\"3\" pipeline=\"lwm-copy.xml\"/>\n"
                        "  <set key=\"run.episodes\" value=\"1\" pipeline=\"lwm\" task=\"metaworld/push\"/>\n</experiment>\n";
  ASSERT_EQ(run_lwm("batch " + exp.string() + " -j 2 --out " + (dir / "out").string(), dir / "log"), 0) << read_text(dir / "log");
  // A scoped set comes after run.episodes=2 and overrides it for its units alone.
  auto episodes = [&](const std::string& unit) {
    return json::parse(read_text(dir / "out" / unit / "seed-0/result.json"))["summary"]["episodes"].get<int>();
  };
  EXPECT_EQ(episodes("metaworld-reach/lwm"), 2);
  EXPECT_EQ(episodes("metaworld-reach/lwm-copy"), 3);
  EXPECT_EQ(episodes("metaworld-push/lwm"), 1);
  EXPECT_EQ(episodes("metaworld-push/lwm-copy"), 3);
  // A pipeline or a task the experiment does not run is an error that names the file, line and key.
  std::ofstream(dir / "bad.xml") << "<experiment>\n  <task name=\"metaworld/reach\"/>\n  <pipeline name=\"lwm\"/>\n"
                                    "  <set key=\"learner.utd\" value=\"2\" pipeline=\"lwm-dop\"/>\n</experiment>\n";
  EXPECT_NE(run_lwm("batch " + (dir / "bad.xml").string(), dir / "log2"), 0);
  EXPECT_NE(read_text(dir / "log2").find("bad.xml:4: set.pipeline: 'lwm-dop' is not one of the experiment's pipelines"),
            std::string::npos)
      << read_text(dir / "log2");
  std::ofstream(dir / "bad2.xml") << "<experiment>\n  <task name=\"metaworld/*\"/>\n  <pipeline name=\"lwm\"/>\n"
                                     "  <set key=\"run.episodes\" value=\"2\" task=\"metaworld/psuh\"/>\n</experiment>\n";
  EXPECT_NE(run_lwm("batch " + (dir / "bad2.xml").string() + " --list", dir / "log3"), 0);
  EXPECT_NE(read_text(dir / "log3").find("bad2.xml:4: set.task: 'metaworld/psuh' is not one of the experiment's tasks; "
                                         "did you mean 'metaworld/push'?"),
            std::string::npos)
      << read_text(dir / "log3");
}

TEST(Batch, AFolderOfAnotherExperimentIsRefusedBeforeAnythingIsWritten) {
  const fs::path dir = scratch_dir("batch", "foreign");
  const fs::path out = dir / "out";
  ASSERT_EQ(run_lwm("batch " + experiment(dir, 1, 1).string() + " --out " + out.string(), dir / "log"), 0)
      << read_text(dir / "log");
  std::map<std::string, fs::file_time_type> before;
  for (const auto& e : fs::recursive_directory_iterator(out)) before[e.path().string()] = fs::last_write_time(e.path());
  auto unchanged = [&] {
    std::map<std::string, fs::file_time_type> now;
    for (const auto& e : fs::recursive_directory_iterator(out)) now[e.path().string()] = fs::last_write_time(e.path());
    return now == before;
  };
  // Another experiment with the very same unit: not skipped as complete, not merged into one report.
  const fs::path other = dir / "other.xml";
  std::ofstream(other) << "<experiment name=\"other\">\n  <task name=\"metaworld/reach\"/>\n  <pipeline name=\"lwm\"/>\n"
                          "  <set key=\"run.episodes\" value=\"1\"/>\n</experiment>\n";
  for (const std::string& extra : {std::string(), std::string(" --list")}) {
    Cmd c = run_lwm("batch " + other.string() + " --out " + out.string() + extra);
    EXPECT_EQ(c.rc, 1) << c.out;
    EXPECT_NE(c.out.find(out.string() + " holds the batch of experiment 't'"), std::string::npos) << c.out;
    EXPECT_TRUE(unchanged()) << extra;
  }
  // The same experiment edited: its unit would now run with other overrides.
  Cmd edited = run_lwm("batch " + experiment(dir, 1, 2).string() + " --out " + out.string());
  EXPECT_EQ(edited.rc, 1) << edited.out;
  EXPECT_NE(edited.out.find("holds experiment 't': metaworld/reach lwm seed 0 --set run.episodes=1; this experiment "
                            "runs experiment 't': metaworld/reach lwm seed 0 --set run.episodes=2"),
            std::string::npos)
      << edited.out;
  EXPECT_TRUE(unchanged());
  // A folder from before batch.json and unit.json: a result of another seed is caught too.
  fs::remove(out / "batch.json");
  fs::remove(out / "metaworld-reach/lwm/seed-0/unit.json");
  fs::copy(out / "metaworld-reach/lwm/seed-0", out / "metaworld-reach/lwm/seed-1");
  Cmd legacy = run_lwm("batch " + experiment(dir, 2, 1).string() + " --out " + out.string());
  EXPECT_EQ(legacy.rc, 1) << legacy.out;
  EXPECT_NE(legacy.out.find("seed-1 holds the result of metaworld/reach seed 0"), std::string::npos) << legacy.out;
}

TEST(Batch, BadShardAndUnknownTaskPatternAreClearErrors) {
  fs::path dir = scratch_dir("batch", "bad");
  fs::path exp = experiment(dir, 1, 1);
  EXPECT_NE(run_lwm("batch " + exp.string() + " --shard 2/2", dir / "log"), 0);
  EXPECT_NE(read_text(dir / "log").find("expected K/N with 0 <= K < N"), std::string::npos) << read_text(dir / "log");
  std::ofstream(dir / "bad.xml") << "<experiment>\n  <task name=\"metaworld/reahc\"/>\n  <pipeline name=\"lwm\"/>\n</experiment>\n";
  EXPECT_NE(run_lwm("batch " + (dir / "bad.xml").string(), dir / "log2"), 0);
  EXPECT_NE(read_text(dir / "log2").find("did you mean 'metaworld/reach'"), std::string::npos) << read_text(dir / "log2");
  std::ofstream(dir / "bad2.xml") << "<experiment>\n  <task name=\"metaworld/reach\"/>\n  <pipelin name=\"lwm\"/>\n</experiment>\n";
  EXPECT_NE(run_lwm("batch " + (dir / "bad2.xml").string(), dir / "log3"), 0);
  EXPECT_NE(read_text(dir / "log3").find("bad2.xml:3: pipelin: unknown element; did you mean 'pipeline'?"), std::string::npos)
      << read_text(dir / "log3");
}

TEST(Batch, ReportDrawsTheFiguresOfLearningUnits) {
  // A planner unit and a learning unit of one task, as `lwm run` writes them: `lwm report` draws
  // the Fig. 3, 6a, 6b and 4/5 views (success, reward-length, curves, paths).
  const fs::path dir = scratch_dir("batch", "figures");
  auto unit = [&](const std::string& pipeline, const json& learning) {
    json j = {{"unit", {{"task", "metaworld/reach"}, {"pipeline", pipeline}, {"seed", 0}}},
              {"program", {{"llm_calls", 0}, {"cache_hits", 0}}},
              {"summary", {{"success_rate", 1.0}, {"mean_length", 25.0}, {"mean_return", 120.0}}},
              {"wall_s", 1.0}};
    if (!learning.is_null()) j["learning"] = learning;
    fs::create_directories(dir / "b" / pipeline);
    std::ofstream(dir / "b" / pipeline / "result.json") << j.dump();
  };
  const json path = json::array({json::array({0.0, 0.6, 0.2}), json::array({0.01, 0.6, 0.22})});
  unit("lwm", json());
  unit("lwm-dpo", {{"curve", json::array({{{"env_steps", 500}, {"success_rate", 0.9}, {"mean_length", 30.0}, {"mean_return", 100.0}},
                                          {{"env_steps", 1000}, {"success_rate", 1.0}, {"mean_length", 23.0}, {"mean_return", 118.0}}})},
                   {"traces", json::array({{{"seed", 7}, {"success", true}, {"path", path}, {"planned", path},
                                            {"planner_path", path}, {"planner_success", true}}})}});
  ASSERT_EQ(run_lwm("report " + (dir / "b").string(), dir / "log"), 0) << read_text(dir / "log");
  for (const char* f : {"report.md", "success.png", "reward-length.png", "curves.png", "paths.png"})
    EXPECT_TRUE(fs::exists(dir / "b" / f)) << f << "\n" << read_text(dir / "log");
  EXPECT_NE(read_text(dir / "b" / "report.md").find("| metaworld | lwm-dpo | 1 | 100.0 % | 23.0 |"), std::string::npos);
}
