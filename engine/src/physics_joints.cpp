// The Bullet constraints of each joint of a PhysicsWorld, added by every rebuild
// (engine/src/physics_build.cpp): its limit, its dry friction, its URDF <mimic> coupling and the
// servo that set_joint_servo drives.
#include "physics_world_impl.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>

#include <cmath>

namespace lwm {

namespace {

constexpr double kMimicMaxForce = 1e4;  // N or N m: rigid for any gripper load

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

void PhysicsWorld::Impl::build_joint(int j) {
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

}  // namespace lwm
