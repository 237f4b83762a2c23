// Meta-World's mocap hand, done with joints: the target moves by a clipped delta each step, IK
// gives the arm posture that puts the hand there with the gripper down, and the joint servos
// move to it along a straight line in joint space over the substeps, with velocity feed-forward
// so the hand does not lag the target.
#include <lwm/controllers.hpp>

#include <algorithm>

namespace lwm {

EndEffectorDeltaController::EndEffectorDeltaController(Arm& arm, Config config)
    : arm_(&arm), config_(std::move(config)) {
  config_.ik.rest = arm.spec().rest;
  reset();
}

Vec3 EndEffectorDeltaController::predict_tcp(const Action& a) const {
  const Vec3 d = a.head<3>().cwiseMax(-1.0).cwiseMin(1.0) * config_.scale;
  return config_.box.clamp(target_ + d) + tcp_offset_world();
}

Eigen::MatrixXd EndEffectorDeltaController::jacobian(const Action& a) const {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3, 4);
  for (int i = 0; i < 3; ++i) {
    const double next = target_[i] + std::clamp(a[i], -1.0, 1.0) * config_.scale;
    const bool clipped = std::abs(a[i]) > 1.0 || next < config_.box.lo[i] || next > config_.box.hi[i];
    j(i, i) = clipped ? 0.0 : config_.scale;
  }
  return j;
}

void EndEffectorDeltaController::set_gripper(Action& a, double closure) const {
  a[3] = 2.0 * std::clamp(closure, 0.0, 1.0) - 1.0;
}

void EndEffectorDeltaController::reset() {
  q_from_ = q_to_ = arm_->q();
  target_ = config_.box.clamp(arm_->chain().fk(q_to_).translation());
  ik_ = IkResult{};
  ik_.q = q_to_;
  grip_ = 2.0 * arm_->closure() - 1.0;
}

void EndEffectorDeltaController::solve() {
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  goal.linear() = config_.rotation;
  goal.translation() = target_;
  ik_ = solve_ik(arm_->chain(), goal, q_to_, config_.ik);
  q_from_ = q_to_;
  q_to_ = ik_.q;
}

void EndEffectorDeltaController::set_target(const Vec3& hand, double grip) {
  target_ = config_.box.clamp(hand);
  grip_ = std::clamp(grip, -1.0, 1.0);
  solve();
}

void EndEffectorDeltaController::apply(const Action& a) {
  target_ = config_.box.clamp(target_ + a.head<3>().cwiseMax(-1.0).cwiseMin(1.0) * config_.scale);
  grip_ = std::clamp(a[3], -1.0, 1.0);
  solve();
}

void EndEffectorDeltaController::add_diagnostics(std::map<std::string, double>& info) const {
  info["ik_error"] = ik_.position_error;
}

void EndEffectorDeltaController::substep(int k) {
  const double s = static_cast<double>(k + 1) / config_.substeps;
  const double span = config_.substeps * arm_->world().options().dt;
  arm_->command(q_from_ + s * (q_to_ - q_from_), (q_to_ - q_from_) / span);
  arm_->command_fingers(0.5 * (grip_ + 1.0));
}

}  // namespace lwm
