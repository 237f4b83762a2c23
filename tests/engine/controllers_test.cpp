// Controllers on real multibody arms: the tool centre point follows what predict_tcp promised,
// Jacobians match finite differences, grippers open and close.
#include <lwm/controllers.hpp>
#include <lwm/error.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kAssets = LWM_ASSET_DIR;
const Eigen::Matrix3d kGripperDown = lwm::Vec3(-1, 1, -1).asDiagonal();

// The Sawyer of the Meta-World scenes, its hand starting at (0, 0.6, 0.2) pointing down.
struct SawyerRig {
  lwm::SceneDesc scene = lwm::load_scene(kAssets / "scenes/metaworld/reach.xml", kAssets);
  lwm::PhysicsWorld world{scene};
  std::unique_ptr<lwm::Arm> arm;
  std::unique_ptr<lwm::EndEffectorDeltaController> ctl;

  SawyerRig() {
    lwm::ArmSpec spec = lwm::arm_spec(scene.robots[0], "hand", "tcp");
    spec.force_scale = 5.0;  // as the Meta-World tasks use it
    spec.rest = Eigen::VectorXd(7);
    spec.rest << 1.57, -1.0, 0.0, 1.5, 0.0, 1.0, 0.0;
    lwm::Arm probe(world, scene.robots[0].links, spec);
    Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
    start.linear() = kGripperDown;
    start.translation() = lwm::Vec3(0, 0.6, 0.2);
    lwm::IkOptions o;
    o.max_iterations = 300;
    spec.rest = lwm::solve_ik(probe.chain(), start, spec.rest, o).q;
    arm = std::make_unique<lwm::Arm>(world, scene.robots[0].links, spec);
    arm->place(spec.rest, 0.0);
    lwm::EndEffectorDeltaController::Config c;
    c.box = {{-0.5, 0.4, 0.05}, {0.5, 1.0, 0.5}};
    c.rotation = kGripperDown;
    c.ik.max_iterations = 10;
    c.ik.position_tolerance = 1e-5;
    c.ik.orientation_tolerance = 1e-4;
    ctl = std::make_unique<lwm::EndEffectorDeltaController>(*arm, c);
  }

  void step(const lwm::Action& a) {
    ctl->apply(a);
    for (int k = 0; k < ctl->substeps(); ++k) {
      ctl->substep(k);
      world.step();
    }
  }
};

// Action that moves the delta controller's tcp towards `p`, at most `speed` of full scale.
lwm::Action towards(const lwm::ActionModel& m, const lwm::Vec3& p, double scale, double speed = 1.0) {
  lwm::Vec3 d = (p - m.predict_tcp(lwm::Action::Zero(m.dim()))) / scale;
  const double biggest = d.cwiseAbs().maxCoeff();
  if (biggest > speed) d *= speed / biggest;
  lwm::Action a = lwm::Action::Zero(m.dim());
  a.head<3>() = d;
  return a;
}

}  // namespace

TEST(EndEffectorDeltaController, PredictsTargetPlusOffsetAndClipsToTheBox) {
  SawyerRig r;
  const lwm::ActionModel& m = *r.ctl;
  EXPECT_EQ(m.dim(), 4);
  const lwm::Vec3 offset = r.ctl->tcp_offset_world();
  EXPECT_TRUE(offset.isApprox(lwm::Vec3(0, 0, -0.025), 1e-9)) << "tcp 2.5 cm below the hand";
  lwm::Action a(4);
  a << 0.5, -2.0, 0.3, 0.0;  // -2 clips to -1
  const lwm::Vec3 expect = r.ctl->target() + lwm::Vec3(0.005, -0.01, 0.003) + offset;
  EXPECT_TRUE(m.predict_tcp(a).isApprox(expect, 1e-12));
  const Eigen::MatrixXd j = m.jacobian(a);
  ASSERT_EQ(j.rows(), 3);
  ASSERT_EQ(j.cols(), 4);
  EXPECT_DOUBLE_EQ(j(0, 0), 0.01);
  EXPECT_DOUBLE_EQ(j(1, 1), 0.0) << "a clipped channel does not move the target";
  EXPECT_DOUBLE_EQ(j(2, 2), 0.01);
  EXPECT_TRUE(j.col(3).isZero()) << "the grip channel does not move the tcp";
  // Finite differences where nothing clips.
  a << 0.2, 0.1, -0.4, 0.5;
  const Eigen::MatrixXd ja = m.jacobian(a);
  for (int i = 0; i < 4; ++i) {
    lwm::Action ap = a, am = a;
    ap[i] += 1e-6;
    am[i] -= 1e-6;
    EXPECT_TRUE(((m.predict_tcp(ap) - m.predict_tcp(am)) / 2e-6).isApprox(ja.col(i), 1e-6) ||
                ja.col(i).isZero());
  }
  // The box holds the target: push down past z = 0.05.
  r.ctl->set_target(lwm::Vec3(0, 0.6, 0.055), 0.0);
  a << 0, 0, -1, 0;
  EXPECT_NEAR(m.predict_tcp(a).z(), 0.05 - 0.025, 1e-12);
  EXPECT_DOUBLE_EQ(m.jacobian(a)(2, 2), 0.0);
  lwm::Action g = lwm::Action::Zero(4);
  m.set_gripper(g, 1.0);
  EXPECT_DOUBLE_EQ(g[3], 1.0);
  m.set_gripper(g, 0.25);
  EXPECT_DOUBLE_EQ(g[3], -0.5);
}

TEST(EndEffectorDeltaController, TcpTracksAMovingTargetWithinOneCentimetre) {
  SawyerRig r;
  const double scale = r.ctl->config().scale;
  double worst = 0.0;
  int steps = 0;
  auto run = [&](const lwm::Vec3& p, double speed) {
    const lwm::Action a = towards(*r.ctl, p, scale, speed);
    const lwm::Vec3 promised = r.ctl->predict_tcp(a);
    r.step(a);
    ++steps;
    ASSERT_TRUE(r.world.healthy()) << r.world.fault();
    worst = std::max(worst, (r.arm->tcp_position() - promised).norm());
  };
  // Straight lines at full speed (1 cm per axis per step), from rest, with sharp corners and a
  // reversal: the hardest case for a causal controller with bounded torques.
  for (const lwm::Vec3& corner : {lwm::Vec3(0.3, 0.9, 0.35), lwm::Vec3(-0.3, 0.9, 0.1),
                                  lwm::Vec3(-0.3, 0.5, 0.4), lwm::Vec3(0.2, 0.5, 0.1)})
    for (int t = 0; t < 60; ++t) run(corner, 1.0);
  // A circle of radius 0.15 m at about 0.6 cm per step.
  for (int t = 0; t < 240; ++t) {
    const double phi = 2 * M_PI * t / 160.0;
    run(lwm::Vec3(0.15 * std::cos(phi), 0.7 + 0.15 * std::sin(phi), 0.25), 1.0);
  }
  EXPECT_LT(worst, 0.01) << "worst distance between the tcp and predict_tcp over " << steps << " steps";
  // The hand also keeps the gripper pointing down.
  const lwm::Pose hand = r.world.body_pose(r.world.body_id("hand"));
  EXPECT_LT(lwm::rotation_error(kGripperDown, hand.rot.toRotationMatrix()).norm(), 0.02);
}

TEST(EndEffectorDeltaController, FingersCloseAndOpen) {
  SawyerRig r;
  lwm::Action a = lwm::Action::Zero(4);
  r.ctl->set_gripper(a, 1.0);
  for (int t = 0; t < 20; ++t) r.step(a);
  EXPECT_GT(r.arm->closure(), 0.95);
  r.ctl->set_gripper(a, 0.0);
  for (int t = 0; t < 20; ++t) r.step(a);
  EXPECT_LT(r.arm->closure(), 0.05);
  const double apart = (r.world.body_pose(r.world.body_id("rightclaw")).pos -
                        r.world.body_pose(r.world.body_id("leftclaw")).pos).norm();
  EXPECT_NEAR(apart, 0.1, 0.002) << "open claws are 0.1 m apart (Meta-World's gripper obs = 1)";
}

namespace {

// A Panda on the floor in Franka-Kitchen's setting: 2 ms physics, 40 substeps per action.
struct PandaRig {
  lwm::SceneDesc scene;
  std::unique_ptr<lwm::PhysicsWorld> world;
  std::unique_ptr<lwm::Arm> arm;
  std::unique_ptr<lwm::JointVelocityController> ctl;

  PandaRig() {
    static const lwm_test::TempDir temp("lwm-controllers-test");
    const fs::path& dir = temp.path();
    std::ofstream(dir / "panda.xml") << "<scene name=\"panda\"><robot name=\"panda\" "
                                        "urdf=\"robots/panda.urdf\"/></scene>";
    scene = lwm::load_scene(dir / "panda.xml", kAssets);
    lwm::PhysicsOptions o;
    o.dt = 0.002;
    world = std::make_unique<lwm::PhysicsWorld>(scene, o);
    lwm::ArmSpec spec = lwm::arm_spec(scene.robots[0], "panda_hand", "panda_hand_tcp");
    spec.rest = Eigen::VectorXd(7);
    spec.rest << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
    arm = std::make_unique<lwm::Arm>(*world, scene.robots[0].links, spec);
    arm->place(spec.rest, 0.0);
    ctl = std::make_unique<lwm::JointVelocityController>(
        *arm, lwm::JointVelocityController::Config{2.0, 40});
  }

  void step(const lwm::Action& a) {
    ctl->apply(a);
    for (int k = 0; k < ctl->substeps(); ++k) {
      ctl->substep(k);
      world->step();
    }
  }
};

}  // namespace

TEST(JointVelocityController, JointsAndTcpTrackTheIntegratedTargets) {
  PandaRig r;
  const lwm::ActionModel& m = *r.ctl;
  ASSERT_EQ(m.dim(), 9);
  ASSERT_EQ(r.arm->spec().fingers.size(), 2u);
  double worst_q = 0.0, worst_tcp = 0.0;
  for (int t = 0; t < 60; ++t) {
    lwm::Action a(9);
    for (int i = 0; i < 7; ++i) a[i] = 0.6 * std::sin(0.1 * t + i);
    a[7] = a[8] = t < 30 ? -1.0 : 1.0;
    const lwm::Vec3 promised = m.predict_tcp(a);
    r.step(a);
    ASSERT_TRUE(r.world->healthy()) << r.world->fault();
    worst_q = std::max(worst_q, (r.arm->q() - r.ctl->target().head(7)).cwiseAbs().maxCoeff());
    worst_tcp = std::max(worst_tcp, (r.arm->tcp_position() - promised).norm());
  }
  EXPECT_LT(worst_q, 0.01) << "rad";
  EXPECT_LT(worst_tcp, 0.01) << "m";
  EXPECT_LT(r.arm->closure(), 0.05) << "the finger channels opened the gripper";
}

TEST(JointVelocityController, IntegratesClipsAndDifferentiates) {
  PandaRig r;
  const lwm::ActionModel& m = *r.ctl;
  const Eigen::VectorXd q0 = r.ctl->target();
  lwm::Action a = lwm::Action::Zero(9);
  a[1] = 0.5;
  a[3] = 3.0;  // clips to 1
  r.ctl->apply(a);
  EXPECT_NEAR(r.ctl->target()[1] - q0[1], 0.5 * 2.0 * 0.08, 1e-12) << "a * scale * dt";
  EXPECT_NEAR(r.ctl->target()[3] - q0[3], 1.0 * 2.0 * 0.08, 1e-12);
  // Jacobian against finite differences of predict_tcp.
  a << 0.1, -0.2, 0.3, -0.1, 0.2, 0.4, -0.3, 0, 0;
  const Eigen::MatrixXd j = m.jacobian(a);
  ASSERT_EQ(j.rows(), 3);
  ASSERT_EQ(j.cols(), 9);
  for (int i = 0; i < 9; ++i) {
    lwm::Action ap = a, am = a;
    ap[i] += 1e-6;
    am[i] -= 1e-6;
    const lwm::Vec3 fd = (m.predict_tcp(ap) - m.predict_tcp(am)) / 2e-6;
    EXPECT_LT((fd - j.col(i)).norm(), 1e-6) << "column " << i;
  }
  // set_gripper moves the finger targets towards the closure, within one step's reach.
  lwm::Action g = lwm::Action::Zero(9);
  m.set_gripper(g, 1.0);
  EXPECT_DOUBLE_EQ(g[7], -0.25) << "(closed 0 - open 0.04) / (scale 2 * dt 0.08)";
  EXPECT_DOUBLE_EQ(g[8], -0.25);
}

TEST(Arm, MissingNamesAreErrors) {
  lwm::SceneDesc s = lwm::load_scene(kAssets / "scenes/metaworld/reach.xml", kAssets);
  lwm::PhysicsWorld w(s);
  lwm::ArmSpec spec = lwm::arm_spec(s.robots[0], "hand", "tcp");
  spec.fingers.push_back("no_such_finger");
  EXPECT_THROW(lwm::Arm(w, s.robots[0].links, spec), lwm::Error);
  EXPECT_THROW(lwm::Arm(w, s.robots[0].links, lwm::arm_spec(s.robots[0], "hand", "nothing")),
               lwm::Error);
}
