// Franka-Kitchen's action space: joint velocities integrated into position targets that the
// joint servos track, interpolated over the substeps with velocity feed-forward.
#include <lwm/controllers.hpp>

#include <algorithm>

namespace lwm {

JointVelocityController::JointVelocityController(Arm& arm, Config config)
    : arm_(&arm), config_(config) {
  const int n = arm.dof(), f = static_cast<int>(arm.spec().fingers.size());
  lower_.resize(n + f);
  upper_.resize(n + f);
  lower_.head(n) = arm.chain().lower();
  upper_.head(n) = arm.chain().upper();
  for (int i = 0; i < f; ++i) {
    lower_[n + i] = arm.finger_position(i, 1.0);
    upper_[n + i] = arm.finger_position(i, 0.0);
  }
  reset();
}

int JointVelocityController::dim() const {
  return arm_->dof() + static_cast<int>(arm_->spec().fingers.size());
}

double JointVelocityController::control_dt() const {
  return config_.substeps * arm_->world().options().dt;
}

Eigen::VectorXd JointVelocityController::next(const Action& a) const {
  const Eigen::VectorXd v = a.head(dim()).cwiseMax(-1.0).cwiseMin(1.0) * config_.scale;
  return (q_to_ + v * control_dt()).cwiseMax(lower_).cwiseMin(upper_);
}

Vec3 JointVelocityController::predict_tcp(const Action& a) const {
  return arm_->tcp_chain().fk(next(a).head(arm_->dof())).translation();
}

Eigen::MatrixXd JointVelocityController::jacobian(const Action& a) const {
  const Eigen::VectorXd q = next(a);
  const int n = arm_->dof();
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3, dim());
  j.leftCols(n) = arm_->tcp_chain().position_jacobian(q.head(n)) * (config_.scale * control_dt());
  for (int i = 0; i < n; ++i) {  // a clipped channel (or a target at its limit) does not move
    const double raw = q_to_[i] + std::clamp(a[i], -1.0, 1.0) * config_.scale * control_dt();
    if (std::abs(a[i]) > 1.0 || raw < lower_[i] || raw > upper_[i]) j.col(i).setZero();
  }
  return j;
}

void JointVelocityController::set_gripper(Action& a, double closure) const {
  const int n = arm_->dof();
  for (int i = n; i < dim(); ++i) {
    const double want = arm_->finger_position(i - n, closure);
    a[i] = std::clamp((want - q_to_[i]) / (config_.scale * control_dt()), -1.0, 1.0);
  }
}

void JointVelocityController::reset() {
  q_to_.resize(dim());
  q_to_.head(arm_->dof()) = arm_->q();
  q_to_.tail(dim() - arm_->dof()) = arm_->finger_q();
  q_from_ = q_to_;
}

void JointVelocityController::apply(const Action& a) {
  q_from_ = q_to_;
  q_to_ = next(a);
}

void JointVelocityController::substep(int k) {
  const double s = static_cast<double>(k + 1) / config_.substeps;
  const int n = arm_->dof();
  const Eigen::VectorXd q = q_from_ + s * (q_to_ - q_from_);
  const Eigen::VectorXd qd = (q_to_ - q_from_) / control_dt();
  arm_->command(q.head(n), qd.head(n));
  arm_->command_finger_positions(q.tail(dim() - n), qd.tail(dim() - n));
}

}  // namespace lwm
