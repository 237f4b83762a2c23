// What a PhysicsWorld reports: where its bodies and sites are and how fast they move, its joint
// positions and velocities, and its contacts.
#include "physics_world_impl.hpp"

#include "bullet_conversions.hpp"

namespace lwm {

using physics_detail::ColliderInfo;
using physics_detail::eig;
using physics_detail::to_pose;

Eigen::Isometry3d PhysicsWorld::Impl::frame_world(int k) const {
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
void PhysicsWorld::Impl::frame_velocity(int k, Vec3& v, Vec3& w) const {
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

Vec3 PhysicsWorld::site_position(int id) const {
  Impl::check_id(id, impl_->sites.size(), "site");
  const auto& [body, pos] = impl_->sites[id];
  return body_pose(body).iso() * pos;
}

double PhysicsWorld::joint_position(int id) const {
  impl_->check_joint(id);
  return impl_->mb_of(id)->getJointPos(impl_->link_of(id));
}
double PhysicsWorld::joint_velocity(int id) const {
  impl_->check_joint(id);
  return impl_->mb_of(id)->getJointVel(impl_->link_of(id));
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
