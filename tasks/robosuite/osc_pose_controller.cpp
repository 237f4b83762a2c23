#include "osc_pose_controller.hpp"

#include <algorithm>
#include <cmath>

namespace lwm::robosuite {

namespace {

double clip(double v) { return std::isfinite(v) ? std::clamp(v, -1.0, 1.0) : 0.0; }

}  // namespace

OscPoseController::OscPoseController(Arm& arm, Config config)
    : arm_(&arm), config_(std::move(config)) {
  config_.ik.rest = arm.spec().rest;
  const double span = config_.substeps * arm.world().options().dt;
  max_step_ = Eigen::VectorXd::Constant(arm.dof(), 1e9);
  for (int i = 0; i < arm.dof(); ++i) {
    const double v = arm.world().joint(arm.world().joint_id(arm.chain().joint_names()[i])).max_velocity;
    if (v > 0) max_step_[i] = v * span;
  }
  reset();
}

Vec3 OscPoseController::predict_tcp(const Action& a) const {
  const Vec3 d(clip(a[0]), clip(a[1]), clip(a[2]));
  return config_.box.clamp(target_.translation() + d * config_.position_scale);
}

Eigen::MatrixXd OscPoseController::jacobian(const Action& a) const {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3, dim());
  for (int i = 0; i < 3; ++i) {
    const double next = target_.translation()[i] + clip(a[i]) * config_.position_scale;
    const bool clipped =
        std::abs(a[i]) > 1.0 || next < config_.box.lo[i] || next > config_.box.hi[i];
    j(i, i) = clipped ? 0.0 : config_.position_scale;
  }
  return j;
}

void OscPoseController::set_gripper(Action& a, double closure) const {
  a[6] = 2.0 * std::clamp(closure, 0.0, 1.0) - 1.0;
}

void OscPoseController::reset() {
  q_from_ = q_to_ = arm_->q();
  target_ = arm_->tcp_chain().fk(q_to_);
  target_.translation() = config_.box.clamp(target_.translation());
  ik_ = IkResult{};
  ik_.q = q_to_;
  closure_ = arm_->closure();
  grip_ = 2.0 * closure_ - 1.0;
}

void OscPoseController::solve() {
  ik_ = solve_ik(arm_->tcp_chain(), target_, q_to_, config_.ik);
  q_from_ = q_to_;
  // Scaled as a whole, so that the joints stay on the straight line to the IK solution (the tcp
  // does not swerve); the rest of the way follows on the next steps.
  const Eigen::VectorXd dq = ik_.q - q_from_;
  const double over = (dq.cwiseAbs().array() / max_step_.array()).maxCoeff();
  q_to_ = over > 1.0 ? Eigen::VectorXd(q_from_ + dq / over) : ik_.q;
}

void OscPoseController::apply(const Action& a) {
  const Vec3 d(clip(a[0]), clip(a[1]), clip(a[2]));
  target_.translation() = config_.box.clamp(target_.translation() + d * config_.position_scale);
  const Vec3 r = Vec3(clip(a[3]), clip(a[4]), clip(a[5])) * config_.rotation_scale;
  if (r.norm() > 0.0) {
    const Eigen::Matrix3d turned = Eigen::AngleAxisd(r.norm(), r.normalized()) * target_.linear();
    // Re-orthonormalise so that many small turns do not accumulate rounding.
    target_.linear() = Eigen::Quaterniond(turned).normalized().toRotationMatrix();
  }
  grip_ = clip(a[6]);
  solve();
}

void OscPoseController::add_diagnostics(std::map<std::string, double>& info) const {
  info["ik_error"] = ik_.position_error;
}

void OscPoseController::substep(int k) {
  const double s = static_cast<double>(k + 1) / config_.substeps;
  const double span = config_.substeps * arm_->world().options().dt;
  arm_->command(q_from_ + s * (q_to_ - q_from_), (q_to_ - q_from_) / span);
  // The finger targets move towards the commanded closure at the finger speed.
  const int n = static_cast<int>(arm_->spec().fingers.size());
  if (n == 0) return;
  const double dt = arm_->world().options().dt;
  const double stroke = std::abs(arm_->finger_position(0, 0.0) - arm_->finger_position(0, 1.0));
  const double rate = stroke > 0 ? config_.finger_speed * dt / stroke : 1.0;  // closure per step
  const double want = 0.5 * (grip_ + 1.0);
  const double step = std::clamp(want - closure_, -rate, rate);
  closure_ += step;
  Eigen::VectorXd q(n), qd(n);
  for (int i = 0; i < n; ++i) {
    q[i] = arm_->finger_position(i, closure_);
    qd[i] = (arm_->finger_position(i, closure_) - arm_->finger_position(i, closure_ - step)) / dt;
  }
  arm_->command_finger_positions(q, qd);
}

}  // namespace lwm::robosuite
