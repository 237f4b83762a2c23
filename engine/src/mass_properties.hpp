#pragma once
// Mass, centre of mass and inertia of scene bodies, from their declared values or their shapes.
// Internal to the engine (physics world, tests).
#include <lwm/scene.hpp>

#include <Eigen/Core>

namespace lwm {

struct MassProps {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();                          ///< in the frame the props are expressed in
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero(); ///< about com, axes of that frame
};

double shape_volume(const Shape& s);
/// Props of a solid shape of the given density, in its body frame.
MassProps shape_mass_props(const Shape& s, double density);
/// Props of a body in its own frame: the declared mass with the declared inertia, or (inertia
/// zero) with the inertia of its colliding shapes at uniform density.
MassProps body_mass_props(const Body& b);
/// `b` expressed in frame A, where `a_from_b` maps B coordinates to A.
MassProps transformed(const MassProps& b, const Eigen::Isometry3d& a_from_b);
/// Sum of two props in the same frame.
MassProps combined(const MassProps& a, const MassProps& b);
/// Principal moments and the rotation whose columns are the principal axes (right-handed).
void principal_axes(const Eigen::Matrix3d& tensor, Vec3& moments, Eigen::Quaterniond& rot);

}  // namespace lwm
