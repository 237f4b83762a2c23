// metaworld/reach through the family plugin, as the runner loads it: reset ranges, the 39-D
// observation, determinism, the success rule and reward, and a scripted straight-line policy. The
// ranges and the radius are the task's own (metaworld/task_ranges.hpp).
#include <lwm/error.hpp>
#include <lwm/physics.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/task.hpp>
#include <lwm/text.hpp>

#include <gtest/gtest.h>

#include <algorithm>

#include "metaworld/task_ranges.hpp"
#include "support/plugins.hpp"

namespace {

using lwm::metaworld::kReach;
using lwm_test::host;

std::unique_ptr<lwm::Task> reach(const std::map<std::string, std::string>& params = {}) {
  return lwm_test::make_task("metaworld/reach", params);
}

// The scripted policy: move the commanded tcp straight at the goal, at most 1 cm per axis per
// step (Meta-World's reach policy, but aimed with the task's action model).
lwm::Action straight_at_goal(const lwm::Task& task) {
  const lwm::ActionModel& m = task.action_model();
  lwm::Vec3 d = (task.state().goal - m.predict_tcp(lwm::Action::Zero(4))) / 0.01;
  const double biggest = d.cwiseAbs().maxCoeff();
  if (biggest > 1.0) d /= biggest;
  lwm::Action a = lwm::Action::Zero(4);
  a.head<3>() = d;
  return a;
}

}  // namespace

TEST(MetaWorldReach, SpecFollowsMetaWorld) {
  auto task = reach();
  const lwm::TaskSpec& s = task->spec();
  EXPECT_EQ(s.full_name(), "metaworld/reach");
  EXPECT_EQ(s.horizon, 500);
  EXPECT_DOUBLE_EQ(s.control_dt, 5 * 0.0025) << "80 Hz: 5 substeps of 2.5 ms";
  EXPECT_EQ(s.action_low.size(), 4);
  EXPECT_EQ(s.obs_low.size(), 39);
  // The tcp box is the hand box shifted by the hand -> tcp offset.
  EXPECT_TRUE(s.workspace.lo.isApprox(lwm::Vec3(-0.5, 0.4, 0.025), 1e-9));
  EXPECT_TRUE(s.workspace.hi.isApprox(lwm::Vec3(0.5, 1.0, 0.475), 1e-9));
  EXPECT_EQ(s.obs_low.segment<3>(36), kReach.goal.lo) << "the goal's bounds are its range";
  EXPECT_EQ(s.obs_high.segment<3>(36), kReach.goal.hi);
  EXPECT_NE(s.description_detailed.find("at most " + lwm::fmt(kReach.success) + " m"),
            std::string::npos);
  EXPECT_NE(s.state_space.find("gripper"), std::string::npos);
  EXPECT_THROW(task->step(lwm::Action::Zero(3)), lwm::Error);
}

TEST(MetaWorldReach, ResetSamplesMetaWorldRangesAndSettlesTheHand) {
  auto task = reach();
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Eigen::VectorXd obs = task->reset(seed);
    const lwm::State s = task->state();
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_TRUE(kReach.goal.contains(s.goal)) << s.goal.transpose();
    EXPECT_TRUE(kReach.object.contains(s.obj, 1e-3)) << s.obj.transpose();
    EXPECT_NEAR(s.obj.z(), kReach.object.lo.z(), 1e-3) << "the puck stands on the table";
    EXPECT_GE((s.obj - s.goal).head<2>().norm(), kReach.apart - 1e-3) << "rejection sampling";
    // After the 50 settling steps the hand is at hand_init with the gripper open.
    EXPECT_LT((obs.head<3>() - lwm::Vec3(0, 0.6, 0.2)).norm(), 0.002);
    EXPECT_NEAR(obs[3], 1.0, 0.02) << "claws 0.1 m apart";
    EXPECT_LT(s.gripper, 0.05);
    EXPECT_LT((s.ee - lwm::Vec3(0, 0.6, 0.175)).norm(), 0.002) << "tcp 2.5 cm below the hand";
  }
}

TEST(MetaWorldReach, ObservationLayout) {
  auto task = reach();
  const Eigen::VectorXd o = task->reset(3);
  const lwm::State s = task->state();
  EXPECT_TRUE(o.segment<3>(4).isApprox(s.obj, 1e-9)) << "object position at 4:7";
  EXPECT_NEAR(o.segment<4>(7).norm(), 1.0, 1e-9) << "object quaternion at 7:11";
  EXPECT_NEAR(o[10], 1.0, 1e-3) << "xyzw order: an upright puck has w = 1 last";
  EXPECT_TRUE(o.segment<7>(11).isZero()) << "no second object";
  EXPECT_EQ(o.segment<18>(18), o.head<18>()) << "on reset the previous frame is a copy";
  EXPECT_TRUE(o.tail<3>().isApprox(s.goal)) << "goal at 36:39";
  lwm::Action a = lwm::Action::Zero(4);
  a[0] = 1.0;
  const Eigen::VectorXd o1 = task->step(a).obs;
  EXPECT_EQ(o1.segment<18>(18), o.head<18>()) << "18:36 is the frame before";
  EXPECT_GT(o1[0], o[0] + 0.005) << "the hand moved +x";
  const Eigen::VectorXd o2 = task->step(a).obs;
  EXPECT_EQ(o2.segment<18>(18), o1.head<18>());

  auto hidden = reach({{"partially_observable", "true"}});
  EXPECT_TRUE(hidden->reset(3).tail<3>().isZero()) << "Meta-World's ML mode hides the goal";
  EXPECT_TRUE(hidden->spec().obs_high.tail<3>().isZero());
}

TEST(MetaWorldReach, SameSeedSameEpisodeBitForBit) {
  auto a = reach(), b = reach();
  EXPECT_EQ(a->reset(77), b->reset(77));
  b->reset(5);          // run b through another episode first:
  b->step(lwm::Action::Ones(4));
  EXPECT_EQ(a->reset(77), b->reset(77)) << "nothing from an earlier episode leaks into a reset";
  for (int t = 0; t < 120; ++t) {
    lwm::Action act(4);
    act << std::sin(0.1 * t), std::cos(0.07 * t), std::sin(0.05 * t + 1), (t / 30) % 2 ? 1.0 : -1.0;
    const lwm::StepResult ra = a->step(act), rb = b->step(act);
    ASSERT_EQ(ra.obs, rb.obs) << "step " << t;
    ASSERT_EQ(ra.reward, rb.reward);
  }
  EXPECT_NE(a->reset(78), b->reset(77));
}

TEST(MetaWorldReach, SuccessRuleAndReward) {
  auto task = reach();
  task->reset(11);
  const lwm::Vec3 goal = task->state().goal;
  const double margin = (lwm::Vec3(0, 0.6, 0.2) - goal).norm();
  double last_reward = -1;
  bool inside_seen = false, outside_seen = false;
  for (int t = 0; t < 60; ++t) {
    const lwm::StepResult r = task->step(straight_at_goal(*task));
    const double d = (task->state().ee - goal).norm();
    EXPECT_NEAR(r.info.at("tcp_to_goal"), d, 1e-12);
    EXPECT_EQ(r.success, d <= kReach.success) << "success iff the tcp is within the radius";
    EXPECT_GE(r.reward, 0.0);
    EXPECT_LE(r.reward, 10.0);
    if (d <= kReach.success) {
      inside_seen = true;
      EXPECT_DOUBLE_EQ(r.reward, 10.0);
    } else {
      outside_seen = true;
      // long-tail tolerance: 1 / (1 + (9 x^2)) with x = (d - radius) / margin (0.1 at margin)
      const double x = (d - kReach.success) / margin;
      EXPECT_NEAR(r.reward, 10.0 / (1.0 + 9.0 * x * x), 1e-9);
      EXPECT_GT(r.reward, last_reward - 1e-9) << "approaching the goal raises the reward";
    }
    last_reward = r.reward;
    EXPECT_FALSE(r.truncated);
  }
  EXPECT_TRUE(inside_seen);
  EXPECT_TRUE(outside_seen);
}

TEST(MetaWorldReach, TruncatesAtTheHorizon) {
  auto task = reach();
  task->reset(2);
  lwm::StepResult r;
  for (int t = 0; t < 500; ++t) {
    r = task->step(lwm::Action::Zero(4));
    ASSERT_EQ(r.truncated, t == 499) << "step " << t;
    ASSERT_FALSE(r.terminated);
    ASSERT_FALSE(r.physics_fault);
  }
}

TEST(MetaWorldReach, ScriptedStraightLineSucceedsOnNearlyEverySeed) {
  // Meta-World judges success at the end of the episode (final info); run all 500 steps.
  auto task = reach();
  int successes = 0, latest_first = 0;
  double worst_tracking = 0.0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    task->reset(seed);
    lwm::StepResult r;
    int first = -1;
    for (int t = 0; t < 500; ++t) {
      const lwm::Action a = straight_at_goal(*task);
      const lwm::Vec3 promised = task->action_model().predict_tcp(a);
      r = task->step(a);
      worst_tracking = std::max(worst_tracking, (task->state().ee - promised).norm());
      if (r.success && first < 0) first = t;
      ASSERT_FALSE(r.physics_fault) << "seed " << seed;
    }
    successes += r.success;
    latest_first = std::max(latest_first, first);
  }
  RecordProperty("successes_of_50", successes);
  EXPECT_GE(successes, 48) << "at least 95% of 50 seeds";
  EXPECT_LT(latest_first, 100) << "well within the 500-step horizon";
  EXPECT_LT(worst_tracking, 0.01) << "the tcp stays within 1 cm of predict_tcp";
}

TEST(MetaWorldReach, UnknownTaskNamesTheKnownOnes) {
  auto fam = host().create<lwm::TaskFamily>("family", "metaworld");
  const std::vector<std::string> names = fam->task_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "reach"), names.end());
  try {
    fam->make_task("reech");
    FAIL();
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'reach'"), std::string::npos) << e.what();
  }
}

TEST(MetaWorldReach, ContactPhysicsOptionsReachTheWorldAndBadOnesAreNamed) {
  auto task = reach({{"torsional_friction", "0.015"}, {"rolling_friction", "0.0001"}, {"contact_erp", "0.1"}});
  ASSERT_NE(task->physics(), nullptr);
  const lwm::PhysicsOptions& o = task->physics()->options();
  EXPECT_DOUBLE_EQ(o.torsional_friction, 0.015);
  EXPECT_DOUBLE_EQ(o.rolling_friction, 0.0001);
  EXPECT_DOUBLE_EQ(o.contact_erp, 0.1);
  EXPECT_DOUBLE_EQ(reach()->physics()->options().contact_erp, 0.2) << "Bullet's own default";
  try {
    reach({{"contact_erp", "0"}});
    FAIL() << "contact_erp 0 was accepted";
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("contact_erp"), std::string::npos) << e.what();
  }
}
