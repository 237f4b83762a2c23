// tabletop/cube-on-pedestal: grasp a 4 cm cube on the table and set it down on a pedestal, then
// let go. Real physics throughout: the arm is lwm's Sawyer-like arm (assets/robots/sawyer.urdf)
// driven by end-effector deltas as Meta-World drives it (lwm::EndEffectorDeltaController), the
// cube holds in the claws by pad friction alone, and it rests on the pedestal only if it was
// set down upright and square.
//
// The arm's setup follows lwm's metaworld family (tasks/metaworld/sawyer_xyz_task.cpp in the lwm
// tree), using only the installed headers: the scene, the physics options that make grasps hold,
// the arm and its rest posture, the controller, and the hand's settling on reset. The control
// step, the physics-fault rule and state() are lwm::ArmTask's (lwm/arm_task.hpp), as for every
// arm task of lwm; this task supplies its observation, reward and success.
#include "tabletop.hpp"

#include <lwm/arm_task.hpp>
#include <lwm/controllers.hpp>
#include <lwm/error.hpp>
#include <lwm/kinematics.hpp>
#include <lwm/physics.hpp>
#include <lwm/scene.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace tabletop {

namespace {

using lwm::Box;
using lwm::Vec3;

constexpr int kHorizon = 500;
constexpr int kFrameSkip = 5;             // physics steps per control step
constexpr double kTimestep = 0.0025;      // s per physics step
constexpr double kActionScale = 0.01;     // m per axis per step at |a| = 1
constexpr int kSettleIterations = 50;     // control steps holding the hand at its start on reset
const Vec3 kHandInit(0.0, 0.6, 0.2);
const Box kHandBox{{-0.5, 0.40, 0.05}, {0.5, 1.0, 0.5}};
// Where reset draws the cube's and the pedestal's centres, at least kApart apart in x-y.
const Box kCubeBox{{-0.12, 0.6, 0.02}, {-0.02, 0.7, 0.02}};
const Box kPedestalBox{{0.04, 0.6, 0.03}, {0.14, 0.75, 0.03}};
constexpr double kApart = 0.12;
constexpr double kCubeHalf = 0.02, kPedestalTop = 0.06;
constexpr double kSuccessRadius = 0.02;   // m between the cube's centre and the goal
constexpr double kReleased = 0.3;         // closure below which the claws hold nothing
const Vec3 kPosLow(-1.0, -0.5, -0.5), kPosHigh(1.0, 1.5, 1.5);

// The gripper points down with the claws closing along world y.
Eigen::Matrix3d gripper_down() { return Vec3(-1.0, 1.0, -1.0).asDiagonal(); }

Eigen::VectorXd sawyer_seed() {
  Eigen::VectorXd q(7);
  q << 1.57, -1.0, 0.0, 1.5, 0.0, 1.0, 0.0;
  return q;
}

Vec3 uniform(std::mt19937_64& rng, const Box& box) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1), the same everywhere
    out[i] = box.lo[i] + u * (box.hi[i] - box.lo[i]);
  }
  return out;
}

/// lwm's Sawyer table scene with this task's bodies added.
lwm::SceneDesc make_scene(const Options& o) {
  lwm::SceneDesc scene = lwm::load_scene(o.assets / "scenes" / "metaworld" / "sawyer_table.xml", o.assets);
  const lwm::SceneDesc own = lwm::load_scene(o.scenes / "cube-on-pedestal.xml", o.assets);
  scene.name = own.name;
  scene.source = own.source;
  scene.bodies.insert(scene.bodies.end(), own.bodies.begin(), own.bodies.end());
  return scene;
}

class CubeOnPedestalTask final : public lwm::ArmTask {
 public:
  explicit CubeOnPedestalTask(const Options& o) : scene_(make_scene(o)) {
    if (scene_.robots.empty()) throw lwm::Error("tabletop/cube-on-pedestal: the scene has no robot");
    const lwm::RobotRef& robot = scene_.robots.front();
    lwm::PhysicsOptions physics;
    physics.dt = kTimestep;
    physics.enforce_mimic = true;     // the claws move as one, as a parallel gripper's do
    physics.friction_anchors = true;  // grasps hold by static friction
    world_ = std::make_unique<lwm::PhysicsWorld>(scene_, physics);

    lwm::ArmSpec arm = lwm::arm_spec(robot, "hand", "tcp");
    arm.force_scale = 5.0;  // servos strong enough to follow 1 cm steps, as metaworld's arm
    arm.finger_force = o.finger_force;
    arm.rest = sawyer_seed();
    {
      lwm::Arm probe(*world_, robot.links, arm);
      Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
      start.linear() = gripper_down();
      start.translation() = kHandInit;
      lwm::IkOptions ik;
      ik.max_iterations = 300;
      ik.rest_gain = 0.0;
      const lwm::IkResult r = lwm::solve_ik(probe.chain(), start, sawyer_seed(), ik);
      if (!r.converged) throw lwm::Error("tabletop/cube-on-pedestal: the arm cannot reach its start");
      q_init_ = r.q;
    }
    arm.rest = q_init_;
    arm_ = std::make_unique<lwm::Arm>(*world_, robot.links, arm);

    lwm::EndEffectorDeltaController::Config c;
    c.scale = kActionScale;
    c.box = kHandBox;
    c.rotation = gripper_down();
    c.substeps = kFrameSkip;
    c.ik.max_iterations = 10;
    c.ik.position_tolerance = 1e-5;
    c.ik.orientation_tolerance = 1e-4;
    controller_ = std::make_unique<lwm::EndEffectorDeltaController>(*arm_, c);

    cube_ = world_->body_id("cube");
    pedestal_ = world_->body_id("pedestal");
    if (cube_ < 0 || pedestal_ < 0) throw lwm::Error("tabletop/cube-on-pedestal: the scene lacks the cube or the pedestal");
    describe();
    bind(*world_, *arm_, *controller_, spec_.full_name());
  }

  const lwm::TaskSpec& spec() const override { return spec_; }

  Eigen::VectorXd reset(std::uint64_t seed) override {
    world_->reset();
    arm_->place(q_init_, 0.0);
    controller_->reset();
    std::mt19937_64 rng(seed);
    Vec3 cube, pedestal;
    do {
      cube = uniform(rng, kCubeBox);
      pedestal = uniform(rng, kPedestalBox);
    } while ((cube - pedestal).head<2>().norm() < kApart);
    place(pedestal_, pedestal);
    place(cube_, cube);
    goal_ = {pedestal.x(), pedestal.y(), kPedestalTop + kCubeHalf};
    for (int i = 0; i < kSettleIterations; ++i) {  // the hand settles at its start, open
      controller_->set_target(kHandInit, -1.0);
      for (int k = 0; k < kFrameSkip; ++k) {
        controller_->substep(k);
        world_->step();
      }
    }
    return begin_episode();
  }

 private:
  Vec3 object_position() const override { return world_->body_pose(cube_).pos; }

  /// Reward and success after a healthy step.
  void evaluate(const lwm::Action&, lwm::StepResult& r) override {
    const Vec3 cube = world_->body_pose(cube_).pos;
    const double to_goal = (cube - goal_).norm(), tcp_to_cube = (cube - arm_->tcp_position()).norm();
    const bool released = arm_->closure() < kReleased;
    r.success = to_goal <= kSuccessRadius && released;
    // Dense shaping: reach the cube, bring it to the goal; 10 once it rests there, let go.
    r.reward = r.success ? 10.0 : 2.0 * (1.0 - std::tanh(10.0 * tcp_to_cube)) + 6.0 * (1.0 - std::tanh(10.0 * to_goal));
    r.info["cube_to_goal"] = to_goal;
    r.info["tcp_to_cube"] = tcp_to_cube;
    r.info["released"] = released ? 1.0 : 0.0;
  }

  void place(int body, const Vec3& pos) {
    lwm::Pose p;
    p.pos = pos;
    world_->set_body_pose(body, p);
  }

  /// tcp (3), gripper closure (1), cube position (3) and orientation (x, y, z, w), goal (3).
  Eigen::VectorXd observe() override {
    const lwm::Pose cube = world_->body_pose(cube_);
    Eigen::VectorXd obs(14);
    obs << arm_->tcp_position(), arm_->closure(), cube.pos, cube.rot.x(), cube.rot.y(), cube.rot.z(), cube.rot.w(),
        goal_;
    return obs.cwiseMax(spec_.obs_low).cwiseMin(spec_.obs_high);
  }

  void describe() {
    spec_.family = "tabletop";
    spec_.name = "cube-on-pedestal";
    spec_.description =
        "Cube on pedestal: grasp the cube standing on the table, set it down on top of the pedestal "
        "so that its centre is at the goal, and open the gripper.";
    spec_.description_detailed =
        spec_.description +
        "\nSuccess: the cube's centre is within 0.02 m of the goal and the gripper is open (closure "
        "below 0.3). The cube (half size 0.02 m, 0.1 kg) is drawn with x in [-0.12, -0.02], y in "
        "[0.6, 0.7] on the table; the pedestal, a block 0.08 x 0.08 m and 0.06 m high, with its "
        "centre x in [0.04, 0.14], y in [0.6, 0.75], at least 0.12 m from the cube in x-y; the goal "
        "is 0.08 m above the table over the pedestal's centre. The claws close along y and hold "
        "by friction: close them with ee about 0.005 m above the cube's centre.";
    spec_.state_space =
        "Positions (x, y, z) in metres, world frame: x to the robot's right, y forward, z up; the "
        "table surface is z = 0. ee: the gripper's tool centre point, moved at most 0.01 m per axis "
        "per step; obj: the cube's centre; goal: where the cube's centre rests on the pedestal; "
        "gripper: closure in [0, 1], 0 open, 1 closed.";
    const Vec3 offset = controller_->tcp_offset_world();
    spec_.workspace = {kHandBox.lo + offset, kHandBox.hi + offset};
    spec_.object_floor_z = 0.0;
    spec_.horizon = kHorizon;
    spec_.control_dt = kFrameSkip * kTimestep;
    spec_.gripper_bodies = {"hand", "rightclaw", "rightpad", "leftclaw", "leftpad"};
    spec_.allowed_contacts = {"cube", "pedestal"};
    spec_.action_low = -Eigen::VectorXd::Ones(4);
    spec_.action_high = Eigen::VectorXd::Ones(4);
    spec_.obs_low.resize(14);
    spec_.obs_high.resize(14);
    spec_.obs_low << spec_.workspace.lo, 0.0, kPosLow, -Eigen::VectorXd::Ones(4), kPedestalBox.lo.head<2>(),
        kPedestalTop + kCubeHalf;
    spec_.obs_high << spec_.workspace.hi, 1.0, kPosHigh, Eigen::VectorXd::Ones(4), kPedestalBox.hi.head<2>(),
        kPedestalTop + kCubeHalf;
  }

  lwm::SceneDesc scene_;
  std::unique_ptr<lwm::PhysicsWorld> world_;
  std::unique_ptr<lwm::Arm> arm_;
  std::unique_ptr<lwm::EndEffectorDeltaController> controller_;
  lwm::TaskSpec spec_;
  Eigen::VectorXd q_init_;
  int cube_ = -1, pedestal_ = -1;
};

}  // namespace

std::unique_ptr<lwm::Task> make_cube_on_pedestal(const Options& options) {
  return std::make_unique<CubeOnPedestalTask>(options);
}

}  // namespace tabletop
