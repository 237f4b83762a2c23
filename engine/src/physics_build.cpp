// The Bullet world of a PhysicsWorld, built from its plan (engine/src/physics_plan.cpp) by the
// constructor and by every reset(): collision shapes and materials, static objects and free
// bodies, and one multibody per articulated tree with its colliders.
#include "physics_world_impl.hpp"

#include "bullet_conversions.hpp"

#include <BulletCollision/CollisionDispatch/btManifoldResult.h>

#include <algorithm>
#include <mutex>

namespace lwm {

using physics_detail::bt;
using physics_detail::ColliderInfo;

namespace {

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

}  // namespace

std::unique_ptr<btCollisionShape> PhysicsWorld::Impl::make_shape(const Shape& s) const {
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
btCollisionShape* PhysicsWorld::Impl::node_shape(int k) {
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

void PhysicsWorld::Impl::set_collider(btCollisionObject* col, int k) {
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

void PhysicsWorld::Impl::rebuild() {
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

void PhysicsWorld::Impl::build_tree(int t) {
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

int PhysicsWorld::Impl::parent_body(int body) const { return body_ids.at(bodies[body]->parent); }

}  // namespace lwm
