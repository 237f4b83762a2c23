// Dynamic environments (docs/dynamic.md): in every <task>-dynamic variant an obstacle appears
// while the episode runs across the base task's reference path. Before it appears the path is
// clear in the FCL mirror; after it appears the same sweep hits it. Without feedback the episodes
// fail; with feedback/fcl (which re-sweeps when the scene changes) and replan/ompl they succeed.
// Also the paper's Fig. 1a: a straight-line program on maze/paper fails without feedback and
// reaches the goal in every episode with it.
#include <lwm/episode_runner.hpp>
#include <lwm/physics.hpp>
#include <lwm/planning.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>
#include <lwm/unit.hpp>

#include <gtest/gtest.h>

#include <algorithm>

#include "support/param_name.hpp"
#include "support/plugins.hpp"

namespace fs = std::filesystem;
using lwm::Vec3;

namespace {

using lwm_test::host;

const std::vector<std::string> kVariants = {
    "metaworld/reach-dynamic",      "metaworld/push-dynamic",           "metaworld/pick-place-dynamic",
    "metaworld/reach-wall-dynamic", "metaworld/pick-place-wall-dynamic", "metaworld/button-press-dynamic",
    "maze/paper-dynamic",           "maze/large-dynamic",
};

std::unique_ptr<lwm::Task> make(const std::string& full, std::shared_ptr<lwm::TaskFamily>& keep) {
  keep = host().create<lwm::TaskFamily>("family", full.substr(0, full.find('/')));
  return keep->make_task(full.substr(full.find('/') + 1));
}

// The variant's program as the lwm pipeline gets it: world_model/reference, codespace/lua.
lwm::Trajectory reference_substates(const lwm::Task& task, std::string* origin) {
  auto wm = host().create<lwm::WorldModel>("world_model", "reference", {});
  auto cs = host().create<lwm::CodeSpace>("codespace", "lua", {});
  auto up = host().create<lwm::Upsampler>("upsample", "linear", {});
  lwm::ProgramRequest req;
  req.task = task.spec();
  req.example = task.state();
  const lwm::WorldModelReply reply = wm->propose(req);
  EXPECT_TRUE(reply.ok) << reply.error;
  *origin = reply.program.origin;
  const lwm::CompileResult compiled = cs->compile(reply.program, task.spec());
  EXPECT_TRUE(compiled.ok()) << compiled.feedback;
  if (!compiled.ok()) return {};
  const lwm::CallResult call = compiled.fn->call(task.state());
  EXPECT_TRUE(call.ok) << call.feedback;
  return up->upsample(call.waypoints).substates;
}

std::string obstacle_of(const std::string& variant) {
  return variant.rfind("maze/", 0) == 0 ? "blocker" : "obstacle";
}

lwm::RunReport run(const std::string& pipeline, const std::string& task, int episodes,
                   std::vector<std::string> sets = {}) {
  lwm::PipelineConfig c = lwm::load_pipeline(fs::path(LWM_CONFIG_DIR) / "pipelines" / (pipeline + ".xml"));
  sets.insert(sets.begin(), {"task.name=" + task, "run.episodes=" + std::to_string(episodes), "run.seed=0"});
  lwm::apply_overrides(c, {}, sets);
  lwm::validate_pipeline(c, host());
  return lwm::run_unit(host(), c);
}

/// The planner stages of lwm (and with `feedback`, of lwm-feedback: feedback/fcl, replan/ompl).
lwm::Stages planner_stages(bool feedback) {
  lwm::Stages s{host().create<lwm::WorldModel>("world_model", "reference", {}),
                host().create<lwm::CodeSpace>("codespace", "lua", {}),
                host().create<lwm::Upsampler>("upsample", "linear", {}),
                host().create<lwm::ActionPlanner>("action", "newton", {})};
  if (feedback) {
    s.feedback = host().create<lwm::FeedbackMonitor>("feedback", "fcl", {});
    s.replan = host().create<lwm::Replanner>("replan", "ompl", {});
  }
  return s;
}

/// Drives `task` from the reset with seed `seed` by `oracle`'s actions; whether it succeeded.
bool drive(lwm::Task& task, lwm::PlannerOracle& oracle, std::uint64_t seed) {
  task.reset(seed);
  if (!oracle.begin_episode()) return false;
  for (int t = 0; t < task.spec().horizon; ++t) {
    const std::optional<lwm::Action> a = oracle.action();
    if (!a) return false;
    const lwm::StepResult r = task.step(*a);
    if (r.success) return true;
    oracle.stepped(r);
  }
  return false;
}

}  // namespace

TEST(Dynamic, TheReferenceModelServesTheBaseProgram) {
  std::shared_ptr<lwm::TaskFamily> fam;
  auto task = make("metaworld/reach-dynamic", fam);
  task->reset(0);
  std::string origin;
  reference_substates(*task, &origin);
  EXPECT_EQ(origin, "reference:metaworld/reach.lua");
  auto maze = make("maze/paper-dynamic", fam);
  maze->reset(0);
  reference_substates(*maze, &origin);
  EXPECT_EQ(origin, "reference:maze/paper.lua");
}

class DynamicVariant : public ::testing::TestWithParam<std::string> {};

// Follows the reference plan as the episode runner does (action/newton, move on when the
// controller commands the sub-state) until the obstacle appears; the plan's rest then collides.
TEST_P(DynamicVariant, TheObstacleAppearsAcrossTheReferencePath) {
  std::shared_ptr<lwm::TaskFamily> fam;
  auto task = make(GetParam(), fam);
  auto newton = host().create<lwm::ActionPlanner>("action", "newton", {});
  const int obstacle = task->physics()->body_id(obstacle_of(GetParam()));
  ASSERT_GE(obstacle, 0) << "the obstacle is a body of the physics scene";
  int blocked = 0;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    task->reset(seed);
    std::string origin;
    const lwm::Trajectory subs = reference_substates(*task, &origin);
    ASSERT_FALSE(subs.empty());
    lwm::GripperScene scene(*task);
    auto sweep_rest = [&](std::size_t from) {
      scene.update(*task);
      std::vector<Vec3> path{task->state().ee};
      for (std::size_t k = from; k < subs.size(); ++k) path.push_back(subs[k].ee);
      return scene.sweep(path, 0.005, true);
    };
    EXPECT_FALSE(sweep_rest(0).hit) << "the base path is clear before the obstacle appears";
    const Vec3 parked = task->physics()->body_pose(obstacle).pos;
    std::size_t i = 0;
    int on = 0;
    bool appeared = false;
    for (int t = 0; t < task->spec().horizon && !appeared; ++t) {
      const lwm::ActionModel& model = task->action_model();
      lwm::StepResult r = task->step(newton->plan(model, task->state(), subs[i]));
      appeared = r.info.count("obstacle") != 0 && r.info.at("obstacle") > 0;
      const lwm::ActionModel& now = task->action_model();
      const Vec3 commanded = now.predict_tcp(lwm::Action::Zero(now.dim()));
      if (i + 1 < subs.size() && ((commanded - subs[i].ee).norm() <= 0.004 || ++on >= 25)) {
        ++i;
        on = 0;
      }
    }
    if (!appeared) continue;  // allowed (a leg too short to block), but rare: counted below
    EXPECT_GT((task->physics()->body_pose(obstacle).pos - parked).norm(), 0.3) << "it moved into the scene";
    const lwm::PathHit hit = sweep_rest(i);
    EXPECT_TRUE(hit.hit) << "the rest of the reference path runs into the new obstacle";
    if (hit.hit) {
      EXPECT_NE(std::find(hit.bodies.begin(), hit.bodies.end(), obstacle_of(GetParam())), hit.bodies.end());
      ++blocked;
    }
  }
  EXPECT_GE(blocked, 3) << "the obstacle blocks the path in most episodes";
}

INSTANTIATE_TEST_SUITE_P(Variants, DynamicVariant, ::testing::ValuesIn(kVariants), lwm_test::ParamName());

// Seeded episodes: each fails without feedback (the gripper or agent is stopped by the obstacle),
// and succeeds with feedback/fcl + replan/ompl, which saw the obstacle appear mid-episode.
TEST(Dynamic, FeedbackAndOmplSucceedWhereThePlanAloneFails) {
  for (const char* task : {"metaworld/reach-dynamic", "metaworld/pick-place-dynamic", "maze/paper-dynamic"}) {
    SCOPED_TRACE(task);
    const lwm::RunReport plain = run("lwm", task, 3);
    const lwm::RunReport fed = run("lwm-feedback", task, 3);
    ASSERT_EQ(plain.episodes.size(), 3u);
    ASSERT_EQ(fed.episodes.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      SCOPED_TRACE("episode " + std::to_string(k));
      const lwm::EpisodeRecord& p = plain.episodes[static_cast<std::size_t>(k)];
      const lwm::EpisodeRecord& f = fed.episodes[static_cast<std::size_t>(k)];
      EXPECT_EQ(p.seed, f.seed);
      EXPECT_EQ(p.status, lwm::EpisodeStatus::failure) << p.feedback;
      EXPECT_EQ(f.status, lwm::EpisodeStatus::success) << f.feedback;
      ASSERT_FALSE(f.feedback_records.empty());
      const lwm::FeedbackRecord& first = f.feedback_records.front();
      EXPECT_EQ(first.feedback.kind, lwm::FeedbackKind::collision);
      EXPECT_GE(first.feedback.step, 0) << "seen when the scene changed, not before execution";
      EXPECT_NE(std::find(first.feedback.bodies.begin(), first.feedback.bodies.end(),
                          obstacle_of(task)), first.feedback.bodies.end());
      EXPECT_NE(first.feedback.text.find("the scene changed"), std::string::npos) << first.feedback.text;
      EXPECT_TRUE(first.replan_ok) << first.note;
    }
  }
}

// Without the resweep, nothing looks at the plan again when the panel appears: only the watch's
// jam or stall detector notices, once the gripper is already pressed against it.
TEST(Dynamic, WithoutTheResweepTheObstacleIsNoticedOnlyOnContact) {
  const lwm::RunReport with = run("lwm-feedback", "metaworld/reach-dynamic", 3);
  const lwm::RunReport without = run("lwm-feedback", "metaworld/reach-dynamic", 3, {"feedback.resweep=false"});
  for (std::size_t k = 0; k < 3; ++k) {
    SCOPED_TRACE("episode " + std::to_string(k));
    ASSERT_FALSE(with.episodes[k].feedback_records.empty());
    ASSERT_FALSE(without.episodes[k].feedback_records.empty());
    const lwm::Feedback& early = with.episodes[k].feedback_records.front().feedback;
    const lwm::Feedback& late = without.episodes[k].feedback_records.front().feedback;
    EXPECT_EQ(early.kind, lwm::FeedbackKind::collision);
    EXPECT_TRUE(late.kind == lwm::FeedbackKind::jam || late.kind == lwm::FeedbackKind::stall) << late.kind;
    EXPECT_GT(late.step, early.step);
  }
}

TEST(Dynamic, MazeStraightLineProgramReachesTheGoalOnlyWithFeedback) {
  const std::string programs = "world_model.programs=" + std::string(LWM_ASSET_DIR) + "/programs-straight";
  const lwm::RunReport without = run("lwm", "maze/paper", 8, {programs});
  const lwm::RunReport with = run("lwm-feedback", "maze/paper", 8, {programs});
  ASSERT_EQ(without.episodes.size(), 8u);
  ASSERT_EQ(with.episodes.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_FALSE(without.episodes[i].success) << "episode " << i << ": the obstacle cells (1,2), (2,2) block the line";
    EXPECT_TRUE(with.episodes[i].success) << "episode " << i;
    EXPECT_GE(with.episodes[i].replans_ok, 1) << "episode " << i << ": the sweep must catch the line before it runs";
  }
}

// A learned policy must see what it has to avoid: a Meta-World variant's panel fills the second
// object's slots of the observation (11:14 position, 14:18 quaternion), which its base task
// leaves at zero.
TEST(Dynamic, AMetaWorldVariantObservesItsObstacleInTheSecondObjectsSlots) {
  std::shared_ptr<lwm::TaskFamily> fam;
  auto base = make("metaworld/reach", fam);
  EXPECT_TRUE(base->reset(0).segment(11, 7).isZero());
  auto task = make("metaworld/reach-dynamic", fam);
  const Eigen::VectorXd first = task->reset(0);
  EXPECT_EQ(first[13], task->spec().obs_low[13]) << "parked below the table (clipped to the bounds)";
  lwm::EpisodeRunner runner(*task, planner_stages(false), lwm::RunConfig{});
  ASSERT_TRUE(runner.prepare().ok);
  auto oracle = runner.oracle();
  task->reset(lwm::episode_seed(0, 0));
  ASSERT_TRUE(oracle->begin_episode());
  const int obstacle = task->physics()->body_id("obstacle");
  bool seen = false;
  for (int t = 0; t < 100 && !seen; ++t) {
    const lwm::StepResult r = task->step(*oracle->action());
    oracle->stepped(r);
    if (r.info.at("obstacle") == 0) continue;
    seen = true;
    const lwm::Pose p = task->physics()->body_pose(obstacle);
    EXPECT_LT((r.obs.segment<3>(11) - p.pos).norm(), 1e-12);
    EXPECT_LT(std::abs(std::abs(r.obs.segment<4>(14).dot(Eigen::Vector4d(p.rot.x(), p.rot.y(), p.rot.z(), p.rot.w()))) - 1), 1e-9);
    EXPECT_GT(r.obs[13], 0.0) << "above the table once it appeared";
  }
  EXPECT_TRUE(seen) << "the panel appears in episode 0";
}

// The planner oracle of a pipeline with feedback (which the learners' noisy demonstrations, DAgger
// and traces follow) watches and replans as the episode runner does: its actions repeat the
// runner's detour around the panel, while the oracle without feedback runs into it.
TEST(Dynamic, ThePlannerOracleWithFeedbackRepeatsTheRunnersDetour) {
  std::shared_ptr<lwm::TaskFamily> fam;
  auto task = make("metaworld/reach-dynamic", fam);
  lwm::EpisodeRunner runner(*task, planner_stages(true), lwm::RunConfig{});
  ASSERT_TRUE(runner.prepare().ok);
  lwm::EpisodeTransitions recorded;
  const lwm::EpisodeRecord e = runner.run_episode(0, &recorded);
  ASSERT_EQ(e.status, lwm::EpisodeStatus::success) << e.feedback;
  ASSERT_GE(e.replans_ok, 1);
  auto oracle = runner.oracle();
  task->reset(e.seed);
  ASSERT_TRUE(oracle->begin_episode());
  for (const lwm::Transition& t : recorded) {
    const std::optional<lwm::Action> a = oracle->action();
    ASSERT_TRUE(a.has_value());
    ASSERT_EQ(*a, t.action);
    oracle->stepped(task->step(*a));
  }
  EXPECT_TRUE(drive(*task, *oracle, e.seed)) << "and again from the same start";
  lwm::EpisodeRunner plain(*task, planner_stages(false), lwm::RunConfig{});
  ASSERT_TRUE(plain.prepare().ok);
  EXPECT_FALSE(drive(*task, *plain.oracle(), e.seed));
}

// The learners with feedback are the learners as they are, with lwm-feedback's stages: a change
// of either learner's settings must reach its feedback twin too.
TEST(Dynamic, TheFeedbackLearnersAreTheLearnersWithLwmFeedbacksStages) {
  const auto load = [](const std::string& name) {
    return lwm::load_pipeline(fs::path(LWM_CONFIG_DIR) / "pipelines" / (name + ".xml"));
  };
  const lwm::PipelineConfig fed = load("lwm-feedback");
  for (const char* learner : {"lwm-dpo", "lwm-dpo-plus"}) {
    SCOPED_TRACE(learner);
    const lwm::PipelineConfig plain = load(learner), twin = load(std::string(learner) + "-feedback");
    EXPECT_EQ(twin.values("learner"), plain.values("learner"));
    for (const char* slot : {"world_model", "codespace", "upsample", "action"})
      EXPECT_EQ(twin.values(slot), plain.values(slot)) << slot;
    for (const char* slot : {"feedback", "replan"}) {
      ASSERT_EQ(twin.stages.count(slot), 1u) << slot;
      EXPECT_EQ(twin.stages.at(slot).plugin, fed.stages.at(slot).plugin) << slot;
      EXPECT_EQ(twin.values(slot), fed.values(slot)) << slot;
    }
  }
}
