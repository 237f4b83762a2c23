#pragma once
// What the articulated-fixture tasks share (buttons, doors, locks, drawers, handles): the fixture
// is a tree fixed to the world whose root is re-placed on every reset (Meta-World sets
// model.body_pos), the fixture's joint and the site the task reports as its object (a handle, a
// button face, a lever). Fixtures that are gripped (handle-pull) use the pads and the caging reward
// of SawyerGraspTask.
#include "sawyer_grasp_task.hpp"

#include <string>

namespace lwm::metaworld {

/// The closed gripper's shape as a program must know it to work near fixtures (docs/robots.md),
/// for the detailed task texts.
inline constexpr const char* kGripperShape =
    " Closed, the claws form a block around ee spanning x +-0.01 m, y +-0.015 m and z from "
    "0.015 m below ee to 0.035 m above it; above that the palm spans x +-0.025 m, y +-0.065 m.";

/// True when some link of a robot in `world` touched scene body `body` in the last physics step
/// (diagnostics: a wall task reports it, so that a monitor or a test can see a brushed wall).
bool robot_touches(const PhysicsWorld& world, int body);

class SawyerFixtureTask : public SawyerGraspTask {
 public:
  /// `root` is the fixture's root body, `joint` its moving joint and `site` the point reported as
  /// the object (observation 4:7 and State::obj); config.object names the moving body, whose
  /// orientation is observation 7:11.
  SawyerFixtureTask(const FamilyOptions& family, TaskConfig config, const std::string& root,
                    const std::string& joint, const std::string& site);

 protected:
  /// Puts the fixture's root at `pos` for this episode, turned as the scene turns it, with its
  /// joint at `joint` (0: the scene's rest position), at rest. Records where the object (the
  /// site) then is: object_init().
  void place_fixture(const Vec3& pos, double joint = 0.0);
  /// The object's position at the start of the episode (a reward margin's reference).
  const Vec3& object_init() const { return object_init_; }
  double joint_position() const;
  /// A site of the scene by name (lwm::Error naming the task when missing).
  int site(const std::string& name) const;
  Vec3 site_position(int id) const { return world().site_position(id); }
  Vec3 object_position() const override { return world().site_position(site_); }

 private:
  int root_ = -1, joint_ = -1, site_ = -1;
  Eigen::Quaterniond root_rot_ = Eigen::Quaterniond::Identity();  ///< the scene's orientation
  Vec3 object_init_ = Vec3::Zero();
};

}  // namespace lwm::metaworld
