#pragma once
// The physics world: Bullet (double precision) built from a SceneDesc. Featherstone multibodies
// for robots and articulated fixtures, rigid bodies for free objects, static objects for bodies
// fixed to the world. Fixed timestep, deterministic (same scene, same calls -> bit-identical
// state), and a blow-up (NaN, runaway speed) is reported by healthy(), never a crash.
// Bullet stays behind a pimpl so that including this header costs nothing.
#include <lwm/scene.hpp>

#include <memory>
#include <string>
#include <vector>

namespace lwm {

struct PhysicsOptions {
  double dt = 0.0025;            ///< seconds per step
  int solver_iterations = 10;    ///< sequential-impulse iterations per step
  double max_linear_speed = 50;  ///< m/s; faster (or NaN) marks the world unhealthy
  double max_angular_speed = 500;  ///< rad/s, likewise
  double collision_margin = 0.001;  ///< convex margin of boxes and cylinders (m)
  /// URDF <mimic> joints follow their leader (q = multiplier * q_leader + offset) through a
  /// constraint instead of being merely recorded; both must be in the same articulation.
  bool enforce_mimic = false;
  /// Contact points keep their anchor while the contact force stays inside the friction cone
  /// (Bullet's friction anchors): static friction without creep, e.g. for objects held between
  /// finger pads. Off: every contact point is re-made each step.
  bool friction_anchors = false;
  /// m: every contact resists spinning about its normal with a torque of up to this times its
  /// normal force (a soft finger's contact patch; MuJoCo's second friction coefficient, 0.005 by
  /// default there). 0: point contacts, which a body held between two pads can turn about freely
  /// (Bullet's default).
  double torsional_friction = 0.0;
  /// m: contacts resist rolling with a torque of up to this times their normal force (MuJoCo's
  /// third friction coefficient, 0.0001 by default there). Bullet applies the torsional friction
  /// of a contact between two free bodies only where this is above 0.
  double rolling_friction = 0.0;
  /// Fraction of a contact's penetration that the solver removes per step (Bullet's erp2, 0.2 by
  /// default). It removes it with velocity, so a body squeezed into another leaves at up to
  /// contact_erp x depth / dt (0.2 x 2 mm / 2.5 ms = 0.16 m/s).
  double contact_erp = 0.2;
};

/// A contact point of the last step, between two scene bodies.
struct Contact {
  int body_a = -1, body_b = -1;  ///< body ids
  int shape_a = -1, shape_b = -1;  ///< index into Body::shapes
  Vec3 point = Vec3::Zero();     ///< on body b, world
  Vec3 normal = Vec3::Zero();    ///< world, pointing from b towards a
  double distance = 0.0;         ///< negative: penetration depth
  double impulse = 0.0;          ///< normal impulse of the last step (N s)
};

class PhysicsWorld {
 public:
  /// Throws lwm::Error for a scene the physics cannot build (e.g. a free body with jointed
  /// children). Robot links come from SceneDesc::robots[i].links.
  explicit PhysicsWorld(const SceneDesc& scene, const PhysicsOptions& options = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Rebuilds every Bullet object from the scene: initial poses, zero velocities, no motors or
  /// torques, time 0, healthy. Nothing from earlier steps (contact caches, warm starts) survives,
  /// which is what makes episodes bit-identical.
  void reset();
  /// One fixed step of options().dt. A no-op once the world is unhealthy.
  void step();
  void step(int n);
  double time() const;
  long step_count() const;
  bool healthy() const;
  const std::string& fault() const;  ///< why the world is unhealthy ("" when healthy)

  const SceneDesc& scene() const;
  const PhysicsOptions& options() const;

  // Bodies: the scene's bodies, then each robot's links, in order. Ids are stable across reset().
  int body_count() const;
  int body_id(const std::string& name) const;  ///< -1 when there is none
  const std::string& body_name(int id) const;
  const Body& body(int id) const;
  Pose body_pose(int id) const;                ///< the body frame in the world
  Vec3 body_linear_velocity(int id) const;     ///< of the body frame origin, world
  Vec3 body_angular_velocity(int id) const;
  /// Free bodies: teleport, with the given velocity. The root body of a tree fixed to the world
  /// (static bodies, or an articulation's base with its links following) may also be re-placed,
  /// at rest, until the next reset() (per-episode fixture placement). lwm::Error otherwise.
  void set_body_pose(int id, const Pose& pose, const Vec3& linear = Vec3::Zero(),
                     const Vec3& angular = Vec3::Zero());

  // Sites of all bodies, in order.
  int site_id(const std::string& name) const;  ///< -1 when there is none
  Vec3 site_position(int id) const;

  // Joints: every hinge and slide joint (scene bodies, then robot links), in order.
  int joint_count() const;
  int joint_id(const std::string& name) const;  ///< -1 when there is none
  const Joint& joint(int id) const;
  double joint_position(int id) const;
  double joint_velocity(int id) const;
  /// Teleports a joint (for resets); poses of the links below follow at once.
  void set_joint_state(int id, double position, double velocity = 0.0);

  // Actuation; each setting holds until changed or reset().
  /// Implicit PD servo (a Bullet motor constraint): every step the solver drives the joint
  /// velocity to velocity + gain * (position - q) / dt with at most max_force (N or N m).
  /// gain in (0, 1] is the fraction of the position error removed per step.
  void set_joint_servo(int id, double position, double velocity, double max_force,
                       double gain = 0.5);
  void clear_joint_servo(int id);
  /// Generalised force added every step (explicit), on top of springs and damping.
  void set_joint_torque(int id, double torque);

  /// Contact points after the last step, deterministic order.
  std::vector<Contact> contacts() const;
  /// True when some contact point between the two bodies is closer than `margin`.
  bool in_contact(int body_a, int body_b, double margin = 1e-4) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lwm
