// The planner oracle (PlannerOracle, engine/include/lwm/stage.hpp) against the in-process fakes of
// tests/engine/runner_fakes.hpp: it follows whoever drives the task and says what the planner
// would do; with a feedback stage it checks, watches and replans as the episode runner does.
#include <lwm/episode_runner.hpp>

#include <gtest/gtest.h>

#include "engine/runner_fakes.hpp"

using lwm::Action;
using lwm::Vec3;
using namespace runner_fakes;

TEST(PlannerOracle, MovesOnByTheRunnersRuleWithAStillGripperToo) {
  Fixture f;
  f.cs->fn->hold_gripper = 1.0;
  f.run.gripper_steps = 5;
  f.run.gripper_still = 0.01;
  auto r = f.runner();
  ASSERT_TRUE(r.prepare().ok);
  const auto e = r.run_episode(0);
  auto oracle = r.oracle();
  ASSERT_TRUE(oracle);
  f.task.reset(lwm::episode_seed(f.run.seed, 0));
  ASSERT_TRUE(oracle->begin_episode());
  int length = 0;
  for (bool done = false; !done && length < 100;) {
    const auto a = oracle->action();
    ASSERT_TRUE(a.has_value());
    const lwm::StepResult step = f.task.step(*a);
    done = step.success;
    oracle->stepped(step);
    ++length;
  }
  EXPECT_EQ(length, e.length);
}

TEST(PlannerOracle, DrivingTheTaskWithItsActionsRepeatsThePlannersEpisode) {
  Fixture f;
  auto r = f.runner();
  r.prepare();
  lwm::EpisodeTransitions recorded;
  const auto e = r.run_episode(0, &recorded);
  ASSERT_EQ(e.status, lwm::EpisodeStatus::success);
  auto oracle = r.oracle();
  ASSERT_NE(oracle, nullptr);
  f.task.reset(lwm::episode_seed(f.run.seed, 0));
  ASSERT_TRUE(oracle->begin_episode());
  for (const auto& t : recorded) {
    const std::optional<Action> a = oracle->action();
    ASSERT_TRUE(a.has_value());
    EXPECT_EQ(*a, t.action);
    oracle->stepped(f.task.step(*a));
  }
}

TEST(PlannerOracle, LabelsTheStatesOfAnotherDriverAndFailsSoftly) {
  Fixture f;
  auto r = f.runner();
  r.prepare();
  auto oracle = r.oracle();
  f.task.reset(lwm::episode_seed(f.run.seed, 0));
  ASSERT_TRUE(oracle->begin_episode());
  // Someone else drives the tool away from the plan (along -y); the oracle's label steers back.
  Action away = Action::Zero(4);
  away[1] = -1;
  for (int k = 0; k < 30; ++k) {
    oracle->stepped(f.task.step(away));
  }
  const std::optional<Action> label = oracle->action();
  ASSERT_TRUE(label.has_value());
  EXPECT_GT((*label)[1], 0.5) << "toward the plan, which runs at y >= 0";
  // A program failing on this episode's state leaves the oracle without a plan, not throwing.
  f.cs->fn->fail_on = {f.cs->fn->calls};
  f.task.reset(lwm::episode_seed(f.run.seed, 1));
  EXPECT_FALSE(oracle->begin_episode());
  EXPECT_FALSE(oracle->action().has_value());
  oracle->stepped(f.task.step(away));
  f.cs->fn->throw_on = {f.cs->fn->calls};
  EXPECT_FALSE(oracle->begin_episode());
}

TEST(PlannerOracle, NoCompiledProgramNoOracle) {
  Fixture f;
  f.wm->ok = false;
  auto r = f.runner();
  r.prepare();
  EXPECT_EQ(r.oracle(), nullptr);
}

TEST(PlannerOracleFeedback, RepeatsTheRunnersEpisodeThroughACheckedAndAWatchedReplan) {
  FeedbackFixture f;
  f.monitor->flag_plans = 1;  // the first plan collides
  f.monitor->stall_at = 4;    // and a stall at step 4
  auto r = f.runner();
  ASSERT_TRUE(r.prepare().ok);
  lwm::EpisodeTransitions recorded;
  const auto e = r.run_episode(0, &recorded);
  ASSERT_EQ(e.status, lwm::EpisodeStatus::success);
  ASSERT_EQ(e.replans_ok, 2);
  auto oracle = r.oracle();
  ASSERT_NE(oracle, nullptr);
  f.monitor->checks = 0;  // the same feedback again in the oracle's episode
  f.replanner->kinds.clear();
  f.task.reset(lwm::episode_seed(f.run.seed, 0));
  ASSERT_TRUE(oracle->begin_episode());
  for (const auto& t : recorded) {
    const std::optional<Action> a = oracle->action();
    ASSERT_TRUE(a.has_value());
    EXPECT_EQ(*a, t.action);
    oracle->stepped(f.task.step(*a));
  }
  EXPECT_EQ(f.replanner->kinds, (std::vector{lwm::FeedbackKind::collision, lwm::FeedbackKind::stall}));
  EXPECT_TRUE(passes_near(oracle->planned(), f.replanner->side, 0.02)) << "the oracle follows the detour";
}

TEST(PlannerOracleFeedback, MaxReplansBoundsTheOraclesReplansPerEpisode) {
  FeedbackFixture f;
  f.monitor->flag_plans = 1000;  // every plan collides
  f.run.max_replans = 2;
  auto r = f.runner();
  ASSERT_TRUE(r.prepare().ok);
  auto oracle = r.oracle();
  for (int episode = 0; episode < 2; ++episode) {
    f.replanner->kinds.clear();
    f.task.reset(lwm::episode_seed(f.run.seed, episode));
    EXPECT_TRUE(oracle->begin_episode()) << "a plan that still collides is followed";
    EXPECT_EQ(f.replanner->kinds.size(), 2u) << "episode " << episode << ": at most run.max_replans";
  }
}
