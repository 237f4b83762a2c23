// The episode runner (Algorithm 1 without learning) against in-process fakes: a point "robot"
// whose commanded target moves by the action, and stages whose behaviour the tests choose.
#include <lwm/episode_runner.hpp>

#include <gtest/gtest.h>

#include <set>

using lwm::Action;
using lwm::Vec3;

namespace {

/// A point tool whose commanded target moves 1 cm per unit action and which lags behind it.
class PointTask : public lwm::Task, public lwm::ActionModel {
 public:
  PointTask() {
    spec_.family = "fake";
    spec_.name = "point";
    spec_.horizon = 100;
    spec_.workspace = {Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  }
  int fault_at = -1;   // step at which the physics "blows up"
  int steps = 0;
  const lwm::TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t seed) override {
    steps = 0;
    target_ = tcp_ = Vec3::Zero();
    goal_ = Vec3(0.1 + 0.001 * static_cast<double>(seed % 50), 0.05, 0);
    return Eigen::VectorXd::Zero(3);
  }
  lwm::StepResult step(const Action& a) override {
    target_ += 0.01 * a.head<3>().cwiseMax(-1).cwiseMin(1);
    tcp_ += 0.5 * (target_ - tcp_);
    ++steps;
    lwm::StepResult r;
    r.success = (tcp_ - goal_).norm() < 0.005;
    r.reward = r.success ? 10 : 0;
    r.truncated = steps >= spec_.horizon;
    r.physics_fault = steps == fault_at;
    return r;
  }
  lwm::State state() const override {
    lwm::State s;
    s.ee = tcp_;
    s.goal = goal_;
    return s;
  }
  const lwm::ActionModel& action_model() const override { return *this; }
  int dim() const override { return 4; }
  Vec3 predict_tcp(const Action& a) const override { return target_ + 0.01 * a.head<3>(); }
  Eigen::MatrixXd jacobian(const Action&) const override {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 4);
    J.leftCols<3>() = 0.01 * Eigen::Matrix3d::Identity();
    return J;
  }
  void set_gripper(Action& a, double c) const override { a[3] = 2 * c - 1; }

 private:
  lwm::TaskSpec spec_;
  Vec3 target_, tcp_, goal_;
};

struct FixedWorldModel : lwm::WorldModel {
  bool ok = true;
  lwm::WorldModelReply propose(const lwm::ProgramRequest&) override {
    lwm::WorldModelReply r;
    r.ok = ok;
    r.error = "no model";
    r.program.origin = "fixed";
    return r;
  }
  std::string label() const override { return "fixed"; }
};

/// Goes straight to the goal; throws or fails on chosen calls.
struct StraightFn : lwm::TrajectoryFn {
  int calls = 0;
  std::set<int> throw_on, fail_on;
  double hold_gripper = -1.0;  // >= 0: first hold the start at this closure (the point task's stays 0)
  double then_gripper = -1.0;  // >= 0 (with hold_gripper): and then at this one
  lwm::CallResult call(const lwm::State& s) override {
    int k = calls++;
    if (throw_on.count(k)) throw std::runtime_error("boom in call " + std::to_string(k));
    lwm::CallResult r;
    if (fail_on.count(k)) {
      r.feedback = "waypoint 1: bad";
      return r;
    }
    r.ok = true;
    lwm::Waypoint a = s, b = s;
    b.ee = s.goal;
    r.waypoints = {a, b};
    if (then_gripper >= 0) {
      r.waypoints.insert(r.waypoints.begin(), a);
      r.waypoints.front().gripper = then_gripper;
    }
    if (hold_gripper >= 0) {
      r.waypoints.insert(r.waypoints.begin(), a);
      r.waypoints.front().gripper = hold_gripper;
    }
    return r;
  }
};

struct FakeCodeSpace : lwm::CodeSpace {
  std::shared_ptr<StraightFn> fn = std::make_shared<StraightFn>();
  lwm::CompileResult compile(const lwm::Program&, const lwm::TaskSpec&) override { return {fn, ""}; }
};

/// Ten sub-states per leg: waypoint k, then nine on the way to k + 1 (which they head for).
struct Densify : lwm::Upsampler {
  lwm::Upsampled upsample(const lwm::Trajectory& w) const override {
    lwm::Upsampled out;
    if (w.empty()) return out;
    for (std::size_t k = 0; k + 1 < w.size(); ++k)
      for (int j = 0; j < 10; ++j) {
        lwm::Waypoint s = w[k];
        s.ee = w[k].ee + (w[k + 1].ee - w[k].ee) * (j / 10.0);
        out.substates.push_back(s);
        out.waypoint_of.push_back(static_cast<int>(j == 0 ? k : k + 1));
      }
    out.substates.push_back(w.back());
    out.waypoint_of.push_back(static_cast<int>(w.size()) - 1);
    return out;
  }
};

struct DeltaPlanner : lwm::ActionPlanner {
  Action plan(const lwm::ActionModel& m, const lwm::State&, const lwm::Waypoint& t) const override {
    Action a = (t.ee - m.predict_tcp(Action::Zero(4))) / 0.01;
    Action out = Action::Zero(4);
    out.head<3>() = a.head<3>() / std::max(1.0, a.head<3>().cwiseAbs().maxCoeff());
    m.set_gripper(out, t.gripper);
    return out;
  }
};

struct Fixture {
  PointTask task;
  std::shared_ptr<FixedWorldModel> wm = std::make_shared<FixedWorldModel>();
  std::shared_ptr<FakeCodeSpace> cs = std::make_shared<FakeCodeSpace>();
  lwm::RunConfig run;
  lwm::EpisodeRunner runner() {
    return lwm::EpisodeRunner(task, {wm, cs, std::make_shared<Densify>(), std::make_shared<DeltaPlanner>()}, run);
  }
};

}  // namespace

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

TEST(EpisodeRunner, EpisodeSeedsAreDistinctAndStable) {
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) seen.insert(lwm::episode_seed(1, i));
  EXPECT_EQ(seen.size(), 1000u);
  EXPECT_EQ(lwm::episode_seed(1, 0), lwm::episode_seed(1, 0));
  EXPECT_NE(lwm::episode_seed(1, 0), lwm::episode_seed(2, 0));
}

// --- feedback and replanning, with a fake monitor and replanner ---------------------------------

namespace {

/// Flags the first `flag_plans` checked plans as colliding, and fires a stall at step `stall_at`.
struct FakeMonitor : lwm::FeedbackMonitor {
  int flag_plans = 0, stall_at = -1;
  int prepares = 0, begins = 0, checks = 0, watches = 0;
  std::vector<std::size_t> checked_sizes;
  void prepare(const lwm::Task&) override { ++prepares; }
  void begin_episode(const lwm::Task&) override {
    EXPECT_GE(prepares, 1) << "prepare() before the first episode";
    ++begins;
  }
  std::optional<lwm::Feedback> check_plan(const lwm::Task&, const lwm::Upsampled& plan) override {
    ++checks;
    checked_sizes.push_back(plan.substates.size());
    EXPECT_EQ(plan.waypoint_of.size(), plan.substates.size());
    if (checks > flag_plans) return std::nullopt;
    lwm::Feedback f;
    f.kind = lwm::FeedbackKind::collision;
    f.bodies = {"wall"};
    f.text = "the plan runs into the wall";
    return f;
  }
  std::optional<lwm::Feedback> watch(const lwm::Task&, const lwm::StepResult&, const lwm::Waypoint&, int step,
                                     int) override {
    ++watches;
    if (step != stall_at) return std::nullopt;
    lwm::Feedback f;
    f.kind = lwm::FeedbackKind::stall;
    f.text = "stuck";
    return f;
  }
};

/// Replans to the goal through a side point; or fails, or throws, or writes a new program.
struct FakeReplanner : lwm::Replanner {
  enum class Mode { detour, fail, fail_then_throw, new_program } mode = Mode::detour;
  std::vector<lwm::FeedbackKind> kinds;
  std::vector<int> at;
  std::vector<std::size_t> waypoint_counts;
  std::vector<bool> had_program;
  std::shared_ptr<StraightFn> fn = std::make_shared<StraightFn>();
  Vec3 side{0.05, -0.05, 0};
  lwm::ReplanResult replan(const lwm::ReplanRequest& r) override {
    kinds.push_back(r.feedback.kind);
    at.push_back(r.at_waypoint);
    waypoint_counts.push_back(r.waypoints.size());
    had_program.push_back(r.program != nullptr);
    lwm::ReplanResult out;
    if (mode == Mode::fail || (mode == Mode::fail_then_throw && kinds.size() == 1)) {
      out.note = "cannot";
      return out;
    }
    if (mode == Mode::fail_then_throw) throw std::runtime_error("replanner exploded");
    lwm::Waypoint a = r.now, b = r.now, c = r.now;
    b.ee = side;
    c.ee = r.now.goal;
    out.ok = true;
    out.waypoints = {a, b, c};
    out.note = "detour";
    out.llm_calls = 2;
    if (mode == Mode::new_program) {
      out.fn = fn;
      out.program.origin = "fixed-by-replanner";
      out.program.source = "-- new";
    }
    return out;
  }
};

struct FeedbackFixture : Fixture {
  std::shared_ptr<FakeMonitor> monitor = std::make_shared<FakeMonitor>();
  std::shared_ptr<FakeReplanner> replanner = std::make_shared<FakeReplanner>();
  bool with_replanner = true;
  lwm::EpisodeRunner runner() {
    return lwm::EpisodeRunner(task, {wm, cs, std::make_shared<Densify>(), std::make_shared<DeltaPlanner>(), monitor,
                                     with_replanner ? replanner : nullptr},
                              run);
  }
};

bool passes_near(const std::vector<Vec3>& path, const Vec3& p, double d) {
  for (const auto& x : path)
    if ((x - p).norm() < d) return true;
  return false;
}

}  // namespace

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
