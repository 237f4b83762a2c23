// upsample/linear and action/newton through the host, against action models defined here:
// a Meta-World-like delta controller and a nonlinear 3-link arm driven by joint velocities.
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include "support/plugins.hpp"

using lwm::Action;
using lwm::Vec3;

namespace {

using lwm_test::host;

/// Target point moved by 1 cm per unit action, 4th channel = gripper (Meta-World style).
class DeltaModel : public lwm::ActionModel {
 public:
  Vec3 target{0, 0.6, 0.2};
  int dim() const override { return 4; }
  Vec3 predict_tcp(const Action& a) const override { return target + 0.01 * a.head<3>(); }
  Eigen::MatrixXd jacobian(const Action&) const override {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 4);
    J.leftCols<3>() = 0.01 * Eigen::Matrix3d::Identity();
    return J;
  }
  void set_gripper(Action& a, double closure) const override { a[3] = 2 * closure - 1; }
};

/// A spatial 3-link arm (yaw, pitch, pitch) whose joints move by a·2·dt per step: the map from
/// action to tool point is nonlinear, as for the Franka Kitchen's joint velocities.
class ArmModel : public lwm::ActionModel {
 public:
  Eigen::Vector3d q{0.3, 0.4, -0.8};
  static constexpr double kDt = 0.08, kScale = 2.0;
  static Vec3 fk(const Eigen::Vector3d& q) {
    const double r = 0.5 * std::cos(q[1]) + 0.4 * std::cos(q[1] + q[2]);
    const double z = 0.3 + 0.5 * std::sin(q[1]) + 0.4 * std::sin(q[1] + q[2]);
    return {r * std::cos(q[0]), r * std::sin(q[0]), z};
  }
  int dim() const override { return 5; }  // 3 joints + 2 fingers
  Vec3 predict_tcp(const Action& a) const override { return fk(q + kScale * kDt * a.head<3>()); }
  Eigen::MatrixXd jacobian(const Action& a) const override {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 5);
    const double h = 1e-7;
    for (int i = 0; i < 3; ++i) {
      Action p = a, m = a;
      p[i] += h;
      m[i] -= h;
      J.col(i) = (predict_tcp(p) - predict_tcp(m)) / (2 * h);
    }
    return J;
  }
  void set_gripper(Action& a, double closure) const override { a[3] = a[4] = -1 + 2 * closure; }
};

lwm::Waypoint at(const Vec3& ee, double grip = 0) {
  lwm::Waypoint w;
  w.ee = ee;
  w.gripper = grip;
  return w;
}

}  // namespace

TEST(UpsampleLinear, RespectsMaxStepAndKeepsEndpoints) {
  auto up = host().create<lwm::Upsampler>("upsample", "linear", {{"max_step", "0.01"}});
  lwm::Trajectory w = {at({0, 0, 0}, 0), at({0.1, 0, 0}, 1), at({0.1, 0.05, 0.0}, 1)};
  const lwm::Upsampled plan = up->upsample(w);
  const lwm::Trajectory& s = plan.substates;
  ASSERT_EQ(s.size(), 1u + 10u + 5u);
  EXPECT_TRUE(s.front().ee.isApprox(w[0].ee));
  EXPECT_TRUE(s.back().ee.isApprox(w[2].ee));
  EXPECT_TRUE(s[10].ee.isApprox(w[1].ee));
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_LE((s[i].ee - s[i - 1].ee).norm(), 0.01 + 1e-12);
  EXPECT_NEAR(s[5].gripper, 0.5, 1e-12);  // the gripper is interpolated with the position
  EXPECT_TRUE(up->upsample({}).substates.empty());
  EXPECT_TRUE(up->upsample({}).waypoint_of.empty());
}

TEST(UpsampleLinear, SaysWhichWaypointEachSubstateHeadsFor) {
  auto up = host().create<lwm::Upsampler>("upsample", "linear", {{"max_step", "0.01"}});
  // Three legs: 3 cm, a hold (the same place, the gripper closing), 1 cm.
  const lwm::Trajectory w = {at({0, 0, 0}), at({0.03, 0, 0}), at({0.03, 0, 0}, 1), at({0.04, 0, 0}, 1)};
  const lwm::Upsampled plan = up->upsample(w);
  EXPECT_EQ(plan.waypoint_of, (std::vector<int>{0, 1, 1, 1, 2, 3}));
  EXPECT_EQ(lwm::upsample_contract_breach(plan, w.size()), "");
  // Each waypoint is the last sub-state that heads for it.
  for (std::size_t i = 0; i < plan.substates.size(); ++i)
    if (i + 1 == plan.substates.size() || plan.waypoint_of[i + 1] != plan.waypoint_of[i]) {
      const lwm::Waypoint& k = w[static_cast<std::size_t>(plan.waypoint_of[i])];
      EXPECT_TRUE(plan.substates[i].ee.isApprox(k.ee) && plan.substates[i].gripper == k.gripper) << i;
    }
}

TEST(UpsampleLinear, RejectsNonPositiveStep) {
  // The declared range (0, inf): the host refuses the value before the factory runs.
  EXPECT_EQ(host().find("upsample", "linear").params.at(0).range, "(0, inf)");
  try {
    host().create<lwm::Upsampler>("upsample", "linear", {{"max_step", "-0.01"}});
    ADD_FAILURE() << "no error";
  } catch (const lwm::Error& e) {
    EXPECT_STREQ(e.what(), "plugin upsample/linear parameter 'max_step' (double): -0.01 is outside (0, inf)");
  }
  EXPECT_THROW(host().create<lwm::Upsampler>("upsample", "linear", {{"max_step", "0"}}), lwm::Error);
}

TEST(UpsampleLinear, ATinyStepIsAnErrorNamingMaxStepAndTheCountNotAnOverflow) {
  // 1e-12 used to overflow the int count (5 sub-states: upsampling off); 1e-9 to allocate gigabytes.
  const lwm::Trajectory w = {at({0, 0, 0}), at({0.1, 0, 0}), at({0.1, 0.1, 0}), at({0, 0.1, 0}), at({0, 0, 0.1})};
  const std::vector<std::pair<std::string, std::string>> cases = {{"1e-12", "4.414e+11"}, {"1e-09", "4.414e+08"}};
  for (const auto& [step, count] : cases) {
    auto up = host().create<lwm::Upsampler>("upsample", "linear", {{"max_step", step}});
    try {
      up->upsample(w);
      ADD_FAILURE() << "no error for max_step " << step;
    } catch (const lwm::Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("max_step=" + step + " would make " + count + " sub-states"), std::string::npos) << m;
    }
  }
  // At the bound exactly: 99,999 steps of 2^-16 m plus the first sub-state (binary-exact values).
  auto fine = host().create<lwm::Upsampler>("upsample", "linear", {{"max_step", "0.0000152587890625"}});
  EXPECT_EQ(fine->upsample({at({0, 0, 0}), at({1.5258636474609375, 0, 0})}).substates.size(), 100000u);
  EXPECT_THROW(fine->upsample({at({0, 0, 0}), at({1.52587890625, 0, 0})}), lwm::Error);  // one more
}

TEST(ActionNewton, DeltaSpaceHitsNearTargetExactly) {
  auto planner = host().create<lwm::ActionPlanner>("action", "newton");
  DeltaModel m;
  Vec3 goal = m.target + Vec3(0.004, -0.002, 0.006);
  Action a = planner->plan(m, {}, at(goal, 1.0));
  EXPECT_LT((m.predict_tcp(a) - goal).norm(), 1e-6);
  EXPECT_DOUBLE_EQ(a[3], 1.0);
}

TEST(ActionNewton, FarTargetIsScaledKeepingDirection) {
  auto planner = host().create<lwm::ActionPlanner>("action", "newton");
  DeltaModel m;
  Vec3 d(0.3, 0.1, -0.05);
  Action a = planner->plan(m, {}, at(m.target + d, 0.0));
  EXPECT_NEAR(a.head<3>().cwiseAbs().maxCoeff(), 1.0, 1e-9);
  EXPECT_NEAR(a.head<3>().normalized().dot(d.normalized()), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(a[3], -1.0);
}

TEST(ActionNewton, NonlinearJointSpaceConvergesAndTracksAPath) {
  auto planner = host().create<lwm::ActionPlanner>("action", "newton");
  ArmModel m;
  // Follow a straight 12 cm line in 1 cm sub-states, applying each action to the arm.
  const Vec3 start = ArmModel::fk(m.q);
  const Vec3 end = start + Vec3(-0.06, 0.08, 0.05);
  double worst = 0;
  for (int i = 1; i <= 12; ++i) {
    Vec3 target = start + (end - start) * (i / 12.0);
    Action a = planner->plan(m, {}, at(target));
    ASSERT_LE(a.cwiseAbs().maxCoeff(), 1.0 + 1e-12);
    m.q += ArmModel::kScale * ArmModel::kDt * a.head<3>();
    worst = std::max(worst, (ArmModel::fk(m.q) - target).norm());
  }
  EXPECT_LT(worst, 1e-4);
}

TEST(ActionNewton, OneIterationIsOnlyALinearisation) {
  // With a single iteration the nonlinear model is not solved exactly: more iterations matter.
  auto one = host().create<lwm::ActionPlanner>("action", "newton", {{"iterations", "1"}});
  auto four = host().create<lwm::ActionPlanner>("action", "newton");
  ArmModel m;
  Vec3 target = ArmModel::fk(m.q) + Vec3(0.02, -0.03, 0.02);
  double e1 = (m.predict_tcp(one->plan(m, {}, at(target))) - target).norm();
  double e4 = (m.predict_tcp(four->plan(m, {}, at(target))) - target).norm();
  EXPECT_LT(e4, 1e-7);
  EXPECT_GT(e1, 10 * e4);
}
