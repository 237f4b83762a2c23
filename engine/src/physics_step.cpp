// Stepping a PhysicsWorld: each joint's spring, damper and torque before a Bullet step, the
// inverse joint-space masses those springs need, and the health check after it.
#include "physics_world_impl.hpp"

#include "bullet_conversions.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace lwm {

using physics_detail::eig;

namespace {

constexpr long kInverseMassRefresh = 8;  // steps between updates of the inverse masses

}  // namespace

void PhysicsWorld::Impl::apply_joint_forces() {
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
void PhysicsWorld::Impl::refresh_dynamics(btMultiBody* mb) {
  mb->computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, b->scratch_r, b->scratch_v2,
                                                           b->scratch_m, false, false, false);
  update_inverse_mass();
}

// Diagonal of the inverse joint-space mass matrix, for the implicit springs and dampers.
void PhysicsWorld::Impl::update_inverse_mass() {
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

void PhysicsWorld::Impl::step() {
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

void PhysicsWorld::Impl::check_health() {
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

void PhysicsWorld::reset() { impl_->rebuild(); }
void PhysicsWorld::step() { impl_->step(); }
void PhysicsWorld::step(int n) {
  for (int i = 0; i < n; ++i) impl_->step();
}
double PhysicsWorld::time() const { return impl_->steps * impl_->opt.dt; }
long PhysicsWorld::step_count() const { return impl_->steps; }
bool PhysicsWorld::healthy() const { return impl_->healthy; }
const std::string& PhysicsWorld::fault() const { return impl_->fault; }

}  // namespace lwm
