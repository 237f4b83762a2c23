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
//
// This file: construction, and the names and ids of bodies, sites and joints. The rest of
// PhysicsWorld::Impl is listed in engine/src/physics_world_impl.hpp.
#include "physics_world_impl.hpp"

#include <lwm/demand.hpp>

namespace lwm {

PhysicsWorld::Impl::Impl(const SceneDesc& s, const PhysicsOptions& o) : scene(s), opt(o) {
  if (!(opt.dt > 0)) throw Error("physics: dt must be > 0");
  if (!(opt.contact_erp > 0 && opt.contact_erp <= 1)) throw Error("physics: contact_erp must be in (0, 1]");
  if (!(opt.torsional_friction >= 0 && opt.rolling_friction >= 0))
    throw Error("physics: torsional_friction and rolling_friction must be >= 0");
  plan();
  rebuild();
}

void PhysicsWorld::Impl::fail(const std::string& what) const {
  throw Error("physics: scene '" + scene.name + "': " + what);
}

// -1 is what body_id, joint_id and site_id return for a name the scene lacks, so a scene file
// can lead a caller to pass it: an lwm::Error. Ids are dense from 0 and come from those
// lookups, so any other id out of range is a caller's bug.
void PhysicsWorld::Impl::check_id(int id, std::size_t count, const char* what) {
  if (id == -1) throw Error(std::string("physics: no ") + what + " with id -1");
  LWM_DEMAND(id >= 0 && static_cast<std::size_t>(id) < count);
}

PhysicsWorld::PhysicsWorld(const SceneDesc& scene, const PhysicsOptions& options)
    : impl_(std::make_unique<Impl>(scene, options)) {}
PhysicsWorld::~PhysicsWorld() = default;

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

int PhysicsWorld::site_id(const std::string& name) const {
  auto it = impl_->site_ids.find(name);
  return it == impl_->site_ids.end() ? -1 : it->second;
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

}  // namespace lwm
