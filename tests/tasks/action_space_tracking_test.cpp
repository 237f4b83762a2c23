// One state trajectory in the program's format (reach a point, close the gripper, move with it
// closed), run through the real stages (upsample/linear and action/newton, loaded as plugins) on
// one task of each family, each with its own action space: Meta-World's 4-D hand deltas, Franka
// Kitchen's 9-D joint velocities, Robosuite's 7-D OSC_POSE deltas. The end effector must follow
// every sub-state within 1 cm and the gripper must close: the decoupling of state and action of
// the paper, checked end to end. A family joins by adding a row to kTasks.
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>
#include <lwm/task.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/param_name.hpp"
#include "support/plugins.hpp"

namespace {

using lwm::Vec3;

using lwm_test::host;

/// A task of each family, and its action space's dimension as the suite defines it:
/// docs/metaworld-definitions.md;
/// docs/robosuite.md, "Robosuite's definitions";
/// docs/kitchen.md, "Franka Kitchen's definitions".
struct Row {
  const char* task;
  int action_dim;
};
const Row kTasks[] = {
    {"metaworld/reach", 4},        // hand deltas + grip
    {"kitchen/slide-cabinet", 9},  // 7 arm joint velocities + 2 fingers
    {"robosuite/lift", 7},         // OSC_POSE deltas (position, rotation) + grip
};

/// The trajectory, relative to the episode's initial end effector: free air above every
/// family's table or counter, away from its objects.
lwm::Trajectory reference_style(const lwm::State& s0) {
  auto at = [&](const Vec3& offset, double grip) {
    lwm::Waypoint w;
    w.ee = s0.ee + offset;
    w.obj = s0.obj;
    w.goal = s0.goal;
    w.gripper = grip;
    return w;
  };
  const Vec3 reach(0.08, 0.05, -0.05), move(-0.06, -0.04, 0.1);
  return {at(Vec3::Zero(), 0.0), at(reach, 0.0), at(reach, 1.0), at(reach, 1.0),
          at(reach + move, 1.0)};
}

void PrintTo(const Row& r, std::ostream* os) { *os << r.task; }

class Tracking : public ::testing::TestWithParam<Row> {};

}  // namespace

TEST_P(Tracking, EndEffectorFollowsEverySubStateWithinOneCentimetre) {
  const Row& row = GetParam();
  const std::string full = row.task;
  const std::string family = full.substr(0, full.find('/'));
  const std::vector<std::string> built = host().names("family");
  if (std::find(built.begin(), built.end(), family) == built.end())
    GTEST_SKIP() << "family " << family << " is not built";
  auto fam = host().create<lwm::TaskFamily>("family", family);
  auto task = fam->make_task(full.substr(full.find('/') + 1));
  auto upsample = host().create<lwm::Upsampler>("upsample", "linear", {{"max_step", "0.01"}});
  auto action = host().create<lwm::ActionPlanner>("action", "newton");
  ASSERT_EQ(task->action_model().dim(), row.action_dim);

  task->reset(3);
  lwm::State s = task->state();
  const lwm::Trajectory subs = upsample->upsample(reference_style(s)).substates;
  ASSERT_GT(subs.size(), 20u);
  double worst = 0.0;
  int steps = 0;
  for (std::size_t i = 1; i < subs.size(); ++i) {
    // One step per sub-state; while the gripper is still on its way, up to 10 more (as the
    // episode runner waits for it).
    for (int k = 0; k < 11; ++k) {
      const lwm::Action a = action->plan(task->action_model(), s, subs[i]);
      ASSERT_EQ(a.size(), row.action_dim);
      const lwm::StepResult r = task->step(a);
      ASSERT_FALSE(r.physics_fault) << "step " << steps;
      ++steps;
      s = task->state();
      const double d = (s.ee - subs[i].ee).norm();
      worst = std::max(worst, d);
      EXPECT_LT(d, 0.01) << full << ": sub-state " << i << " of " << subs.size() << ", step " << steps;
      if (std::abs(s.gripper - subs[i].gripper) < 0.15) break;
    }
  }
  EXPECT_GT(s.gripper, 0.85) << full << ": the gripper closed";
  RecordProperty("worst_mm", std::to_string(1000 * worst));
}

INSTANTIATE_TEST_SUITE_P(OneTaskPerFamily, Tracking, ::testing::ValuesIn(kTasks), lwm_test::ParamName());
