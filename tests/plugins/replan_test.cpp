// replan/llm and replan/ompl through the host on metaworld/reach-wall, with a scripted world
// model standing in for the LLM and the real Lua code space.
#include <lwm/error.hpp>
#include <lwm/planning.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>

#include "support/error_of.hpp"
#include "support/plugins.hpp"

using lwm::Vec3;

namespace {

using lwm_test::host;

// Waypoint lists as Lua programs: over the wall, and straight through it.
const char* kOver = R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  return { { {init_ee[1], init_ee[2], init_ee[3]}, init_obj, goal, 0 },
           { {0.1, 0.62, 0.25}, init_obj, goal, 0 },
           { {0.1, 0.87, 0.25}, init_obj, goal, 0 },
           { {0.1, 0.87, 0.08}, init_obj, goal, 0 } }
end
)";
const char* kThrough = R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  return { { {init_ee[1], init_ee[2], init_ee[3]}, init_obj, goal, 0 },
           { {0.1, 0.62, 0.08}, init_obj, goal, 0 },
           { {0.1, 0.87, 0.08}, init_obj, goal, 0 } }
end
)";

/// Hands out the queued programs in turn and remembers what it was asked.
struct ScriptedWorldModel : lwm::WorldModel {
  std::deque<std::string> replies;
  std::vector<lwm::ProgramRequest> asked;
  std::string label() const override { return "scripted"; }
  lwm::WorldModelReply propose(const lwm::ProgramRequest& r) override {
    asked.push_back(r);
    lwm::WorldModelReply out;
    out.llm_calls = 1;
    if (replies.empty()) {
      out.error = "no more replies";
      return out;
    }
    out.ok = true;
    out.program.source = replies.front();
    out.program.origin = "scripted:" + std::to_string(asked.size());
    replies.pop_front();
    return out;
  }
};

struct WallScene {
  std::shared_ptr<lwm::TaskFamily> family = host().create<lwm::TaskFamily>("family", "metaworld");
  std::unique_ptr<lwm::Task> task;
  std::shared_ptr<lwm::CodeSpace> codespace = host().create<lwm::CodeSpace>("codespace", "lua");
  ScriptedWorldModel world_model;
  lwm::Program previous{"lua", kThrough, "scripted:0"};
  lwm::Trajectory waypoints;
  lwm::Feedback feedback;
  lwm::State now;
  WallScene() {
    auto names = family->task_names();
    if (std::find(names.begin(), names.end(), "reach-wall") == names.end()) return;
    task = family->make_task("reach-wall");
    task->reset(2);
    now = task->state();
    auto fn = codespace->compile(previous, task->spec()).fn;
    waypoints = fn->call(now).waypoints;
    feedback.kind = lwm::FeedbackKind::collision;
    feedback.bodies = {"wall"};
    feedback.text = "The planned path runs the gripper into wall.";
  }
  lwm::ReplanResult replan(lwm::Replanner& r, int at = 0) {
    return r.replan({*task, now, waypoints, at, feedback, &world_model, codespace.get(), &previous});
  }
};

std::shared_ptr<lwm::Replanner> llm(const std::map<std::string, std::string>& p = {}) {
  return host().create<lwm::Replanner>("replan", "llm", p);
}

using lwm_test::error_of;

}  // namespace

TEST(ReplanLlm, TheWorldModelsNewProgramReplacesTheOld) {
  WallScene s;
  if (!s.task) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  s.world_model.replies = {kOver};
  lwm::ReplanResult r = s.replan(*llm());
  ASSERT_TRUE(r.ok) << r.note;
  ASSERT_NE(r.fn, nullptr);
  EXPECT_EQ(r.program.origin, "scripted:1");
  EXPECT_EQ(r.program.source, kOver);
  ASSERT_EQ(r.waypoints.size(), 4u);
  EXPECT_EQ(r.waypoints.front().ee, s.now.ee) << "called on the current state";
  EXPECT_EQ(r.llm_calls, 1);
  EXPECT_NE(r.note.find("attempt 1 of 2 gave a new program (scripted:1, 4 waypoints)"), std::string::npos) << r.note;
  ASSERT_EQ(s.world_model.asked.size(), 1u);
  const lwm::ProgramRequest& q = s.world_model.asked.front();
  EXPECT_EQ(q.previous, &s.previous) << "the previous program goes back to the world model";
  EXPECT_NE(q.feedback.find("The planned path runs the gripper into wall."), std::string::npos) << q.feedback;
  EXPECT_NE(q.feedback.find("Now ee is at"), std::string::npos) << q.feedback;
  EXPECT_EQ(q.example.ee, s.now.ee);
  EXPECT_EQ(q.task.full_name(), "metaworld/reach-wall");
}

TEST(ReplanLlm, APathStillThroughTheWallIsSentBackForAnotherAttempt) {
  WallScene s;
  if (!s.task) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  s.world_model.replies = {std::string(kThrough) + "-- tweaked\n", kOver};
  lwm::ReplanResult r = s.replan(*llm());
  ASSERT_TRUE(r.ok) << r.note;
  EXPECT_EQ(r.program.origin, "scripted:2");
  EXPECT_EQ(r.llm_calls, 2);
  ASSERT_EQ(s.world_model.asked.size(), 2u);
  EXPECT_NE(s.world_model.asked[1].feedback.find("still runs the gripper into wall"), std::string::npos)
      << s.world_model.asked[1].feedback;
}

TEST(ReplanLlm, TheSameProgramBackMeansTheOmplFallback) {
  WallScene s;
  if (!s.task) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  s.world_model.replies = {kThrough, kOver};
  lwm::ReplanResult r = s.replan(*llm());
  ASSERT_TRUE(r.ok) << r.note;
  EXPECT_EQ(r.fn, nullptr) << "a detour, not a new program";
  EXPECT_EQ(s.world_model.asked.size(), 1u) << "asking again would give the same";
  EXPECT_NE(r.note.find("unchanged: the world model returned the same program"), std::string::npos) << r.note;
  EXPECT_NE(r.note.find("fallback OMPL: detour around wall"), std::string::npos) << r.note;
  EXPECT_EQ(r.llm_calls, 1);
  EXPECT_EQ(r.waypoints.front().ee, s.now.ee);
  EXPECT_EQ(r.waypoints.back().ee, s.waypoints.back().ee);
}

TEST(ReplanLlm, WithoutFallbackFailedAttemptsFail) {
  WallScene s;
  if (!s.task) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  s.world_model.replies = {"function generate_trajectory(", "return 1 +"};
  lwm::ReplanResult r = s.replan(*llm({{"fallback", "none"}, {"attempts", "2"}}));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(s.world_model.asked.size(), 2u);
  EXPECT_NE(r.note.find("attempt 1: the program did not compile"), std::string::npos) << r.note;
  EXPECT_NE(r.note.find("attempt 2: the program did not compile"), std::string::npos) << r.note;
  EXPECT_NE(r.note.find("no fallback"), std::string::npos) << r.note;
  EXPECT_NE(s.world_model.asked[1].feedback.find("Your previous attempt failed too"), std::string::npos);
}

TEST(ReplanLlm, BadParametersAreConfigureTimeErrors) {
  std::string msg = error_of([] { llm({{"fallback", "maybe"}}); });
  EXPECT_NE(msg.find("parameter 'fallback' (string): 'maybe' is not one of ompl, none"), std::string::npos) << msg;
  msg = error_of([] { llm({{"planner", "RRTconect"}}); });
  EXPECT_NE(msg.find("replan/llm: planner: unknown OMPL planner 'RRTconect'; did you mean 'RRTConnect'?"),
            std::string::npos)
      << msg;
  msg = error_of([] { host().create<lwm::Replanner>("replan", "ompl", {{"planner", "PRN"}}); });
  EXPECT_NE(msg.find("replan/ompl: planner: unknown OMPL planner 'PRN'; did you mean 'PRM'?"), std::string::npos)
      << msg;
}

TEST(ReplanOmpl, DetoursOverTheWallAndRefusesWhatADetourCannotFix) {
  WallScene s;
  if (!s.task) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  auto ompl = host().create<lwm::Replanner>("replan", "ompl", {});
  lwm::ReplanResult r = s.replan(*ompl);
  ASSERT_TRUE(r.ok) << r.note;
  EXPECT_EQ(r.fn, nullptr);
  EXPECT_EQ(r.waypoints.front().ee, s.now.ee);
  EXPECT_EQ(r.waypoints.back().ee, s.waypoints.back().ee);
  lwm::GripperScene scene(*s.task);
  std::vector<Vec3> path;
  for (const auto& w : r.waypoints) path.push_back(w.ee);
  EXPECT_FALSE(scene.sweep(path, 0.002).hit) << "the spliced plan is collision-free";

  s.feedback.kind = lwm::FeedbackKind::lost_object;
  r = s.replan(*ompl);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.note.find("cannot recover a lost object"), std::string::npos) << r.note;
  s.feedback.kind = lwm::FeedbackKind::program;
  s.waypoints.clear();
  r = s.replan(*ompl);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.note.find("no waypoints to repair"), std::string::npos) << r.note;
}

TEST(ReplanOmpl, NothingInTheWayIsNoReplan) {
  WallScene s;
  if (!s.task) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  s.waypoints = s.codespace->compile({"lua", kOver, "over"}, s.task->spec()).fn->call(s.now).waypoints;
  s.feedback.kind = lwm::FeedbackKind::stall;
  lwm::ReplanResult r = s.replan(*host().create<lwm::Replanner>("replan", "ompl", {}));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.note.find("nothing in the way"), std::string::npos) << r.note;
}
