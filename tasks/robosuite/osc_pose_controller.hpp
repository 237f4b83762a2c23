#pragma once
// Robosuite's OSC_POSE controller in delta mode (docs/robosuite.md, "Robosuite's definitions"),
// done with joint servos: the commanded tool-centre-point pose moves by the scaled action each
// control step (position += clip(a[0:3]) * 0.05 m,
// orientation = exp(clip(a[3:6]) * 0.5 rad) * orientation, an axis-angle delta in the world frame),
// position clipped to a box; IK once per step (full pose, warm-started, null-space pull to the rest
// posture) gives the joint targets, which the servos follow along a straight joint-space line over
// the substeps, no faster than the joints' rated velocities (URDF <limit velocity>). a[6] is the
// gripper: -1 open, +1 closed, a position target in between, which the fingers approach at most at
// `finger_speed` (the Franka hand's 0.2 m/s; slamming shut squirts light objects out).
#include <lwm/controllers.hpp>

namespace lwm::robosuite {

class OscPoseController : public Controller {
 public:
  struct Config {
    double position_scale = 0.05;  ///< m per step at |a| = 1
    double rotation_scale = 0.5;   ///< rad per step at |a| = 1
    Box box;                       ///< where the commanded tcp may go
    int substeps = 25;
    double finger_speed = 0.2;     ///< m/s per finger
    IkOptions ik;                  ///< per step; warm-started from the last solution
  };
  OscPoseController(Arm& arm, Config config);

  int dim() const override { return 7; }
  /// The commanded tcp position after `a`; rotations turn the tool about the tcp, so only the
  /// position channels move it.
  Vec3 predict_tcp(const Action& a) const override;
  Eigen::MatrixXd jacobian(const Action& a) const override;
  void set_gripper(Action& a, double closure) const override;

  void reset() override;
  void apply(const Action& a) override;
  void substep(int k) override;
  int substeps() const override { return config_.substeps; }

  /// The commanded tcp pose (world).
  const Eigen::Isometry3d& target() const { return target_; }
  const Config& config() const { return config_; }
  const IkResult& last_ik() const { return ik_; }
  /// info["ik_error"]: last_ik()'s position error, m.
  void add_diagnostics(std::map<std::string, double>& info) const override;

 private:
  void solve();
  Arm* arm_;
  Config config_;
  Eigen::Isometry3d target_ = Eigen::Isometry3d::Identity();
  double grip_ = -1.0;
  double closure_ = 0.0;  ///< where the finger targets are now (0 open .. 1 closed)
  Eigen::VectorXd q_from_, q_to_;
  Eigen::VectorXd max_step_;  ///< rad per control step, from the joints' velocity limits
  IkResult ik_;
};

}  // namespace lwm::robosuite
