// ArmTask (lwm/arm_task.hpp) on the Sawyer of the Meta-World scenes, with a probe task that logs
// its hooks: the order of one control step, the clipped action evaluate() sees, the horizon, an
// action of the wrong size, the physics-fault return with the last good observation, state(),
// and the invariants bind() checks.
#include <lwm/arm_task.hpp>
#include <lwm/error.hpp>

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

const std::filesystem::path kAssets = LWM_ASSET_DIR;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// An elbow-up posture of the Sawyer; where exactly the hand is does not matter here.
Eigen::VectorXd sawyer_posture() {
  Eigen::VectorXd q(7);
  q << 1.57, -1.0, 0.0, 1.5, 0.0, 1.0, 0.0;
  return q;
}

class ProbeTask final : public lwm::ArmTask {
 public:
  explicit ProbeTask(int horizon, bool bound = true) {
    scene_ = lwm::load_scene(kAssets / "scenes/metaworld/reach.xml", kAssets);
    world_ = std::make_unique<lwm::PhysicsWorld>(scene_);
    lwm::ArmSpec spec = lwm::arm_spec(scene_.robots[0], "hand", "tcp");
    spec.rest = sawyer_posture();
    arm_ = std::make_unique<lwm::Arm>(*world_, scene_.robots[0].links, spec);
    lwm::EndEffectorDeltaController::Config c;
    c.box = {{-0.5, 0.4, 0.05}, {0.5, 1.0, 0.5}};
    c.rotation = lwm::Vec3(-1, 1, -1).asDiagonal();
    controller_ = std::make_unique<lwm::EndEffectorDeltaController>(*arm_, c);
    spec_.family = "test";
    spec_.name = "probe";
    spec_.horizon = horizon;
    spec_.obs_low = Eigen::VectorXd::Constant(3, -10.0);
    spec_.obs_high = Eigen::VectorXd::Constant(3, 10.0);
    if (bound) bind_all();
  }

  void bind_all() { bind(*world_, *arm_, *controller_, "test/probe"); }
  /// Binds an arm of another world: a programmer error.
  void bind_foreign_arm(lwm::Arm& arm) { bind(*world_, arm, *controller_, "test/probe"); }

  const lwm::TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t) override {
    world_->reset();
    arm_->place(sawyer_posture(), 0.0);
    controller_->reset();
    goal_ = lwm::Vec3(0.1, 0.8, 0.2);
    const Eigen::VectorXd obs = begin_episode();
    calls.clear();  // the steps' hooks only
    return obs;
  }

  lwm::PhysicsWorld& world() { return *world_; }
  const lwm::Arm& arm() const { return *arm_; }
  const lwm::EndEffectorDeltaController& controller() const { return *controller_; }

  std::vector<std::string> calls;  ///< the hooks, in the order they ran
  lwm::Action evaluated;           ///< the action evaluate() saw last

 private:
  void after_physics_step() override { calls.push_back("physics"); }
  void after_control_step(lwm::StepResult& r) override {
    calls.push_back("control");
    r.info["control"] = 1.0;
  }
  Eigen::VectorXd observe() override {
    calls.push_back("observe");
    return arm_->tcp_position();
  }
  void evaluate(const lwm::Action& a, lwm::StepResult& r) override {
    calls.push_back("evaluate");
    evaluated = a;
    r.success = a[0] > 0.0;
    r.reward = 7.0;
  }
  lwm::Vec3 object_position() const override { return {0.1, 0.6, 0.02}; }

  lwm::TaskSpec spec_;
  lwm::SceneDesc scene_;
  std::unique_ptr<lwm::PhysicsWorld> world_;
  std::unique_ptr<lwm::Arm> arm_;
  std::unique_ptr<lwm::EndEffectorDeltaController> controller_;
};

std::vector<std::string> one_step_calls(int substeps) {
  std::vector<std::string> c(substeps, "physics");
  c.insert(c.end(), {"control", "observe", "evaluate"});
  return c;
}

}  // namespace

TEST(ArmTask, AStepRunsTheControllerThenTheHooksInTheirOrder) {
  ProbeTask task(100);
  const Eigen::VectorXd first = task.reset(0);
  EXPECT_EQ(first, Eigen::VectorXd(task.arm().tcp_position())) << "the reset's observation";
  lwm::Action a(4);
  a << 2.0, kNaN, -0.5, -3.0;
  const lwm::StepResult r = task.step(a);
  EXPECT_EQ(task.calls, one_step_calls(task.controller().substeps()));
  lwm::Action clipped(4);
  clipped << 1.0, 0.0, -0.5, -1.0;
  EXPECT_EQ(task.evaluated, clipped) << "evaluate sees the clipped action, NaN as 0";
  EXPECT_EQ(r.obs, Eigen::VectorXd(task.arm().tcp_position()));
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.reward, 7.0);
  EXPECT_EQ(r.info.at("success"), 1.0);
  EXPECT_EQ(r.info.at("control"), 1.0) << "after_control_step may add to the info";
  EXPECT_EQ(r.info.at("ik_error"), task.controller().last_ik().position_error)
      << "the controller's diagnostics";
  EXPECT_FALSE(r.truncated);
  EXPECT_FALSE(r.physics_fault);
  EXPECT_EQ(task.step(lwm::Action::Zero(4)).info.at("success"), 0.0);
}

TEST(ArmTask, StateIsTheArmsTcpAndClosureWithTheTasksObjectAndGoal) {
  ProbeTask task(100);
  task.reset(0);
  lwm::Action close = lwm::Action::Zero(4);
  close[3] = 1.0;
  for (int t = 0; t < 10; ++t) task.step(close);
  const lwm::State s = task.state();
  EXPECT_EQ(s.ee, task.arm().tcp_position());
  EXPECT_EQ(s.obj, lwm::Vec3(0.1, 0.6, 0.02));
  EXPECT_EQ(s.goal, lwm::Vec3(0.1, 0.8, 0.2));
  EXPECT_EQ(s.gripper, task.arm().closure());
  EXPECT_GT(s.gripper, 0.5) << "the claws closed";
  EXPECT_EQ(&task.action_model(), &task.controller());
  EXPECT_EQ(task.physics(), &task.world());
}

TEST(ArmTask, TruncatesAtTheHorizonCountingFromTheReset) {
  ProbeTask task(3);
  for (int episode = 0; episode < 2; ++episode) {
    task.reset(episode);
    for (int t = 1; t <= 4; ++t) EXPECT_EQ(task.step(lwm::Action::Zero(4)).truncated, t >= 3) << t;
  }
}

TEST(ArmTask, AnActionOfTheWrongSizeThrowsNamingTheTaskAndCountsNoStep) {
  ProbeTask task(2);
  task.reset(0);
  const lwm::Vec3 ee = task.state().ee;
  try {
    task.step(lwm::Action::Zero(3));
    FAIL() << "no error for a 3-D action";
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("test/probe: actions have 4 values, got 3"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(task.calls.empty()) << "no hook ran";
  EXPECT_EQ(task.state().ee, ee) << "nothing moved";
  EXPECT_FALSE(task.step(lwm::Action::Zero(4)).truncated) << "the failed step was not counted";
  EXPECT_TRUE(task.step(lwm::Action::Zero(4)).truncated);
}

TEST(ArmTask, APhysicsFaultReturnsTheLastGoodObservationAndNothingElse) {
  ProbeTask task(100);
  task.reset(0);
  lwm::Action a = lwm::Action::Zero(4);
  a[0] = 1.0;
  const Eigen::VectorXd good = task.step(a).obs;
  lwm::PhysicsWorld& w = task.world();
  w.set_joint_state(w.joint_count() - 1, kNaN);  // a finger: the world blows up on its next step
  for (int t = 0; t < 2; ++t) {
    task.calls.clear();
    const lwm::StepResult r = task.step(a);
    EXPECT_TRUE(r.physics_fault);
    EXPECT_FALSE(w.healthy());
    EXPECT_EQ(r.obs, good) << "the observation of the last healthy step";
    EXPECT_TRUE(r.info.empty());
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.reward, 0.0);
    EXPECT_EQ(task.calls, std::vector<std::string>(task.controller().substeps(), "physics"))
        << "no observation, no evaluation";
  }
  const Eigen::VectorXd fresh = task.reset(1);
  EXPECT_TRUE(w.healthy());
  EXPECT_EQ(task.step(a).physics_fault, false);
  EXPECT_NE(fresh, good);
}

TEST(ArmTask, BindChecksItsInvariants) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(
      {
        ProbeTask task(100);
        task.bind_all();
      },
      "LWM_DEMAND\\(world_ == nullptr\\) failed");
  EXPECT_DEATH(
      {
        ProbeTask task(100, false);
        lwm::SceneDesc scene = lwm::load_scene(kAssets / "scenes/metaworld/reach.xml", kAssets);
        lwm::PhysicsWorld elsewhere(scene);
        lwm::ArmSpec spec = lwm::arm_spec(scene.robots[0], "hand", "tcp");
        spec.rest = sawyer_posture();
        lwm::Arm foreign(elsewhere, scene.robots[0].links, spec);
        task.bind_foreign_arm(foreign);
      },
      "LWM_DEMAND\\(&arm.world\\(\\) == &world\\) failed");
  EXPECT_DEATH(
      {
        ProbeTask task(100, false);
        task.step(lwm::Action::Zero(4));
      },
      "LWM_DEMAND\\(world_ != nullptr\\) failed");
  EXPECT_DEATH(ProbeTask(0), "LWM_DEMAND\\(spec\\(\\).horizon > 0\\) failed");
}
