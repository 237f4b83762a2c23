#pragma once
// What the grasping tasks share (pick-place, basketball, bin-picking, ...): where the finger pads
// are, whether both touch an object, Meta-World's gripper-caging reward
// (docs/metaworld-definitions.md), and placing free bodies on reset. Grasps hold by
// friction between the pads and the object.
#include "sawyer_xyz_task.hpp"

#include <string>

namespace lwm::metaworld {

/// Parameters of Meta-World's _gripper_caging_reward. The defaults are pick-place's, so a task
/// names only what differs, e.g. `{.obj_radius = 0.025, .high_density = true}`.
struct CagingParams {
  double obj_radius = 0.015;          ///< pads this close in y count as caging
  double pad_success_thresh = 0.05;   ///< ... up to this far
  double object_reach_radius = 0.01;  ///< medium density: reach bound
  double xz_thresh = 0.005;           ///< tcp-object x-z distance that counts as caged
  double desired_gripper_effort = 1.0;
  bool high_density = false;
  bool medium_density = false;
};

/// Parameters of the caging term that Meta-World's pushing and sweeping tasks (push-back, sweep,
/// sweep-into, soccer) define for themselves in place of the shared one.
struct PushCagingParams {
  double obj_radius;     ///< each pad at least this far from the object's centre in y
  double grip_slack;     ///< gripping: ... and at most obj_radius + this
  double xz_thresh;      ///< tcp-object x-z distance that counts as caged
};

class SawyerGraspTask : public SawyerXyzTask {
 public:
  SawyerGraspTask(const FamilyOptions& family, TaskConfig config);
  /// The base's reset, then records where the pads start (pushing_caging_reward's margins).
  Eigen::VectorXd reset(std::uint64_t seed) override;

 protected:
  /// Centre of the left (0) or right (1) finger pad's box, world.
  Vec3 pad_center(int side) const;
  /// Both pads touch scene body `body` (contacts of the last physics step).
  bool pads_touch(int body) const;
  /// Meta-World's caging-and-gripping term in [0, 1]; `obj_init` is the object's initial
  /// position, action[3] the grip effort.
  double gripper_caging_reward(const Action& a, const Vec3& obj, const Vec3& obj_init,
                               const CagingParams& p) const;
  /// The pushing tasks' caging term in [0, 1]: the mean of caging (each pad on its own side of
  /// the object in y, joined with the tcp over it in x-z) and, once caging exceeds 0.95, the pads
  /// closed on it. The grip effort does not enter.
  double pushing_caging_reward(const Vec3& obj, const Vec3& obj_init,
                               const PushCagingParams& p) const;
  /// The diagnostics every grasping task reports: grasp_reward, in_place_reward and grasped
  /// (both pads touch config.object).
  void report_grasp(StepResult& r, double grasp, double in_place) const;

 private:
  int object_ = -1;
  int pad_[2] = {-1, -1};
  Vec3 pad_offset_[2];
  Vec3 pad_init_[2];  ///< the pads' centres when the episode starts
};

}  // namespace lwm::metaworld
