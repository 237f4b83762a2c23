// The Robosuite tasks through the family plugin: the OSC_POSE controller's step semantics; the
// reference programs solve lift, stack, door and the pick-place tasks by pad friction; success
// rules on constructed states (the door's hinge angle behind its latch, each object's own
// quadrant, the red cube on the green one); reset ranges over many seeds. The ranges and thresholds are the tasks' own (robosuite/task_ranges.hpp).
#include <lwm/episode_runner.hpp>
#include <lwm/physics.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>
#include <lwm/task.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "robosuite/task_ranges.hpp"
#include "support/plugins.hpp"

namespace lwm::robosuite {

// gtest prints a pick-place case by its object's name, not as raw bytes.
void PrintTo(const PickObject& o, std::ostream* os) { *os << o.name; }

}  // namespace lwm::robosuite

namespace {

using lwm::Vec3;
namespace rs = lwm::robosuite;

constexpr double kTableZ = 0.8;  // the top of lift's table and of door's, and the bins' floors


std::unique_ptr<lwm::Task> make(const std::string& name) { return lwm_test::make_task("robosuite/" + name); }

using lwm_test::Recorder;

// Tests construct states by teleporting bodies and joints; the task's world is otherwise
// read-only.
lwm::PhysicsWorld& world_of(lwm::Task& task) {
  return *const_cast<lwm::PhysicsWorld*>(task.physics());
}

lwm::Action zero() { return lwm::Action::Zero(7); }

// The proprioceptive part of the observation (docs/robosuite.md, "Observation"): eef_pos 0:3,
// eef_quat 3:7, gripper_qpos 7:9, gripper_qvel 9:11; the task's part starts at kObject.
constexpr int kObject = 11;

Eigen::Quaterniond tcp_rotation(const lwm::Task& task) {
  const lwm::PhysicsWorld& w = *task.physics();
  return w.body_pose(w.body_id("panda_hand_tcp")).rot;
}

double yaw_of(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

// Runs `episodes` episodes of the lwm pipeline with the shipped program and calls `check` on
// every recorded episode.
void run_reference(const std::string& name, int episodes, std::uint64_t seed,
                   const std::function<void(const Recorder&, const lwm::EpisodeRecord&)>& check) {
  auto task = make(name);
  Recorder rec(*task);
  lwm::RunConfig run;
  run.seed = seed;
  lwm::EpisodeRunner runner(rec, lwm_test::reference_stages(), run);
  const lwm::ProgramRecord& program = runner.prepare();
  ASSERT_TRUE(program.ok) << program.error;
  for (int ep = 0; ep < episodes; ++ep) {
    SCOPED_TRACE(name + " episode " + std::to_string(ep));
    const lwm::EpisodeRecord e = runner.run_episode(ep);
    ASSERT_FALSE(rec.steps.empty()) << e.status << ": " << e.feedback;
    for (const lwm::StepResult& r : rec.steps) {
      ASSERT_FALSE(r.physics_fault);
      ASSERT_EQ(r.info.at("success"), r.success ? 1.0 : 0.0);
      ASSERT_GE(r.reward, 0.0);
      ASSERT_LE(r.reward, 1.0);
    }
    EXPECT_FALSE(rec.steps.front().success);
    check(rec, e);
  }
}

}  // namespace

TEST(OscPoseController, FullActionInXMovesTheTcpFiveCentimetresWithoutTurningIt) {
  auto task = make("lift");
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    task->reset(seed);
    const Vec3 p0 = task->state().ee;
    const Eigen::Quaterniond q0 = tcp_rotation(*task);
    const lwm::ActionModel& m = task->action_model();
    lwm::Action a = zero();
    a[0] = 1.0;
    m.set_gripper(a, 0.0);
    EXPECT_NEAR((m.predict_tcp(a) - m.predict_tcp(zero())).norm(), 0.05, 1e-12);
    const Eigen::MatrixXd j = m.jacobian(zero());
    ASSERT_EQ(j.rows(), 3);
    ASSERT_EQ(j.cols(), 7);
    EXPECT_TRUE(j.leftCols(3).isApprox(0.05 * Eigen::Matrix3d::Identity()));
    EXPECT_EQ(j.rightCols(4).cwiseAbs().maxCoeff(), 0.0) << "turning about the tcp does not move it";
    task->step(a);
    EXPECT_GT((task->state().ee - p0).x(), 0.03) << "most of the way in the step itself";
    for (int t = 0; t < 5; ++t) {
      // The rest follows (the joints' velocity limits), along the line, without turning.
      const Vec3 d = task->state().ee - p0;
      EXPECT_LT(std::hypot(d.y(), d.z()), 0.003) << "step " << t;
      EXPECT_LT(tcp_rotation(*task).angularDistance(q0), 0.01) << "no orientation drift";
      task->step(zero());
    }
    EXPECT_NEAR((task->state().ee - p0).x(), 0.05, 0.002) << "5 cm for a = +1";
  }
}

TEST(OscPoseController, RotationChannelsTurnTheToolAboutTheTcp) {
  // a[5] = +1: half a radian about world z in one command; the joints' velocity limits spread
  // the turn over a few steps, the tcp stays where it was.
  auto task = make("lift");
  task->reset(4);
  const Vec3 p0 = task->state().ee;
  const double yaw0 = yaw_of(tcp_rotation(*task));
  lwm::Action a = zero();
  a[5] = 1.0;
  task->step(a);
  for (int t = 0; t < 8; ++t) task->step(zero());
  EXPECT_NEAR(yaw_of(tcp_rotation(*task)) - yaw0, 0.5, 0.02);
  EXPECT_LT((task->state().ee - p0).norm(), 0.005);
  EXPECT_NEAR((task->action_model().predict_tcp(zero()) - p0).norm(), 0.0, 0.003);
}

TEST(RobosuiteLift, ResetDrawsTheCubeWithinThreeCentimetresWithRandomYawAndSize) {
  auto task = make("lift");
  double zmin = 1e9, zmax = -1e9, yawmin = 1e9, yawmax = -1e9;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Eigen::VectorXd o = task->reset(seed);
    const lwm::State s = task->state();
    EXPECT_LE(std::abs(s.obj.x()), rs::kLift.xy + 1e-3);
    EXPECT_LE(std::abs(s.obj.y()), rs::kLift.xy + 1e-3);
    EXPECT_GE(s.obj.z(), kTableZ + rs::kLift.half_lo - 1e-3) << "the smallest half size";
    EXPECT_LE(s.obj.z(), kTableZ + rs::kLift.half_hi + 1e-3) << "the largest half size";
    EXPECT_NEAR(s.goal.z(), s.obj.z() + rs::kLift.lift, 2e-3);
    EXPECT_LT((o.segment<3>(kObject) - s.obj).norm(), 1e-12) << "the object part starts with the cube";
    EXPECT_LT((o.segment<3>(kObject + 7) - (s.obj - s.ee)).norm(), 1e-12) << "gripper to cube";
    zmin = std::min(zmin, s.obj.z());
    zmax = std::max(zmax, s.obj.z());
    const Eigen::Quaterniond q(o[kObject + 6], o[kObject + 3], o[kObject + 4], o[kObject + 5]);
    yawmin = std::min(yawmin, yaw_of(q));
    yawmax = std::max(yawmax, yaw_of(q));
    const lwm::StepResult r = task->step(zero());
    EXPECT_FALSE(r.success);
  }
  EXPECT_GT(zmax - zmin, 0.0012) << "the cube's size is drawn per episode";
  EXPECT_GT(yawmax - yawmin, 4.0) << "yaw covers most of the circle";
}

TEST(RobosuiteLift, ObservationCarriesTheFingersVelocities) {
  auto task = make("lift");
  Eigen::VectorXd prev = task->reset(3);
  // Closing: both fingers move, each velocity agreeing in sign with its position's change.
  lwm::Action a = zero();
  a[6] = 1.0;
  for (int t = 0; t < 3; ++t) {
    const Eigen::VectorXd o = task->step(a).obs;
    for (int f = 0; f < 2; ++f) {
      ASSERT_GT(std::abs(o[7 + f] - prev[7 + f]), 1e-4) << "finger " << f << " moves";
      EXPECT_GT(o[9 + f] * (o[7 + f] - prev[7 + f]), 0.0) << "finger " << f << " step " << t;
    }
    prev = o;
  }
  // Closed on nothing and held: the fingers come to rest.
  Eigen::VectorXd o;
  for (int t = 0; t < 40; ++t) o = task->step(a).obs;
  EXPECT_LT(o.segment<2>(9).norm(), 1e-3);
}

TEST(RobosuiteLift, ReferenceProgramLiftsTheCubeByPadFriction) {
  run_reference("lift", 5, 3, [](const Recorder& rec, const lwm::EpisodeRecord& e) {
    EXPECT_TRUE(e.success) << e.status << ": " << e.feedback;
    for (std::size_t t = 0; t < rec.steps.size(); ++t)
      ASSERT_EQ(rec.steps[t].success, rec.states[t].obj.z() > kTableZ + rs::kLift.lift)
          << "step " << t;
    if (!e.success) return;
    EXPECT_EQ(rec.steps.back().info.at("grasped"), 1.0) << "both pads hold the cube";
    EXPECT_LT((rec.states.back().obj - rec.states.back().ee).norm(), 0.03) << "it is in the hand";
  });
}

TEST(RobosuiteDoor, TheLatchHoldsTheDoorUntilTheHandleIsTurned) {
  auto task = make("door");
  task->reset(5);
  lwm::PhysicsWorld& w = world_of(*task);
  const int hinge = w.joint_id("door_hinge"), latch = w.joint_id("door_latch");
  w.set_joint_state(hinge, 0.35);
  lwm::StepResult r = task->step(zero());
  EXPECT_LT(std::abs(r.info.at("hinge_qpos")), 0.01) << "the latch pulls the door shut";
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.info.at("latched"), 1.0);
  w.set_joint_state(latch, 0.3);
  r = task->step(zero());
  EXPECT_EQ(r.info.at("latched"), 1.0) << "0.3 rad of the handle is not enough";
  w.set_joint_state(latch, 0.5);
  r = task->step(zero());
  EXPECT_EQ(r.info.at("latched"), 0.0);
  for (int t = 0; t < 20; ++t) r = task->step(zero());
  EXPECT_LT(r.info.at("handle_qpos"), 0.1) << "the handle's spring turned it back";
  EXPECT_EQ(r.info.at("latched"), 0.0) << "the door stays unlatched";
}

TEST(RobosuiteDoor, SuccessIsTheHingeAnglePastPointThree) {
  auto task = make("door");
  task->reset(6);
  lwm::PhysicsWorld& w = world_of(*task);
  const int hinge = w.joint_id("door_hinge");
  w.set_joint_state(w.joint_id("door_latch"), 0.5);
  lwm::Action back = zero();
  back[0] = -1.0;  // the gripper out of the opening door's way
  for (int t = 0; t < 5; ++t) task->step(back);
  for (double q : {0.25, 0.29, 0.31, 0.38, 0.2}) {
    w.set_joint_state(hinge, q);
    const lwm::StepResult r = task->step(zero());
    EXPECT_NEAR(r.info.at("hinge_qpos"), q, 0.005) << "the door stays where it was put";
    EXPECT_EQ(r.success, r.info.at("hinge_qpos") > rs::kDoor.success) << "hinge " << q;
  }
}

TEST(RobosuiteDoor, ResetPlacesAndTurnsTheDoorWithinRobosuitesRanges) {
  auto task = make("door");
  double yaw_min = 1e9, yaw_max = -1e9;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    task->reset(seed);
    const lwm::PhysicsWorld& w = *task->physics();
    const lwm::Pose frame = w.body_pose(w.body_id("door_frame"));
    const lwm::Box at{rs::kDoor.origin + rs::kDoor.offset.lo,
                      rs::kDoor.origin + rs::kDoor.offset.hi};
    EXPECT_TRUE(at.contains(frame.pos, 1e-9)) << frame.pos.transpose();
    const double yaw = yaw_of(frame.rot);
    EXPECT_GE(yaw, rs::kDoor.yaw_lo - 1e-9);
    EXPECT_LE(yaw, rs::kDoor.yaw_hi + 1e-9);
    yaw_min = std::min(yaw_min, yaw);
    yaw_max = std::max(yaw_max, yaw);
    const lwm::State s = task->state();
    EXPECT_NEAR((s.goal - (frame.pos + Vec3(0, 0, 0.12))).norm(), 0.0, 1e-9) << "goal: the hinge";
    EXPECT_NEAR((s.obj - s.goal).head<2>().norm(), 0.35, 1e-3) << "the handle 0.35 m from it";
  }
  EXPECT_GT(yaw_max - yaw_min, 0.15);
}

TEST(RobosuiteDoor, ReferenceProgramTurnsTheHandleThenOpensTheDoor) {
  run_reference("door", 4, 2, [](const Recorder& rec, const lwm::EpisodeRecord& e) {
    EXPECT_TRUE(e.success) << e.status << ": " << e.feedback;
    int unlatched_at = -1, opening_at = -1;
    for (std::size_t t = 0; t < rec.steps.size(); ++t) {
      const lwm::StepResult& r = rec.steps[t];
      ASSERT_EQ(r.success, r.info.at("hinge_qpos") > rs::kDoor.success) << "step " << t;
      if (unlatched_at < 0 && r.info.at("latched") == 0.0) unlatched_at = static_cast<int>(t);
      if (opening_at < 0 && r.info.at("hinge_qpos") > 0.05) opening_at = static_cast<int>(t);
    }
    EXPECT_GE(unlatched_at, 0) << "the handle was turned";
    EXPECT_GT(opening_at, unlatched_at) << "the door moved only after the latch let go";
  });
}

namespace {

// Each object's quadrant, yaw range and footprint radius.
const rs::PickObject kPickCases[] = {rs::kMilk, rs::kBread, rs::kCereal, rs::kCan};

class PickPlace : public ::testing::TestWithParam<rs::PickObject> {};

void teleport(lwm::Task& task, const std::string& body, const Vec3& pos) {
  lwm::PhysicsWorld& w = world_of(task);
  lwm::Pose p;
  p.pos = pos;
  w.set_body_pose(w.body_id(body), p);
}

}  // namespace

TEST_P(PickPlace, SuccessIsTheObjectInItsOwnQuadrant) {
  const rs::PickObject& c = GetParam();
  auto task = make(std::string("pick-place-") + c.name);
  const lwm::State s0 = [&] { task->reset(1); return task->state(); }();
  const Vec3 centre = 0.5 * (c.quadrant_lo + c.quadrant_hi);
  EXPECT_NEAR((s0.goal - centre).head<2>().norm(), 0.0, 1e-12) << "goal: the quadrant's centre";
  const double stand = s0.obj.z();
  for (const rs::PickObject& other : kPickCases) {
    SCOPED_TRACE(std::string("placed in the quadrant of ") + other.name);
    task->reset(1);
    const Vec3 q = 0.5 * (other.quadrant_lo + other.quadrant_hi);
    teleport(*task, c.name, {q.x(), q.y(), stand});
    lwm::StepResult r;
    for (int t = 0; t < 3; ++t) r = task->step(zero());
    EXPECT_EQ(r.success, std::string(other.name) == c.name);
    EXPECT_EQ(r.info.at("in_quadrant"), std::string(other.name) == c.name ? 1.0 : 0.0);
  }
  // Inside the quadrant in x-y but lifted above its z range does not count.
  task->reset(1);
  for (int t = 0; t < 2; ++t) {
    teleport(*task, c.name, {centre.x(), centre.y(), 1.0});
    EXPECT_FALSE(task->step(zero()).success);
  }
}

TEST_P(PickPlace, ResetDrawsTheObjectInBinOne) {
  const rs::PickObject& c = GetParam();
  auto task = make(std::string("pick-place-") + c.name);
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    task->reset(seed);
    const lwm::State s = task->state();
    const rs::BinRange& bin = rs::kBin1;
    EXPECT_GE(s.obj.x(), bin.x - bin.half_x + c.radius - 2e-3);
    EXPECT_LE(s.obj.x(), bin.x + bin.half_x - c.radius + 2e-3);
    EXPECT_GE(s.obj.y(), bin.y - bin.half_y + c.radius - 2e-3);
    EXPECT_LE(s.obj.y(), bin.y + bin.half_y - c.radius + 2e-3);
    EXPECT_NEAR(s.obj.z(), s.goal.z(), 2e-3) << "standing on bin1's floor, as at the goal";
    const lwm::PhysicsWorld& w = *task->physics();
    EXPECT_LE(std::abs(yaw_of(w.body_pose(w.body_id(c.name)).rot)), c.yaw_range + 1e-3);
    lo = lo.cwiseMin(s.obj);
    hi = hi.cwiseMax(s.obj);
  }
  EXPECT_GT(hi.x() - lo.x(), 0.6 * (2 * rs::kBin1.half_x - 2 * c.radius));
  EXPECT_GT(hi.y() - lo.y(), 0.6 * (2 * rs::kBin1.half_y - 2 * c.radius));
}

TEST_P(PickPlace, ReferenceProgramCarriesTheObjectIntoItsQuadrantAndLetsGo) {
  const rs::PickObject& c = GetParam();
  run_reference(std::string("pick-place-") + c.name, 3, 7,
                [&](const Recorder& rec, const lwm::EpisodeRecord& e) {
    EXPECT_TRUE(e.success) << e.status << ": " << e.feedback;
    bool carried = false;
    for (std::size_t t = 0; t < rec.steps.size(); ++t) {
      const lwm::StepResult& r = rec.steps[t];
      const lwm::State& st = rec.states[t];
      if (st.obj.z() > rec.start.obj.z() + 0.08 && (st.obj - st.ee).norm() < 0.05) carried = true;
      const Vec3 o = rec.states[t].obj;
      const bool inside = o.x() > c.quadrant_lo.x() && o.x() < c.quadrant_hi.x() &&
                          o.y() > c.quadrant_lo.y() && o.y() < c.quadrant_hi.y() &&
                          o.z() > c.quadrant_lo.z() && o.z() < c.quadrant_hi.z();
      ASSERT_EQ(r.success, inside && (o - rec.states[t].ee).norm() > rs::kReleased) << "step " << t;
    }
    EXPECT_TRUE(carried) << "lifted 8 cm in the hand";
  });
}

INSTANTIATE_TEST_SUITE_P(Objects, PickPlace, ::testing::ValuesIn(kPickCases),
                         [](const auto& info) { return std::string(info.param.name); });

namespace {

/// stack's observation part: cubeA_pos 0:3, cubeA_quat 3:7, cubeB_pos 7:10, cubeB_quat 10:14,
/// cubeA_to_cubeB 14:17, gripper_to_cubeA 17:20, gripper_to_cubeB 20:23.
Vec3 cube_b(const Eigen::VectorXd& o) { return o.segment<3>(kObject + 7); }

}  // namespace

TEST(RobosuiteStack, ResetPlacesBothCubesApartAtAnyYaw) {
  auto task = make("stack");
  double yawmin = 1e9, yawmax = -1e9;
  const double apart = std::sqrt(2.0) * (rs::kStack.half_a + rs::kStack.half_b);
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Eigen::VectorXd o = task->reset(seed);
    const lwm::State s = task->state();
    const Vec3 b = cube_b(o);
    for (const Vec3& c : {s.obj, b}) {
      EXPECT_LE(std::abs(c.x()), rs::kStack.xy + 1e-3);
      EXPECT_LE(std::abs(c.y()), rs::kStack.xy + 1e-3);
    }
    EXPECT_NEAR(s.obj.z(), kTableZ + rs::kStack.half_a, 1e-3) << "the red cube stands on the table";
    EXPECT_NEAR(b.z(), kTableZ + rs::kStack.half_b, 1e-3) << "so does the green one";
    EXPECT_GT((s.obj - b).head<2>().norm(), apart - 1e-3) << "their horizontal radii apart";
    EXPECT_LT((s.goal - (b + Vec3(0, 0, rs::kStack.half_a + rs::kStack.half_b))).norm(), 2e-3)
        << "the goal: the red cube resting on the green one";
    EXPECT_LT((o.segment<3>(kObject + 14) - (b - s.obj)).norm(), 1e-12) << "cubeA_to_cubeB";
    EXPECT_LT((o.segment<3>(kObject + 17) - (s.obj - s.ee)).norm(), 1e-12) << "gripper to cubeA";
    const Eigen::Quaterniond q(o[kObject + 6], o[kObject + 3], o[kObject + 4], o[kObject + 5]);
    yawmin = std::min(yawmin, yaw_of(q));
    yawmax = std::max(yawmax, yaw_of(q));
    EXPECT_FALSE(task->step(zero()).success);
  }
  EXPECT_GT(yawmax - yawmin, 4.0) << "yaw covers most of the circle";
}

TEST(RobosuiteStack, SuccessIsTheRedCubeRestingOnTheGreenOneWithTheHandAway) {
  auto task = make("stack");
  struct Case {
    Vec3 offset;  ///< the red cube's centre from where it rests on the green one
    bool success;
  };
  // On it (dropped from 2 mm), beside it on the table, floating 5 cm above it (one step: falling).
  const Case cases[] = {{{0, 0, 0.002}, true}, {{0.1, 0, -0.025}, false}, {{0, 0, 0.05}, false}};
  for (std::uint64_t seed = 0; seed < 3; ++seed)
    for (const Case& c : cases) {
      task->reset(seed);
      const Vec3 goal = task->state().goal;
      teleport(*task, "cubeA", goal + c.offset);
      lwm::StepResult r = task->step(zero());
      for (int t = 0; t < 5 && c.offset.z() < 0.01; ++t) r = task->step(zero());  // settle
      SCOPED_TRACE("seed " + std::to_string(seed) + " offset " + std::to_string(c.offset.x()) + " " +
                   std::to_string(c.offset.z()));
      EXPECT_EQ(r.success, c.success);
      EXPECT_EQ(r.info.at("grasped"), 0.0);
      EXPECT_EQ(r.info.at("cubes_touch"), c.success ? 1.0 : 0.0);
      if (c.success) {
        EXPECT_DOUBLE_EQ(r.reward, 1.0) << "stacking pays the most, 2 / 2";
      }
    }
}

TEST(RobosuiteStack, ReferenceProgramSetsTheRedCubeOnTheGreenOne) {
  int successes = 0;
  run_reference("stack", 5, 3, [&successes](const Recorder& rec, const lwm::EpisodeRecord& e) {
    if (!e.success) return;
    ++successes;
    const lwm::StepResult& last = rec.steps.back();
    EXPECT_EQ(last.info.at("cubes_touch"), 1.0);
    EXPECT_EQ(last.info.at("grasped"), 0.0) << "let go";
    EXPECT_LT((rec.states.back().obj - rec.states.back().goal).norm(), 0.02) << "on the green cube";
    bool carried = false;  // held in the pads above the table on the way
    for (std::size_t t = 0; t < rec.steps.size(); ++t)
      carried |= rec.steps[t].info.at("grasped") == 1.0 && rec.states[t].obj.z() > kTableZ + 0.08;
    EXPECT_TRUE(carried);
  });
  EXPECT_GE(successes, 4);
}
