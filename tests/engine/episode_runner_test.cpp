// The episode runner (Algorithm 1 without learning) against in-process fakes: a point "robot"
// whose commanded target moves by the action, and stages whose behaviour the tests choose.
#include <lwm/episode_runner.hpp>

#include <gtest/gtest.h>

#include <set>

#include "engine/runner_fakes.hpp"

using lwm::Action;
using lwm::Vec3;
using namespace runner_fakes;

TEST(EpisodeRunner, FollowsProgramToSuccessAndStopsThere) {
  Fixture f;
  auto r = f.runner();
  ASSERT_TRUE(r.prepare().ok);
  auto e = r.run_episode(0);
  EXPECT_EQ(e.status, lwm::EpisodeStatus::success);
  EXPECT_TRUE(e.success);
  EXPECT_LT(e.length, 40);
  EXPECT_EQ(e.substates, 11);
  EXPECT_EQ(static_cast<int>(e.executed.size()), e.length + 1);
  EXPECT_LT((e.executed.back() - e.goal).norm(), 0.005);
}

TEST(EpisodeRunner, WithoutEarlyTerminationSuccessIsJudgedAtTheEnd) {
  Fixture f;
  f.run.terminate_on_success = false;
  auto r = f.runner();
  r.prepare();
  auto e = r.run_episode(0);
  EXPECT_EQ(e.length, 100);
  EXPECT_TRUE(e.success);
}

TEST(EpisodeRunner, AGripperThatCannotReachItsClosureIsWaitedForRunGripperSteps) {
  auto length = [](double hold_gripper, int gripper_steps, double gripper_still = 0.0, double then_gripper = -1.0) {
    Fixture f;
    f.cs->fn->hold_gripper = hold_gripper;
    f.cs->fn->then_gripper = then_gripper;
    f.run.gripper_steps = gripper_steps;
    f.run.gripper_still = gripper_still;
    auto r = f.runner();
    EXPECT_TRUE(r.prepare().ok);
    const auto e = r.run_episode(0);
    EXPECT_TRUE(e.success);
    return e.length;
  };
  // The program holds the start for 10 sub-states (the fake upsampler's), then goes to the goal.
  // Held at the closure the gripper has, each takes one step; at a closure of 1, which it never
  // reaches, each takes gripper_steps.
  const int reached = length(0.0, 5);
  EXPECT_EQ(length(0.0, 3), reached);
  EXPECT_EQ(length(1.0, 5), reached + 10 * 4);
  EXPECT_EQ(length(1.0, 3), reached + 10 * 2);
  // With run.gripper_still the point task's gripper, which never moves, has settled on every
  // sub-state that asks for the closure the one before asked for: only the first waits.
  EXPECT_EQ(length(1.0, 5, 0.01), reached + 4);
  EXPECT_EQ(length(0.0, 5, 0.01), reached);
  // Then ten more sub-states at 0.6 (ten more steps at least): without the rule each waits too;
  // with it the pads, pushed the same way (0.6 and 1 both above the gripper's 0), have settled,
  // and no sub-state at 0.6 waits.
  EXPECT_EQ(length(1.0, 3, 0.0, 0.6), reached + 10 + 20 * 2);
  EXPECT_EQ(length(1.0, 3, 0.01, 0.6), reached + 10 + 2);
}

TEST(EpisodeRunner, ProgramFailureAndStageThrowAreRecordedAndTheRunGoesOn) {
  Fixture f;
  f.cs->fn->fail_on = {1};
  f.cs->fn->throw_on = {2};
  auto r = f.runner();
  r.prepare();
  auto e0 = r.run_episode(0), e1 = r.run_episode(1), e2 = r.run_episode(2), e3 = r.run_episode(3);
  EXPECT_EQ(e0.status, lwm::EpisodeStatus::success);
  EXPECT_EQ(e1.status, lwm::EpisodeStatus::program_error);
  EXPECT_EQ(e1.feedback, "waypoint 1: bad");
  EXPECT_EQ(e2.status, lwm::EpisodeStatus::stage_error);
  EXPECT_NE(e2.feedback.find("boom in call 2"), std::string::npos);
  EXPECT_EQ(e3.status, lwm::EpisodeStatus::success);
}

TEST(EpisodeRunner, PhysicsFaultEndsTheEpisodeAsFailed) {
  Fixture f;
  f.task.fault_at = 3;
  auto r = f.runner();
  r.prepare();
  auto e = r.run_episode(0);
  EXPECT_EQ(e.status, lwm::EpisodeStatus::physics_fault);
  EXPECT_FALSE(e.success);
  EXPECT_EQ(e.length, 3);
}

TEST(EpisodeRunner, WorldModelFailureMakesEveryEpisodeAProgramError) {
  Fixture f;
  f.wm->ok = false;
  auto r = f.runner();
  EXPECT_FALSE(r.prepare().ok);
  auto e = r.run_episode(0);
  EXPECT_EQ(e.status, lwm::EpisodeStatus::program_error);
  EXPECT_NE(e.feedback.find("no model"), std::string::npos);
}

TEST(EpisodeRunner, EpisodeSeedsAreDistinctAndStable) {
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) seen.insert(lwm::episode_seed(1, i));
  EXPECT_EQ(seen.size(), 1000u);
  EXPECT_EQ(lwm::episode_seed(1, 0), lwm::episode_seed(1, 0));
  EXPECT_NE(lwm::episode_seed(1, 0), lwm::episode_seed(2, 0));
}

TEST(EpisodeRunnerFeedback, WatchesEveryStepAndChangesNothingWhenAllIsWell) {
  FeedbackFixture f;
  auto r = f.runner();
  ASSERT_TRUE(r.prepare().ok);
  auto e = r.run_episode(0);
  Fixture plain;
  auto p = plain.runner();
  p.prepare();
  auto q = p.run_episode(0);
  EXPECT_EQ(e.status, lwm::EpisodeStatus::success);
  EXPECT_EQ(e.executed, q.executed) << "a silent monitor leaves the episode as it was";
  EXPECT_EQ(f.monitor->begins, 1);
  EXPECT_EQ(f.monitor->checks, 1);
  EXPECT_EQ(f.monitor->watches, e.length - 1) << "every step but the last, which ends the episode";
  EXPECT_TRUE(e.feedback_records.empty());
  EXPECT_EQ(e.replans, 0);
  EXPECT_TRUE(f.replanner->kinds.empty());
}

TEST(EpisodeRunnerFeedback, ACollidingPlanIsReplannedAndTheNewPlanCheckedBeforeExecution) {
  FeedbackFixture f;
  f.monitor->flag_plans = 1;
  auto r = f.runner();
  r.prepare();
  auto e = r.run_episode(0);
  EXPECT_EQ(e.status, lwm::EpisodeStatus::success);
  EXPECT_EQ(f.monitor->checks, 2);
  ASSERT_EQ(f.replanner->kinds, std::vector{lwm::FeedbackKind::collision});
  EXPECT_EQ(f.replanner->at.front(), 0);
  EXPECT_EQ(f.replanner->waypoint_counts.front(), 2u);
  EXPECT_TRUE(f.replanner->had_program.front());
  ASSERT_EQ(e.feedback_records.size(), 1u);
  const auto& rec = e.feedback_records.front();
  EXPECT_EQ(rec.feedback.kind, lwm::FeedbackKind::collision);
  EXPECT_EQ(rec.feedback.step, -1);
  EXPECT_EQ(rec.feedback.waypoint, 0);
  EXPECT_TRUE(rec.replanned);
  EXPECT_TRUE(rec.replan_ok);
  EXPECT_EQ(rec.note, "detour");
  EXPECT_EQ(rec.waypoints, 3);
  EXPECT_EQ(rec.plan.size(), 21u);
  EXPECT_EQ(e.replans, 1);
  EXPECT_EQ(e.replans_ok, 1);
  EXPECT_EQ(e.llm_calls, 2);
  EXPECT_EQ(e.substates, 11) << "the record keeps the program's own plan";
  EXPECT_TRUE(passes_near(e.executed, f.replanner->side, 0.02)) << "the detour was followed";
}

TEST(EpisodeRunnerFeedback, FeedbackDuringExecutionReplansFromWhereTheRobotIs) {
  FeedbackFixture f;
  f.monitor->stall_at = 4;
  auto r = f.runner();
  r.prepare();
  auto e = r.run_episode(0);
  EXPECT_EQ(e.status, lwm::EpisodeStatus::success);
  ASSERT_EQ(f.replanner->kinds, std::vector{lwm::FeedbackKind::stall});
  EXPECT_EQ(f.replanner->at.front(), 1) << "heading for waypoint 1 when it fired";
  ASSERT_EQ(e.feedback_records.size(), 1u);
  EXPECT_EQ(e.feedback_records[0].feedback.step, 4);
  EXPECT_EQ(e.feedback_records[0].feedback.waypoint, 1);
  EXPECT_EQ(f.monitor->checks, 2) << "the new plan is checked too";
  EXPECT_TRUE(passes_near(e.executed, f.replanner->side, 0.02));
}

TEST(EpisodeRunnerFeedback, MaxReplansBoundsTheReplannerAndFeedbackIsStillRecorded) {
  FeedbackFixture f;
  f.monitor->flag_plans = 100;
  auto r = f.runner();
  r.prepare();
  auto e = r.run_episode(0);
  EXPECT_EQ(e.replans, 3);
  EXPECT_EQ(f.replanner->kinds.size(), 3u);
  EXPECT_EQ(e.feedback_count, 4);
  ASSERT_EQ(e.feedback_records.size(), 4u);
  EXPECT_FALSE(e.feedback_records.back().replanned) << "no replans left";
  EXPECT_EQ(e.status, lwm::EpisodeStatus::success) << "the last plan is executed as it is";

  FeedbackFixture none;
  none.monitor->flag_plans = 100;
  none.run.max_replans = 0;
  auto r0 = none.runner();
  r0.prepare();
  auto e0 = r0.run_episode(0);
  EXPECT_EQ(e0.replans, 0);
  EXPECT_TRUE(none.replanner->kinds.empty());
  EXPECT_EQ(e0.feedback_count, 1);
}

TEST(EpisodeRunnerFeedback, WithoutAReplannerFeedbackIsOnlyRecorded) {
  FeedbackFixture f;
  f.with_replanner = false;
  f.monitor->flag_plans = 1;
  f.monitor->stall_at = 3;
  auto r = f.runner();
  r.prepare();
  auto e = r.run_episode(0);
  EXPECT_EQ(e.status, lwm::EpisodeStatus::success);
  ASSERT_EQ(e.feedback_records.size(), 2u);
  EXPECT_EQ(e.feedback_records[0].feedback.kind, lwm::FeedbackKind::collision);
  EXPECT_EQ(e.feedback_records[1].feedback.kind, lwm::FeedbackKind::stall);
  EXPECT_FALSE(e.feedback_records[0].replanned);
  EXPECT_EQ(e.replans, 0);
}

TEST(EpisodeRunnerFeedback, AFailingOrThrowingReplannerIsRecordedAndTheEpisodeGoesOn) {
  FeedbackFixture f;
  f.replanner->mode = FakeReplanner::Mode::fail_then_throw;
  f.monitor->flag_plans = 1;
  f.monitor->stall_at = 2;
  auto r = f.runner();
  r.prepare();
  auto e = r.run_episode(0);
  EXPECT_EQ(e.status, lwm::EpisodeStatus::success);
  ASSERT_EQ(e.feedback_records.size(), 2u);
  EXPECT_FALSE(e.feedback_records[0].replan_ok);
  EXPECT_EQ(e.feedback_records[0].note, "cannot");
  EXPECT_FALSE(e.feedback_records[1].replan_ok);
  EXPECT_EQ(e.feedback_records[1].note, "the replanner threw: replanner exploded");
  EXPECT_EQ(e.replans, 2);
  EXPECT_EQ(e.replans_ok, 0);
}

TEST(EpisodeRunnerFeedback, AProgramFailureGoesToTheReplannerAndItsProgramIsKept) {
  FeedbackFixture f;
  f.cs->fn->fail_on = {0};
  f.replanner->mode = FakeReplanner::Mode::new_program;
  auto r = f.runner();
  r.prepare();
  auto e0 = r.run_episode(0);
  EXPECT_EQ(e0.status, lwm::EpisodeStatus::success) << e0.feedback;
  ASSERT_EQ(f.replanner->kinds, std::vector{lwm::FeedbackKind::program});
  EXPECT_EQ(f.replanner->waypoint_counts.front(), 0u);
  ASSERT_EQ(e0.feedback_records.size(), 1u);
  EXPECT_EQ(e0.feedback_records[0].feedback.text, "waypoint 1: bad");
  EXPECT_EQ(e0.feedback_records[0].program_origin, "fixed-by-replanner");
  auto e1 = r.run_episode(1);
  EXPECT_EQ(e1.status, lwm::EpisodeStatus::success);
  EXPECT_EQ(f.cs->fn->calls, 1) << "the failed program is not called again";
  EXPECT_EQ(f.replanner->fn->calls, 1) << "later episodes use the replanner's program";

  // Without a replanner the same failure ends the episode as before.
  FeedbackFixture g;
  g.with_replanner = false;
  g.cs->fn->fail_on = {0};
  auto rg = g.runner();
  rg.prepare();
  EXPECT_EQ(rg.run_episode(0).status, lwm::EpisodeStatus::program_error);
}
