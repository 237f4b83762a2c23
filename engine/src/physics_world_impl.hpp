#pragma once
// PhysicsWorld::Impl (lwm/physics.hpp): the plan of a scene's bodies and the Bullet world built
// from it. Internal to the engine; its members are defined by topic in
//   engine/src/physics_world.cpp   the overview, construction, names and ids;
//   engine/src/physics_plan.cpp    the body-tree plan: nodes, trees, mass properties;
//   engine/src/physics_build.cpp   the Bullet world built from the plan (shapes, bodies, trees);
//   engine/src/physics_joints.cpp  each joint's constraints: limit, dry friction, mimic, servo;
//   engine/src/physics_step.cpp    stepping: joint springs, dampers and torques, health;
//   engine/src/physics_queries.cpp poses, velocities and contacts;
//   engine/src/physics_commands.cpp teleports, servos and torques set by callers.
#include <lwm/error.hpp>
#include <lwm/physics.hpp>

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace lwm {

namespace physics_detail {

// Per collision object: the friction of each compound child, and which body/shape it came from.
struct ColliderInfo {
  std::vector<double> friction;
  std::vector<int> body, shape;
  int pick(int index) const {
    return (index >= 0 && index < static_cast<int>(friction.size())) ? index : 0;
  }
};

}  // namespace physics_detail

struct PhysicsWorld::Impl {
  using ColliderInfo = physics_detail::ColliderInfo;

  // ---- the plan (fixed for the life of the world)
  enum class Kind { fixed, rigid, base, link };
  struct Node {
    Kind kind = Kind::fixed;
    int body = -1;                 // the node's own body
    std::vector<int> members;      // bodies lumped here, own body first
    std::vector<Eigen::Isometry3d> member_pose;  // node body frame -> member body frame
    int parent = -1;               // parent node (links)
    int tree = -1, link = -1;      // multibody and link index (-1: base)
    double mass = 0.0;
    Vec3 moments = Vec3::Zero();
    Eigen::Isometry3d body_from_frame = Eigen::Isometry3d::Identity();  // Bullet frame in body
    Eigen::Isometry3d world = Eigen::Isometry3d::Identity();  // initial world pose of the body
    ColliderInfo collider;
  };
  struct Place {
    int node = -1;
    Eigen::Isometry3d frame_from_body = Eigen::Isometry3d::Identity();
  };
  struct JointRef {
    int body = -1, node = -1;
  };
  struct Tree {
    int base = -1;             // node
    std::vector<int> links;    // nodes, link index order
  };

  SceneDesc scene;
  PhysicsOptions opt;
  std::vector<const Body*> bodies;
  std::map<std::string, int> body_ids, joint_ids, site_ids;
  std::vector<std::pair<int, Vec3>> sites;
  std::vector<Node> nodes;
  std::vector<Place> places;
  std::vector<JointRef> joints;
  std::vector<Tree> trees;

  // ---- runtime (rebuilt by reset)
  struct Bullet {
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher{&config};
    btDbvtBroadphase broadphase;
    btMultiBodyConstraintSolver solver;
    btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    std::vector<std::unique_ptr<btRigidBody>> rigid;              // statics and free bodies
    std::vector<std::unique_ptr<btMultiBody>> multibodies;
    std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
    std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
    std::vector<btRigidBody*> node_rigid;                         // per node (rigid kind)
    std::vector<btMultiBodyJointMotor*> servo;                    // per joint
    std::vector<Eigen::Isometry3d> fixed_world;  // per node: where a fixed root stands now
    btAlignedObjectArray<btQuaternion> scratch_q;
    btAlignedObjectArray<btVector3> scratch_v, scratch_v2;
    btAlignedObjectArray<btScalar> scratch_r;
    btAlignedObjectArray<btMatrix3x3> scratch_m;
    ~Bullet() {
      for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
      for (auto& c : colliders) world.removeCollisionObject(c.get());
      for (auto& m : multibodies) world.removeMultiBody(m.get());
      for (auto& r : rigid) world.removeRigidBody(r.get());
    }
  };
  std::unique_ptr<Bullet> b;
  std::vector<double> torque, inv_mass;  // per joint
  long steps = 0;
  bool healthy = true;
  std::string fault;

  // engine/src/physics_world.cpp
  Impl(const SceneDesc& s, const PhysicsOptions& o);
  [[noreturn]] void fail(const std::string& what) const;

  // engine/src/physics_plan.cpp
  void plan();
  Eigen::Isometry3d pose_in_node(int i, const std::vector<int>& node_of) const;
  void finish_node(int k);

  // engine/src/physics_build.cpp
  std::unique_ptr<btCollisionShape> make_shape(const Shape& s) const;
  btCollisionShape* node_shape(int k);
  void set_collider(btCollisionObject* col, int k);
  void rebuild();
  void build_tree(int t);
  int parent_body(int body) const;

  // engine/src/physics_joints.cpp
  void build_joint(int j);

  // engine/src/physics_step.cpp
  void apply_joint_forces();
  void refresh_dynamics(btMultiBody* mb);
  void update_inverse_mass();
  void step();
  void check_health();

  // engine/src/physics_queries.cpp
  Eigen::Isometry3d frame_world(int k) const;
  void frame_velocity(int k, Vec3& v, Vec3& w) const;

  // engine/src/physics_commands.cpp
  void move_fixed_root(int k, const Eigen::Isometry3d& world);

  // ---- shared by those files
  // The multibody and the link of joint j.
  btMultiBody* mb_of(int j) const { return b->multibodies[nodes[joints[j].node].tree].get(); }
  int link_of(int j) const { return nodes[joints[j].node].link; }

  // engine/src/physics_world.cpp: an lwm::Error for id -1, an LWM_DEMAND failure for any other
  // id out of range.
  static void check_id(int id, std::size_t count, const char* what);
  void check_body(int id) const { check_id(id, bodies.size(), "body"); }
  void check_joint(int id) const { check_id(id, joints.size(), "joint"); }
};

}  // namespace lwm
