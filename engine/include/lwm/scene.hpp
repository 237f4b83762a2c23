#pragma once
// Scene description: plain data read from our scene XML (and from URDF for robots). The same
// description builds the Bullet world (physics.hpp) and the FCL mirror (collision.hpp), so
// feedback sees the geometry the physics sees.
#include <lwm/state.hpp>

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

namespace lwm {

struct Pose {
  Vec3 pos = Vec3::Zero();
  Eigen::Quaterniond rot = Eigen::Quaterniond::Identity();
  Eigen::Isometry3d iso() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(pos);
    t.rotate(rot);
    return t;
  }
};

/// Primitive collision (and visual) shape, placed relative to its body frame.
/// Cylinders and capsules lie along their local z axis.
struct Shape {
  enum class Type { box, sphere, cylinder, capsule };
  Type type = Type::box;
  /// box: half extents; sphere: (radius, -, -); cylinder and capsule: (radius, half length of
  /// the straight part, -).
  Vec3 size = Vec3::Zero();
  Pose pose;
  double friction = 1.0;
  std::string name;
  bool collide = true;  ///< false: visual/marker only (no contact, not in the FCL mirror)
};

/// How a body hangs from its parent.
struct Joint {
  enum class Type { fixed, free, hinge, slide };
  Type type = Type::fixed;
  std::string name;        ///< defaults to the body name
  Vec3 axis = Vec3::UnitZ();  ///< in the body (child) frame
  bool limited = false;
  double lower = 0.0, upper = 0.0;
  double damping = 0.0;     ///< N·s/m or N·m·s/rad
  double stiffness = 0.0;   ///< spring towards spring_ref
  double spring_ref = 0.0;
  double friction = 0.0;    ///< joint friction force/torque
  double max_velocity = 0.0;  ///< 0: none
  double max_effort = 0.0;    ///< 0: none
  /// URDF <mimic>: this joint should follow multiplier * q(mimic) + offset. Informational: the
  /// physics keeps the joint independent; controllers drive both.
  std::string mimic;
  double mimic_multiplier = 1.0, mimic_offset = 0.0;
};

/// A named point on a body (e.g. a handle, a goal marker, the tool centre point).
struct Site {
  std::string name;
  Vec3 pos = Vec3::Zero();  ///< in the body frame
};

struct Body {
  std::string name;
  std::string parent;  ///< empty: the world
  Pose pose;           ///< body frame relative to the parent body frame at joint position 0
  Joint joint;         ///< fixed to the world = static; free = a dynamic rigid body
  double mass = 0.0;   ///< 0 with a fixed world joint: static
  Pose inertial;       ///< centre-of-mass frame relative to the body frame
  Vec3 inertia = Vec3::Zero();  ///< principal moments at the centre of mass; zero: from shapes
  std::vector<Shape> shapes;
  std::vector<Site> sites;
};

/// A robot placed in a scene; its links come from a URDF file.
struct RobotRef {
  std::string name;               ///< e.g. "arm"
  std::filesystem::path urdf;     ///< resolved against the assets folder
  Pose base;                      ///< base link pose in the world
  /// The URDF links as bodies, filled by load_scene: links[0] is the base link (parent "", fixed
  /// to the world, pose = base), parents before children. Link names are scene-wide names.
  std::vector<Body> links;
};

struct SceneDesc {
  std::string name;
  std::filesystem::path source;   ///< the file it was read from
  Vec3 gravity{0.0, 0.0, -9.81};
  std::vector<Body> bodies;       ///< parents before children
  std::vector<RobotRef> robots;
  /// A body or robot link by name; nullptr when there is none.
  const Body* find(const std::string& body) const;
};

/// Reads a scene XML file. Throws lwm::ConfigError naming the file, line and element/attribute.
SceneDesc load_scene(const std::filesystem::path& file, const std::filesystem::path& assets);

/// Reads a URDF robot into bodies (links) with hinge/slide/fixed joints, the base link first,
/// parents before children. Only primitive collision shapes (box, sphere, cylinder); a cylinder
/// <collision name="capsule..."> becomes a capsule of that radius and straight length, and a
/// link's <contact><lateral_friction value=".."/></contact> (the PyBullet convention) sets the
/// friction of its shapes. Throws lwm::ConfigError naming the file, line and element.
std::vector<Body> load_urdf(const std::filesystem::path& file);

}  // namespace lwm
