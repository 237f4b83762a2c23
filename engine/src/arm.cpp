// Arm: the joints, fingers and kinematic chains of one robot in a PhysicsWorld.
#include <lwm/controllers.hpp>
#include <lwm/error.hpp>

#include <algorithm>
#include <cmath>

namespace lwm {

Controller::~Controller() = default;

Action Controller::run_step(PhysicsWorld& world, const Action& action, const std::string& task,
                            const std::function<void()>& after_physics_step) {
  const int n = dim();
  if (action.size() != n)
    throw Error(task + ": actions have " + std::to_string(n) + " values, got " + std::to_string(action.size()));
  Action a = action;
  for (int i = 0; i < n; ++i) a[i] = std::isfinite(a[i]) ? std::clamp(a[i], -1.0, 1.0) : 0.0;
  apply(a);
  for (int k = 0; k < substeps(); ++k) {
    substep(k);
    world.step();
    if (after_physics_step) after_physics_step();
  }
  return a;
}

void Controller::add_diagnostics(std::map<std::string, double>&) const {}

Arm::Arm(PhysicsWorld& world, const std::vector<Body>& links, ArmSpec spec)
    : world_(&world),
      spec_(std::move(spec)),
      chain_(links, spec_.base, spec_.hand),
      tcp_chain_(links, spec_.base, spec_.tcp) {
  // The chains were built from the scene description; take the base pose the world uses.
  const int base = world.body_id(spec_.base);
  if (base < 0) throw Error("arm: no body '" + spec_.base + "' in the world");
  chain_.set_base_pose(world.body_pose(base).iso());
  tcp_chain_.set_base_pose(world.body_pose(base).iso());
  if (tcp_chain_.joint_names() != chain_.joint_names())
    throw Error("arm: tcp '" + spec_.tcp + "' must hang rigidly below hand '" + spec_.hand + "'");
  for (const std::string& name : chain_.joint_names()) {
    const int id = world.joint_id(name);
    if (id < 0) throw Error("arm: no joint '" + name + "' in the world");
    joints_.push_back(id);
    const double effort = world.joint(id).max_effort;
    effort_.push_back(effort > 0 ? effort : 100.0);
  }
  for (const std::string& name : spec_.fingers) {
    const int id = world.joint_id(name);
    if (id < 0) throw Error("arm: no finger joint '" + name + "' in the world");
    if (!world.joint(id).limited) throw Error("arm: finger joint '" + name + "' needs limits");
    fingers_.push_back(id);
  }
  if (spec_.rest.size() == 0) spec_.rest = Eigen::VectorXd::Zero(dof());
  if (spec_.rest.size() != dof())
    throw Error("arm: rest posture has " + std::to_string(spec_.rest.size()) + " values, the arm " +
                std::to_string(dof()) + " joints");
  hand_body_ = world.body_id(spec_.hand);
  tcp_body_ = world.body_id(spec_.tcp);
  if (hand_body_ < 0 || tcp_body_ < 0) throw Error("arm: hand or tcp body missing in the world");
  const Eigen::Isometry3d hand = chain_.fk(spec_.rest), tcp = tcp_chain_.fk(spec_.rest);
  tcp_offset_ = hand.linear().transpose() * (tcp.translation() - hand.translation());
}

Eigen::VectorXd Arm::q() const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = world_->joint_position(joints_[i]);
  return q;
}

Eigen::VectorXd Arm::finger_q() const {
  Eigen::VectorXd q(static_cast<int>(fingers_.size()));
  for (std::size_t i = 0; i < fingers_.size(); ++i) q[i] = world_->joint_position(fingers_[i]);
  return q;
}

double Arm::closure() const {
  if (fingers_.empty()) return 0.0;
  double sum = 0.0;
  for (int f : fingers_) {
    const Joint& j = world_->joint(f);
    sum += (j.upper - world_->joint_position(f)) / (j.upper - j.lower);
  }
  return std::clamp(sum / static_cast<double>(fingers_.size()), 0.0, 1.0);
}

Vec3 Arm::hand_position() const { return world_->body_pose(hand_body_).pos; }
Vec3 Arm::tcp_position() const { return world_->body_pose(tcp_body_).pos; }

double Arm::finger_position(int i, double closure) const {
  const Joint& j = world_->joint(fingers_[i]);
  return j.upper - std::clamp(closure, 0.0, 1.0) * (j.upper - j.lower);
}

void Arm::place(const Eigen::VectorXd& q, double closure) {
  for (int i = 0; i < dof(); ++i) world_->set_joint_state(joints_[i], q[i], 0.0);
  for (std::size_t i = 0; i < fingers_.size(); ++i)
    world_->set_joint_state(fingers_[i], finger_position(static_cast<int>(i), closure), 0.0);
  command(q, Eigen::VectorXd::Zero(dof()));
  command_fingers(closure);
}

void Arm::command(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  for (int i = 0; i < dof(); ++i)
    world_->set_joint_servo(joints_[i], q[i], qd[i], spec_.force_scale * effort_[i],
                            spec_.servo_gain);
}

void Arm::command_fingers(double closure) {
  for (std::size_t i = 0; i < fingers_.size(); ++i)
    world_->set_joint_servo(fingers_[i], finger_position(static_cast<int>(i), closure), 0.0,
                            spec_.finger_force, spec_.servo_gain);
}

void Arm::command_finger_positions(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  for (std::size_t i = 0; i < fingers_.size(); ++i)
    world_->set_joint_servo(fingers_[i], q[i], qd[i], spec_.finger_force, spec_.servo_gain);
}

ArmSpec arm_spec(const RobotRef& robot, const std::string& hand, const std::string& tcp) {
  if (robot.links.empty()) throw Error("arm: robot '" + robot.name + "' has no links");
  ArmSpec s;
  s.base = robot.links.front().name;
  s.hand = hand;
  s.tcp = tcp;
  for (const Body& l : robot.links)
    if (l.joint.type == Joint::Type::slide) s.fingers.push_back(l.joint.name);
  return s;
}

}  // namespace lwm
