// The feedback loop end to end on metaworld/reach-wall: a program whose path runs straight
// through the wall fails without feedback, and succeeds with feedback/fcl + replan/ompl (the
// sweep catches the wall before execution, OMPL plans over it). With replan/llm and the offline
// reference world model (which hands back the same program), the OMPL fallback does the same;
// with world_model/openai on a scripted server, the LLM's second program replaces the first.
#include <lwm/plugin_host.hpp>
#include <lwm/unit.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/fake_chat_server.hpp"

#include <fstream>
#include <unistd.h>

#include "support/plugins.hpp"

namespace fs = std::filesystem;

namespace {

// Down low in front of the wall's middle, straight through it at that height, over to the goal.
const char* kThroughTheWall = R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local low = 0.08
  return {
    { {init_ee[1], init_ee[2], init_ee[3]}, init_obj, goal, 0 },
    { {0.1, 0.62, low}, init_obj, goal, 0 },
    { {0.1, goal[2], low}, init_obj, goal, 0 },
    { {goal[1], goal[2], goal[3]}, init_obj, goal, 0 },
  }
end
)";

// What the scripted LLM answers when told about the wall: over it, then down to the goal.
const char* kOverTheWall = R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  return {
    { {init_ee[1], init_ee[2], init_ee[3]}, init_obj, goal, 0 },
    { {0.1, 0.62, 0.25}, init_obj, goal, 0 },
    { {0.1, goal[2], 0.25}, init_obj, goal, 0 },
    { {goal[1], goal[2], goal[3]}, init_obj, goal, 0 },
  }
end
)";

using lwm_test::host;

bool have_reach_wall() {
  auto names = host().create<lwm::TaskFamily>("family", "metaworld")->task_names();
  return std::find(names.begin(), names.end(), "reach-wall") != names.end();
}

struct Programs {
  fs::path dir = fs::temp_directory_path() / ("lwm-replan-" + std::to_string(::getpid()));
  Programs() {
    fs::create_directories(dir / "metaworld");
    std::ofstream(dir / "metaworld" / "reach-wall.lua") << kThroughTheWall;
  }
  ~Programs() { fs::remove_all(dir); }
};

lwm::RunReport run(const std::string& pipeline, const Programs& p, std::vector<std::string> stages = {},
                   std::vector<std::string> sets = {}) {
  lwm::PipelineConfig c = lwm::load_pipeline(fs::path(LWM_CONFIG_DIR) / "pipelines" / (pipeline + ".xml"));
  sets.insert(sets.begin(), {"task.name=metaworld/reach-wall", "run.episodes=4", "run.seed=11",
                             "world_model.programs=" + p.dir.string()});
  lwm::apply_overrides(c, stages, sets);
  lwm::validate_pipeline(c, host());
  return lwm::run_unit(host(), c);
}

}  // namespace

TEST(Replan, ThroughTheWallFailsWithoutFeedback) {
  if (!have_reach_wall()) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  Programs p;
  lwm::RunReport r = run("lwm", p);
  ASSERT_EQ(r.episodes.size(), 4u);
  int low = 0;
  for (const auto& e : r.episodes) {
    EXPECT_TRUE(e.feedback_records.empty());
    EXPECT_EQ(e.replans, 0);
    // Pressed against the wall while the commanded point rises behind it to a high goal, the
    // gripper can slide up the wall and over it; below the top plus the claws' reach it cannot.
    if (e.goal.z() > 0.12) continue;
    ++low;
    EXPECT_EQ(e.status, lwm::EpisodeStatus::failure) << "episode " << e.index << ": " << e.feedback;
    double farthest = 0;
    for (const auto& x : e.executed) farthest = std::max(farthest, x.y());
    // The wall spans y [0.74, 0.76] (assets/scenes/metaworld/reach-wall.xml): the tool centre
    // stops at its near face, give or take the contact's millimetre.
    EXPECT_LT(farthest, 0.745) << "episode " << e.index << ": stopped at the wall's near face";
  }
  EXPECT_GE(low, 2) << "the seed must give low goals, or the test shows nothing";
}

TEST(Replan, FeedbackAndOmplGoOverTheWall) {
  if (!have_reach_wall()) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  Programs p;
  lwm::RunReport r = run("lwm-feedback", p);
  ASSERT_EQ(r.episodes.size(), 4u);
  int replans = 0;
  for (const auto& e : r.episodes) {
    SCOPED_TRACE("episode " + std::to_string(e.index));
    EXPECT_EQ(e.status, lwm::EpisodeStatus::success) << e.feedback;
    ASSERT_FALSE(e.feedback_records.empty());
    const lwm::FeedbackRecord& f = e.feedback_records.front();
    EXPECT_EQ(f.feedback.kind, lwm::FeedbackKind::collision);
    EXPECT_EQ(f.feedback.step, -1) << "caught before execution";
    EXPECT_EQ(f.feedback.bodies, std::vector<std::string>{"wall"});
    EXPECT_TRUE(f.replanned);
    EXPECT_TRUE(f.replan_ok) << f.note;
    EXPECT_NE(f.note.find("OMPL: detour around wall"), std::string::npos) << f.note;
    EXPECT_GE(e.replans_ok, 1);
    EXPECT_LE(e.replans, r.run.max_replans);
    double top = 0;
    for (const auto& x : f.plan) top = std::max(top, x.z());
    EXPECT_GT(top, 0.135) << "the new plan crosses above the wall and the claws' reach";
    replans += e.replans;
  }
  // The result file carries the records and the summary the batch report reads.
  const fs::path file = p.dir / "result.json";
  lwm::write_result_file(file, r);
  nlohmann::json j = nlohmann::json::parse(std::ifstream(file));
  EXPECT_EQ(j["summary"]["replans"].get<int>(), replans);
  EXPECT_EQ(j["run"]["max_replans"].get<int>(), 3);
  const auto& rec = j["episodes"][0]["feedback_records"][0];
  EXPECT_EQ(rec["kind"], "collision");
  EXPECT_EQ(rec["bodies"][0], "wall");
  EXPECT_TRUE(rec["replan_ok"].get<bool>());
  EXPECT_FALSE(rec["text"].get<std::string>().empty());
  EXPECT_GT(rec["plan"].size(), 10u);
}

TEST(Replan, LlmReplannerFallsBackToOmplWithTheReferenceModel) {
  if (!have_reach_wall()) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  Programs p;
  lwm::RunReport r = run("lwm-feedback", p, {"replan=llm"}, {"run.episodes=1"});
  ASSERT_EQ(r.episodes.size(), 1u);
  const auto& e = r.episodes[0];
  EXPECT_EQ(e.status, lwm::EpisodeStatus::success) << e.feedback;
  ASSERT_FALSE(e.feedback_records.empty());
  const std::string& note = e.feedback_records.front().note;
  EXPECT_NE(note.find("the world model returned the same program"), std::string::npos) << note;
  EXPECT_NE(note.find("fallback OMPL: detour around wall"), std::string::npos) << note;
  EXPECT_EQ(e.llm_calls, 0) << "the reference model is no LLM";
}

TEST(Replan, SameSeedSameEpisodes) {
  if (!have_reach_wall()) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  Programs p;
  lwm::RunReport a = run("lwm-feedback", p, {}, {"run.episodes=2"});
  lwm::RunReport b = run("lwm-feedback", p, {}, {"run.episodes=2"});
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  for (std::size_t i = 0; i < a.episodes.size(); ++i) {
    EXPECT_EQ(a.episodes[i].executed, b.episodes[i].executed) << i;
    ASSERT_EQ(a.episodes[i].feedback_records.size(), b.episodes[i].feedback_records.size());
    EXPECT_EQ(a.episodes[i].feedback_records[0].plan, b.episodes[i].feedback_records[0].plan);
  }
}

TEST(Replan, TheLlmRewritesTheProgramFromTheFeedback) {
  if (!have_reach_wall()) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  Programs p;
  lwm_test::FakeChatServer server;
  server.push(lwm_test::FakeChatServer::ok(std::string("```lua\n") + kThroughTheWall + "```"));
  server.push(lwm_test::FakeChatServer::ok(std::string("Going over it:\n```lua\n") + kOverTheWall + "```"));
  lwm::RunReport r = run("lwm-llm-feedback", p, {},
                         {"run.episodes=2", "world_model.base_url=" + server.base_url(), "world_model.cache=off",
                          "world_model.max_retries=0", "world_model.programs=" + p.dir.string()});
  ASSERT_TRUE(r.program.ok) << r.program.error;
  ASSERT_EQ(r.episodes.size(), 2u);
  const auto& first = r.episodes[0];
  EXPECT_EQ(first.status, lwm::EpisodeStatus::success) << first.feedback;
  ASSERT_EQ(first.feedback_records.size(), 1u);
  const lwm::FeedbackRecord& f = first.feedback_records[0];
  EXPECT_EQ(f.feedback.kind, lwm::FeedbackKind::collision);
  EXPECT_TRUE(f.replan_ok) << f.note;
  EXPECT_NE(f.note.find("LLM: attempt 1 of 2 gave a new program"), std::string::npos) << f.note;
  EXPECT_FALSE(f.program_origin.empty());
  EXPECT_EQ(first.llm_calls, 1);
  // The second request carried the previous program and the feedback text.
  ASSERT_EQ(server.requests(), 2u);
  const std::string body = server.seen()[1].body;
  EXPECT_NE(body.find("runs the gripper"), std::string::npos) << body;
  EXPECT_NE(body.find("into wall"), std::string::npos);
  EXPECT_NE(body.find("local low = 0.08"), std::string::npos) << "the previous program goes back";
  // The next episode runs the rewritten program: nothing to report, no LLM call.
  const auto& second = r.episodes[1];
  EXPECT_EQ(second.status, lwm::EpisodeStatus::success) << second.feedback;
  EXPECT_TRUE(second.feedback_records.empty());
  EXPECT_EQ(second.llm_calls, 0);
  EXPECT_EQ(server.requests(), 2u);
}
