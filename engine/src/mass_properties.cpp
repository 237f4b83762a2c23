#include "mass_properties.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace lwm {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double shape_volume(const Shape& s) {
  const double r = s.size.x(), h = s.size.y();
  switch (s.type) {
    case Shape::Type::box: return 8.0 * s.size.x() * s.size.y() * s.size.z();
    case Shape::Type::sphere: return 4.0 / 3.0 * kPi * r * r * r;
    case Shape::Type::cylinder: return kPi * r * r * 2.0 * h;
    case Shape::Type::capsule: return kPi * r * r * 2.0 * h + 4.0 / 3.0 * kPi * r * r * r;
  }
  return 0.0;
}

MassProps shape_mass_props(const Shape& s, double density) {
  MassProps p;
  p.mass = density * shape_volume(s);
  const double m = p.mass, r = s.size.x(), h = s.size.y();
  Vec3 d = Vec3::Zero();  // principal moments in the shape frame
  switch (s.type) {
    case Shape::Type::box: {
      const Vec3 e = s.size.cwiseProduct(s.size);
      d = m / 3.0 * Vec3(e.y() + e.z(), e.x() + e.z(), e.x() + e.y());
      break;
    }
    case Shape::Type::sphere: d.setConstant(0.4 * m * r * r); break;
    case Shape::Type::cylinder: {
      const double t = m * (3 * r * r + 4 * h * h) / 12.0;
      d = Vec3(t, t, 0.5 * m * r * r);
      break;
    }
    case Shape::Type::capsule: {
      // Straight part plus two hemispheres (each centroid 3r/8 beyond its flat face).
      const double vc = kPi * r * r * 2 * h, vs = 4.0 / 3.0 * kPi * r * r * r;
      const double mc = m * vc / (vc + vs), ms = m - mc;
      const double t = mc * (r * r / 4 + h * h / 3) + ms * (0.4 * r * r + h * h + 0.75 * h * r);
      d = Vec3(t, t, 0.5 * mc * r * r + 0.4 * ms * r * r);
      break;
    }
  }
  MassProps local;
  local.mass = m;
  local.inertia = d.asDiagonal();
  return transformed(local, s.pose.iso());
}

MassProps body_mass_props(const Body& b) {
  MassProps p;
  p.mass = b.mass;
  if (b.mass <= 0) return p;
  if (!b.inertia.isZero()) {
    const Eigen::Matrix3d r = b.inertial.rot.toRotationMatrix();
    p.com = b.inertial.pos;
    p.inertia = r * b.inertia.asDiagonal() * r.transpose();
    return p;
  }
  double volume = 0.0;
  for (const Shape& s : b.shapes)
    if (s.collide) volume += shape_volume(s);
  if (volume <= 0) {
    // No shapes to spread the mass over: a small solid sphere (1 cm) at the declared com.
    p.com = b.inertial.pos;
    p.inertia = Eigen::Matrix3d::Identity() * 0.4 * b.mass * 1e-4;
    return p;
  }
  MassProps sum;
  for (const Shape& s : b.shapes)
    if (s.collide) sum = combined(sum, shape_mass_props(s, b.mass / volume));
  return sum;
}

MassProps transformed(const MassProps& b, const Eigen::Isometry3d& a_from_b) {
  MassProps out;
  out.mass = b.mass;
  out.com = a_from_b * b.com;
  const Eigen::Matrix3d r = a_from_b.linear();
  out.inertia = r * b.inertia * r.transpose();
  return out;
}

MassProps combined(const MassProps& a, const MassProps& b) {
  MassProps out;
  out.mass = a.mass + b.mass;
  if (out.mass <= 0) return out;
  out.com = (a.mass * a.com + b.mass * b.com) / out.mass;
  auto shift = [&](const MassProps& p) {  // parallel-axis term to the common com
    const Vec3 d = p.com - out.com;
    return Eigen::Matrix3d(p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() -
                                     d * d.transpose()));
  };
  out.inertia = a.inertia + shift(a) + b.inertia + shift(b);
  return out;
}

void principal_axes(const Eigen::Matrix3d& tensor, Vec3& moments, Eigen::Quaterniond& rot) {
  const double off = std::abs(tensor(0, 1)) + std::abs(tensor(0, 2)) + std::abs(tensor(1, 2));
  if (off <= 1e-12 * tensor.diagonal().cwiseAbs().sum()) {
    moments = tensor.diagonal();
    rot = Eigen::Quaterniond::Identity();
    return;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(tensor);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  moments = eig.eigenvalues().cwiseMax(0.0);
  rot = Eigen::Quaterniond(axes).normalized();
}

}  // namespace lwm
