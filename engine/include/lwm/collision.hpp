#pragma once
// The FCL mirror of a scene: the collision geometry of every body (free bodies, fixtures and robot
// links), built from the same SceneDesc as the physics so that feedback sees what the physics
// sees. Bodies are moved with set_body_pose (typically from the physics after each step); the
// queries are contacts of a body set against the rest, distances, and a sweep of loose geometry
// (e.g. the gripper) along a path of poses. FCL stays out of this header.
//
// Thread safety: queries are const and may run concurrently; set_body_pose may not run
// concurrently with anything else on the same mirror.
#include <lwm/scene.hpp>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace lwm {

/// One contact between a shape of `body_a` and a shape of `body_b`. (Not lwm::Contact, the
/// physics' contact point of physics.hpp: both headers may be included together.)
struct CollisionContact {
  std::string body_a, body_b;
  std::string shape_a, shape_b;  ///< Shape::name (may be empty)
  Vec3 point = Vec3::Zero();     ///< world frame
  Vec3 normal = Vec3::Zero();    ///< unit, world frame, from a towards b
  double depth = 0.0;            ///< penetration depth, >= 0
};

/// Closest approach between a body and the rest of the scene.
struct Proximity {
  bool found = false;         ///< false: nothing to measure against (all other bodies ignored)
  double distance = 0.0;      ///< > 0 separated; <= 0 touching or penetrating (signed: -depth)
  std::string body, other;    ///< the closest pair of bodies
  Vec3 point_on_body = Vec3::Zero(), point_on_other = Vec3::Zero();  ///< world frame
};

/// Result of sweeping geometry along a path of poses.
struct SweepHit {
  bool hit = false;
  int index = -1;  ///< first path index whose pose (or the segment arriving at it) collides
  double fraction = 1.0;  ///< where on the segment (index-1 → index) the first contact was: (0, 1]
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< the colliding pose
  std::vector<std::string> bodies;  ///< scene bodies hit there, sorted, unique
  std::vector<CollisionContact> contacts;  ///< body_a is "<swept>", body_b the scene body
};

struct SweepOptions {
  /// Longest translation (m) between two checked poses; consecutive path poses farther apart are
  /// subdivided (rotation interpolated by slerp). 0: check only the given poses.
  double max_step = 0.0;
  int max_contacts = 8;  ///< contacts kept at the hit pose
};

class CollisionMirror {
 public:
  /// Mirrors scene.bodies and every robot's links (RobotRef::links) at their rest poses (joints at
  /// 0). Shapes with collide == false are left out. Throws lwm::Error for duplicate body names,
  /// unknown parents or degenerate shapes.
  explicit CollisionMirror(const SceneDesc& scene);
  ~CollisionMirror();
  CollisionMirror(CollisionMirror&&) noexcept;
  CollisionMirror& operator=(CollisionMirror&&) noexcept;

  /// Every body name, in scene order (bodies, then robot links).
  std::vector<std::string> body_names() const;
  bool has_body(const std::string& name) const;
  /// The link names of robot `robot` (empty when there is no such robot).
  std::vector<std::string> robot_links(const std::string& robot) const;
  /// The collidable shapes of a body, in its body frame (for sweeping a copy of it).
  std::vector<Shape> shapes_of(const std::string& body) const;

  /// Moves a body (world ← body frame) and refreshes its bounding boxes. Throws lwm::Error for an
  /// unknown name.
  void set_body_pose(const std::string& body, const Eigen::Isometry3d& world_from_body);
  Eigen::Isometry3d body_pose(const std::string& body) const;

  /// Contacts of the bodies in `bodies` with every other body, except those named in `allowed`
  /// (unknown allowed names are ignored). Pairs inside `bodies` are not checked. At most
  /// `max_contacts` contacts in total, deepest first. Throws lwm::Error for an unknown body.
  std::vector<CollisionContact> collide(const std::vector<std::string>& bodies,
                               const std::vector<std::string>& allowed = {},
                               int max_contacts = 16) const;
  bool in_collision(const std::vector<std::string>& bodies,
                    const std::vector<std::string>& allowed = {}) const;

  /// Closest approach of `body` to every other body not in `ignore`. With `signed_distance`, a
  /// penetration gives minus its depth; otherwise it gives 0.
  Proximity distance(const std::string& body, const std::vector<std::string>& ignore = {},
                     bool signed_distance = true) const;

  /// Sweeps `shapes` (given in a moving frame) along `path` (world ← moving frame) and reports
  /// the first pose that collides with any body not in `allowed`.
  SweepHit sweep(const std::vector<Shape>& shapes, const std::vector<Eigen::Isometry3d>& path,
                 const std::vector<std::string>& allowed = {},
                 const SweepOptions& options = {}) const;

  struct Impl;  ///< opaque: the FCL objects and broadphase trees

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace lwm
