// feedback/fcl through the host: the sweep on metaworld/reach-wall (a path through the wall is
// caught, one over it is not, allowed contacts suppress it), a jam driven into the wall, and
// stalls and lost objects on a scripted task without physics.
#include <lwm/physics.hpp>
#include <lwm/planning.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>

#include <gtest/gtest.h>

#include <algorithm>

#include "support/plugins.hpp"

using lwm::Action;
using lwm::Vec3;

namespace {

using lwm_test::host;

std::shared_ptr<lwm::FeedbackMonitor> monitor(const std::map<std::string, std::string>& params = {}) {
  return host().create<lwm::FeedbackMonitor>("feedback", "fcl", params);
}

struct WallTask {
  std::shared_ptr<lwm::TaskFamily> family;
  std::unique_ptr<lwm::Task> task;
};

/// metaworld/reach-wall, or nothing when this build's family does not have it yet.
WallTask reach_wall() {
  WallTask w;
  w.family = host().create<lwm::TaskFamily>("family", "metaworld");
  auto names = w.family->task_names();
  if (std::find(names.begin(), names.end(), "reach-wall") != names.end()) w.task = w.family->make_task("reach-wall");
  return w;
}

/// Linear sub-states at most 1 cm apart through `points`, from the task's current state.
lwm::Upsampled plan_through(const lwm::State& s, const std::vector<Vec3>& points) {
  lwm::Trajectory waypoints;
  lwm::Waypoint w = s;
  waypoints.push_back(w);
  for (const Vec3& q : points) {
    w.ee = q;
    waypoints.push_back(w);
  }
  lwm::Upsampled p;
  p.substates.push_back(waypoints.front());
  p.waypoint_of.push_back(0);
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    const Vec3 a = waypoints[k - 1].ee, b = waypoints[k].ee;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.01)));
    for (int j = 1; j <= n; ++j) {
      lwm::Waypoint x = waypoints[k];
      x.ee = a + (b - a) * (static_cast<double>(j) / n);
      p.substates.push_back(x);
      p.waypoint_of.push_back(static_cast<int>(k));
    }
  }
  EXPECT_EQ(lwm::upsample_contract_breach(p, waypoints.size()), "");
  return p;
}

/// What the engine does before an episode: prepare (once per task), then begin_episode.
void start(lwm::FeedbackMonitor& m, const lwm::Task& task) {
  m.prepare(task);
  m.begin_episode(task);
}

/// Steps the task towards `target` (1 cm per unit action), at most `steps` times; calls `each`
/// after every step and stops when it returns true.
template <class F>
int drive(lwm::Task& task, const Vec3& target, int steps, F each, double closure = 0.0) {
  for (int t = 0; t < steps; ++t) {
    const lwm::ActionModel& m = task.action_model();
    Action a = Action::Zero(m.dim());
    const Vec3 d = (target - m.predict_tcp(Action::Zero(m.dim()))) / 0.01;
    a.head<3>() = d / std::max(1.0, d.cwiseAbs().maxCoeff());
    m.set_gripper(a, closure);
    lwm::StepResult r = task.step(a);
    if (each(r, t)) return t;
  }
  return -1;
}

/// A task without physics whose state the test sets.
class ScriptedTask : public lwm::Task, public lwm::ActionModel {
 public:
  lwm::State now;
  ScriptedTask() {
    spec_.family = "fake";
    spec_.name = "scripted";
    spec_.horizon = 100;
  }
  const lwm::TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t) override { return Eigen::VectorXd::Zero(3); }
  lwm::StepResult step(const Action&) override { return {}; }
  lwm::State state() const override { return now; }
  const lwm::ActionModel& action_model() const override { return *this; }
  int dim() const override { return 4; }
  Vec3 predict_tcp(const Action&) const override { return now.ee; }
  Eigen::MatrixXd jacobian(const Action&) const override { return Eigen::MatrixXd::Zero(3, 4); }
  void set_gripper(Action&, double) const override {}

 private:
  lwm::TaskSpec spec_;
};

}  // namespace

TEST(FeedbackFcl, SweepFindsTheWallBetweenStartAndGoal) {
  WallTask w = reach_wall();
  if (!w.task) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  lwm::Task& task = *w.task;
  task.reset(3);
  const lwm::State s = task.state();
  auto m = monitor();
  start(*m, task);

  // Down in front of the wall, then straight through it to a low point behind.
  lwm::Upsampled through = plan_through(s, {Vec3(0.1, 0.62, 0.08), Vec3(0.1, 0.85, 0.08)});
  std::optional<lwm::Feedback> f = m->check_plan(task, through);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, lwm::FeedbackKind::collision);
  EXPECT_EQ(f->step, -1);
  EXPECT_EQ(f->waypoint, 2);
  EXPECT_EQ(f->bodies, std::vector<std::string>{"wall"});
  // The hand (0.065 m either side along y, its bottom 0.035 m above ee) and the open claws
  // (0.055 m) meet the wall's near face (y = 0.74) from ee y = 0.675 on.
  EXPECT_GE(f->numbers.at("y"), 0.675);
  EXPECT_LT(f->numbers.at("y"), 0.695) << "caught where the gripper meets the wall's near face";
  EXPECT_NEAR(f->numbers.at("z"), 0.08, 1e-9);
  EXPECT_NE(f->text.find("into wall"), std::string::npos) << f->text;
  EXPECT_NE(f->text.find("wall occupies x [-0.020, 0.220], y [0.740, 0.760], z [0.000, 0.120]"), std::string::npos)
      << f->text;
  EXPECT_NE(f->text.find("below ee"), std::string::npos) << f->text;

  // Over the top, with the claws' reach: clear.
  lwm::Upsampled over = plan_through(s, {Vec3(0.1, 0.62, 0.2), Vec3(0.1, 0.85, 0.2), Vec3(0.1, 0.85, 0.08)});
  EXPECT_FALSE(m->check_plan(task, over).has_value());

  // Low, but the claws just clear the top (it is 0.12 high, they reach 0.015 below ee)?
  lwm::Upsampled skim = plan_through(s, {Vec3(0.1, 0.62, 0.13), Vec3(0.1, 0.85, 0.13)});
  f = m->check_plan(task, skim);
  ASSERT_TRUE(f.has_value()) << "0.13 - 0.015 is below the wall's top";
  EXPECT_EQ(f->bodies, std::vector<std::string>{"wall"});

  // An allowed contact is no collision.
  auto allowing = monitor({{"allowed_contacts", "wall"}});
  start(*allowing, task);
  EXPECT_FALSE(allowing->check_plan(task, through).has_value());
}

TEST(FeedbackFcl, SweepSeesTheTaskObjectOnlyWhenNotAllowed) {
  WallTask w = reach_wall();
  if (!w.task) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  lwm::Task& task = *w.task;
  task.reset(5);
  const lwm::State s = task.state();
  ASSERT_EQ(task.spec().allowed_contacts, std::vector<std::string>{"puck"});
  // Slide the open gripper along y onto the puck at its height: the claws (0.05 m either side
  // of ee along y) cut through it. (Along x the puck would pass between them.)
  lwm::Upsampled p = plan_through(s, {s.obj + Vec3(0, -0.1, 0.01), s.obj + Vec3(0, 0, 0.01)});
  auto m = monitor();
  start(*m, task);
  EXPECT_FALSE(m->check_plan(task, p).has_value()) << "the task object is allowed";
  // A task whose spec allows nothing: the same path hits the puck.
  auto strict = monitor({{"padding", "0"}});
  class NoAllowed : public lwm::Task {
   public:
    explicit NoAllowed(lwm::Task& t) : t_(t), spec_(t.spec()) { spec_.allowed_contacts.clear(); }
    const lwm::TaskSpec& spec() const override { return spec_; }
    Eigen::VectorXd reset(std::uint64_t s) override { return t_.reset(s); }
    lwm::StepResult step(const Action& a) override { return t_.step(a); }
    lwm::State state() const override { return t_.state(); }
    const lwm::ActionModel& action_model() const override { return t_.action_model(); }
    const lwm::PhysicsWorld* physics() const override { return t_.physics(); }

   private:
    lwm::Task& t_;
    lwm::TaskSpec spec_;
  } bare(task);
  start(*strict, bare);
  std::optional<lwm::Feedback> f = strict->check_plan(bare, p);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->bodies, std::vector<std::string>{"puck"});
}

TEST(FeedbackFcl, AHeldObjectIsSweptAlongButMayStayOnWhatItRestsOn) {
  std::shared_ptr<lwm::TaskFamily> family = host().create<lwm::TaskFamily>("family", "metaworld");
  auto names = family->task_names();
  if (std::find(names.begin(), names.end(), "pick-place-wall") == names.end())
    GTEST_SKIP() << "metaworld/pick-place-wall is not in this build";
  std::unique_ptr<lwm::Task> task = family->make_task("pick-place-wall");
  task->reset(1);
  const Vec3 obj = task->state().obj;
  auto never = [](const lwm::StepResult&, int) { return false; };
  drive(*task, obj + Vec3(0, 0, 0.1), 40, never);
  drive(*task, Vec3(obj.x(), obj.y(), std::max(0.025, obj.z() + 0.005)), 40, never);
  drive(*task, Vec3(obj.x(), obj.y(), std::max(0.025, obj.z() + 0.005)), 25, never, 1.0);
  ASSERT_GT(task->state().gripper, 0.3) << "closed on the puck";
  lwm::GripperScene scene(*task);
  ASSERT_EQ(scene.held(), "puck");
  EXPECT_FALSE(scene.held_shapes().empty());
  EXPECT_TRUE(scene.contacts(scene.tcp()).empty()) << "the puck still stands on the table: that is no collision";
  EXPECT_FALSE(scene.collides(scene.tcp() - Vec3(0, 0, 0.005)));
  // Carried low into the wall, the puck hits it as well as the claws.
  const Vec3 into(0.1, 0.735, 0.06);
  bool puck_hits = false;
  for (const auto& c : scene.contacts(into, 16)) puck_hits |= c.shape_a.rfind("held:puck", 0) == 0 && c.body_b == "wall";
  EXPECT_TRUE(puck_hits);
  // Without carrying, only the gripper counts.
  lwm::GripperSceneOptions o;
  o.carry_held_object = false;
  lwm::GripperScene bare(*task, o);
  EXPECT_EQ(bare.held(), "");
  for (const auto& c : bare.contacts(into, 16)) EXPECT_NE(c.shape_a.rfind("held:", 0), 0u) << c.shape_a;
}

TEST(FeedbackFcl, DrivingIntoTheWallIsAJam) {
  WallTask w = reach_wall();
  if (!w.task) GTEST_SKIP() << "metaworld/reach-wall is not in this build";
  lwm::Task& task = *w.task;
  task.reset(3);
  auto m = monitor({{"stall_steps", "0"}, {"lost_distance", "0"}});
  start(*m, task);
  // Down in front of the wall, clear of it and of the puck: nothing fires.
  const Vec3 front(0.1, 0.62, 0.07);
  lwm::Waypoint target = task.state();
  target.ee = front;
  int fired = drive(task, front, 60, [&](const lwm::StepResult& r, int t) {
    return m->watch(task, r, target, t, 0).has_value();
  });
  EXPECT_EQ(fired, -1) << "free motion must not look like a jam";
  // Then press on into the wall.
  const Vec3 behind(0.1, 0.85, 0.07);
  target.ee = behind;
  std::optional<lwm::Feedback> jam;
  fired = drive(task, behind, 80, [&](const lwm::StepResult& r, int t) {
    jam = m->watch(task, r, target, t, 0);
    return jam.has_value();
  });
  ASSERT_GE(fired, 0) << "pressing into the wall must be seen as a jam";
  EXPECT_EQ(jam->kind, lwm::FeedbackKind::jam);
  EXPECT_EQ(jam->bodies, std::vector<std::string>{"wall"});
  EXPECT_GT(jam->numbers.at("force"), 150.0);
  EXPECT_LT(jam->numbers.at("force_y"), 0.0) << "the wall pushes the gripper back towards the robot";
  EXPECT_NE(jam->text.find("jammed against wall"), std::string::npos) << jam->text;
}

TEST(FeedbackFcl, StallFiresAfterStallStepsFarFromTheTarget) {
  ScriptedTask task;
  auto m = monitor({{"sweep", "false"}, {"stall_steps", "5"}, {"stall_distance", "0.03"}});
  start(*m, task);
  lwm::Waypoint target;
  target.ee = Vec3(0.0, 0.0, 0.0);
  task.now.ee = Vec3(0.02, 0, 0);  // close enough: following
  for (int t = 0; t < 20; ++t) EXPECT_FALSE(m->watch(task, {}, target, t, 3).has_value()) << t;
  task.now.ee = Vec3(0.05, 0, 0);  // held back
  for (int t = 20; t < 24; ++t) EXPECT_FALSE(m->watch(task, {}, target, t, 3).has_value()) << t;
  std::optional<lwm::Feedback> f = m->watch(task, {}, target, 24, 3);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, lwm::FeedbackKind::stall);
  EXPECT_EQ(f->step, 24);
  EXPECT_DOUBLE_EQ(f->numbers.at("distance"), 0.05);
  EXPECT_EQ(f->numbers.at("substate"), 3);
  EXPECT_NE(f->text.find("stopped following the plan"), std::string::npos) << f->text;
  EXPECT_FALSE(m->watch(task, {}, target, 25, 3).has_value()) << "counts again from zero";
  // A new plan starts the count afresh.
  for (int t = 26; t < 29; ++t) m->watch(task, {}, target, t, 3);
  m->check_plan(task, {});
  EXPECT_FALSE(m->watch(task, {}, target, 29, 0).has_value());
}

TEST(FeedbackFcl, LostObjectOnlyWhileThePlanHoldsIt) {
  ScriptedTask task;
  auto m = monitor({{"sweep", "false"}, {"stall_steps", "0"}});
  start(*m, task);
  lwm::Waypoint target;
  target.gripper = 0.6;
  task.now.ee = Vec3(0, 0.6, 0.1);
  task.now.obj = Vec3(0, 0.6, 0.095);
  task.now.gripper = 0.5;
  EXPECT_FALSE(m->watch(task, {}, target, 0, 0).has_value());  // grasped
  task.now.obj = Vec3(0, 0.6, 0.02);                             // dropped to the table
  std::optional<lwm::Feedback> f = m->watch(task, {}, target, 1, 0);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, lwm::FeedbackKind::lost_object);
  EXPECT_NEAR(f->numbers.at("distance"), 0.08, 1e-12);
  EXPECT_NE(f->text.find("slipped out of the gripper"), std::string::npos) << f->text;
  EXPECT_FALSE(m->watch(task, {}, target, 2, 0).has_value()) << "reported once";

  // Releasing on purpose is not losing it.
  task.now.obj = task.now.ee;
  EXPECT_FALSE(m->watch(task, {}, target, 3, 0).has_value());
  target.gripper = 0.0;
  task.now.obj = Vec3(0, 0.6, 0.02);
  EXPECT_FALSE(m->watch(task, {}, target, 4, 0).has_value());
  // Nor is an object the gripper never held.
  target.gripper = 1.0;
  task.now.gripper = 1.0;
  EXPECT_FALSE(m->watch(task, {}, target, 5, 0).has_value());
}

TEST(FeedbackFcl, SweepNeedsPhysicsUnlessSwitchedOffAndPrepareSaysSo) {
  ScriptedTask task;
  try {
    monitor()->prepare(task);  // configure time, before any episode
    FAIL() << "expected an error";
  } catch (const lwm::ParamError& e) {
    EXPECT_EQ(e.key, "sweep");
    EXPECT_NE(e.problem.find("task fake/scripted has no physics world"), std::string::npos) << e.problem;
    EXPECT_NE(e.problem.find("feedback.sweep=false"), std::string::npos) << e.problem;
  }
  auto watching = monitor({{"sweep", "false"}});
  EXPECT_NO_THROW(start(*watching, task));
  EXPECT_FALSE(watching->check_plan(task, plan_through(task.now, {Vec3(0.1, 0, 0)})).has_value());
}

TEST(FeedbackFcl, PrepareRefusesBodiesTheSceneLacks) {
  auto task = lwm_test::make_task("metaworld/reach");
  for (const char* key : {"gripper_bodies", "allowed_contacts"}) {
    SCOPED_TRACE(key);
    try {
      monitor({{key, "rightclaw, no_such_link"}})->prepare(*task);
      FAIL() << "expected an error";
    } catch (const lwm::Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("feedback/fcl: task metaworld/reach: "), std::string::npos) << m;
      EXPECT_NE(m.find("'no_such_link' is not a body of scene"), std::string::npos) << m;
    }
  }
  EXPECT_NO_THROW(monitor()->prepare(*task)) << "before the task's first reset";
}

TEST(FeedbackFcl, BadParametersAreConfigureTimeErrors) {
  EXPECT_THROW(monitor({{"sweep_step", "0"}}), lwm::Error);
  EXPECT_THROW(monitor({{"hold_closure", "1.5"}}), lwm::Error);
  EXPECT_THROW(monitor({{"jam_steps", "0"}}), lwm::Error);
}
