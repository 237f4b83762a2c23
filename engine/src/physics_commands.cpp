// What callers set in a PhysicsWorld: teleports (body poses, joint states, fixtures placed per
// episode) and actuation (joint servos and torques).
#include "physics_world_impl.hpp"

#include "bullet_conversions.hpp"

#include <algorithm>

namespace lwm {

using physics_detail::bt;

// Re-places a tree fixed to the world (static shapes, or an articulation's base with its links
// following) until the next rebuild: fixtures drawn per episode, as Meta-World moves model.body_pos.
void PhysicsWorld::Impl::move_fixed_root(int k, const Eigen::Isometry3d& world) {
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

}  // namespace lwm
