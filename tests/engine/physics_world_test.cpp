// The Bullet world built from scene descriptions: contacts, springs, limits, servos, pose
// queries that agree with kinematics, determinism, and blow-ups that are reported, not crashed.
#include <lwm/error.hpp>
#include <lwm/kinematics.hpp>
#include <lwm/physics.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kAssets = LWM_ASSET_DIR;

lwm::SceneDesc scene(const std::string& text) {
  static const lwm_test::TempDir temp("lwm-physics-test");
  const fs::path& dir = temp.path();
  const fs::path p = dir / "scene.xml";
  std::ofstream(p) << text;
  return lwm::load_scene(p, kAssets);
}

const char* kTableAndPuck = R"(<scene name="t">
  <body name="table" pos="0 0.6 0"><geom type="box" size="0.7 0.4 0.027" pos="0 0 -0.027"/></body>
  <body name="puck" pos="0 0.6 0.1" mass="0.75"><joint type="free"/>
    <geom type="cylinder" size="0.02 0.02"/><site name="top" pos="0 0 0.02"/></body>
</scene>)";

// A door on a vertical hinge (gravity does not act on it) with a spring, and a drawer sliding
// down under gravity onto its lower limit.
const char* kFixtures = R"(<scene name="fixtures">
  <body name="frame" pos="0 0 0.5">
    <geom type="box" size="0.05 0.05 0.05"/>
    <body name="door" pos="0.1 0 0" mass="1">
      <joint type="hinge" axis="0 0 1" range="-2 2" stiffness="2" damping="0.3" springref="0.2"/>
      <geom type="box" size="0.2 0.01 0.1" pos="0.2 0 0"/>
      <site name="handle" pos="0.35 0.02 0"/>
    </body>
    <body name="drawer" pos="0 0.3 0" mass="0.5">
      <joint type="slide" axis="0 0 1" range="-0.1 0.05"/>
      <geom type="box" size="0.05 0.05 0.02"/>
    </body>
  </body>
</scene>)";

}  // namespace

TEST(PhysicsWorld, PuckFallsAndRestsOnTheTable) {
  lwm::PhysicsWorld w(scene(kTableAndPuck));
  const int puck = w.body_id("puck"), table = w.body_id("table");
  ASSERT_GE(puck, 0);
  ASSERT_GE(table, 0);
  w.step(800);  // 2 s
  ASSERT_TRUE(w.healthy()) << w.fault();
  const lwm::Pose p = w.body_pose(puck);
  EXPECT_NEAR(p.pos.z(), 0.02, 1e-3) << "standing on the surface z = 0";
  EXPECT_NEAR(p.pos.x(), 0.0, 1e-3);
  EXPECT_LT(w.body_linear_velocity(puck).norm(), 1e-3);
  EXPECT_NEAR(w.site_position(w.site_id("top")).z(), 0.04, 1e-3);
  EXPECT_TRUE(w.in_contact(puck, table));
  bool found = false;
  for (const lwm::Contact& c : w.contacts())
    if ((c.body_a == puck && c.body_b == table) || (c.body_a == table && c.body_b == puck)) {
      found = true;
      EXPECT_EQ(c.shape_a, 0);
      EXPECT_EQ(c.shape_b, 0);
      EXPECT_GT(c.impulse, 0.0);
    }
  EXPECT_TRUE(found);
  EXPECT_DOUBLE_EQ(w.time(), 800 * 0.0025);
}

TEST(PhysicsWorld, TeleportingAFreeBodyAndRefusingOthers) {
  lwm::PhysicsWorld w(scene(kTableAndPuck));
  lwm::Pose p;
  p.pos = lwm::Vec3(0.1, 0.7, 0.02);
  w.set_body_pose(w.body_id("puck"), p, lwm::Vec3(0, 0, 0));
  EXPECT_TRUE(w.body_pose(w.body_id("puck")).pos.isApprox(p.pos, 1e-12));
  EXPECT_THROW(w.set_body_pose(w.body_id("table"), p, lwm::Vec3(0.1, 0, 0)), lwm::Error)
      << "a body fixed to the world can be re-placed, never set moving";
  EXPECT_EQ(w.body_id("ghost"), -1);
  EXPECT_THROW(w.body_pose(w.body_id("ghost")), lwm::Error) << "a body the scene lacks";
  EXPECT_DEATH(w.body_pose(99), "physics_world.cpp:[0-9]+: LWM_DEMAND\\(id >= 0 && .*\\) failed")
      << "no lookup returns 99: a bug";
  lwm::PhysicsWorld f(scene(kFixtures));
  EXPECT_THROW(f.set_body_pose(f.body_id("door"), p), lwm::Error) << "a jointed link moves by its joint";
}

TEST(PhysicsWorld, FixturesAreRePlacedUntilTheNextReset) {
  // Meta-World draws fixture positions per episode: the root of a tree fixed to the world moves,
  // with its shapes (contacts happen at the new place), its jointed links and their sites.
  lwm::PhysicsWorld w(scene(std::string(R"(<scene name="t">
  <body name="block" pos="0 0 0.05"><geom type="box" size="0.05 0.05 0.05"/></body>
  <body name="ball" pos="0.3 0.2 0.3" mass="0.1"><joint type="free"/><geom type="sphere" size="0.02"/></body>
  <body name="frame" pos="0 0 0.5">
    <geom type="box" size="0.05 0.05 0.05"/>
    <body name="door" pos="0.1 0 0" mass="1">
      <joint type="hinge" axis="0 0 1" range="-2 2" damping="0.3"/>
      <geom type="box" size="0.2 0.01 0.1" pos="0.2 0 0"/>
      <site name="handle" pos="0.35 0.02 0"/>
    </body>
  </body>
</scene>)")));
  const int block = w.body_id("block"), ball = w.body_id("ball"), frame = w.body_id("frame");
  const lwm::Vec3 handle0 = w.site_position(w.site_id("handle"));
  lwm::Pose to;
  to.pos = lwm::Vec3(0.3, 0.2, 0.05);
  w.set_body_pose(block, to);
  to.pos = lwm::Vec3(-0.2, 0.1, 0.6);
  w.set_body_pose(frame, to);
  EXPECT_TRUE(w.body_pose(block).pos.isApprox(lwm::Vec3(0.3, 0.2, 0.05), 1e-12));
  EXPECT_TRUE(w.site_position(w.site_id("handle")).isApprox(handle0 + lwm::Vec3(-0.2, 0.1, 0.1), 1e-9));
  w.step(400);
  ASSERT_TRUE(w.healthy()) << w.fault();
  EXPECT_NEAR(w.body_pose(ball).pos.z(), 0.12, 2e-3) << "the ball lands on the block where it now is";
  EXPECT_TRUE(w.in_contact(ball, block));
  w.reset();
  EXPECT_TRUE(w.body_pose(block).pos.isApprox(lwm::Vec3(0, 0, 0.05), 1e-12)) << "reset restores the scene";
  EXPECT_TRUE(w.site_position(w.site_id("handle")).isApprox(handle0, 1e-12));
  w.step(400);
  EXPECT_LT(w.body_pose(ball).pos.z(), 0.05) << "with the block back at the origin the ball falls past";
}

TEST(PhysicsWorld, HingeSpringReturnsTowardsItsReference) {
  lwm::PhysicsWorld w(scene(kFixtures));
  const int door = w.joint_id("door");
  ASSERT_GE(door, 0);
  w.set_joint_state(door, 1.2);
  double extreme = 1.2;
  for (int i = 0; i < 4000; ++i) {  // 10 s
    w.step();
    extreme = std::min(extreme, w.joint_position(door));
  }
  ASSERT_TRUE(w.healthy()) << w.fault();
  EXPECT_NEAR(w.joint_position(door), 0.2, 0.01) << "settles at springref";
  EXPECT_GT(extreme, 0.2 - 1.0) << "damped: the swing past springref is smaller than the start offset";
  EXPECT_LT(std::abs(w.joint_velocity(door)), 0.01);
}

TEST(PhysicsWorld, SlideRespectsItsLimits) {
  lwm::PhysicsWorld w(scene(kFixtures));
  const int drawer = w.joint_id("drawer");
  double lowest = 0.0;
  for (int i = 0; i < 800; ++i) {
    w.step();
    lowest = std::min(lowest, w.joint_position(drawer));
  }
  EXPECT_GT(lowest, -0.1 - 0.005) << "falls onto its lower limit, not through it";
  EXPECT_NEAR(w.joint_position(drawer), -0.1, 0.003);
  // Pushed up hard it stops at the upper limit.
  w.set_joint_torque(drawer, 50.0);
  double highest = -1;
  for (int i = 0; i < 800; ++i) {
    w.step();
    highest = std::max(highest, w.joint_position(drawer));
  }
  EXPECT_LT(highest, 0.05 + 0.01) << "a hard hit may overshoot briefly";
  EXPECT_NEAR(w.joint_position(drawer), 0.05, 0.003);
}

TEST(PhysicsWorld, StiffAndHeavilyDampedJointsStayStable) {
  // Explicit damping would explode here (damping * dt / inertia >> 2); the implicit form must not.
  lwm::PhysicsWorld w(scene(R"(<scene name="stiff"><body name="f">
    <body name="lever" mass="0.05"><joint type="hinge" axis="0 0 1" damping="500" stiffness="5000"/>
      <geom type="box" size="0.05 0.005 0.005" pos="0.05 0 0"/></body></body></scene>)"));
  const int j = w.joint_id("lever");
  w.set_joint_state(j, 0.5, 20.0);
  w.step(400);
  ASSERT_TRUE(w.healthy()) << w.fault();
  EXPECT_LT(std::abs(w.joint_position(j)), 0.01);
}

TEST(PhysicsWorld, ServoHoldsAndTracksAgainstGravity) {
  // A horizontal arm on a hinge about x: gravity pulls it down, the servo holds it level.
  lwm::PhysicsWorld w(scene(R"(<scene name="arm"><body name="f" pos="0 0 1">
    <body name="arm" mass="1"><joint type="hinge" axis="1 0 0"/>
      <geom type="capsule" size="0.02 0.2" euler="1.5707963267948966 0 0" pos="0 0.2 0"/></body></body></scene>)"));
  const int j = w.joint_id("arm");
  for (int i = 0; i < 400; ++i) {
    w.set_joint_servo(j, 0.0, 0.0, 50.0);
    w.step();
  }
  EXPECT_NEAR(w.joint_position(j), 0.0, 1e-3);
  // Follows a ramp with velocity feed-forward.
  for (int i = 0; i < 400; ++i) {
    const double t = (i + 1) * w.options().dt;
    w.set_joint_servo(j, 0.5 * t, 0.5, 50.0);
    w.step();
  }
  EXPECT_NEAR(w.joint_position(j), 0.5, 2e-3);
  // Too weak a servo cannot hold it.
  w.clear_joint_servo(j);
  for (int i = 0; i < 400; ++i) {
    w.set_joint_servo(j, 0.5, 0.0, 0.1);
    w.step();
  }
  EXPECT_LT(w.joint_position(j), 0.0);
}

TEST(PhysicsWorld, RobotLinkPosesAgreeWithKinematics) {
  const lwm::SceneDesc s = lwm::load_scene(kAssets / "scenes/metaworld/reach.xml", kAssets);
  lwm::PhysicsWorld w(s);
  const lwm::KinematicChain tcp(s.robots[0].links, "right_arm_base_link", "tcp");
  const lwm::KinematicChain l4(s.robots[0].links, "right_arm_base_link", "right_l4");
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = std::uniform_real_distribution<double>(-1.5, 1.5)(rng);
    for (int i = 0; i < 7; ++i) w.set_joint_state(w.joint_id(tcp.joint_names()[i]), q[i]);
    const lwm::Pose p = w.body_pose(w.body_id("tcp"));  // a massless frame lumped into the hand
    const Eigen::Isometry3d f = tcp.fk(q);
    EXPECT_LT((p.pos - f.translation()).norm(), 1e-9);
    EXPECT_LT(lwm::rotation_error(p.rot.toRotationMatrix(), f.linear()).norm(), 1e-9);
    const Eigen::Isometry3d g = l4.fk(q.head(l4.dof()));
    EXPECT_LT((w.body_pose(w.body_id("right_l4")).pos - g.translation()).norm(), 1e-9);
  }
}

TEST(PhysicsWorld, SameCallsGiveBitIdenticalStatesAndResetReplays) {
  const lwm::SceneDesc s = lwm::load_scene(kAssets / "scenes/metaworld/reach.xml", kAssets);
  auto run = [&](lwm::PhysicsWorld& w) {
    std::vector<double> out;
    const int j1 = w.joint_id("right_j1"), puck = w.body_id("puck");
    for (int i = 0; i < 300; ++i) {
      w.set_joint_servo(j1, -1.0 + 0.001 * i, 0.4, 80.0);
      w.step();
      out.push_back(w.joint_position(j1));
      out.push_back(w.body_pose(puck).pos.z());
    }
    return out;
  };
  lwm::PhysicsWorld a(s), b(s);
  const auto ra = run(a);
  EXPECT_EQ(ra, run(b));
  a.reset();
  EXPECT_EQ(a.time(), 0.0);
  EXPECT_EQ(ra, run(a)) << "reset() rebuilds everything, so a replay is bit-identical";
}

TEST(PhysicsWorld, BlowUpIsReportedAndNeverCrashes) {
  lwm::PhysicsWorld w(scene(kFixtures));
  ASSERT_TRUE(w.healthy());
  EXPECT_EQ(w.fault(), "");
  w.set_joint_state(w.joint_id("door"), 0.0, 1e6);  // runaway speed
  w.step();
  EXPECT_FALSE(w.healthy());
  EXPECT_NE(w.fault().find("door"), std::string::npos) << w.fault();
  const long n = w.step_count();
  w.step(10);
  EXPECT_EQ(w.step_count(), n) << "an unhealthy world does not step";
  w.reset();
  EXPECT_TRUE(w.healthy());

  lwm::PhysicsWorld v(scene(kTableAndPuck));
  lwm::Pose p;
  p.pos = lwm::Vec3(0, 0.6, std::nan(""));
  v.set_body_pose(v.body_id("puck"), p);
  v.step(5);
  EXPECT_FALSE(v.healthy());
  EXPECT_NE(v.fault().find("puck"), std::string::npos) << v.fault();
}

TEST(PhysicsWorld, UnsupportedTopologyIsAnError) {
  EXPECT_THROW(lwm::PhysicsWorld(scene(R"(<scene name="x">
    <body name="box" mass="1"><joint type="free"/><geom type="sphere" size="0.1"/>
      <body name="lid" mass="1"><joint type="hinge"/><geom type="sphere" size="0.1"/></body>
    </body></scene>)")),
               lwm::Error);
}

TEST(PhysicsWorld, MimicJointFollowsItsLeaderOnlyWhenEnforced) {
  // The Sawyer's left claw mimics the right one (sawyer.urdf); only the right one is driven.
  const char* text = R"(<scene name="mimic" gravity="0 0 0">
    <robot name="sawyer" urdf="robots/sawyer.urdf"/>
  </scene>)";
  for (const bool enforce : {false, true}) {
    SCOPED_TRACE(enforce ? "enforced" : "recorded only");
    lwm::PhysicsOptions options;
    options.enforce_mimic = enforce;
    lwm::PhysicsWorld w(scene(text), options);
    const int right = w.joint_id("r_close"), left = w.joint_id("l_close");
    ASSERT_GE(right, 0);
    ASSERT_GE(left, 0);
    for (int j = 0; j < w.joint_count(); ++j)  // the arm holds still
      if (j != right && j != left) w.set_joint_servo(j, w.joint_position(j), 0.0, 1000.0);
    w.set_joint_servo(right, 0.03, 0.0, 20.0);
    w.step(400);
    ASSERT_TRUE(w.healthy()) << w.fault();
    EXPECT_NEAR(w.joint_position(right), 0.03, 1e-3);
    if (enforce)
      EXPECT_NEAR(w.joint_position(left), w.joint_position(right), 1e-4) << "the claws move as one";
    else
      EXPECT_LT(w.joint_position(left), 0.01) << "an undriven claw is left behind";
  }
}

TEST(PhysicsWorld, TorsionalAndRollingFrictionStopABallOnItsContact) {
  // A ball touches the table at one point, which resists neither spinning about the normal nor
  // rolling; a contact patch (torsional_friction, rolling_friction) does.
  const char* kBall = R"(<scene name="b">
  <body name="table" pos="0 0 0"><geom type="box" size="0.5 0.5 0.02" pos="0 0 -0.02"/></body>
  <body name="ball" pos="0 0 0.03" mass="0.2"><joint type="free"/><geom type="sphere" size="0.03"/></body>
</scene>)";
  // The ball's spin about z and its speed after 0.5 s, from a spin of 10 rad/s about z or a
  // roll at 0.3 m/s along x.
  auto after = [&](double torsional, double rolling, bool roll) {
    lwm::PhysicsOptions o;
    o.torsional_friction = torsional;
    o.rolling_friction = rolling;
    lwm::PhysicsWorld w(scene(kBall), o);
    const int ball = w.body_id("ball");
    w.step(200);
    const lwm::Pose p = w.body_pose(ball);
    if (roll) w.set_body_pose(ball, p, lwm::Vec3(0.3, 0, 0), lwm::Vec3(0, 0.3 / 0.03, 0));
    else w.set_body_pose(ball, p, lwm::Vec3::Zero(), lwm::Vec3(0, 0, 10));
    w.step(200);
    EXPECT_TRUE(w.healthy()) << w.fault();
    EXPECT_NEAR(w.body_pose(ball).pos.z(), 0.03, 2e-3) << "still on the table";
    return std::make_pair(w.body_angular_velocity(ball).z(), w.body_linear_velocity(ball).norm());
  };
  EXPECT_GT(after(0.0, 0.0, false).first, 9.0);
  // 0.01 m x m g against I = 0.4 m r^2: 270 rad/s^2, so the spin stops within 0.04 s.
  EXPECT_LT(std::abs(after(0.01, 1e-4, false).first), 0.1);
  EXPECT_GT(after(0.0, 0.0, true).second, 0.29) << "a point contact rolls on";
  // 0.003 m of rolling friction decelerates the ball by about 0.003 g / (1.4 r) = 0.7 m/s^2.
  EXPECT_LT(after(0.0, 0.003, true).second, 0.1);
  lwm::PhysicsOptions bad;
  bad.rolling_friction = -1;
  EXPECT_THROW(lwm::PhysicsWorld(scene(kBall), bad), lwm::Error);
}

TEST(PhysicsWorld, ContactErpSetsHowFastAPenetrationIsPushedOut) {
  // The puck starts 3 mm deep in the table; the solver pushes it out with a velocity of about
  // contact_erp x depth / dt.
  auto rise = [&](double erp) {
    lwm::PhysicsOptions o;
    o.contact_erp = erp;
    lwm::PhysicsWorld w(scene(kTableAndPuck), o);
    const int puck = w.body_id("puck");
    lwm::Pose p = w.body_pose(puck);
    p.pos = lwm::Vec3(0, 0.6, 0.017);
    w.set_body_pose(puck, p);
    w.step();
    return w.body_linear_velocity(puck).z();
  };
  const double bullet_default = rise(0.2), low = rise(0.05);
  EXPECT_NEAR(bullet_default, 0.2 * 0.003 / 0.0025, 0.1);
  EXPECT_GT(low, 0.0);
  EXPECT_LT(low, 0.5 * bullet_default);
  lwm::PhysicsOptions bad;
  bad.contact_erp = 0;
  EXPECT_THROW(lwm::PhysicsWorld(scene(kTableAndPuck), bad), lwm::Error);
}
