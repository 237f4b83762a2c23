#include "sawyer_fixture_task.hpp"

#include <lwm/error.hpp>

namespace lwm::metaworld {

bool robot_touches(const PhysicsWorld& world, int body) {
  // Robot links come after the scene's own bodies (physics.hpp).
  const int first_link = static_cast<int>(world.scene().bodies.size());
  for (const Contact& c : world.contacts()) {
    if (c.distance > 1e-4) continue;
    if ((c.body_a == body && c.body_b >= first_link) || (c.body_b == body && c.body_a >= first_link))
      return true;
  }
  return false;
}

SawyerFixtureTask::SawyerFixtureTask(const FamilyOptions& family, TaskConfig config,
                                     const std::string& root, const std::string& joint,
                                     const std::string& site_name)
    : SawyerGraspTask(family, std::move(config)) {
  root_ = world().body_id(root);
  joint_ = world().joint_id(joint);
  if (root_ < 0 || joint_ < 0)
    throw Error("metaworld/" + this->config().name + ": scene '" + this->config().scene +
                "' lacks body '" + root + "' or joint '" + joint + "'");
  site_ = site(site_name);
  root_rot_ = world().body_pose(root_).rot;
}

int SawyerFixtureTask::site(const std::string& name) const {
  const int id = world().site_id(name);
  if (id < 0)
    throw Error("metaworld/" + config().name + ": scene '" + config().scene + "' lacks site '" +
                name + "'");
  return id;
}

void SawyerFixtureTask::place_fixture(const Vec3& pos, double joint) {
  Pose p;
  p.pos = pos;
  p.rot = root_rot_;
  world().set_body_pose(root_, p);
  world().set_joint_state(joint_, joint, 0.0);
  object_init_ = object_position();
}

double SawyerFixtureTask::joint_position() const { return world().joint_position(joint_); }

}  // namespace lwm::metaworld
