// Meta-World's stick tasks (stick-push, stick-pull) through the family plugin, as the runner loads
// them: where the reset puts the stick, the thermos and the goal over many seeds, the thermos as
// the observation's second object (11:18, and the other tasks keeping those slots empty), the
// success rules on constructed states (the thermos moved on its slides, the stick teleported) and
// against the observation on every step of real episodes, and the reference programs succeeding
// through the whole LWM pipeline with the stick held by pad friction. Ranges and offsets are the
// tasks' own (metaworld/task_ranges.hpp); the rest is written from docs/metaworld-definitions.md,
// and assets/scenes/metaworld/stick_and_thermos.xml.
#include <lwm/physics.hpp>
#include <lwm/task.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "metaworld/task_ranges.hpp"
#include "support/plugins.hpp"
#include "support/reference_episodes.hpp"

namespace {

using lwm::Vec3;
namespace mw = lwm::metaworld;

std::unique_ptr<lwm::Task> make(const std::string& name) { return lwm_test::make_task("metaworld/" + name); }

Vec3 stick(const Eigen::VectorXd& o) { return o.segment<3>(4); }
Vec3 thermos(const Eigen::VectorXd& o) { return o.segment<3>(11); }
Vec3 goal(const Eigen::VectorXd& o) { return o.segment<3>(36); }
/// The stick's +x end from the observation: its centre and orientation (x y z w at 7:11).
Vec3 stick_end(const Eigen::VectorXd& o) {
  const Eigen::Quaterniond q(o[10], o[7], o[8], o[9]);
  return stick(o) + q * Vec3(0.05, 0, 0);
}

lwm::PhysicsWorld& world_of(lwm::Task& t) { return *const_cast<lwm::PhysicsWorld*>(t.physics()); }

/// stick-pull's rule on the observation: the loop's middle within the radius of the goal, the
/// stick's end through the loop.
bool pull_rule(const Eigen::VectorXd& o) {
  const Vec3 end = stick_end(o), loop = thermos(o);
  return (loop - goal(o)).norm() <= mw::kStickPull.success && end.x() >= loop.x() &&
         std::abs(end.y() - loop.y()) <= mw::kStickInLoop.y() &&
         std::abs(end.z() - loop.z()) <= mw::kStickInLoop.z();
}

/// Moves the thermos by `d` (x, y) from its start on its slides, at rest.
void slide_thermos(lwm::Task& t, const Vec3& start_slides, const Vec3& d) {
  lwm::PhysicsWorld& w = world_of(t);
  w.set_joint_state(w.joint_id("obj_slidex"), start_slides.x() + d.x(), 0.0);
  w.set_joint_state(w.joint_id("obj_slidey"), start_slides.y() + d.y(), 0.0);
}

}  // namespace

TEST(MetaWorldStick, ResetPlacesStickThermosAndGoal) {
  for (const bool push : {true, false}) {
    const mw::DrawnRanges& r = push ? mw::kStickPush : mw::kStickPull;
    auto task = make(push ? "stick-push" : "stick-pull");
    SCOPED_TRACE(task->spec().name);
    for (std::uint64_t seed = 0; seed < 30; ++seed) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      const Eigen::VectorXd o = task->reset(seed);
      const lwm::State s = task->state();
      EXPECT_TRUE(r.object.contains(s.obj, 2e-3)) << s.obj.transpose() << ": the stick lies on the table";
      EXPECT_TRUE(r.goal.contains(s.goal, 1e-9)) << s.goal.transpose();
      EXPECT_GE((s.obj - s.goal).head<2>().norm(), r.apart);
      EXPECT_LT((stick(o) - s.obj).norm(), 1e-12) << "observation 4:7 is State::obj, the stick";
      EXPECT_LT((goal(o) - s.goal).norm(), 1e-12);
      // The thermos's point where Meta-World starts it: the axis (push) or the loop's middle
      // (pull), both at (0.2, 0.6, 0.132); its quaternion zeros, as Meta-World reports it.
      EXPECT_LT((thermos(o) - Vec3(0.2, 0.6, 0.132)).norm(), 1e-9) << thermos(o).transpose();
      EXPECT_TRUE(o.segment<4>(14).isZero()) << "Meta-World's quaternion of zeros";
      EXPECT_EQ(o.segment<7>(29), o.segment<7>(11)) << "the frame before, on reset a copy";
      EXPECT_FALSE(task->step(lwm::Action::Zero(4)).success) << "nothing is done at the start";
    }
  }
}

TEST(MetaWorldStick, SecondObjectFollowsTheThermos) {
  for (const bool push : {true, false}) {
    auto task = make(push ? "stick-push" : "stick-pull");
    SCOPED_TRACE(task->spec().name);
    const Vec3 slides = push ? mw::kStickPushSlides : mw::kStickPullSlides;
    const Eigen::VectorXd o0 = task->reset(2);
    slide_thermos(*task, slides, Vec3(0.1, -0.05, 0));
    const Eigen::VectorXd o1 = task->step(lwm::Action::Zero(4)).obs;
    EXPECT_LT((thermos(o1) - thermos(o0) - Vec3(0.1, -0.05, 0)).norm(), 2e-3) << thermos(o1).transpose();
    EXPECT_EQ(o1.segment<7>(29), o0.segment<7>(11)) << "18:36 is the frame before";
    EXPECT_LT((stick(o1) - stick(o0)).norm(), 1e-3) << "the stick stays where it lies";
  }
}

TEST(MetaWorldStick, OtherTasksKeepTheSecondSlotEmpty) {
  // The second object is the stick tasks' own: every other task (dynamic variants aside, whose
  // panel takes the slots) observes zeros there, as before the hook.
  auto family = lwm_test::host().create<lwm::TaskFamily>("family", "metaworld", {});
  int checked = 0;
  for (const std::string& name : family->task_names()) {
    if (name.rfind("stick-", 0) == 0 || name.find("-dynamic") != std::string::npos) continue;
    auto task = family->make_task(name);
    EXPECT_TRUE(task->reset(1).segment<7>(11).isZero()) << name;
    EXPECT_TRUE(task->step(lwm::Action::Ones(4)).obs.segment<7>(11).isZero()) << name;
    ++checked;
  }
  EXPECT_EQ(checked, 48);
}

TEST(MetaWorldStick, PushRuleWantsTheThermosAtTheGoalAndTheStickHeld) {
  // The thermos slid to the goal counts only with the stick held up between the pads: lying on
  // the table the stick is not held, so nothing is done.
  auto task = make("stick-push");
  task->reset(4);
  const Vec3 g = task->state().goal;
  slide_thermos(*task, mw::kStickPushSlides, Vec3(g.x() - 0.2, g.y() - 0.6, 0));
  const lwm::StepResult r = task->step(lwm::Action::Zero(4));
  EXPECT_LT((thermos(r.obs) - g).norm(), 0.01) << "the thermos at the goal";
  EXPECT_FALSE(r.success) << "the stick still lies on the table";
  EXPECT_LT(r.reward, 10.0);
  EXPECT_EQ(r.info.at("grasp_success"), 0.0);
}

TEST(MetaWorldStick, PullRuleWantsTheLoopAtTheGoalAndTheStickThrough) {
  // The loop slid to the goal and the stick teleported into it, its end past or short of the
  // loop's middle, or past it beside the loop (outside the post); then the loop short of the goal.
  auto task = make("stick-pull");
  lwm::PhysicsWorld& w = world_of(*task);
  struct Probe {
    Vec3 end_from_loop, off_goal;
    bool success;
  };
  for (const Probe& p : {Probe{{0.02, 0, -0.035}, {0, 0, 0}, true}, Probe{{-0.02, 0, -0.035}, {0, 0, 0}, false},
                         Probe{{0.02, 0.035, -0.035}, {0, 0, 0}, true}, Probe{{0.02, -0.075, -0.035}, {0, 0, 0}, false},
                         Probe{{0.02, 0, -0.035}, {0.05, 0, 0}, false}}) {
    task->reset(5);
    const Vec3 g = task->state().goal;
    const Vec3 loop = g + p.off_goal + Vec3(0, 0, 0.112);
    slide_thermos(*task, mw::kStickPullSlides, Vec3(loop.x() - 0.2, loop.y() - 0.6, 0));
    lwm::Pose pose;
    pose.pos = loop + p.end_from_loop - Vec3(0.05, 0, 0);
    w.set_body_pose(w.body_id("stick"), pose);
    const lwm::StepResult r = task->step(lwm::Action::Zero(4));
    EXPECT_EQ(r.success, pull_rule(r.obs)) << p.end_from_loop.transpose() << ", " << p.off_goal.transpose();
    EXPECT_EQ(r.success, p.success) << "end " << stick_end(r.obs).transpose() << ", loop "
                                    << thermos(r.obs).transpose() << ", goal " << goal(r.obs).transpose();
  }
}

TEST(MetaWorldStick, ReferenceProgramsMeetTheRules) {
  const int episodes = 6;
  {
    auto task = make("stick-push");
    const int successes = lwm_test::check_reference_episodes(
        *task, episodes,
        [](const lwm_test::Recorder& rec, std::size_t t) {
          const lwm::StepResult& r = rec.steps[t];
          return (thermos(r.obs) - goal(r.obs)).norm() <= mw::kStickPush.success &&
                 stick(r.obs).z() > mw::kStickPush.object.lo.z() + 0.01 && r.obs[3] > 0 &&
                 r.info.at("grasped") == 1.0;
        },
        [](const lwm_test::Recorder& rec) {
          EXPECT_GT(thermos(rec.steps.back().obs).x() - thermos(rec.initial).x(), 0.08) << "pushed along +x";
          EXPECT_EQ(rec.steps.back().reward, 10.0);
        });
    EXPECT_EQ(successes, episodes);
  }
  {
    auto task = make("stick-pull");
    const int successes = lwm_test::check_reference_episodes(
        *task, episodes, [](const lwm_test::Recorder& rec, std::size_t t) { return pull_rule(rec.steps[t].obs); },
        [](const lwm_test::Recorder& rec) {
          const lwm::StepResult& last = rec.steps.back();
          EXPECT_GT((thermos(last.obs) - thermos(rec.initial)).norm(), 0.1) << "dragged";
          EXPECT_EQ(last.info.at("grasped"), 1.0) << "the stick still between the pads";
          EXPECT_EQ(last.reward, 10.0);
        });
    EXPECT_EQ(successes, episodes);
  }
}
