// Named task sets as a user meets them: Meta-World's MT50 in an experiment file expands to the
// benchmark's fifty tasks in its order, an unknown set is an error naming the file, the line and
// the sets there are, `lwm tasks` lists both of Meta-World's sets, and the shipped MT10
// experiment (config/experiments/mt10.xml) is MT10 with the planner alone. MT10's own expansion
// is in batch_test.cpp (ATaskSetExpandsToItsTasksInOrder).
#include <gtest/gtest.h>

#include "support/cli.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace lwm_test;

namespace {

// Meta-World's MT50 as its env_dict.py lists all its v3 environments, written here from that list.
const std::vector<std::string> kMt50 = {
    "assembly", "basketball", "bin-picking", "box-close", "button-press-topdown",
    "button-press-topdown-wall", "button-press", "button-press-wall", "coffee-button", "coffee-pull",
    "coffee-push", "dial-turn", "disassemble", "door-close", "door-lock", "door-open", "door-unlock",
    "hand-insert", "drawer-close", "drawer-open", "faucet-open", "faucet-close", "hammer",
    "handle-press-side", "handle-press", "handle-pull-side", "handle-pull", "lever-pull",
    "pick-place-wall", "pick-out-of-hole", "pick-place", "plate-slide", "plate-slide-side",
    "plate-slide-back", "plate-slide-back-side", "peg-insert-side", "peg-unplug-side", "soccer",
    "stick-push", "stick-pull", "push", "push-wall", "push-back", "reach", "reach-wall",
    "shelf-place", "sweep-into", "sweep", "window-open", "window-close"};

/// The units `lwm batch FILE --list` prints, as "family/task" in order.
std::vector<std::string> listed_tasks(const std::string& list) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while ((at = list.find("metaworld/", at)) != std::string::npos) {
    const std::size_t end = list.find(' ', at);
    out.push_back(list.substr(at, end - at));
    at = end;
  }
  return out;
}

}  // namespace

TEST(TaskSets, Mt50IsAllFiftyMetaWorldTasksInTheBenchmarksOrder) {
  const fs::path dir = scratch_dir("task-sets", "mt50");
  for (const char* set : {"metaworld/mt50", "mt50"}) {
    std::ofstream(dir / "e.xml") << "<experiment>\n  <task set=\"" << set << "\"/>\n"
                                    "  <pipeline name=\"lwm\"/>\n</experiment>\n";
    ASSERT_EQ(run_lwm("batch " + (dir / "e.xml").string() + " --list --out " + (dir / "out").string(), dir / "log"), 0)
        << read_text(dir / "log");
    std::vector<std::string> expected;
    for (const auto& t : kMt50) expected.push_back("metaworld/" + t);
    EXPECT_EQ(listed_tasks(read_text(dir / "log")), expected) << set;
  }
  EXPECT_FALSE(fs::exists(dir / "out")) << "--list runs nothing";
}

TEST(TaskSets, AnUnknownSetNamesTheFileTheLineAndTheKnownSets) {
  const fs::path dir = scratch_dir("task-sets", "unknown");
  struct Case {
    const char* set;
    const char* says;
  };
  for (const Case& c : {Case{"mt5", "bad.xml:4: task.set: no family has the task set 'mt5'; did you mean "
                                    "'metaworld/mt50'?; known: metaworld/mt10, metaworld/mt50"},
                        Case{"metaworld/MT10", "bad.xml:4: task.set: no family has the task set "
                                               "'metaworld/MT10'; did you mean 'metaworld/mt10'?; known: "
                                               "metaworld/mt10, metaworld/mt50"},
                        Case{"everything", "bad.xml:4: task.set: no family has the task set 'everything'; "
                                           "known: metaworld/mt10, metaworld/mt50"}}) {
    std::ofstream(dir / "bad.xml") << "<experiment>\n  <pipeline name=\"lwm\"/>\n  <task name=\"metaworld/reach\"/>\n"
                                      "  <task set=\"" << c.set << "\"/>\n</experiment>\n";
    EXPECT_NE(run_lwm("batch " + (dir / "bad.xml").string() + " --out " + (dir / "out").string(), dir / "log"), 0);
    const std::string log = read_text(dir / "log");
    EXPECT_NE(log.find(c.says), std::string::npos) << log;
  }
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing ran";
}

TEST(TaskSets, LwmTasksListsMetaWorldsSetsAfterItsTasks) {
  const Cmd c = run_lwm("tasks");
  ASSERT_EQ(c.rc, 0) << c.out;
  EXPECT_NE(c.out.find("metaworld/stick-pull\n"), std::string::npos) << c.out;
  const std::size_t sets = c.out.find("task sets (");
  ASSERT_NE(sets, std::string::npos) << c.out;
  EXPECT_NE(c.out.find("\n  metaworld/mt10: ", sets), std::string::npos) << c.out;
  std::string mt50 = "\n  metaworld/mt50: Meta-World's MT50, all fifty of its tasks:";
  for (const auto& t : kMt50) mt50 += " " + t;
  EXPECT_NE(c.out.find(mt50 + "\n", sets), std::string::npos) << c.out;
}

TEST(TaskSets, TheShippedMt10ExperimentIsMt10WithThePlannerAlone) {
  const fs::path dir = scratch_dir("task-sets", "shipped");
  const fs::path file = fs::path(LWM_CONFIG_DIR) / "experiments/mt10.xml";
  ASSERT_EQ(run_lwm("batch " + file.string() + " --list --out " + (dir / "out").string(), dir / "log"), 0)
      << read_text(dir / "log");
  const std::string list = read_text(dir / "log");
  const std::vector<std::string> mt10 = {"reach", "push", "pick-place", "door-open", "drawer-open", "drawer-close",
                                         "button-press-topdown", "peg-insert-side", "window-open", "window-close"};
  std::vector<std::string> expected;
  for (const auto& t : mt10) expected.push_back("metaworld/" + t);
  EXPECT_EQ(listed_tasks(list), expected) << list;
  std::size_t units = 0;
  for (std::size_t at = list.find(" lwm "); at != std::string::npos; at = list.find(" lwm ", at + 1)) ++units;
  EXPECT_EQ(units, 10u) << "one pipeline, one seed\n" << list;
  EXPECT_EQ(list.find("seed 1"), std::string::npos) << list;
}
