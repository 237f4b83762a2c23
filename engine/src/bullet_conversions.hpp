#pragma once
// Conversions between Eigen (lwm's vectors, rotations and poses) and Bullet's double-precision
// types. Internal to the engine: the physics world's sources (engine/src/physics_*.cpp).
#include <lwm/scene.hpp>

#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>

namespace lwm::physics_detail {

inline btVector3 bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline btQuaternion bt(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }
inline btTransform bt(const Eigen::Isometry3d& t) {
  return btTransform(bt(Eigen::Quaterniond(t.linear()).normalized()), bt(Vec3(t.translation())));
}
inline Eigen::Isometry3d eig(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = eig(t.getOrigin());
  return out;
}
inline Pose to_pose(const Eigen::Isometry3d& t) {
  Pose p;
  p.pos = t.translation();
  p.rot = Eigen::Quaterniond(t.linear()).normalized();
  return p;
}
inline Eigen::Isometry3d frame(const Vec3& pos, const Eigen::Quaterniond& rot) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rot.toRotationMatrix();
  t.translation() = pos;
  return t;
}

}  // namespace lwm::physics_detail
