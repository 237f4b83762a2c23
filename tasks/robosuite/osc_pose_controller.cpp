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
  grip_ = 2.0 * arm_->closure() - 1.0;
}

void OscPoseController::solve() {
  ik_ = solve_ik(arm_->tcp_chain(), target_, q_to_, config_.ik);
  q_from_ = q_to_;
  q_to_ = ik_.q;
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

void OscPoseController::substep(int k) {
  const double s = static_cast<double>(k + 1) / config_.substeps;
  const double span = config_.substeps * arm_->world().options().dt;
  arm_->command(q_from_ + s * (q_to_ - q_from_), (q_to_ - q_from_) / span);
  arm_->command_fingers(0.5 * (grip_ + 1.0));
}

}  // namespace lwm::robosuite
