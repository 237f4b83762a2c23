// The Meta-World grasping tasks through the family plugin: a scripted grasp lifts the puck by pad
// friction alone and carries it without slipping; success rules on constructed states (objects
// teleported next to the goal); reset ranges and rejection radii over many seeds. The ranges and
// radii are the tasks' own (metaworld/task_ranges.hpp).
#include <lwm/episode_runner.hpp>
#include <lwm/error.hpp>
#include <lwm/physics.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/task.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "metaworld/task_ranges.hpp"
#include "support/param_name.hpp"
#include "support/plugins.hpp"

namespace {

namespace mw = lwm::metaworld;


std::unique_ptr<lwm::Task> make(const std::string& name) { return lwm_test::make_task("metaworld/" + name); }

// Tests construct states by teleporting free bodies; the task's world is otherwise read-only.
lwm::PhysicsWorld& world_of(lwm::Task& task) {
  return *const_cast<lwm::PhysicsWorld*>(task.physics());
}

void teleport(lwm::Task& task, const std::string& body, const lwm::Vec3& pos) {
  lwm::PhysicsWorld& w = world_of(task);
  lwm::Pose p;
  p.pos = pos;
  w.set_body_pose(w.body_id(body), p);
}

// One step towards `ee` (at most 1 cm per axis, as the action space allows) with the gripper at
// `closure`, aimed through the task's own action model.
lwm::StepResult step_towards(lwm::Task& task, const lwm::Vec3& ee, double closure) {
  const lwm::ActionModel& m = task.action_model();
  lwm::Vec3 d = (ee - m.predict_tcp(lwm::Action::Zero(4))) / 0.01;
  const double biggest = d.cwiseAbs().maxCoeff();
  if (biggest > 1.0) d /= biggest;
  lwm::Action a = lwm::Action::Zero(4);
  a.head<3>() = d;
  m.set_gripper(a, closure);
  return task.step(a);
}

lwm::StepResult go(lwm::Task& task, const lwm::Vec3& ee, double closure, int steps) {
  lwm::StepResult r;
  for (int t = 0; t < steps; ++t) r = step_towards(task, ee, closure);
  return r;
}

}  // namespace

class ScriptedGrasp : public ::testing::TestWithParam<const char*> {};

TEST_P(ScriptedGrasp, LiftsTheObjectAndCarriesItBetweenThePads) {
  // Friction only: no grasp assist exists. Down open around the object's middle, close, wait,
  // lift 10 cm, carry 15 cm sideways and 10 cm forward at full speed. pick-place's puck is
  // 0.75 kg; hand-insert's box is 10 g, which pads squeezing too hard (or contacts without
  // friction anchors) shake out.
  auto task = make(GetParam());
  int clean_carries = 0;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    task->reset(seed);
    const lwm::Vec3 obj0 = task->state().obj;
    go(*task, obj0 + lwm::Vec3(0, 0, 0.1), 0.0, 20);
    go(*task, obj0 + lwm::Vec3(0, 0, 0.005), 0.0, 15);
    lwm::StepResult r = go(*task, obj0 + lwm::Vec3(0, 0, 0.005), 1.0, 25);
    EXPECT_EQ(r.info.at("grasped"), 1.0) << "both pads touch the object";
    EXPECT_GT(task->state().gripper, 0.4) << "the claws closed onto the object";
    EXPECT_LT(task->state().gripper, 0.65) << "... and were stopped by it";
    go(*task, obj0 + lwm::Vec3(0, 0, 0.105), 1.0, 25);
    lwm::State s = task->state();
    ASSERT_GE(s.obj.z() - obj0.z(), 0.05) << "lifted at least 5 cm";
    const lwm::Vec3 held = s.obj - s.ee;  // where the object sits in the hand
    double drift = 0.0;
    bool always_between = true;
    const lwm::Vec3 far = obj0 + lwm::Vec3(obj0.x() > 0 ? -0.15 : 0.15, 0.1, 0.105);
    for (int t = 0; t < 30; ++t) {
      r = step_towards(*task, far, 1.0);
      s = task->state();
      drift = std::max(drift, (s.obj - s.ee - held).norm());
      // Between the pads: centred in y (the claws close along y), inside the pads' width in x,
      // level with them in z (they span ee +- 0.015).
      always_between = always_between && std::abs(s.obj.y() - s.ee.y()) < 0.005 &&
                       std::abs(s.obj.x() - s.ee.x()) < 0.01 &&
                       std::abs(s.obj.z() - s.ee.z()) < 0.015 && r.info.at("grasped") == 1.0;
    }
    EXPECT_TRUE(always_between);
    EXPECT_LT(drift, 0.01) << "the object does not slip in the hand";
    EXPECT_GT(s.obj.z() - obj0.z(), 0.09) << "still up";
    clean_carries += always_between && drift < 0.01;
  }
  EXPECT_EQ(clean_carries, 6);
}

INSTANTIATE_TEST_SUITE_P(Objects, ScriptedGrasp, ::testing::Values("pick-place", "hand-insert"),
                         lwm_test::ParamName());

TEST(MetaWorldGrasp, OpeningTheClawsDropsThePuck) {
  auto task = make("pick-place");
  task->reset(3);
  const lwm::Vec3 puck0 = task->state().obj;
  go(*task, puck0 + lwm::Vec3(0, 0, 0.1), 0.0, 20);
  go(*task, puck0 + lwm::Vec3(0, 0, 0.005), 0.0, 15);
  go(*task, puck0 + lwm::Vec3(0, 0, 0.005), 1.0, 25);
  go(*task, puck0 + lwm::Vec3(0, 0, 0.105), 1.0, 25);
  ASSERT_GT(task->state().obj.z(), 0.09);
  go(*task, puck0 + lwm::Vec3(0, 0, 0.105), 0.0, 40);
  EXPECT_NEAR(task->state().obj.z(), 0.02, 0.003) << "fell back onto the table";
}

TEST(MetaWorldGrasp, StrongerClawsHoldThePuckThroughReversalsAlongTheirAxis) {
  // push's puck gripped at its middle, then dragged along y, the axis the claws close along, with
  // the hand reversing every other step, as a policy that dithers at the start of its drag does.
  // Along y only the claws' servos hold the puck; with finger_force 150 N instead of 60 N it lags
  // the hand less (measured: the worst lag over six seeds, printed below).
  auto worst_lag = [](double finger_force) {
    auto task = lwm_test::make_task("metaworld/push", {{"finger_force", std::to_string(finger_force)}});
    double worst = 0.0;
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
      task->reset(seed);
      const lwm::Vec3 puck0 = task->state().obj;
      go(*task, puck0 + lwm::Vec3(0, 0, 0.1), 0.0, 20);
      go(*task, lwm::Vec3(puck0.x(), puck0.y(), 0.025), 0.0, 15);
      go(*task, lwm::Vec3(puck0.x(), puck0.y(), 0.025), 1.0, 3);
      for (int t = 0; t < 12; ++t) {
        lwm::Action a = lwm::Action::Zero(4);
        a[1] = t % 2 == 0 ? 1.0 : -0.6;
        a[3] = 1.0;
        task->step(a);
        const lwm::State s = task->state();
        worst = std::max(worst, std::abs(s.obj.y() - s.ee.y()));
      }
    }
    return worst;
  };
  const double weak = worst_lag(60.0), strong = worst_lag(150.0);
  std::printf("worst lag along y: %.1f mm at 60 N, %.1f mm at 150 N\n", 1000 * weak, 1000 * strong);
  EXPECT_LT(strong, 0.5 * weak);
  try {
    lwm_test::make_task("metaworld/push", {{"finger_force", "0"}});
    FAIL() << "finger_force 0 was accepted";
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("finger_force"), std::string::npos) << e.what();
  }
}

// Success rules: the object put at distances just inside and just outside each task's radius
// from its goal, then one step with the gripper open and the hand away.
struct Rule {
  const char* task;
  const char* body;
  double radius;
};

void PrintTo(const Rule& r, std::ostream* os) { *os << r.task; }

class GraspSuccessRule : public ::testing::TestWithParam<Rule> {};

TEST_P(GraspSuccessRule, HoldsExactlyWithinTheRadius) {
  const Rule rule = GetParam();
  auto task = make(rule.task);
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    task->reset(seed);
    const lwm::Vec3 goal = task->state().goal;
    // Straight above the goal (which is where the object rests or floats free); a free body
    // falls for one step (0.0125 s, under 1 mm) after the teleport: stay clear of the border by
    // more than that.
    for (const double d : {0.0, rule.radius - 0.01, rule.radius + 0.01, rule.radius + 0.05}) {
      task->reset(seed);
      go(*task, lwm::Vec3(0, 0.45, 0.35), 0.0, 20);  // the hand out of the way
      teleport(*task, rule.body, goal + lwm::Vec3(0, 0, d));
      const lwm::StepResult r = task->step(lwm::Action::Zero(4));
      const double dist = (task->state().obj - goal).norm();
      SCOPED_TRACE(std::string(rule.task) + " seed " + std::to_string(seed) + " offset " +
                   std::to_string(d));
      EXPECT_NEAR(dist, d, 0.002);
      EXPECT_EQ(r.success, d < rule.radius);
      EXPECT_EQ(r.info.at("success"), r.success ? 1.0 : 0.0);
      // Meta-World pays 10 within its target radius, 0.05 m, even where success reaches further.
      if (d < 0.05) {
        EXPECT_DOUBLE_EQ(r.reward, 10.0);
      }
      EXPECT_GE(r.reward, 0.0);
      EXPECT_LE(r.reward, 10.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Tasks, GraspSuccessRule,
                         ::testing::Values(
                             Rule{"pick-place", "puck", mw::kPickPlace.success},
                             Rule{"pick-place-wall", "puck", mw::kPickPlaceWall.success},
                             Rule{"bin-picking", "cube", mw::kBinPicking.success},
                             Rule{"hand-insert", "box", mw::kHandInsert.success},
                             Rule{"basketball", "ball", mw::kBasketball.success},
                             Rule{"box-close", "top_link", mw::kBoxClose.success}),
                         lwm_test::ParamName());

// Reset ranges (docs/metaworld-definitions.md) over many seeds.
struct Ranges {
  const char* task;
  lwm::Box obj, goal;
  double reject;  ///< minimum x-y distance between the object and goal + reject_from (0: none)
  lwm::Vec3 reject_from = lwm::Vec3::Zero();
};

void PrintTo(const Ranges& r, std::ostream* os) { *os << r.task; }

Ranges ranges(const char* task, const mw::DrawnRanges& r) {
  return {task, r.object, r.goal, r.apart};
}

lwm::Box shifted(const lwm::Box& b, const lwm::Vec3& by) { return {b.lo + by, b.hi + by}; }

// assembly's obj is the nut's handle, 0.13 m along +x from its centre (the scene's RoundNut-8).
const lwm::Vec3 kNutHandle(0.13, 0.0, 0.0);

// peg-insert-side's obj is the site pegGrasp, 0.03 m along +x and 0.01 m up from the peg's
// centre; its head is 0.1 m along -x from the centre.
const lwm::Vec3 kPegGrip(0.03, 0.0, 0.01);
const lwm::Vec3 kPegHead(-0.1, 0.0, 0.0);

class GraspResetRanges : public ::testing::TestWithParam<Ranges> {};

TEST_P(GraspResetRanges, ObjectAndGoalStayInTheirRanges) {
  const Ranges want = GetParam();
  auto task = make(want.task);
  lwm::Box seen_obj{lwm::Vec3::Constant(1e9), lwm::Vec3::Constant(-1e9)};
  lwm::Box seen_goal = seen_obj;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    task->reset(seed);
    const lwm::State s = task->state();
    SCOPED_TRACE(std::string(want.task) + " seed " + std::to_string(seed));
    EXPECT_TRUE(want.obj.contains(s.obj, 2e-3)) << s.obj.transpose();
    EXPECT_TRUE(want.goal.contains(s.goal, 1e-9)) << s.goal.transpose();
    if (want.reject > 0) {
      EXPECT_GE((s.obj - s.goal - want.reject_from).head<2>().norm(), want.reject - 2e-3);
    }
    EXPECT_LT(s.gripper, 0.05) << "the hand settles with the claws open";
    seen_obj = {seen_obj.lo.cwiseMin(s.obj), seen_obj.hi.cwiseMax(s.obj)};
    seen_goal = {seen_goal.lo.cwiseMin(s.goal), seen_goal.hi.cwiseMax(s.goal)};
  }
  // The draws spread over the ranges (not stuck at a corner): at least half of each extent.
  for (int i = 0; i < 3; ++i) {
    const double obj_extent = want.obj.hi[i] - want.obj.lo[i];
    const double goal_extent = want.goal.hi[i] - want.goal.lo[i];
    if (obj_extent > 0) {
      EXPECT_GT(seen_obj.hi[i] - seen_obj.lo[i], 0.5 * obj_extent) << i;
    }
    if (goal_extent > 0) {
      EXPECT_GT(seen_goal.hi[i] - seen_goal.lo[i], 0.5 * goal_extent) << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Tasks, GraspResetRanges,
    ::testing::Values(
        ranges("pick-place", mw::kPickPlace), ranges("pick-place-wall", mw::kPickPlaceWall),
        ranges("bin-picking", mw::kBinPicking), ranges("hand-insert", mw::kHandInsert),
        // the goal is the rim's centre, hoop + rim; the rejection is from the hoop
        Ranges{"basketball", mw::kBasketball.object, mw::kBasketball.goal, mw::kBasketball.apart,
               -mw::kBasketballRim},
        ranges("box-close", mw::kBoxClose), ranges("hammer", mw::kHammer),
        // the nut lies at a fixed place; obj is its handle
        Ranges{"assembly", shifted(mw::kAssembly.object, kNutHandle), mw::kAssembly.goal,
               mw::kAssembly.apart, kNutHandle},
        // obj is the peg's grip site, the goal inside the block's tunnel; the rejection is
        // between the peg's centre and the block, which differ from those by offsets in z only
        Ranges{"peg-insert-side", shifted(mw::kPegInsertSide.object, kPegGrip),
               shifted(mw::kPegInsertSide.goal, mw::kPegInsertSideGoal), mw::kPegInsertSide.apart}),
    lwm_test::ParamName());

TEST(MetaWorldGrasp, HandBoxesAndFloorsFollowMetaWorld) {
  // tcp box = hand box shifted 2.5 cm down (docs/robots.md).
  EXPECT_NEAR(make("bin-picking")->spec().workspace.lo.z(), 0.07 - 0.025, 1e-9);
  auto insert = make("hand-insert");
  EXPECT_NEAR(insert->spec().workspace.lo.z(), -0.15 - 0.025, 1e-9);
  EXPECT_NEAR(insert->spec().object_floor_z, -0.04, 1e-9) << "the hole's floor";
  EXPECT_NEAR(make("pick-place")->spec().object_floor_z, 0.0, 1e-9);
  for (const char* name : {"pick-place", "pick-place-wall", "bin-picking", "hand-insert",
                           "basketball", "box-close", "hammer", "assembly", "peg-insert-side"}) {
    auto t = make(name);
    EXPECT_EQ(t->spec().horizon, 500) << name;
    EXPECT_NE(t->spec().description_detailed.find("Success: "), std::string::npos) << name;
  }
}

TEST(MetaWorldGrasp, TheBoxDroppedOverTheHoleLandsOnTheGoal) {
  // The hole is open: the box falls through the table's surface onto the pocket floor.
  auto task = make("hand-insert");
  task->reset(4);
  const lwm::Vec3 goal = task->state().goal;
  teleport(*task, "box", goal + lwm::Vec3(0, 0, 0.08));
  lwm::StepResult r;
  for (int t = 0; t < 40 && !r.success; ++t) r = task->step(lwm::Action::Zero(4));
  for (int t = 0; t < 40; ++t) r = task->step(lwm::Action::Zero(4));
  EXPECT_NEAR(task->state().obj.z(), mw::kHandInsert.goal.lo.z(), 0.003)
      << "resting on the pocket floor";
  EXPECT_TRUE(r.success);
}

TEST(MetaWorldGrasp, HammerSucceedsOnceTheNailIsInBeyondNineCentimetres) {
  auto task = make("hammer");
  lwm::PhysicsWorld& w = world_of(*task);
  const int nail = w.joint_id("NailSlideJoint");
  ASSERT_GE(nail, 0);
  for (const double q : {0.0, 0.05, 0.085, 0.095, 0.1}) {
    task->reset(2);
    w.set_joint_state(nail, q, 0.0);
    const lwm::StepResult r = task->step(lwm::Action::Zero(4));
    SCOPED_TRACE("nail at " + std::to_string(q));
    EXPECT_NEAR(r.info.at("nail_driven"), q, 1e-3) << "the nail's friction holds it";
    EXPECT_EQ(r.success, q > mw::kHammerDriven);
  }
  // The goal is the nail head's face while it is out; the reset pulls the nail out again.
  task->reset(3);
  EXPECT_NEAR(w.joint_position(nail), 0.0, 1e-9);
  EXPECT_TRUE(task->state().goal.isApprox(mw::kHammerGoal, 1e-6));
}

TEST(MetaWorldGrasp, TheLidRestsOnTheBoxAtTheGoal) {
  // The box stands under the goal: a lid dropped onto it comes to rest with obj on the goal.
  auto task = make("box-close");
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    task->reset(seed);
    const lwm::Vec3 goal = task->state().goal;
    teleport(*task, "top_link", goal + lwm::Vec3(0.01, -0.01, 0.03));
    lwm::StepResult r;
    for (int t = 0; t < 60; ++t) r = task->step(lwm::Action::Zero(4));
    EXPECT_NEAR(task->state().obj.z(), goal.z(), 0.003) << "on the walls, not inside the box";
    EXPECT_TRUE(r.success);
    EXPECT_NEAR(r.info.at("upright"), 1.0, 1e-3);
  }
}

TEST(MetaWorldGrasp, TheNutCountsOnlyAroundThePegBelowItsTop) {
  auto task = make("assembly");
  struct Case {
    lwm::Vec3 offset;  ///< nut centre from the peg's top
    bool success;
  };
  // Around the peg (the hole leaves 9 mm), above its top, and beside it at the same height.
  const Case cases[] = {{{0, 0, -0.03}, true},     {{0.005, 0, -0.06}, true},
                        {{0, 0, 0.03}, false},     {{0.1, 0, -0.05}, false},
                        {{0, -0.12, -0.05}, false}};
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    for (const Case& c : cases) {
      task->reset(seed);
      const lwm::Vec3 peg_top = task->state().goal;
      go(*task, lwm::Vec3(0, 0.45, 0.35), 0.0, 20);  // the hand out of the way
      teleport(*task, "RoundNut", peg_top + c.offset);
      const lwm::StepResult r = task->step(lwm::Action::Zero(4));
      SCOPED_TRACE("seed " + std::to_string(seed) + " offset " +
                   std::to_string(c.offset.x()) + " " + std::to_string(c.offset.y()) + " " +
                   std::to_string(c.offset.z()));
      EXPECT_EQ(r.success, c.success);
      EXPECT_NEAR(r.info.at("nut_to_peg_xy"), c.offset.head<2>().norm(), 1e-3);
      // obj is the handle, 0.13 m along +x from the nut's centre
      EXPECT_NEAR((task->state().obj - (peg_top + c.offset)).norm(), 0.13, 2e-3);
    }
  }
}

TEST(MetaWorldGrasp, PegInsertSideMeasuresTheHeadWithYAndZCountedTwice) {
  // The peg held level in the air with its head at offsets from the goal, inside the tunnel or
  // just outside its mouth: obj_to_target is |(dx, 2 dy, 2 dz)| and success is that within 0.07.
  auto task = make("peg-insert-side");
  struct Case {
    lwm::Vec3 offset;  ///< head from the goal
    bool success;
  };
  const Case cases[] = {{{0.05, 0, 0}, true},        {{0.04, 0.01, 0.01}, true},
                        {{0.06, -0.01, 0.008}, true}, {{0.09, 0, 0}, false},
                        {{0.075, 0.01, 0}, false}};
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    for (const Case& c : cases) {
      task->reset(seed);
      const lwm::Vec3 goal = task->state().goal;
      go(*task, lwm::Vec3(0.2, 0.45, 0.35), 0.0, 20);  // the hand out of the way
      teleport(*task, "peg", goal + c.offset - kPegHead);
      const lwm::StepResult r = task->step(lwm::Action::Zero(4));
      SCOPED_TRACE("seed " + std::to_string(seed) + " offset " + std::to_string(c.offset.x()) +
                   " " + std::to_string(c.offset.y()) + " " + std::to_string(c.offset.z()));
      EXPECT_EQ(r.success, c.success);
      // one step of free fall (under 1 mm) after the teleport
      const lwm::Vec3 scaled(c.offset.x(), 2 * c.offset.y(), 2 * c.offset.z());
      EXPECT_NEAR(r.info.at("obj_to_target"), scaled.norm(), 2e-3);
      EXPECT_NEAR((task->state().obj - (goal + c.offset - kPegHead + kPegGrip)).norm(), 0.0, 2e-3);
    }
  }
}

TEST(MetaWorldGrasp, PegInsertSideReferenceProgramCarriesThePegIntoTheTunnel) {
  // The LWM pipeline with the shipped program: every episode succeeds (Meta-World's rule holds
  // from the head 4 mm outside the mouth on) with the head at the tunnel's mouth and lined up
  // with it, within 0.015 m of its axis (the 0.03 m peg then fits the 0.06 m opening), the peg
  // lifted and held by the pads.
  auto task = make("peg-insert-side");
  lwm_test::Recorder rec(*task);
  lwm::RunConfig run;
  run.seed = 5;
  lwm::EpisodeRunner runner(rec, lwm_test::reference_stages(), run);
  ASSERT_TRUE(runner.prepare().ok);
  for (int ep = 0; ep < 4; ++ep) {
    SCOPED_TRACE("episode " + std::to_string(ep));
    const lwm::EpisodeRecord e = runner.run_episode(ep);
    ASSERT_TRUE(e.success) << e.status << ": " << e.feedback;
    const lwm::State& end = rec.states.back();
    const lwm::Vec3 head = end.obj - kPegGrip + kPegHead;
    const lwm::Vec3 mouth = end.goal - mw::kPegInsertSideGoal + lwm::Vec3(0.096, 0, 0.13);
    EXPECT_LT(head.x(), mouth.x() + 0.004) << "the head at the mouth";
    EXPECT_LT(std::abs(head.y() - mouth.y()), 0.015);
    EXPECT_LT(std::abs(head.z() - mouth.z()), 0.015);
    EXPECT_EQ(rec.steps.back().info.at("grasped"), 1.0);
    for (const lwm::StepResult& r : rec.steps) {
      ASSERT_GE(r.reward, 0.0);
      ASSERT_LE(r.reward, 10.0);
    }
  }
}
