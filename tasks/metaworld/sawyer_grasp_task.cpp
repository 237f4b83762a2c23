#include "sawyer_grasp_task.hpp"

#include "reward_shaping.hpp"

#include <lwm/error.hpp>

#include <algorithm>
#include <cmath>

namespace lwm::metaworld {

SawyerGraspTask::SawyerGraspTask(const FamilyOptions& family, TaskConfig config)
    : SawyerXyzTask(family, std::move(config)) {
  object_ = world().body_id(this->config().object);  // the base checked it exists
  const char* names[2] = {"leftpad", "rightpad"};
  for (int s = 0; s < 2; ++s) {
    pad_[s] = world().body_id(names[s]);
    if (pad_[s] < 0 || world().body(pad_[s]).shapes.empty())
      throw Error("metaworld/" + this->config().name + ": the robot has no '" + names[s] +
                  "' with a collision box");
    pad_offset_[s] = world().body(pad_[s]).shapes.front().pose.pos;
  }
}

Eigen::VectorXd SawyerGraspTask::reset(std::uint64_t seed) {
  Eigen::VectorXd obs = SawyerXyzTask::reset(seed);
  for (int s = 0; s < 2; ++s) pad_init_[s] = pad_center(s);
  return obs;
}

Vec3 SawyerGraspTask::pad_center(int side) const {
  return world().body_pose(pad_[side]).iso() * pad_offset_[side];
}

bool SawyerGraspTask::pads_touch(int body) const {
  bool touch[2] = {false, false};
  for (const Contact& c : world().contacts()) {
    if (c.distance > 1e-3) continue;
    for (int s = 0; s < 2; ++s)
      if ((c.body_a == pad_[s] && c.body_b == body) || (c.body_b == pad_[s] && c.body_a == body))
        touch[s] = true;
  }
  return touch[0] && touch[1];
}

double SawyerGraspTask::gripper_caging_reward(const Action& a, const Vec3& obj,
                                              const Vec3& obj_init, const CagingParams& p) const {
  // y-caging: each pad's y distance to the object, between obj_radius and pad_success_thresh,
  // with a margin measured from the object's initial position.
  double caging_lr[2];
  for (int s = 0; s < 2; ++s) {
    const double pad_y = pad_center(s).y();
    const double to_obj = std::abs(pad_y - obj.y());
    const double margin = std::abs(std::abs(pad_y - obj_init.y()) - p.pad_success_thresh);
    caging_lr[s] = tolerance(to_obj, p.obj_radius, p.pad_success_thresh, margin);
  }
  const double caging_y = hamacher_product(caging_lr[0], caging_lr[1]);

  // xz-caging: the tcp over the object in the x-z plane.
  const Vec3 t = tcp(), t0 = init_tcp();
  const double xz = std::hypot(t.x() - obj.x(), t.z() - obj.z());
  const double xz_margin = std::hypot(obj_init.x() - t0.x(), obj_init.z() - t0.z()) - p.xz_thresh;
  const double caging_xz = tolerance(xz, 0.0, p.xz_thresh, xz_margin);

  const double closed = std::clamp(a[3], 0.0, p.desired_gripper_effort) / p.desired_gripper_effort;
  const double caging = hamacher_product(caging_y, caging_xz);
  const double gripping = caging > 0.97 ? closed : 0.0;
  double out = hamacher_product(caging, gripping);
  if (p.high_density) out = 0.5 * (out + caging);
  if (p.medium_density) {
    const double reach_margin = std::abs((obj_init - t0).norm() - p.object_reach_radius);
    const double reach = tolerance((obj - t).norm(), 0.0, p.object_reach_radius, reach_margin);
    out = 0.5 * (out + reach);
  }
  return out;
}

double SawyerGraspTask::pushing_caging_reward(const Vec3& obj, const Vec3& obj_init,
                                              const PushCagingParams& p) const {
  // The left pad (index 0) is on the +y side of the tcp, the right one on the -y side; each
  // counts from the object's centre towards its own side, so a pad on the wrong side scores low.
  const double pad_reach = 0.05;
  const double gap[2] = {pad_center(0).y() - obj.y(), obj.y() - pad_center(1).y()};
  double caging[2], gripping[2];
  for (int s = 0; s < 2; ++s) {
    const double margin = std::abs(std::abs(obj.y() - pad_init_[s].y()) - pad_reach);
    caging[s] = tolerance(gap[s], p.obj_radius, pad_reach, margin);
    gripping[s] = tolerance(gap[s], p.obj_radius, p.obj_radius + p.grip_slack, margin);
  }
  const Vec3 t = tcp(), t0 = init_tcp();
  const double xz = std::hypot(t.x() - obj.x(), t.z() - obj.z());
  const double xz_margin = std::hypot(obj_init.x() - t0.x(), obj_init.z() - t0.z()) - p.xz_thresh;
  const double caged =
      hamacher_product(hamacher_product(caging[0], caging[1]), tolerance(xz, 0.0, p.xz_thresh, xz_margin));
  const double gripped = caged > 0.95 ? hamacher_product(gripping[0], gripping[1]) : 0.0;
  return 0.5 * (caged + gripped);
}

void SawyerGraspTask::report_grasp(StepResult& r, double grasp, double in_place) const {
  r.info["grasp_reward"] = grasp;
  r.info["in_place_reward"] = in_place;
  r.info["grasped"] = pads_touch(object_) ? 1.0 : 0.0;
}

}  // namespace lwm::metaworld
