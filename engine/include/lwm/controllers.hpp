#pragma once
// Controllers: turn a task's actions into joint servo targets on a robot in a PhysicsWorld.
// Each one is also the task's ActionModel (task.hpp): a one-step model from an action to where
// the tool centre point will be commanded, and its analytic Jacobian, for the action planner.
//
// Use per control step:  apply(a)  then for k in 0..n-1 { substep(k); world.step(); },
// which is what run_step() does.
#include <lwm/kinematics.hpp>
#include <lwm/physics.hpp>
#include <lwm/task.hpp>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lwm {

/// Which parts of a robot a controller drives.
struct ArmSpec {
  std::string base;                  ///< base link
  std::string hand;                  ///< the body whose position is the "hand" (IK target)
  std::string tcp;                   ///< tool centre point frame (a body, e.g. a fixed link)
  std::vector<std::string> fingers;  ///< finger slide joints: lower limit = closed, upper = open
  Eigen::VectorXd rest;              ///< rest posture of the arm joints (null-space pull)
  double finger_force = 40.0;        ///< N, per finger
  double force_scale = 1.0;          ///< arm servo force = scale * URDF effort
  double servo_gain = 0.5;           ///< fraction of joint error removed per physics step
};

/// The arm of one robot: its kinematic chain (base -> hand), joints and fingers in a world.
class Arm {
 public:
  /// Arm joints are the moving joints from spec.base to spec.hand; throws lwm::Error when a
  /// name is missing.
  Arm(PhysicsWorld& world, const std::vector<Body>& links, ArmSpec spec);

  PhysicsWorld& world() const { return *world_; }
  const ArmSpec& spec() const { return spec_; }
  const KinematicChain& chain() const { return chain_; }   ///< base -> hand
  const KinematicChain& tcp_chain() const { return tcp_chain_; }  ///< base -> tcp
  int dof() const { return chain_.dof(); }
  /// Hand -> tcp offset in the hand frame.
  const Vec3& tcp_offset() const { return tcp_offset_; }

  Eigen::VectorXd q() const;            ///< measured arm joint positions
  Eigen::VectorXd finger_q() const;     ///< measured finger positions
  double closure() const;               ///< measured gripper closure, 0 open .. 1 closed
  Vec3 hand_position() const;           ///< from the physics
  Vec3 tcp_position() const;            ///< from the physics
  /// Teleports the arm (and the fingers to `closure`); servos then hold it there.
  void place(const Eigen::VectorXd& q, double closure = 0.0);
  /// Servo targets for one physics step.
  void command(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  void command_fingers(double closure);
  void command_finger_positions(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  double finger_position(int i, double closure) const;  ///< joint value for a closure

 private:
  PhysicsWorld* world_;
  ArmSpec spec_;
  KinematicChain chain_, tcp_chain_;
  Vec3 tcp_offset_ = Vec3::Zero();
  std::vector<int> joints_, fingers_;
  std::vector<double> effort_;
  int hand_body_ = -1, tcp_body_ = -1;
};

/// Base of the controllers. A Controller is the task's ActionModel.
class Controller : public ActionModel {
 public:
  ~Controller() override;
  /// Takes the current physics state as the command (after the arm was placed).
  virtual void reset() = 0;
  /// One control step's action; clipped to [-1, 1].
  virtual void apply(const Action& a) = 0;
  /// Before physics step k of `substeps()`.
  virtual void substep(int k) = 0;
  virtual int substeps() const = 0;

  /// One control step of a task: `action` (non-finite entries become 0) clipped to [-1, 1] and
  /// applied, then substeps() steps of `world`, each after substep(k) and followed by
  /// `after_physics_step` when given. Returns the clipped action. Throws lwm::Error naming
  /// `task` when the action does not have dim() values.
  Action run_step(PhysicsWorld& world, const Action& action, const std::string& task,
                  const std::function<void()>& after_physics_step = {});
  /// Adds what the controller knows of its last control step to a step's diagnostics
  /// (StepResult::info); nothing by default. The IK-driven controllers add "ik_error".
  virtual void add_diagnostics(std::map<std::string, double>& info) const;
};

/// Meta-World style: a target point for the hand moves by clip(a, -1, 1) * scale per step,
/// clipped to a box; the hand follows it with a fixed orientation (gripper down) through IK
/// once per step and joint servos interpolated over the substeps. Action (dx, dy, dz, grip):
/// grip -1 opens the fingers, +1 closes them (a position target in between).
class EndEffectorDeltaController : public Controller {
 public:
  struct Config {
    double scale = 0.01;                 ///< m per step at |a| = 1
    Box box;                             ///< where the hand target may go
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< hand frame to hold, in world
    int substeps = 5;
    IkOptions ik;                        ///< per step; warm-started from the last solution
  };
  EndEffectorDeltaController(Arm& arm, Config config);

  int dim() const override { return 4; }
  Vec3 predict_tcp(const Action& a) const override;
  Eigen::MatrixXd jacobian(const Action& a) const override;
  void set_gripper(Action& a, double closure) const override;

  void reset() override;
  void apply(const Action& a) override;
  void substep(int k) override;
  int substeps() const override { return config_.substeps; }

  /// Moves the target directly (resets: Meta-World's hand settling).
  void set_target(const Vec3& hand, double grip);
  const Vec3& target() const { return target_; }
  /// Fixed hand -> tcp offset in the world (the hand's orientation is held).
  Vec3 tcp_offset_world() const { return config_.rotation * arm_->tcp_offset(); }
  const Config& config() const { return config_; }
  const IkResult& last_ik() const { return ik_; }
  /// info["ik_error"]: last_ik()'s position error, m.
  void add_diagnostics(std::map<std::string, double>& info) const override;

 private:
  void solve();
  Arm* arm_;
  Config config_;
  Vec3 target_ = Vec3::Zero();
  double grip_ = -1.0;
  Eigen::VectorXd q_from_, q_to_;
  IkResult ik_;
};

/// Franka-Kitchen style: 7 arm joint velocities + one per finger; a * scale * dt (dt = the
/// control step) is added to the joint position target, clipped to the joint limits. Finger
/// channels: + opens (towards the upper limit), - closes.
class JointVelocityController : public Controller {
 public:
  struct Config {
    double scale = 2.0;    ///< rad/s (m/s for fingers) at |a| = 1
    int substeps = 40;     ///< physics steps per control step
  };
  JointVelocityController(Arm& arm, Config config);

  int dim() const override;
  Vec3 predict_tcp(const Action& a) const override;
  Eigen::MatrixXd jacobian(const Action& a) const override;
  void set_gripper(Action& a, double closure) const override;

  void reset() override;
  void apply(const Action& a) override;
  void substep(int k) override;
  int substeps() const override { return config_.substeps; }

  const Eigen::VectorXd& target() const { return q_to_; }  ///< arm then fingers

 private:
  double control_dt() const;
  Eigen::VectorXd next(const Action& a) const;  ///< the target after action a
  Arm* arm_;
  Config config_;
  Eigen::VectorXd q_from_, q_to_, lower_, upper_;
};

/// The ArmSpec of a robot whose URDF follows lwm's conventions: the arm runs from its first
/// link to `hand`, `tcp` hangs below the hand, and every slide joint is a finger.
ArmSpec arm_spec(const RobotRef& robot, const std::string& hand, const std::string& tcp);

}  // namespace lwm
