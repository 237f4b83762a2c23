// The Meta-World tasks whose block, ball or mug is slid over the table (push-back, sweep-into,
// sweep, soccer, coffee-push, coffee-pull) through
// the family plugin, as the runner loads them: reset ranges and rejection over many seeds, the
// success rule on constructed states (the block teleported near the goal) and against the
// observation on every step of real episodes, and the reference programs succeeding through the
// whole LWM pipeline. Ranges and radii are the tasks' own (metaworld/task_ranges.hpp); the rest is
// written from docs/metaworld-definitions.md.
#include <lwm/episode_runner.hpp>
#include <lwm/physics.hpp>
#include <lwm/task.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "metaworld/task_ranges.hpp"
#include "support/param_name.hpp"
#include "support/plugins.hpp"
#include "support/reference_episodes.hpp"

namespace {

using lwm::Vec3;
namespace mw = lwm::metaworld;

std::unique_ptr<lwm::Task> make(const std::string& name) { return lwm_test::make_task("metaworld/" + name); }

Vec3 obj(const Eigen::VectorXd& o) { return o.segment<3>(4); }
Vec3 goal(const Eigen::VectorXd& o) { return o.segment<3>(36); }

struct Case {
  std::string name;
  const mw::DrawnRanges& r;
  bool planar;     ///< the rule measures x-y only (sweep-into)
  bool goal_at_y;  ///< the goal takes the block's starting y (sweep)
  std::string body = "block";  ///< the scene body slid
  double rest_z = 0.02;        ///< its centre's height resting on the table
  Vec3 scale = Vec3::Ones();   ///< the rule's weights per axis (soccer: x three times)
  std::string goal_body;       ///< a body the reset puts at the goal ("" none)
  bool held = true;            ///< the program ends with the object between the pads
  Vec3 com = Vec3::Zero();     ///< the object point from the body's origin (the mug's centre of mass)
  /// The goal body stands at this offset from the goal, or (at_start) from the body's start.
  Vec3 stand = Vec3::Zero();
  bool at_start = false;
  /// The reward is 10 with the object within `full_marks` of the goal, axes weighted so.
  double full_marks = 0.05;
  Vec3 reward_scale = Vec3::Ones();
};

/// Meta-World's rule for the case, from the observation.
bool rule(const Case& c, const Eigen::VectorXd& o) {
  Vec3 d = (obj(o) - goal(o)).cwiseProduct(c.scale);
  if (c.planar) d.z() = 0.0;
  return d.norm() <= c.r.success;
}

std::vector<Case> cases() {
  Case soccer{"soccer", mw::kSoccer, false, false, "ball", 0.026, mw::kSoccerScale, "soccer_goal", false};
  soccer.full_marks = mw::kSoccer.success;
  soccer.reward_scale = mw::kSoccerScale;
  // The coffee machine stands behind the goal (push) or the mug's start (pull), the spot under
  // its spout there; the object is the mug's centre of mass; the reward weighs x and y twice.
  auto mug = [](const char* name, const mw::DrawnRanges& r, bool pull) {
    Case k{name, r, false, false, "mug", mw::kCoffeeMugCom.z(), Vec3::Ones(), "coffee_machine", true,
           mw::kCoffeeMugCom, mw::kCoffeeMachineFromSpout, pull};
    k.reward_scale = mw::kCoffeeMugScale;
    return k;
  };
  return {{"push-back", mw::kPushBack, false, false},
          {"sweep-into", mw::kSweepInto, true, false},
          {"sweep", mw::kSweep, false, true},
          soccer,
          mug("coffee-push", mw::kCoffeePush, false),
          mug("coffee-pull", mw::kCoffeePull, true)};
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Pushed : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(Pushed, ResetDrawsMetaWorldsRanges) {
  const Case& c = GetParam();
  auto task = make(c.name);
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Eigen::VectorXd o = task->reset(seed);
    const lwm::State s = task->state();
    const Vec3 origin = s.obj - c.com;  // the body's origin (the mug stands upright)
    for (int i = 0; i < 3; ++i) {
      const double settle = i == 2 ? 5e-3 : 1e-3;  // the ball is drawn 4 mm above its rest
      EXPECT_GE(origin[i], c.r.object.lo[i] - settle) << "axis " << i;
      EXPECT_LE(origin[i], c.r.object.hi[i] + settle) << "axis " << i;
      const double g_lo = c.goal_at_y && i == 1 ? s.obj.y() - 1e-3 : c.r.goal.lo[i];
      const double g_hi = c.goal_at_y && i == 1 ? s.obj.y() + 1e-3 : c.r.goal.hi[i];
      EXPECT_GE(s.goal[i], g_lo) << "goal axis " << i;
      EXPECT_LE(s.goal[i], g_hi) << "goal axis " << i;
    }
    if (c.r.apart > 0) {
      EXPECT_GE((origin - s.goal).head<2>().norm(), c.r.apart - 1e-3);
    }
    EXPECT_LT((obj(o) - s.obj).norm(), 1e-12);
    EXPECT_LT((goal(o) - s.goal).norm(), 1e-12);
    EXPECT_FALSE(rule(c, o));
    if (!c.goal_body.empty()) {
      const lwm::PhysicsWorld& w = *task->physics();
      const Vec3 stand = (c.at_start ? Vec3(origin.x(), origin.y(), 0.0) : s.goal) + c.stand;
      EXPECT_LT((w.body_pose(w.body_id(c.goal_body)).pos - stand).norm(), 2e-3) << "the goal's fixture stands there";
    }
    lo = lo.cwiseMin(origin);
    hi = hi.cwiseMax(origin);
  }
  // The draws cover their ranges, less what the rejection from the goal cuts off.
  for (int i = 0; i < 2; ++i) EXPECT_GT(hi[i] - lo[i], 0.5 * (c.r.object.hi[i] - c.r.object.lo[i]));
}

TEST_P(Pushed, RuleHoldsWithinTheRadiusAndNotBeyond) {
  // The object teleported in front of the goal (along -y), resting on the table, at weighted
  // distances either side of the radius: success follows the rule, and the reward is 10 within
  // the reward's weighted radius only (Case::full_marks). For sweep-into the
  // block is also put above the goal's height: the rule counts x-y only.
  const Case& c = GetParam();
  auto task = make(c.name);
  lwm::PhysicsWorld& w = *const_cast<lwm::PhysicsWorld*>(task->physics());
  const int body = w.body_id(c.body);
  ASSERT_GE(body, 0);
  for (const double d : {0.045, c.r.success - 0.004, c.r.success + 0.004}) {
    for (const double up : {0.0, c.planar ? 0.1 : 0.0}) {
      task->reset(2);
      const lwm::State s0 = task->state();
      // Resting on the table (sweep's goal is 0.01 m below the block's centre there, soccer's
      // 0.026 m below the ball's); sweep-into's block is inside the 0.2 m hole, over its pocket.
      const double dz = c.planar ? 0.0 : (c.rest_z - s0.goal.z()) * c.scale.z();
      ASSERT_GT(d, dz);
      lwm::Pose p;
      p.pos = Vec3(s0.goal.x(), s0.goal.y() - std::sqrt(d * d - dz * dz), c.rest_z + up) - c.com;
      w.set_body_pose(body, p);
      const lwm::StepResult r = task->step(lwm::Action::Zero(4));
      EXPECT_NEAR(r.info.at("obj_to_target"), d, 2e-3);
      EXPECT_EQ(r.success, rule(c, r.obs)) << "at " << d;
      EXPECT_EQ(r.success, d <= c.r.success) << "at " << d << " up " << up;
      Vec3 off = (obj(r.obs) - goal(r.obs)).cwiseProduct(c.reward_scale);
      if (c.planar) off.z() = 0.0;
      const double weighted = off.norm();
      EXPECT_EQ(r.reward == 10.0, weighted < c.full_marks) << "at " << d;
    }
  }
}

TEST_P(Pushed, ReferenceProgramMeetsTheRule) {
  // Episodes of the LWM pipeline with the shipped program: the task's success flag equals the rule
  // on the observation at every step; the block really travelled, held between the pads.
  const Case& c = GetParam();
  auto task = make(c.name);
  const int episodes = 6;
  const int successes = lwm_test::check_reference_episodes(
      *task, episodes, [&](const lwm_test::Recorder& rec, std::size_t t) { return rule(c, rec.steps[t].obs); },
      [&](const lwm_test::Recorder& rec) {
        // Every goal is at least 0.15 m from the object in x-y and the radius at most 0.07 m.
        EXPECT_GT((rec.states.back().obj - rec.start.obj).norm(), 0.075) << "the object travelled";
        EXPECT_EQ(rec.steps.back().info.at("grasped"), c.held ? 1.0 : 0.0) << "between the pads or not";
      });
  EXPECT_GE(successes, episodes - 1);
}

INSTANTIATE_TEST_SUITE_P(MetaWorld, Pushed, ::testing::ValuesIn(cases()), lwm_test::ParamName());
