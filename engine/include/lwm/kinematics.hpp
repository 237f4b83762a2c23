#pragma once
// Kinematics of a serial chain of scene bodies (e.g. a URDF arm): forward kinematics, the
// geometric Jacobian, and damped-least-squares inverse kinematics with joint limits and a
// null-space pull to a rest posture. Pure Eigen, no physics: the controllers use it every step.
#include <lwm/scene.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace lwm {

class KinematicChain {
 public:
  /// The chain from body `base` down to body `tip` in `bodies` (e.g. RobotRef::links), then the
  /// fixed `tip_offset` on the tip. Movable joints on the way (hinge, slide) are the chain's
  /// coordinates, base first; fixed ones are folded in. The world pose of `base` is composed
  /// from the poses of its ancestors, which must hang by fixed joints. Throws lwm::Error when
  /// the bodies are not connected that way.
  KinematicChain(const std::vector<Body>& bodies, const std::string& base, const std::string& tip,
                 const Pose& tip_offset = {});

  int dof() const { return static_cast<int>(joints_.size()); }
  bool is_slide(int i) const { return joints_[i].slide; }  ///< else a hinge
  const std::vector<std::string>& joint_names() const { return names_; }
  const Eigen::VectorXd& lower() const { return lower_; }  ///< -inf where unlimited
  const Eigen::VectorXd& upper() const { return upper_; }
  const Eigen::Isometry3d& base_pose() const { return base_; }
  void set_base_pose(const Eigen::Isometry3d& world_from_base) { base_ = world_from_base; }

  /// World pose of the tip frame.
  Eigen::Isometry3d fk(const Eigen::VectorXd& q) const;
  /// World pose of the tip and the world frames of every movable joint (joint origin and axis).
  Eigen::Isometry3d fk(const Eigen::VectorXd& q, std::vector<Vec3>* joint_origins,
                       std::vector<Vec3>* joint_axes) const;
  /// Geometric Jacobian at the tip origin in world axes: rows 0-2 linear, 3-5 angular velocity.
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const Eigen::VectorXd& q) const;
  /// The linear rows only (3 x dof).
  Eigen::Matrix<double, 3, Eigen::Dynamic> position_jacobian(const Eigen::VectorXd& q) const;

 private:
  struct Element {
    Eigen::Isometry3d offset;  // parent frame -> this joint's frame at q = 0
    Vec3 axis;                 // in this joint's frame
    bool slide = false;
  };
  Eigen::Isometry3d base_ = Eigen::Isometry3d::Identity();
  std::vector<Element> joints_;
  Eigen::Isometry3d tip_ = Eigen::Isometry3d::Identity();  // last joint frame -> tip
  std::vector<std::string> names_;
  Eigen::VectorXd lower_, upper_;
};

struct IkOptions {
  int max_iterations = 100;
  double position_tolerance = 1e-4;     ///< m
  double orientation_tolerance = 1e-3;  ///< rad
  bool orientation = true;              ///< false: position only (3 x n)
  double orientation_weight = 0.2;      ///< m per rad: how much a radian of error counts
  double damping = 0.02;                ///< DLS lambda (m)
  double max_step = 0.2;                ///< largest joint change per iteration (rad or m)
  Eigen::VectorXd rest;                 ///< empty: no null-space pull
  double rest_gain = 0.1;               ///< fraction of (rest - q) pulled per iteration
};

struct IkResult {
  Eigen::VectorXd q;
  double position_error = 0.0;     ///< m, at the returned q
  double orientation_error = 0.0;  ///< rad
  int iterations = 0;
  bool converged = false;
};

/// Damped least squares from `q0` towards the world pose `target` of the chain's tip, clamped to
/// the joint limits every iteration; the null space pulls towards options.rest.
IkResult solve_ik(const KinematicChain& chain, const Eigen::Isometry3d& target,
                  const Eigen::VectorXd& q0, const IkOptions& options = {});

/// Rotation vector (axis * angle) that turns `from` into `to`, in world axes.
Vec3 rotation_error(const Eigen::Matrix3d& to, const Eigen::Matrix3d& from);

}  // namespace lwm
