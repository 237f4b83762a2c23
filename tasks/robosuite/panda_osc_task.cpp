#include "panda_osc_task.hpp"

#include <lwm/error.hpp>
#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>
#include <new>

namespace lwm::robosuite {

namespace {

// Finite bounds for the proprioceptive part (robosuite leaves them infinite) so that learners
// can normalise: tcp anywhere over the tables, quaternion components, finger positions.
const Vec3 kEefLow(-1.5, -1.5, 0.0), kEefHigh(1.5, 1.5, 2.5);
// Finger speeds (m/s) beyond any the gripper reaches.
constexpr double kFingerSpeed = 1.0;

PhysicsOptions physics_options() {
  PhysicsOptions o;
  o.dt = PandaOscTask::kTimestep;
  // The fingers move as one (panda_finger_joint2 mimics joint1), as the Franka hand's do; with
  // two independent force-limited fingers a squeezed object drifts sideways in the hand.
  o.enforce_mimic = true;
  // Grasped objects hold by static friction between the pads and the object (docs/metaworld.md).
  o.friction_anchors = true;
  return o;
}

}  // namespace

Eigen::VectorXd PandaOscTask::init_qpos() {
  Eigen::VectorXd q(7);
  q << 0.0, M_PI / 16.0, 0.0, -M_PI / 2.0 - M_PI / 3.0, 0.0, M_PI - 0.2, M_PI / 4.0;
  return q;
}

PandaOscTask::PandaOscTask(const FamilyOptions& family, TaskConfig config)
    : family_(family), config_(std::move(config)) {
  scene_ = load_scene(family_.assets / config_.scene, family_.assets);
  if (scene_.robots.empty())
    throw Error("robosuite/" + config_.name + ": scene '" + config_.scene + "' has no robot");
  world_ = std::make_unique<PhysicsWorld>(scene_, physics_options());
  const RobotRef& robot = scene_.robots.front();
  ArmSpec arm = arm_spec(robot, "panda_hand", "panda_hand_tcp");
  arm.rest = init_qpos();
  // Robosuite's OSC torques are bounded by the Panda's ratings; twice those lets the joint servos
  // keep the tcp within a few millimetres of a target moving 1 cm per step.
  arm.force_scale = 2.0;
  // Grasps hold by pad friction alone (TaskConfig::finger_force).
  arm.finger_force = config_.finger_force;
  {
    // On this URDF robosuite's init_qpos tilts the tool 11 degrees forward; the start posture is
    // the nearest one (IK from init_qpos) with the tcp at the same point and the gripper pointing
    // straight down, fingers closing along y.
    const Arm probe(*world_, robot.links, arm);
    Eigen::Isometry3d down = probe.tcp_chain().fk(init_qpos());
    down.linear() = Vec3(1.0, -1.0, -1.0).asDiagonal();
    IkOptions ik;
    ik.max_iterations = 300;
    ik.rest = init_qpos();
    const IkResult r = solve_ik(probe.tcp_chain(), down, init_qpos(), ik);
    if (!r.converged) throw Error("robosuite/" + config_.name + ": no start posture with the gripper down");
    q_start_ = r.q;
  }
  arm.rest = q_start_;
  arm_ = std::make_unique<Arm>(*world_, robot.links, arm);

  OscPoseController::Config c;
  c.box = config_.workspace;
  c.substeps = kSubsteps;
  c.ik.max_iterations = 20;
  c.ik.position_tolerance = 1e-5;
  c.ik.orientation_tolerance = 1e-4;
  controller_ = std::make_unique<OscPoseController>(*arm_, c);

  const char* fingers[2] = {"panda_leftfinger", "panda_rightfinger"};
  const char* joints[2] = {"panda_finger_joint1", "panda_finger_joint2"};
  for (int s = 0; s < 2; ++s) {
    fingers_[s] = require_body(fingers[s]);
    finger_joints_[s] = require_joint(joints[s]);
  }
  tcp_body_ = require_body("panda_hand_tcp");
  if (!config_.object.empty()) require_body(config_.object);

  spec_.family = "robosuite";
  spec_.name = config_.name;
  spec_.workspace = config_.workspace;
  spec_.object_floor_z = config_.object_floor_z;
  spec_.gripper_bodies = {"panda_hand", "panda_leftfinger", "panda_rightfinger"};
  if (!config_.object.empty()) spec_.allowed_contacts = {config_.object};
  spec_.horizon = kHorizon;
  spec_.control_dt = kSubsteps * kTimestep;
  spec_.action_low = -Eigen::VectorXd::Ones(7);
  spec_.action_high = Eigen::VectorXd::Ones(7);
  const int n = kProprioObs + config_.object_obs;
  if (config_.object_obs_low.size() != config_.object_obs ||
      config_.object_obs_high.size() != config_.object_obs)
    throw Error("robosuite/" + config_.name + ": object observation bounds have the wrong size");
  spec_.obs_low.resize(n);
  spec_.obs_high.resize(n);
  spec_.obs_low << kEefLow, -Eigen::VectorXd::Ones(4), -0.05, -0.05, -kFingerSpeed, -kFingerSpeed,
      config_.object_obs_low;
  spec_.obs_high << kEefHigh, Eigen::VectorXd::Ones(4), 0.05, 0.05, kFingerSpeed, kFingerSpeed,
      config_.object_obs_high;
  bind(*world_, *arm_, *controller_, "robosuite/" + config_.name);
}

PandaOscTask::~PandaOscTask() = default;

int PandaOscTask::require_body(const std::string& name) const {
  const int id = world_->body_id(name);
  if (id < 0) throw Error("robosuite/" + config_.name + ": the scene has no body '" + name + "'");
  return id;
}

int PandaOscTask::require_joint(const std::string& name) const {
  const int id = world_->joint_id(name);
  if (id < 0) throw Error("robosuite/" + config_.name + ": the scene has no joint '" + name + "'");
  return id;
}

void PandaOscTask::describe(const std::string& task_text, const std::string& obj_text,
                            const std::string& goal_text, const std::string& geometry) {
  const Box& w = spec_.workspace;
  spec_.description = task_text;
  spec_.state_space =
      "All positions are (x, y, z) in metres in the world frame: x forward away from the robot, "
      "y to the robot's left, z up; the floor is z = 0.\n"
      "- ee: the gripper's tool centre point (between the finger pads, 1 cm above their tips). "
      "The controller keeps it in x [" + fmt(w.lo.x()) + ", " + fmt(w.hi.x()) + "], y [" +
      fmt(w.lo.y()) + ", " + fmt(w.hi.y()) + "], z [" + fmt(w.lo.z()) + ", " + fmt(w.hi.z()) +
      "] and moves it at most 0.05 m per axis per control step (" + fmt(1.0 / spec_.control_dt) +
      " steps per second, " + std::to_string(kHorizon) + " steps per episode); the gripper "
      "points straight down with the fingers closing along y.\n"
      "- obj: " + obj_text + "\n"
      "- goal: " + goal_text + "\n"
      "- gripper: closure in [0, 1]; 0 fully open (finger pads 0.08 m apart), 1 closed.";
  spec_.description_detailed =
      task_text + "\n" + geometry +
      "\nRobot: a Franka Panda (7 joints) on a mount at " + fmt(scene_.robots.front().base.pos) +
      ", reaching forward (+x). Its two fingers close along y and hold objects by friction: close "
      "them with the pads around the object's middle and let the grip settle before lifting.";
}

double PandaOscTask::uniform(std::mt19937_64& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1)
  return lo + u * (hi - lo);
}

double PandaOscTask::gaussian(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform(rng, 0.0, 1.0);  // (0, 1]
  const double u2 = uniform(rng, 0.0, 1.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

bool PandaOscTask::edit_scene(SceneDesc&, std::mt19937_64&) { return false; }

void PandaOscTask::build_world() {
  // Rebuilt in place: the Arm, the controller and Task::physics() users keep the same world
  // object (ids do not change, only shape sizes).
  PhysicsWorld* w = world_.get();
  w->~PhysicsWorld();
  ::new (w) PhysicsWorld(scene_, physics_options());
}

Eigen::Quaterniond PandaOscTask::tcp_orientation() const {
  return world_->body_pose(tcp_body_).rot;
}

bool PandaOscTask::pads_touch(int body) const {
  bool touch[2] = {false, false};
  for (const Contact& c : world_->contacts()) {
    if (c.distance > 1e-3) continue;
    for (int s = 0; s < 2; ++s)
      if ((c.body_a == fingers_[s] && c.body_b == body) ||
          (c.body_b == fingers_[s] && c.body_a == body))
        touch[s] = true;
  }
  return touch[0] && touch[1];
}

void PandaOscTask::place_free(int id, const Vec3& pos, double yaw) {
  Pose p;
  p.pos = pos;
  p.rot = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  world_->set_body_pose(id, p);
}

Eigen::VectorXd PandaOscTask::reset(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  if (edit_scene(scene_, rng)) build_world();
  else world_->reset();
  Eigen::VectorXd q = q_start_;
  for (int i = 0; i < q.size(); ++i) q[i] += kInitNoise * gaussian(rng);
  arm_->place(q, 0.0);
  controller_->reset();
  reset_model(rng);
  // Let placed objects come to rest on their supports, the arm held where it is.
  for (int k = 0; k < kSettleSteps; ++k) {
    controller_->substep(kSubsteps - 1);
    world_->step();
  }
  return begin_episode();
}

Eigen::VectorXd PandaOscTask::observe() {
  Eigen::VectorXd obs(spec_.obs_low.size());
  const Eigen::Quaterniond q = tcp_orientation();
  obs << tcp(), q.x(), q.y(), q.z(), q.w(), world_->joint_position(finger_joints_[0]),
      -world_->joint_position(finger_joints_[1]), world_->joint_velocity(finger_joints_[0]),
      -world_->joint_velocity(finger_joints_[1]), object_observation();
  return obs.cwiseMax(spec_.obs_low).cwiseMin(spec_.obs_high);
}

}  // namespace lwm::robosuite
