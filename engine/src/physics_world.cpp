// PhysicsWorld: a SceneDesc turned into a Bullet btMultiBodyDynamicsWorld (double precision).
//
// Topology, decided once in the constructor:
//  - bodies hanging by fixed joints are lumped into the nearest moving ancestor (a "node");
//  - a tree fixed to the world with no moving joint becomes static collision objects;
//  - a tree fixed to the world with hinge/slide joints becomes one fixed-base btMultiBody whose
//    links are its moving nodes;
//  - a free root becomes a btRigidBody.
// Bullet objects are rebuilt from that plan by reset(), so no solver or contact cache survives an
// episode. Each Bullet frame is the node's centre of mass on its principal axes; poses of scene
// bodies are that frame times a fixed offset.
#include <lwm/demand.hpp>
#include <lwm/error.hpp>
#include <lwm/physics.hpp>

#include "mass_properties.hpp"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>

namespace lwm {

namespace {

btVector3 bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion bt(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }
btTransform bt(const Eigen::Isometry3d& t) {
  return btTransform(bt(Eigen::Quaterniond(t.linear()).normalized()), bt(Vec3(t.translation())));
}
Eigen::Isometry3d eig(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = eig(t.getOrigin());
  return out;
}
Pose to_pose(const Eigen::Isometry3d& t) {
  Pose p;
  p.pos = t.translation();
  p.rot = Eigen::Quaterniond(t.linear()).normalized();
  return p;
}
Eigen::Isometry3d frame(const Vec3& pos, const Eigen::Quaterniond& rot) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rot.toRotationMatrix();
  t.translation() = pos;
  return t;
}

// Per collision object: the friction of each compound child, and which body/shape it came from.
struct ColliderInfo {
  std::vector<double> friction;
  std::vector<int> body, shape;
  int pick(int index) const {
    return (index >= 0 && index < static_cast<int>(friction.size())) ? index : 0;
  }
};

// Contact friction is the larger of the two shapes' frictions (as in MuJoCo, which Meta-World
// numbers assume), per compound child; Bullet's default would multiply them per object.
bool combine_friction(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int index0,
                      const btCollisionObjectWrapper* w1, int, int index1) {
  auto friction = [](const btCollisionObjectWrapper* w, int index) {
    const auto* info = static_cast<const ColliderInfo*>(w->getCollisionObject()->getUserPointer());
    if (info == nullptr || info->friction.empty()) return w->getCollisionObject()->getFriction();
    return info->friction[info->pick(index)];
  };
  cp.m_combinedFriction = std::max(friction(w0, index0), friction(w1, index1));
  const btCollisionObject *a = w0->getCollisionObject(), *b = w1->getCollisionObject();
  cp.m_combinedSpinningFriction = std::max(a->getSpinningFriction(), b->getSpinningFriction());
  cp.m_combinedRollingFriction = std::max(a->getRollingFriction(), b->getRollingFriction());
  cp.m_combinedRestitution = 0;
  return true;
}

// A joint limit whose rows exist only near the limit. Bullet's version adds two solver rows per
// limited joint every step, which for a 7-joint arm costs more than its motors.
class NearJointLimit final : public btMultiBodyJointLimitConstraint {
 public:
  NearJointLimit(btMultiBody* mb, int link, double lower, double upper)
      : btMultiBodyJointLimitConstraint(mb, link, lower, upper), lower_(lower), upper_(upper) {}

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    const double q = m_bodyA->getJointPos(m_linkA), v = m_bodyA->getJointVel(m_linkA);
    // Far means not reachable within a step even if the solver doubles the speed or adds a
    // large kick (kMargin covers a servo at full force on a light link).
    const double reach = 2.0 * std::abs(v) * info.m_timeStep + kMargin;
    if (q - lower_ > reach && upper_ - q > reach) return;
    btMultiBodyJointLimitConstraint::createConstraintRows(rows, data, info);
  }

 private:
  static constexpr double kMargin = 0.05;  // rad or m
  double lower_, upper_;
};

// A URDF <mimic> made physical (PhysicsOptions::enforce_mimic): one bilateral row holding
// q_follower = multiplier * q_leader + offset on two 1-dof links of the same multibody, e.g. the
// two fingers of a parallel gripper, which a real gripper couples mechanically. Without it two
// force-limited finger servos squeezing an object both saturate and the pair (with the object)
// can drift sideways in the hand.
class MimicJoint final : public btMultiBodyConstraint {
 public:
  MimicJoint(btMultiBody* mb, int follower, int leader, double multiplier, double offset,
             double max_impulse)
      : btMultiBodyConstraint(mb, mb, follower, leader, 1, false, MULTIBODY_CONSTRAINT_GEAR),
        multiplier_(multiplier), offset_(offset) {
    m_maxAppliedImpulse = max_impulse;
  }

  void finalizeMultiDof() override {
    allocateJacobiansMultiDof();
    // Both entries in body A's row (bodies A and B are the same multibody): the solver then
    // includes the cross term of the two dofs in the row's effective mass.
    jacobianA(0)[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = 1.0;
    jacobianA(0)[6 + m_bodyA->getLink(m_linkB).m_dofOffset] -= multiplier_;
    m_numDofsFinalized = m_jacSizeBoth;
  }
  int getIslandIdA() const override { return island(m_bodyA, m_linkA); }
  int getIslandIdB() const override { return island(m_bodyB, m_linkB); }
  void debugDraw(btIDebugDraw*) override {}

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
    const double error =
        m_bodyA->getJointPos(m_linkA) - multiplier_ * m_bodyB->getJointPos(m_linkB) - offset_;
    btMultiBodySolverConstraint& row = rows.expandNonInitializing();
    row.m_orgConstraint = this;
    row.m_orgDofIndex = 0;
    const btMultibodyLink& link = m_bodyA->getLink(m_linkA);
    const btVector3 axis = quatRotate(link.m_cachedWorldTransform.getRotation(),
                                      link.m_jointType == btMultibodyLink::ePrismatic
                                          ? link.m_axes[0].m_bottomVec
                                          : link.m_axes[0].m_topVec);
    row.m_contactNormal1.setZero();
    row.m_contactNormal2.setZero();
    row.m_relpos1CrossNormal.setZero();
    row.m_relpos2CrossNormal.setZero();
    if (link.m_jointType == btMultibodyLink::ePrismatic) {
      row.m_contactNormal1 = axis;
      row.m_contactNormal2 = -axis;
    } else {
      row.m_relpos1CrossNormal = axis;
      row.m_relpos2CrossNormal = -axis;
    }
    const btVector3 zero(0, 0, 0);
    fillMultiBodyConstraint(row, data, jacobianA(0), jacobianB(0), zero, zero, zero, zero, error,
                            info, -m_maxAppliedImpulse, m_maxAppliedImpulse);
  }

 private:
  static int island(const btMultiBody* mb, int link) {
    const btMultiBodyLinkCollider* c =
        link < 0 ? mb->getBaseCollider() : mb->getLink(link).m_collider;
    return c != nullptr ? c->getIslandTag() : -1;
  }
  double multiplier_, offset_;
};

}  // namespace

struct PhysicsWorld::Impl {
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
  static constexpr long kInverseMassRefresh = 8;
  static constexpr double kMimicMaxForce = 1e4;  // N or N m: rigid for any gripper load
  std::vector<double> torque, inv_mass;  // per joint
  long steps = 0;
  bool healthy = true;
  std::string fault;

  Impl(const SceneDesc& s, const PhysicsOptions& o) : scene(s), opt(o) {
    if (!(opt.dt > 0)) throw Error("physics: dt must be > 0");
    if (!(opt.contact_erp > 0 && opt.contact_erp <= 1)) throw Error("physics: contact_erp must be in (0, 1]");
    if (!(opt.torsional_friction >= 0 && opt.rolling_friction >= 0))
      throw Error("physics: torsional_friction and rolling_friction must be >= 0");
    plan();
    rebuild();
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw Error("physics: scene '" + scene.name + "': " + what);
  }

  // ------------------------------------------------------------------ plan
  void plan() {
    for (const Body& x : scene.bodies) bodies.push_back(&x);
    for (const RobotRef& r : scene.robots)
      for (const Body& x : r.links) bodies.push_back(&x);
    const int n = static_cast<int>(bodies.size());
    std::vector<int> parent(n, -1), node_of(n, -1);
    for (int i = 0; i < n; ++i) {
      const Body& x = *bodies[i];
      if (!body_ids.emplace(x.name, i).second) fail("duplicate body name '" + x.name + "'");
      if (!x.parent.empty()) {
        auto it = body_ids.find(x.parent);
        if (it == body_ids.end())
          fail("body '" + x.name + "': parent '" + x.parent + "' is not declared before it");
        parent[i] = it->second;
      }
      for (const Site& s : x.sites) {
        if (!site_ids.emplace(s.name, static_cast<int>(sites.size())).second)
          fail("duplicate site name '" + s.name + "'");
        sites.emplace_back(i, s.pos);
      }
    }

    // Nodes: roots, moving bodies and free bodies start one; fixed children join their parent's.
    places.resize(n);
    for (int i = 0; i < n; ++i) {
      const Body& x = *bodies[i];
      const bool moving = x.joint.type == Joint::Type::hinge || x.joint.type == Joint::Type::slide;
      if (x.joint.type == Joint::Type::free && parent[i] >= 0)
        fail("body '" + x.name + "': a free joint only hangs from the world");
      if (parent[i] < 0 || moving) {
        Node nd;
        nd.body = i;
        nd.members = {i};
        nd.member_pose = {Eigen::Isometry3d::Identity()};
        nd.kind = parent[i] < 0 ? (x.joint.type == Joint::Type::free ? Kind::rigid : Kind::fixed)
                                : Kind::link;
        nd.parent = parent[i] < 0 ? -1 : node_of[parent[i]];
        nd.world = parent[i] < 0 ? x.pose.iso()
                                 : nodes[node_of[parent[i]]].world *
                                       nodes[node_of[parent[i]]].member_pose[0] *
                                       pose_in_node(parent[i], node_of) * x.pose.iso();
        node_of[i] = static_cast<int>(nodes.size());
        nodes.push_back(nd);
        if (moving) {
          if (x.mass <= 0) fail("body '" + x.name + "' moves and needs a mass > 0");
          joint_ids.emplace(x.joint.name, static_cast<int>(joints.size()));
          joints.push_back({i, node_of[i]});
        }
      } else {
        const int nd = node_of[parent[i]];
        node_of[i] = nd;
        nodes[nd].members.push_back(i);
        nodes[nd].member_pose.push_back(pose_in_node(parent[i], node_of) * x.pose.iso());
      }
    }
    if (joint_ids.size() != joints.size()) fail("two joints share a name");

    // Trees: a fixed root with moving descendants is a multibody base.
    std::vector<int> root_of(nodes.size(), -1);
    for (std::size_t k = 0; k < nodes.size(); ++k)
      root_of[k] = nodes[k].parent < 0 ? static_cast<int>(k) : root_of[nodes[k].parent];
    std::map<int, int> tree_of_root;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      Node& nd = nodes[k];
      if (nd.kind != Kind::link) continue;
      Node& root = nodes[root_of[k]];
      if (root.kind == Kind::rigid)
        fail("body '" + bodies[nd.body]->name + "' hangs by a joint from free body '" +
             bodies[root.body]->name + "' (not supported: give the free body a fixed root)");
      auto [it, fresh] = tree_of_root.emplace(root_of[k], static_cast<int>(trees.size()));
      if (fresh) {
        trees.push_back({root_of[k], {}});
        root.kind = Kind::base;
        root.tree = it->second;
      }
      nd.tree = it->second;
      nd.link = static_cast<int>(trees[it->second].links.size());
      trees[it->second].links.push_back(static_cast<int>(k));
    }

    for (std::size_t k = 0; k < nodes.size(); ++k) finish_node(static_cast<int>(k));
    for (int i = 0; i < n; ++i) {
      const Node& nd = nodes[node_of[i]];
      places[i].node = node_of[i];
      const auto it = std::find(nd.members.begin(), nd.members.end(), i);
      places[i].frame_from_body =
          nd.body_from_frame.inverse() * nd.member_pose[it - nd.members.begin()];
    }
    torque.assign(joints.size(), 0.0);
    inv_mass.assign(joints.size(), 0.0);
  }

  // Pose of body i in the frame of its node's own body.
  Eigen::Isometry3d pose_in_node(int i, const std::vector<int>& node_of) const {
    const Node& nd = nodes[node_of[i]];
    const auto it = std::find(nd.members.begin(), nd.members.end(), i);
    return nd.member_pose[it - nd.members.begin()];
  }

  // Mass properties, the Bullet frame and the collision children of a node.
  void finish_node(int k) {
    Node& nd = nodes[k];
    MassProps sum;
    for (std::size_t m = 0; m < nd.members.size(); ++m)
      sum = combined(sum, transformed(body_mass_props(*bodies[nd.members[m]]), nd.member_pose[m]));
    nd.mass = sum.mass;
    if (nd.kind == Kind::rigid || nd.kind == Kind::link) {
      if (sum.mass <= 0) fail("body '" + bodies[nd.body]->name + "' has no mass");
      Eigen::Quaterniond rot;
      principal_axes(sum.inertia, nd.moments, rot);
      // Featherstone needs positive moments; a point mass gets a tiny sphere's.
      nd.moments = nd.moments.cwiseMax(1e-9 + 1e-6 * sum.mass);
      nd.body_from_frame = frame(sum.com, rot);
    } else {
      nd.moments = Vec3::Zero();
      nd.body_from_frame = Eigen::Isometry3d::Identity();  // fixed: frame = body frame
    }
    for (std::size_t m = 0; m < nd.members.size(); ++m) {
      const Body& x = *bodies[nd.members[m]];
      for (std::size_t s = 0; s < x.shapes.size(); ++s) {
        if (!x.shapes[s].collide) continue;
        nd.collider.friction.push_back(x.shapes[s].friction);
        nd.collider.body.push_back(nd.members[m]);
        nd.collider.shape.push_back(static_cast<int>(s));
      }
    }
  }

  // ------------------------------------------------------------------ build
  std::unique_ptr<btCollisionShape> make_shape(const Shape& s) const {
    std::unique_ptr<btCollisionShape> out;
    switch (s.type) {
      case Shape::Type::box: out = std::make_unique<btBoxShape>(bt(s.size)); break;
      case Shape::Type::sphere: out = std::make_unique<btSphereShape>(s.size.x()); break;
      case Shape::Type::cylinder:
        out = std::make_unique<btCylinderShapeZ>(btVector3(s.size.x(), s.size.x(), s.size.y()));
        break;
      case Shape::Type::capsule:
        out = std::make_unique<btCapsuleShapeZ>(s.size.x(), 2 * s.size.y());
        break;
    }
    if (s.type == Shape::Type::box || s.type == Shape::Type::cylinder) {
      // Bullet's default margin (4 cm) is larger than small objects; boxes and cylinders keep
      // their outer size when the margin changes.
      const double smallest = s.type == Shape::Type::box ? s.size.minCoeff()
                                                         : std::min(s.size.x(), s.size.y());
      out->setMargin(std::min(opt.collision_margin, 0.25 * smallest));
    }
    return out;
  }

  // The collision shape of a node in its Bullet frame; nullptr when it has no colliding shape.
  btCollisionShape* node_shape(int k) {
    const Node& nd = nodes[k];
    struct Child {
      const Shape* shape;
      Eigen::Isometry3d pose;
    };
    std::vector<Child> children;
    for (std::size_t c = 0; c < nd.collider.body.size(); ++c) {
      const int body = nd.collider.body[c];
      const Shape& s = bodies[body]->shapes[nd.collider.shape[c]];
      children.push_back({&s, places[body].frame_from_body * s.pose.iso()});
    }
    if (children.empty()) return nullptr;
    if (children.size() == 1 && children[0].pose.isApprox(Eigen::Isometry3d::Identity(), 1e-12)) {
      b->shapes.push_back(make_shape(*children[0].shape));
      return b->shapes.back().get();
    }
    auto compound = std::make_unique<btCompoundShape>(false, static_cast<int>(children.size()));
    for (const Child& c : children) {
      b->shapes.push_back(make_shape(*c.shape));
      compound->addChildShape(bt(c.pose), b->shapes.back().get());
    }
    b->shapes.push_back(std::move(compound));
    return b->shapes.back().get();
  }

  void set_collider(btCollisionObject* col, int k) {
    const Node& nd = nodes[k];
    col->setUserPointer(const_cast<ColliderInfo*>(&nd.collider));
    col->setUserIndex(k);
    col->setFriction(nd.collider.friction.empty() ? 1.0 : nd.collider.friction[0]);
    col->setRestitution(0);
    col->setSpinningFriction(opt.torsional_friction);
    col->setRollingFriction(opt.rolling_friction);
    col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
    // A contact point within its friction cone keeps its anchor instead of being re-made each
    // step, so static friction holds without creep (grasped objects stay put between pads).
    if (opt.friction_anchors)
      col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  }

  void rebuild() {
    b.reset();
    b = std::make_unique<Bullet>();
    static std::once_flag once;  // a Bullet global, shared by every world in the process
    std::call_once(once, [] { gContactAddedCallback = combine_friction; });
    b->world.setGravity(bt(scene.gravity));
    btContactSolverInfo& info = b->world.getSolverInfo();
    info.m_numIterations = opt.solver_iterations;
    info.m_erp2 = opt.contact_erp;
    info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;  // determinism
    b->node_rigid.assign(nodes.size(), nullptr);
    b->fixed_world.clear();
    for (const Node& nd : nodes) b->fixed_world.push_back(nd.world);
    b->servo.assign(joints.size(), nullptr);

    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const Node& nd = nodes[k];
      if (nd.kind == Kind::fixed) {
        // One static object per shape: no compound needed, exact per-shape friction.
        const Eigen::Isometry3d world = nd.world;
        for (std::size_t c = 0; c < nd.collider.body.size(); ++c) {
          const int body = nd.collider.body[c];
          const Shape& s = bodies[body]->shapes[nd.collider.shape[c]];
          b->shapes.push_back(make_shape(s));
          btRigidBody::btRigidBodyConstructionInfo ci(0, nullptr, b->shapes.back().get());
          auto rb = std::make_unique<btRigidBody>(ci);
          rb->setWorldTransform(bt(world * places[body].frame_from_body * s.pose.iso()));
          set_collider(rb.get(), static_cast<int>(k));
          rb->setUserPointer(nullptr);  // single shape: its own friction
          rb->setFriction(s.friction);
          rb->setUserIndex2(static_cast<int>(c));
          b->world.addRigidBody(rb.get());
          b->rigid.push_back(std::move(rb));
        }
      } else if (nd.kind == Kind::rigid) {
        btCollisionShape* shape = node_shape(static_cast<int>(k));
        if (shape == nullptr) {
          b->shapes.push_back(std::make_unique<btCompoundShape>());
          shape = b->shapes.back().get();
        }
        btRigidBody::btRigidBodyConstructionInfo ci(nd.mass, nullptr, shape, bt(nd.moments));
        auto rb = std::make_unique<btRigidBody>(ci);
        rb->setWorldTransform(bt(nd.world * nd.body_from_frame));
        rb->setActivationState(DISABLE_DEACTIVATION);
        rb->setDamping(0, 0);
        rb->setSleepingThresholds(0, 0);
        set_collider(rb.get(), static_cast<int>(k));
        b->world.addRigidBody(rb.get());
        b->node_rigid[k] = rb.get();
        b->rigid.push_back(std::move(rb));
      }
    }
    for (std::size_t t = 0; t < trees.size(); ++t) build_tree(static_cast<int>(t));
    for (std::size_t j = 0; j < joints.size(); ++j) build_joint(static_cast<int>(j));

    std::fill(torque.begin(), torque.end(), 0.0);
    steps = 0;
    for (auto& mb : b->multibodies) refresh_dynamics(mb.get());
    healthy = true;
    fault.clear();
  }

  void build_tree(int t) {
    const Tree& tr = trees[t];
    const Node& base = nodes[tr.base];
    auto mb = std::make_unique<btMultiBody>(static_cast<int>(tr.links.size()), 0.0,
                                            btVector3(0, 0, 0), true, false);
    mb->setBaseWorldTransform(bt(base.world));
    for (std::size_t i = 0; i < tr.links.size(); ++i) {
      const Node& nd = nodes[tr.links[i]];
      const Node& par = nodes[nd.parent];
      const Body& x = *bodies[nd.body];
      // Joint pivot = origin of the link's body; all vectors below go into Bullet frames.
      const Eigen::Isometry3d parent_from_body =
          par.member_pose[std::find(par.members.begin(), par.members.end(),
                                    parent_body(nd.body)) - par.members.begin()] *
          x.pose.iso();
      const Eigen::Matrix3d qp = par.body_from_frame.linear(), qi = nd.body_from_frame.linear();
      const Vec3 cp = par.body_from_frame.translation(), ci = nd.body_from_frame.translation();
      const Eigen::Matrix3d rot_parent_to_this = qi.transpose() * parent_from_body.linear().transpose() * qp;
      const Vec3 parent_com_to_pivot = qp.transpose() * (parent_from_body.translation() - cp);
      const Vec3 pivot_to_com = qi.transpose() * ci;
      const Vec3 axis = qi.transpose() * x.joint.axis.normalized();
      const int parent_link = par.kind == Kind::base ? -1 : par.link;
      const btQuaternion q = bt(Eigen::Quaterniond(rot_parent_to_this).normalized());
      if (x.joint.type == Joint::Type::hinge)
        mb->setupRevolute(static_cast<int>(i), nd.mass, bt(nd.moments), parent_link, q, bt(axis),
                          bt(parent_com_to_pivot), bt(pivot_to_com), true);
      else
        mb->setupPrismatic(static_cast<int>(i), nd.mass, bt(nd.moments), parent_link, q, bt(axis),
                           bt(parent_com_to_pivot), bt(pivot_to_com), true);
    }
    mb->finalizeMultiDof();
    mb->setLinearDamping(0);
    mb->setAngularDamping(0);
    mb->setHasSelfCollision(false);  // robots: no self contact (as Meta-World's mocap arm)
    mb->setMaxCoordinateVelocity(1e4);  // let runaways show instead of being hidden by a clamp
    mb->setCanSleep(false);
    b->world.addMultiBody(mb.get());

    if (btCollisionShape* shape = node_shape(tr.base)) {
      auto col = std::make_unique<btMultiBodyLinkCollider>(mb.get(), -1);
      col->setCollisionShape(shape);
      col->setWorldTransform(bt(base.world));
      col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      set_collider(col.get(), tr.base);
      b->world.addCollisionObject(col.get(), btBroadphaseProxy::StaticFilter,
                                  btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
      mb->setBaseCollider(col.get());
      b->colliders.push_back(std::move(col));
    }
    for (std::size_t i = 0; i < tr.links.size(); ++i) {
      btCollisionShape* shape = node_shape(tr.links[i]);
      // Bullet solves a link's motors and limits in the island of the link's collider, so a link
      // without shapes gets a collider that touches nothing (filter 0).
      const bool touches = shape != nullptr;
      if (!touches) {
        b->shapes.push_back(std::make_unique<btSphereShape>(1e-3));
        shape = b->shapes.back().get();
      }
      auto col = std::make_unique<btMultiBodyLinkCollider>(mb.get(), static_cast<int>(i));
      col->setCollisionShape(shape);
      set_collider(col.get(), tr.links[i]);
      col->setActivationState(DISABLE_DEACTIVATION);
      b->world.addCollisionObject(col.get(), touches ? int(btBroadphaseProxy::DefaultFilter) : 0,
                                  touches ? int(btBroadphaseProxy::AllFilter) : 0);
      mb->getLink(static_cast<int>(i)).m_collider = col.get();
      b->colliders.push_back(std::move(col));
    }
    mb->forwardKinematics(b->scratch_q, b->scratch_v);
    mb->updateCollisionObjectWorldTransforms(b->scratch_q, b->scratch_v);
    b->multibodies.push_back(std::move(mb));
  }

  int parent_body(int body) const { return body_ids.at(bodies[body]->parent); }

  void build_joint(int j) {
    const Node& nd = nodes[joints[j].node];
    btMultiBody* mb = b->multibodies[nd.tree].get();
    const Joint& jt = bodies[joints[j].body]->joint;
    if (jt.limited) {
      auto c = std::make_unique<NearJointLimit>(mb, nd.link, jt.lower, jt.upper);
      b->world.addMultiBodyConstraint(c.get());
      b->constraints.push_back(std::move(c));
    }
    if (jt.friction > 0) {  // dry friction: a velocity motor towards 0 with bounded force
      auto c = std::make_unique<btMultiBodyJointMotor>(mb, nd.link, 0.0, jt.friction * opt.dt);
      b->world.addMultiBodyConstraint(c.get());
      b->constraints.push_back(std::move(c));
    }
    if (opt.enforce_mimic && !jt.mimic.empty()) {
      const auto leader = joint_ids.find(jt.mimic);
      if (leader == joint_ids.end())
        fail("joint '" + jt.name + "' mimics '" + jt.mimic + "', which is not a joint");
      const Node& ld = nodes[joints[leader->second].node];
      if (ld.tree != nd.tree)
        fail("joint '" + jt.name + "' mimics '" + jt.mimic + "' of another articulation");
      auto c = std::make_unique<MimicJoint>(mb, nd.link, ld.link, jt.mimic_multiplier,
                                            jt.mimic_offset, kMimicMaxForce * opt.dt);
      b->world.addMultiBodyConstraint(c.get());
      b->constraints.push_back(std::move(c));
    }
    auto servo = std::make_unique<btMultiBodyJointMotor>(mb, nd.link, 0.0, 0.0);  // off
    b->servo[j] = servo.get();
    b->world.addMultiBodyConstraint(servo.get());
    b->constraints.push_back(std::move(servo));
  }

  // ------------------------------------------------------------------ step
  btMultiBody* mb_of(int j) const { return b->multibodies[nodes[joints[j].node].tree].get(); }
  int link_of(int j) const { return nodes[joints[j].node].link; }

  void apply_joint_forces() {
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const Joint& jt = bodies[joints[j].body]->joint;
      double tau = torque[j];
      if (jt.damping > 0 || jt.stiffness > 0) {
        // Spring and damper, implicit in the joint's own velocity so that stiff or heavily
        // damped fixtures stay stable at any step size.
        btMultiBody* mb = mb_of(static_cast<int>(j));
        const int l = link_of(static_cast<int>(j));
        const double q = mb->getJointPos(l), v = mb->getJointVel(l), h = opt.dt;
        const double c = jt.damping + jt.stiffness * h;
        tau += -(c * v + jt.stiffness * (q - jt.spring_ref)) / (1.0 + c * h * inv_mass[j]);
      }
      if (tau != 0.0) mb_of(static_cast<int>(j))->addJointTorque(link_of(static_cast<int>(j)), tau);
    }
  }

  // After a teleport (or a rebuild) Bullet's articulated-body cache is stale; a zero-length pass
  // of the articulated-body algorithm refreshes it without touching velocities.
  void refresh_dynamics(btMultiBody* mb) {
    mb->computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, b->scratch_r, b->scratch_v2,
                                                             b->scratch_m, false, false, false);
    update_inverse_mass();
  }

  // Diagonal of the inverse joint-space mass matrix, for the implicit springs and dampers.
  void update_inverse_mass() {
    std::vector<btScalar> force, out;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const Joint& jt = bodies[joints[j].body]->joint;
      if (jt.damping <= 0 && jt.stiffness <= 0) continue;
      btMultiBody* mb = mb_of(static_cast<int>(j));
      const int l = link_of(static_cast<int>(j));
      const int dofs = 6 + mb->getNumDofs();
      force.assign(dofs, 0.0);
      out.assign(dofs, 0.0);
      const int dof = 6 + mb->getLink(l).m_dofOffset;
      force[dof] = 1.0;
      mb->calcAccelerationDeltasMultiDof(force.data(), out.data(), b->scratch_r, b->scratch_v2);
      inv_mass[j] = std::isfinite(out[dof]) ? std::max(0.0, static_cast<double>(out[dof])) : 0.0;
    }
  }

  void step() {
    if (!healthy) return;
    apply_joint_forces();
    b->world.stepSimulation(opt.dt, 0, opt.dt);
    for (auto& mb : b->multibodies) mb->forwardKinematics(b->scratch_q, b->scratch_v);
    ++steps;
    check_health();
    // The effective inertia changes with the posture, slowly: refreshing it every few steps
    // keeps the implicit springs stable at a fraction of the cost.
    if (healthy && steps % kInverseMassRefresh == 0) update_inverse_mass();
  }

  void check_health() {
    std::ostringstream why;
    for (std::size_t j = 0; j < joints.size() && healthy; ++j) {
      const double q = mb_of(static_cast<int>(j))->getJointPos(link_of(static_cast<int>(j)));
      const double v = mb_of(static_cast<int>(j))->getJointVel(link_of(static_cast<int>(j)));
      const bool slide = bodies[joints[j].body]->joint.type == Joint::Type::slide;
      const double limit = slide ? opt.max_linear_speed : opt.max_angular_speed;
      if (!std::isfinite(q) || !std::isfinite(v) || std::abs(v) > limit) {
        why << "joint '" << bodies[joints[j].body]->joint.name << "' q=" << q << " v=" << v;
        healthy = false;
      }
    }
    for (std::size_t k = 0; k < nodes.size() && healthy; ++k) {
      const btRigidBody* rb = b->node_rigid[k];
      if (rb == nullptr) continue;
      const Vec3 p = eig(rb->getWorldTransform().getOrigin());
      const Vec3 v = eig(rb->getLinearVelocity()), w = eig(rb->getAngularVelocity());
      if (!p.allFinite() || !v.allFinite() || !w.allFinite() || v.norm() > opt.max_linear_speed ||
          w.norm() > opt.max_angular_speed) {
        why << "body '" << bodies[nodes[k].body]->name << "' speed " << v.norm() << " m/s, "
            << w.norm() << " rad/s";
        healthy = false;
      }
    }
    if (!healthy) {
      std::ostringstream m;
      m << "physics blew up at t=" << steps * opt.dt << " s (step " << steps << "): " << why.str();
      fault = m.str();
    }
  }

  // ------------------------------------------------------------------ queries
  Eigen::Isometry3d frame_world(int k) const {
    const Node& nd = nodes[k];
    switch (nd.kind) {
      case Kind::fixed: return b->fixed_world[k];
      case Kind::rigid: return eig(b->node_rigid[k]->getWorldTransform());
      case Kind::base: return eig(b->multibodies[nd.tree]->getBaseWorldTransform());
      case Kind::link: return eig(b->multibodies[nd.tree]->getLink(nd.link).m_cachedWorldTransform);
    }
    return Eigen::Isometry3d::Identity();
  }

  // Linear and angular velocity of a node's Bullet frame origin, world.
  void frame_velocity(int k, Vec3& v, Vec3& w) const {
    const Node& nd = nodes[k];
    v.setZero();
    w.setZero();
    if (nd.kind == Kind::rigid) {
      v = eig(b->node_rigid[k]->getLinearVelocity());
      w = eig(b->node_rigid[k]->getAngularVelocity());
    } else if (nd.kind == Kind::link) {
      const btMultiBody* mb = b->multibodies[nd.tree].get();
      std::vector<btVector3> om(mb->getNumLinks() + 1), ve(mb->getNumLinks() + 1);
      mb->compTreeLinkVelocities(om.data(), ve.data());  // in each link's own frame
      const Eigen::Matrix3d r = frame_world(k).linear();
      v = r * eig(ve[nd.link + 1]);
      w = r * eig(om[nd.link + 1]);
    }
  }

  // Re-places a tree fixed to the world (static shapes, or an articulation's base with its links
  // following) until the next rebuild: fixtures drawn per episode, as Meta-World moves model.body_pos.
  void move_fixed_root(int k, const Eigen::Isometry3d& world) {
    const Node& nd = nodes[k];
    if (nd.kind == Kind::fixed) {
      b->fixed_world[k] = world;
      for (auto& rb : b->rigid) {
        if (rb->getUserIndex() != k || !rb->isStaticObject()) continue;
        const int c = rb->getUserIndex2();
        const int body = nd.collider.body[c];
        const Shape& s = bodies[body]->shapes[nd.collider.shape[c]];
        rb->setWorldTransform(bt(world * places[body].frame_from_body * s.pose.iso()));
        b->world.updateSingleAabb(rb.get());
      }
      return;
    }
    btMultiBody* mb = b->multibodies[nd.tree].get();
    mb->setBaseWorldTransform(bt(world));
    mb->forwardKinematics(b->scratch_q, b->scratch_v);
    mb->updateCollisionObjectWorldTransforms(b->scratch_q, b->scratch_v);
    if (mb->getBaseCollider()) b->world.updateSingleAabb(mb->getBaseCollider());
    for (int i = 0; i < mb->getNumLinks(); ++i)
      if (mb->getLink(i).m_collider) b->world.updateSingleAabb(mb->getLink(i).m_collider);
    refresh_dynamics(mb);
  }

  // -1 is what body_id, joint_id and site_id return for a name the scene lacks, so a scene file
  // can lead a caller to pass it: an lwm::Error. Ids are dense from 0 and come from those
  // lookups, so any other id out of range is a caller's bug.
  static void check_id(int id, std::size_t count, const char* what) {
    if (id == -1) throw Error(std::string("physics: no ") + what + " with id -1");
    LWM_DEMAND(id >= 0 && static_cast<std::size_t>(id) < count);
  }
  void check_body(int id) const { check_id(id, bodies.size(), "body"); }
  void check_joint(int id) const { check_id(id, joints.size(), "joint"); }
};

PhysicsWorld::PhysicsWorld(const SceneDesc& scene, const PhysicsOptions& options)
    : impl_(std::make_unique<Impl>(scene, options)) {}
PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::reset() { impl_->rebuild(); }
void PhysicsWorld::step() { impl_->step(); }
void PhysicsWorld::step(int n) {
  for (int i = 0; i < n; ++i) impl_->step();
}
double PhysicsWorld::time() const { return impl_->steps * impl_->opt.dt; }
long PhysicsWorld::step_count() const { return impl_->steps; }
bool PhysicsWorld::healthy() const { return impl_->healthy; }
const std::string& PhysicsWorld::fault() const { return impl_->fault; }
const SceneDesc& PhysicsWorld::scene() const { return impl_->scene; }
const PhysicsOptions& PhysicsWorld::options() const { return impl_->opt; }

int PhysicsWorld::body_count() const { return static_cast<int>(impl_->bodies.size()); }
int PhysicsWorld::body_id(const std::string& name) const {
  auto it = impl_->body_ids.find(name);
  return it == impl_->body_ids.end() ? -1 : it->second;
}
const std::string& PhysicsWorld::body_name(int id) const { return body(id).name; }
const Body& PhysicsWorld::body(int id) const {
  impl_->check_body(id);
  return *impl_->bodies[id];
}

Pose PhysicsWorld::body_pose(int id) const {
  impl_->check_body(id);
  const Impl::Place& p = impl_->places[id];
  return to_pose(impl_->frame_world(p.node) * p.frame_from_body);
}

Vec3 PhysicsWorld::body_linear_velocity(int id) const {
  impl_->check_body(id);
  const Impl::Place& p = impl_->places[id];
  Vec3 v, w;
  impl_->frame_velocity(p.node, v, w);
  const Eigen::Isometry3d f = impl_->frame_world(p.node);
  const Vec3 offset = f.linear() * p.frame_from_body.translation();
  return v + w.cross(offset);
}

Vec3 PhysicsWorld::body_angular_velocity(int id) const {
  impl_->check_body(id);
  Vec3 v, w;
  impl_->frame_velocity(impl_->places[id].node, v, w);
  return w;
}

void PhysicsWorld::set_body_pose(int id, const Pose& pose, const Vec3& linear, const Vec3& angular) {
  impl_->check_body(id);
  const Impl::Place& p = impl_->places[id];
  btRigidBody* rb = impl_->b->node_rigid[p.node];
  if (rb == nullptr && impl_->nodes[p.node].body == id && impl_->nodes[p.node].parent < 0 &&
      (impl_->nodes[p.node].kind == Impl::Kind::fixed || impl_->nodes[p.node].kind == Impl::Kind::base)) {
    if (!linear.isZero() || !angular.isZero())
      throw Error("physics: body '" + body_name(id) + "' is fixed to the world; it cannot move");
    impl_->move_fixed_root(p.node, pose.iso() * p.frame_from_body.inverse());
    return;
  }
  if (rb == nullptr || impl_->nodes[p.node].body != id)
    throw Error("physics: body '" + body_name(id) +
                "' is neither a free body nor the root of a fixed tree");
  const Eigen::Isometry3d f = pose.iso() * p.frame_from_body.inverse();
  rb->setWorldTransform(bt(f));
  rb->setInterpolationWorldTransform(bt(f));
  // `linear` is the velocity of the body origin; Bullet wants the centre of mass's.
  const Vec3 com_offset = f.translation() - pose.pos;
  rb->setLinearVelocity(bt(Vec3(linear + angular.cross(com_offset))));
  rb->setAngularVelocity(bt(angular));
  rb->setInterpolationLinearVelocity(rb->getLinearVelocity());
  rb->setInterpolationAngularVelocity(rb->getAngularVelocity());
  rb->clearForces();
  impl_->b->world.updateSingleAabb(rb);
}

int PhysicsWorld::site_id(const std::string& name) const {
  auto it = impl_->site_ids.find(name);
  return it == impl_->site_ids.end() ? -1 : it->second;
}

Vec3 PhysicsWorld::site_position(int id) const {
  Impl::check_id(id, impl_->sites.size(), "site");
  const auto& [body, pos] = impl_->sites[id];
  return body_pose(body).iso() * pos;
}

int PhysicsWorld::joint_count() const { return static_cast<int>(impl_->joints.size()); }
int PhysicsWorld::joint_id(const std::string& name) const {
  auto it = impl_->joint_ids.find(name);
  return it == impl_->joint_ids.end() ? -1 : it->second;
}
const Joint& PhysicsWorld::joint(int id) const {
  impl_->check_joint(id);
  return impl_->bodies[impl_->joints[id].body]->joint;
}
double PhysicsWorld::joint_position(int id) const {
  impl_->check_joint(id);
  return impl_->mb_of(id)->getJointPos(impl_->link_of(id));
}
double PhysicsWorld::joint_velocity(int id) const {
  impl_->check_joint(id);
  return impl_->mb_of(id)->getJointVel(impl_->link_of(id));
}

void PhysicsWorld::set_joint_state(int id, double position, double velocity) {
  impl_->check_joint(id);
  btMultiBody* mb = impl_->mb_of(id);
  mb->setJointPos(impl_->link_of(id), position);
  mb->setJointVel(impl_->link_of(id), velocity);
  mb->forwardKinematics(impl_->b->scratch_q, impl_->b->scratch_v);
  mb->updateCollisionObjectWorldTransforms(impl_->b->scratch_q, impl_->b->scratch_v);
  for (int i = 0; i < mb->getNumLinks(); ++i)
    if (mb->getLink(i).m_collider) impl_->b->world.updateSingleAabb(mb->getLink(i).m_collider);
  impl_->refresh_dynamics(mb);
}

void PhysicsWorld::set_joint_servo(int id, double position, double velocity, double max_force,
                                   double gain) {
  impl_->check_joint(id);
  btMultiBodyJointMotor* m = impl_->b->servo[id];
  m->setPositionTarget(position, std::clamp(gain, 0.0, 1.0));
  m->setVelocityTarget(velocity, 1.0);
  m->setMaxAppliedImpulse(std::max(0.0, max_force) * impl_->opt.dt);
}

void PhysicsWorld::clear_joint_servo(int id) {
  impl_->check_joint(id);
  impl_->b->servo[id]->setMaxAppliedImpulse(0.0);
}

void PhysicsWorld::set_joint_torque(int id, double torque) {
  impl_->check_joint(id);
  impl_->torque[id] = torque;
}

std::vector<Contact> PhysicsWorld::contacts() const {
  std::vector<Contact> out;
  btCollisionDispatcher& d = impl_->b->dispatcher;
  auto which = [&](const btCollisionObject* o, int index, int& body, int& shape) {
    const int k = o->getUserIndex();
    const ColliderInfo& ci = impl_->nodes[k].collider;
    const int c = o->getUserPointer() == nullptr ? o->getUserIndex2() : ci.pick(index);
    body = ci.body.empty() ? impl_->nodes[k].body : ci.body[c];
    shape = ci.shape.empty() ? -1 : ci.shape[c];
  };
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    for (int i = 0; i < pm->getNumContacts(); ++i) {
      const btManifoldPoint& p = pm->getContactPoint(i);
      Contact c;
      which(pm->getBody0(), p.m_index0, c.body_a, c.shape_a);
      which(pm->getBody1(), p.m_index1, c.body_b, c.shape_b);
      c.point = eig(p.getPositionWorldOnB());
      c.normal = eig(p.m_normalWorldOnB);
      c.distance = p.getDistance();
      c.impulse = p.getAppliedImpulse();
      out.push_back(c);
    }
  }
  return out;
}

bool PhysicsWorld::in_contact(int body_a, int body_b, double margin) const {
  for (const Contact& c : contacts())
    if (c.distance < margin &&
        ((c.body_a == body_a && c.body_b == body_b) || (c.body_a == body_b && c.body_b == body_a)))
      return true;
  return false;
}

}  // namespace lwm
