// The kitchen tasks through the family plugin, as the runner loads them, checked against
// Franka Kitchen's facts (docs/kitchen.md, "Franka Kitchen's definitions"), with the goals, the
// reset noise and the success bound from the tasks' one definition of them
// (kitchen/task_ranges.hpp): goals at OBS_ELEMENT_GOALS, success iff the L2 error over OBS_ELEMENT_INDICES is below the bound
// (kettle: its position), reset noise and determinism, the joint-velocity action model's Jacobian
// against finite differences, and the reference programs succeeding through the whole LWM pipeline.
#include <lwm/episode_runner.hpp>
#include <lwm/error.hpp>
#include <lwm/physics.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>
#include <lwm/task.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include "kitchen/task_ranges.hpp"
#include "support/param_name.hpp"
#include "support/plugins.hpp"

namespace {

using lwm::Vec3;
namespace kt = lwm::kitchen;

using lwm_test::host;

std::unique_ptr<lwm::Task> make(const std::string& name) { return lwm_test::make_task("kitchen/" + name); }

/// Franka Kitchen's OBS_ELEMENT_INDICES (full qpos; docs/kitchen.md, "Franka Kitchen's
/// definitions") and the goals there (OBS_ELEMENT_GOALS).
struct Case {
  std::string name;
  std::vector<int> qpos;
  std::vector<double> goals;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"bottom-burner", {11, 12}, kt::kBottomBurner.goals},
      {"top-burner", {15, 16}, kt::kTopBurner.goals},
      {"light-switch", {17, 18}, kt::kLightSwitch.goals},
      {"slide-cabinet", {19}, kt::kSlideCabinet.goals},
      {"hinge-cabinet", {20, 21}, kt::kHingeCabinet.goals},
      {"microwave", {22}, kt::kMicrowave.goals},
      // position part; success on position
      {"kettle", {23, 24, 25}, {kt::kKettleGoal.x(), kt::kKettleGoal.y(), kt::kKettleGoal.z()}},
  };
  return c;
}

// The 59-D observation holds Franka Kitchen's qpos 0..8 at 0..8, qvel 0..8 at 9..17 and the
// element qpos 9..29 at 18..38.
int obs_index(int qpos) { return qpos < 9 ? qpos : qpos + 9; }

double rule_error(const Case& c, const Eigen::VectorXd& obs) {
  double sum = 0.0;
  for (std::size_t i = 0; i < c.qpos.size(); ++i) {
    const double e = obs[obs_index(c.qpos[i])] - c.goals[i];
    sum += e * e;
  }
  return std::sqrt(sum);
}

using lwm_test::Recorder;

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Kitchen : public ::testing::TestWithParam<Case> {};

double angle_about(const Vec3& p, double cx, double cy) { return std::atan2(p.y() - cy, p.x() - cx); }

}  // namespace

TEST(KitchenFamily, ListsTheSevenTasksAndNamesTheClosestForATypo) {
  auto fam = host().create<lwm::TaskFamily>("family", "kitchen");
  // The seven single-element tasks, then the multi-element one (tests/tasks/kitchen_multi_test.cpp).
  EXPECT_EQ(fam->task_names(), (std::vector<std::string>{"microwave", "kettle", "light-switch",
                                                         "slide-cabinet", "bottom-burner",
                                                         "top-burner", "hinge-cabinet", "multi"}));
  try {
    fam->make_task("micowave");
    FAIL() << "no error for an unknown task";
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'microwave'"), std::string::npos) << e.what();
  }
}

TEST(KitchenFamily, SpecFollowsFrankaKitchensTimingAndActionSpace) {
  auto task = make("microwave");
  const lwm::TaskSpec& s = task->spec();
  EXPECT_EQ(s.horizon, 280);
  EXPECT_DOUBLE_EQ(s.control_dt, 40 * 0.002);
  EXPECT_EQ(task->action_model().dim(), 9) << "7 arm joint velocities + 2 fingers";
  EXPECT_EQ(s.obs_low.size(), 59) << "9 qpos + 9 qvel + 21 element qpos + 20 element qvel";
  EXPECT_EQ(s.allowed_contacts, std::vector<std::string>{"microwave_door"});
  try {
    task->step(lwm::Action::Zero(4));
    FAIL() << "no error for a 4-D action";
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("actions have 9 values, got 4"), std::string::npos) << e.what();
  }
}

TEST(KitchenFamily, GoalsSitWhereTheElementsReachOBS_ELEMENT_GOALS) {
  // The hinge and axis positions come from the scene file (assets/scenes/kitchen/kitchen.xml);
  // each goal must be the object point turned or slid by Franka Kitchen's goal value.
  const double noise = kt::kElementNoise;  // elements start a little open
  {
    auto t = make("microwave");
    t->reset(3);
    const lwm::State s = t->state();
    const double turn = angle_about(s.goal, -0.7738, 0.338) - angle_about(s.obj, -0.7738, 0.338);
    EXPECT_NEAR(turn, kt::kMicrowave.goals[0], noise);
    EXPECT_NEAR((s.goal - Vec3(-0.7738, 0.338, s.goal.z())).norm(), 0.34, 1e-4) << "pin radius";
  }
  {
    auto t = make("hinge-cabinet");
    t->reset(3);
    const lwm::State s = t->state();
    EXPECT_NEAR(angle_about(s.goal, 0.54, -0.25) - angle_about(s.obj, 0.54, -0.25),
                kt::kHingeCabinet.goals[1], noise);
  }
  for (const auto& [name, ax, ay, goal] :
       {std::tuple{"bottom-burner", 0.18, 0.32, kt::kBottomBurner.goals[0]},
        std::tuple{"top-burner", 0.18, 0.45, kt::kTopBurner.goals[0]}}) {
    auto t = make(name);
    t->reset(3);
    const lwm::State s = t->state();
    EXPECT_NEAR(angle_about(s.goal, ax, ay) - angle_about(s.obj, ax, ay), goal, noise) << name;
  }
  {
    auto t = make("light-switch");
    t->reset(3);
    const lwm::State s = t->state();  // about +x through the lever's foot (0.44, 0.40, 1.64)
    const double a = std::atan2(s.goal.z() - 1.64, s.goal.y() - 0.40) - std::atan2(s.obj.z() - 1.64, s.obj.y() - 0.40);
    EXPECT_NEAR(a, kt::kLightSwitch.goals[0], noise);
  }
  {
    auto t = make("slide-cabinet");
    t->reset(3);
    const lwm::State s = t->state();
    EXPECT_NEAR(s.goal.x() - s.obj.x(), kt::kSlideCabinet.goals[0], noise);
    EXPECT_NEAR(s.goal.y(), s.obj.y(), 1e-9);
  }
  {
    auto t = make("kettle");
    t->reset(3);
    EXPECT_TRUE(t->state().goal.isApprox(kt::kKettleGoal, 1e-12));
  }
}

TEST(KitchenFamily, ResetNoiseIsSmallAndSeeded) {
  auto a = make("kettle"), b = make("kettle");
  Eigen::VectorXd lo = a->reset(0), hi = lo;
  for (std::uint64_t seed = 1; seed < 30; ++seed) {
    const Eigen::VectorXd o = a->reset(seed);
    ASSERT_EQ(o, b->reset(seed)) << "same seed, same start, bit for bit (seed " << seed << ")";
    EXPECT_EQ(a->state().ee, b->state().ee);
    lo = lo.cwiseMin(o);
    hi = hi.cwiseMax(o);
    for (int q = 9; q <= 22; ++q) {  // elements start closed, at most the noise open
      const double v = o[obs_index(q)];
      EXPECT_LE(std::abs(v), kt::kElementNoise + 1e-12) << "qpos " << q;
    }
    const Vec3 kettle = o.segment<3>(obs_index(23));
    EXPECT_LE(std::abs(kettle.x() - kt::kKettleStart.x()), kt::kKettleNoise + 1e-12);
    EXPECT_LE(std::abs(kettle.y() - kt::kKettleStart.y()), kt::kKettleNoise + 1e-12);
  }
  const Eigen::VectorXd spread = hi - lo;
  EXPECT_LE(spread.head(7).maxCoeff(), 2 * kt::kArmNoise + 1e-12) << "arm joints within the noise";
  EXPECT_GT(spread.head(7).minCoeff(), kt::kArmNoise) << "every arm joint is randomised";
  EXPECT_GT(spread[obs_index(23)], kt::kKettleNoise) << "the kettle is randomised";
}

TEST(KitchenFamily, JointVelocityJacobianMatchesFiniteDifferences) {
  auto task = make("slide-cabinet");
  task->reset(5);
  const lwm::ActionModel& m = task->action_model();
  ASSERT_EQ(m.dim(), 9);
  for (int t = 0; t < 3; ++t) {  // also away from the start posture
    lwm::Action a(9);
    for (int i = 0; i < 9; ++i) a[i] = 0.3 * std::sin(1.7 * i + t);
    const Eigen::MatrixXd j = m.jacobian(a);
    ASSERT_EQ(j.rows(), 3);
    ASSERT_EQ(j.cols(), 9);
    for (int i = 0; i < 9; ++i) {
      lwm::Action ap = a, am = a;
      ap[i] += 1e-6;
      am[i] -= 1e-6;
      const Vec3 fd = (m.predict_tcp(ap) - m.predict_tcp(am)) / 2e-6;
      EXPECT_LT((fd - j.col(i)).norm(), 1e-6) << "column " << i << " after " << t << " steps";
    }
    EXPECT_TRUE(j.rightCols(2).isZero()) << "the fingers do not move the tool centre point";
    EXPECT_GT(j.leftCols(7).norm(), 0.01);
    const Vec3 promised = m.predict_tcp(a);
    task->step(a);
    EXPECT_LT((task->state().ee - promised).norm(), 0.01) << "the arm reaches what predict_tcp said";
  }
  lwm::Action g = lwm::Action::Zero(9);
  m.set_gripper(g, 1.0);
  EXPECT_LT(g[7], 0.0) << "closing moves the fingers towards their lower limit";
  EXPECT_LT(g[8], 0.0);
  EXPECT_TRUE(g.head(7).isZero()) << "set_gripper leaves the arm alone";
}

TEST(KitchenFamily, WanderingArmKeepsThePhysicsHealthy) {
  // The benchmark's smooth wander (every channel 0.3 sin(0.05 t + 1.3 i)) sweeps the arm through
  // the kitchen and knocks the kettle off the counter in episode 2; it must land on the floor
  // (it once fell forever, until its speed faulted the physics).
  auto task = make("kettle");
  for (std::uint64_t ep = 0; ep < 3; ++ep) {
    task->reset(ep);
    for (int t = 0; t < task->spec().horizon; ++t) {
      lwm::Action a(9);
      for (int i = 0; i < 9; ++i) a[i] = 0.3 * std::sin(0.05 * t + 1.3 * i);
      const lwm::StepResult r = task->step(a);
      ASSERT_FALSE(r.physics_fault) << "episode " << ep << ", step " << t << ": " << task->physics()->fault();
    }
    EXPECT_GE(task->state().obj.z(), task->spec().object_floor_z - 0.005);
    if (ep == 2) {
      EXPECT_LT(task->state().obj.z(), 1.0) << "the case this test is about: the kettle fell";
    }
  }
}

TEST_P(Kitchen, ReferenceProgramSucceedsAndSuccessIsTheJointErrorRule) {
  // Episodes of the LWM pipeline with the shipped program: on every step the task's success flag
  // equals Franka Kitchen's rule on the observation (L2 error over the element's qpos below the
  // bound),
  // each episode starts unsolved and ends in success.
  const Case& c = GetParam();
  auto task = make(c.name);
  Recorder rec(*task);
  lwm::RunConfig run;
  run.seed = 21;
  lwm::EpisodeRunner runner(rec, lwm_test::reference_stages(), run);
  const lwm::ProgramRecord& program = runner.prepare();
  ASSERT_TRUE(program.ok) << program.error;
  int successes = 0;
  const int episodes = 4;
  for (int ep = 0; ep < episodes; ++ep) {
    SCOPED_TRACE("episode " + std::to_string(ep));
    const lwm::EpisodeRecord e = runner.run_episode(ep);
    ASSERT_FALSE(rec.steps.empty()) << e.status << ": " << e.feedback;
    EXPECT_GE(rule_error(c, rec.initial), kt::kSuccessError) << "episodes start unsolved";
    for (std::size_t t = 0; t < rec.steps.size(); ++t) {
      const lwm::StepResult& r = rec.steps[t];
      ASSERT_FALSE(r.physics_fault) << "step " << t;
      const double err = rule_error(c, r.obs);
      ASSERT_EQ(r.success, err < kt::kSuccessError) << "step " << t << ": rule error " << err;
      ASSERT_NEAR(r.info.at("element_error"), err, 1e-9) << "step " << t;
      ASSERT_GE(r.reward, 0.0);
      ASSERT_LE(r.reward, 10.0);
    }
    successes += e.success ? 1 : 0;
  }
  EXPECT_EQ(successes, episodes);
}

INSTANTIATE_TEST_SUITE_P(AllTasks, Kitchen, ::testing::ValuesIn(cases()), lwm_test::ParamName());
