// Forward kinematics against hand-computed poses, the Jacobian against finite differences, and
// damped-least-squares IK, including the robot-choice proof: the Sawyer as placed in the
// Meta-World scenes reaches every corner of Meta-World's hand box with the gripper down.
#include <lwm/kinematics.hpp>
#include <lwm/scene.hpp>

#include <gtest/gtest.h>

#include <random>

namespace {

const std::filesystem::path kAssets = LWM_ASSET_DIR;

lwm::KinematicChain panda() {
  return lwm::KinematicChain(lwm::load_urdf(kAssets / "robots/panda.urdf"), "panda_link0",
                             "panda_hand_tcp");
}

lwm::KinematicChain sawyer_in_reach_scene(const std::string& tip = "hand") {
  const lwm::SceneDesc s = lwm::load_scene(kAssets / "scenes/metaworld/reach.xml", kAssets);
  return lwm::KinematicChain(s.robots.at(0).links, "right_arm_base_link", tip);
}

Eigen::VectorXd random_q(const lwm::KinematicChain& c, std::mt19937_64& rng) {
  Eigen::VectorXd q(c.dof());
  for (int i = 0; i < c.dof(); ++i) {
    std::uniform_real_distribution<double> u(std::max(-3.0, c.lower()[i]), std::min(3.0, c.upper()[i]));
    q[i] = u(rng);
  }
  return q;
}

// Meta-World's mocap orientation: gripper down, claws closing along world y.
Eigen::Matrix3d gripper_down() { return lwm::Vec3(-1, 1, -1).asDiagonal(); }

}  // namespace

TEST(Kinematics, PandaForwardKinematicsMatchesHandComputedPoses) {
  const lwm::KinematicChain c = panda();
  ASSERT_EQ(c.dof(), 7);
  // q = 0: the arm stands straight up; the flange is at (0.088, 0, 0.333 + 0.316 + 0.384 -
  // 0.107) pointing down, and the tcp 0.1034 m further down.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  Eigen::Isometry3d t = c.fk(q);
  EXPECT_TRUE(t.translation().isApprox(lwm::Vec3(0.088, 0, 0.926 - 0.1034), 1e-9))
      << t.translation().transpose();
  EXPECT_TRUE((t.linear() * lwm::Vec3::UnitZ()).isApprox(-lwm::Vec3::UnitZ(), 1e-9)) << "approach down";
  // The hand is yawed by -pi/4 from link 8, whose x is world +x at q = 0 (link7 is flipped
  // about x), so hand x = (cos, sin)(+pi/4) in world.
  EXPECT_TRUE((t.linear() * lwm::Vec3::UnitX()).isApprox(lwm::Vec3(M_SQRT1_2, M_SQRT1_2, 0), 1e-9))
      << (t.linear() * lwm::Vec3::UnitX()).transpose();
  // Joint 1 turns everything about world z.
  q[0] = M_PI / 2;
  EXPECT_TRUE(c.fk(q).translation().isApprox(lwm::Vec3(0, 0.088, 0.8226), 1e-9));
  // Joint 7 spins the hand about its own axis, which passes through the tcp here.
  q[6] = 1.0;
  EXPECT_TRUE(c.fk(q).translation().isApprox(lwm::Vec3(0, 0.088, 0.8226), 1e-9));
  EXPECT_NEAR(c.lower()[3], -3.0718, 1e-9);
  EXPECT_NEAR(c.upper()[5], 3.7525, 1e-9);
}

TEST(Kinematics, SawyerBaseLinkOffsets) {
  // Up to right_j1 the chain is two translations and one rotation about z: check them by hand.
  const auto links = lwm::load_urdf(kAssets / "robots/sawyer.urdf");
  const lwm::KinematicChain c(links, "right_arm_base_link", "right_l1");
  ASSERT_EQ(c.dof(), 2);
  Eigen::VectorXd q(2);
  q << M_PI / 2, 0.3;  // j1 rotates the l1 frame about its own origin, which does not move it
  EXPECT_TRUE(c.fk(q).translation().isApprox(lwm::Vec3(-0.05, 0.081, 0.08 + 0.237), 1e-9))
      << c.fk(q).translation().transpose();
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(3);
  for (const lwm::KinematicChain& c : {panda(), sawyer_in_reach_scene("tcp")}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = random_q(c, rng);
      const auto j = c.jacobian(q);
      const Eigen::Isometry3d t0 = c.fk(q);
      const double h = 1e-6;
      for (int i = 0; i < c.dof(); ++i) {
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const Eigen::Isometry3d tp = c.fk(qp), tm = c.fk(qm);
        const lwm::Vec3 dv = (tp.translation() - tm.translation()) / (2 * h);
        const lwm::Vec3 dw = (lwm::rotation_error(tp.linear(), t0.linear()) -
                              lwm::rotation_error(tm.linear(), t0.linear())) / (2 * h);
        EXPECT_LT((j.block<3, 1>(0, i) - dv).norm(), 1e-6) << "linear column " << i;
        EXPECT_LT((j.block<3, 1>(3, i) - dw).norm(), 1e-6) << "angular column " << i;
      }
      EXPECT_TRUE(c.position_jacobian(q).isApprox(j.topRows<3>()));
    }
  }
}

TEST(Kinematics, IkReachesRandomReachablePosesWithinLimits) {
  const lwm::KinematicChain c = panda();
  std::mt19937_64 rng(11);
  int converged = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q_true = random_q(c, rng);
    const Eigen::Isometry3d target = c.fk(q_true);
    Eigen::VectorXd q0 = q_true + 0.3 * Eigen::VectorXd::Random(7);
    lwm::IkOptions o;
    o.max_iterations = 200;
    const lwm::IkResult r = lwm::solve_ik(c, target, q0, o);
    converged += r.converged;
    EXPECT_TRUE((r.q.array() >= c.lower().array()).all() && (r.q.array() <= c.upper().array()).all());
    if (r.converged) {
      EXPECT_LT((c.fk(r.q).translation() - target.translation()).norm(), 1e-4);
      EXPECT_LT(lwm::rotation_error(target.linear(), c.fk(r.q).linear()).norm(), 1e-3);
    }
  }
  EXPECT_GE(converged, 18) << "from a nearby start DLS should converge almost always";
}

TEST(Kinematics, NullSpacePullDoesNotDisturbTheTask) {
  const lwm::KinematicChain c = sawyer_in_reach_scene();
  lwm::IkOptions o;
  o.max_iterations = 300;
  o.rest = Eigen::VectorXd::Zero(7);
  o.rest << 1.57, -1.0, 0.0, 1.5, 0.0, 1.0, 0.0;
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear() = gripper_down();
  target.translation() = lwm::Vec3(0.1, 0.7, 0.25);
  const lwm::IkResult pulled = lwm::solve_ik(c, target, o.rest, o);
  ASSERT_TRUE(pulled.converged);
  o.rest_gain = 0.0;
  const lwm::IkResult free = lwm::solve_ik(c, target, o.rest, o);
  ASSERT_TRUE(free.converged);
  EXPECT_LE((pulled.q - o.rest).norm(), (free.q - o.rest).norm() + 1e-9)
      << "the pull ends nearer the rest posture";
}

TEST(RobotChoice, SawyerReachesEveryHandBoxCornerWithTheGripperDown) {
  // Meta-World's hand box (docs/metaworld-definitions.md), for the arm as the
  // Meta-World scenes place it.
  const lwm::KinematicChain c = sawyer_in_reach_scene();
  const lwm::Vec3 lo(-0.5, 0.40, 0.05), hi(0.5, 1.0, 0.5);
  lwm::IkOptions o;
  o.max_iterations = 300;
  o.rest = Eigen::VectorXd(7);
  o.rest << 1.57, -1.0, 0.0, 1.5, 0.0, 1.0, 0.0;
  std::vector<lwm::Vec3> points;
  for (int k = 0; k < 8; ++k)
    points.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  points.push_back((lo + hi) / 2);
  for (const lwm::Vec3& p : points) {
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.linear() = gripper_down();
    target.translation() = p;
    // One deterministic start: the rest posture (no random restarts).
    const lwm::IkResult r = lwm::solve_ik(c, target, o.rest, o);
    EXPECT_LT(r.position_error, 0.002) << "corner " << p.transpose();
    EXPECT_LT(r.orientation_error, 0.01) << "corner " << p.transpose();
  }
}

TEST(RobotChoice, SawyerAtMetaWorldsOriginMissesTheFarCorners) {
  // Why the arm is not at the origin: with its base where Meta-World has it, the far corners
  // of the hand box are out of reach with the gripper down (docs/robots.md).
  auto links = lwm::load_urdf(kAssets / "robots/sawyer.urdf");
  const lwm::KinematicChain c(links, "right_arm_base_link", "hand");
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear() = gripper_down();
  target.translation() = lwm::Vec3(0.5, 1.0, 0.5);
  std::mt19937_64 rng(5);
  double best = 1e9;
  lwm::IkOptions o;
  o.max_iterations = 300;
  for (int start = 0; start < 30; ++start)
    best = std::min(best, lwm::solve_ik(c, target, random_q(c, rng), o).position_error);
  EXPECT_GT(best, 0.02);
}
