// Programs that misbehave on some initial states: each such episode ends with a clear error (the
// limit that stopped it), and the run goes on to the next episode; the result file stays small
// whatever texts the program makes. How long a limit takes to stop a program depends on the
// machine and is not asserted here.
#include <lwm/plugin_host.hpp>
#include <lwm/run_report.hpp>
#include <lwm/unit.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

/// A reach program that behaves on goals with x <= 0 and misbehaves (with `bad`) otherwise.
std::string program(const std::string& bad) {
  return "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n"
         "  if goal[1] > 0 then\n" + bad + "\n  end\n"
         "  return { { {init_ee[1], init_ee[2], init_ee[3]}, init_obj, goal, 0 },\n"
         "           { {goal[1], goal[2], goal[3]}, init_obj, goal, 0 } }\n"
         "end\n";
}

struct Outcome {
  int good = 0, bad = 0, success = 0;
  std::string feedback;
  std::uintmax_t result_bytes = 0;  ///< size of the run's result.json
};

/// Runs `source` as metaworld/reach's program for 8 episodes; `result_bytes` gets the size of the
/// result file written from the report.
lwm::RunReport run_program(const std::string& source, std::uintmax_t& result_bytes) {
  fs::path dir = fs::temp_directory_path() / ("lwm-hostile-" + std::to_string(::getpid()));
  fs::create_directories(dir / "metaworld");
  std::ofstream(dir / "metaworld" / "reach.lua") << source;
  lwm::PluginHost host({LWM_PLUGIN_DIR});
  lwm::PipelineConfig c = lwm::load_pipeline(fs::path(LWM_CONFIG_DIR) / "pipelines" / "lwm.xml");
  lwm::apply_overrides(c, {}, {"task.name=metaworld/reach", "run.episodes=8", "run.seed=3",
                               "world_model.programs=" + dir.string()});
  lwm::validate_pipeline(c, host);
  lwm::RunReport r = lwm::run_unit(host, c);
  lwm::write_result_file(dir / "result.json", r);
  result_bytes = fs::file_size(dir / "result.json");
  fs::remove_all(dir);
  return r;
}

Outcome run_with(const std::string& bad) {
  Outcome o;
  const lwm::RunReport r = run_program(program(bad), o.result_bytes);
  for (const auto& e : r.episodes) {
    if (e.goal.x() > 0) {
      ++o.bad;
      EXPECT_EQ(e.status, lwm::EpisodeStatus::program_error) << e.feedback;
      o.feedback = e.feedback;
    } else {
      ++o.good;
      o.success += e.success ? 1 : 0;
    }
  }
  return o;
}

void expect_contained(const Outcome& o, const std::string& text) {
  EXPECT_GT(o.bad, 0);
  EXPECT_GT(o.good, 0);
  EXPECT_EQ(o.success, o.good) << "the well-behaved episodes after a bad one must still run";
  EXPECT_NE(o.feedback.find(text), std::string::npos) << o.feedback;
}

}  // namespace

TEST(HostilePrograms, EndlessLoop) { expect_contained(run_with("while true do end"), "instruction budget exceeded"); }
TEST(HostilePrograms, UnboundedAllocation) {
  expect_contained(run_with("local t = {} local s = 'x' while true do s = s .. s t[#t+1] = s end"),
                   "memory limit exceeded");
}
TEST(HostilePrograms, OsExecute) { expect_contained(run_with("os.execute('touch /tmp/lwm-pwned')"), "'os' is not available"); }
TEST(HostilePrograms, IoOpen) { expect_contained(run_with("io.open('/etc/passwd')"), "'io' is not available"); }
TEST(HostilePrograms, LoadBytecode) {
  expect_contained(run_with("local f = load(string.char(27) .. 'Lua') f()"), "'load' is not available");
}
// Issue 29's stall: one table.insert that walks a 1,990-table __index/__newindex chain for each of
// 2^24 entries runs no Lua instruction for minutes; the code space kills it at its deadline.
TEST(HostilePrograms, StallInsideALibraryCall) {
  expect_contained(
      run_with("local head = {} local t = head\n"
               "for i = 1, 1990 do local n = {} setmetatable(t, {__index = n, __newindex = n}) t = n end\n"
               "table.insert(setmetatable({}, {__len = function() return (1 << 24) - 1 end, "
               "__index = head, __newindex = head}), 1, 0)"),
      "time limit exceeded");
}
// 20 MB of error text in every bad episode: the result file stays under 1 MB.
TEST(HostilePrograms, HugeErrorText) {
  const Outcome o = run_with("error(('xy'):rep(10 << 20))");
  expect_contained(o, "more bytes truncated]");
  EXPECT_LT(o.result_bytes, 1u << 20);
}
TEST(HostilePrograms, HugePrintOutput) {
  const Outcome o = run_with("for i = 1, 100 do print(('p'):rep(1 << 20)) end error('printed')");
  expect_contained(o, "more bytes truncated]");
  EXPECT_LT(o.result_bytes, 1u << 20);
}
// A valid program whose 1,000 waypoints zigzag across the workspace: 100,000 sub-states per
// episode. The result file records the planned path thinned, and stays under 1 MB.
TEST(HostilePrograms, ThousandsOfWaypoints) {
  std::uintmax_t bytes = 0;
  const lwm::RunReport r = run_program(
      "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n"
      "  local w = {}\n"
      "  for i = 1, 1000 do\n"
      "    w[i] = { {i % 2 == 0 and -0.5 or 0.5, 0.4 + (i % 3) * 0.25, i % 4 < 2 and 0.05 or 0.3},\n"
      "             init_obj, goal, 0 }\n"
      "  end\n"
      "  return w\n"
      "end\n",
      bytes);
  ASSERT_EQ(r.episodes.size(), 8u);
  EXPECT_LT(bytes, 1u << 20);  // unthinned: 2.4 MB per episode
}
