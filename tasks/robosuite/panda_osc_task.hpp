#pragma once
// What every Robosuite task shares (docs/robosuite.md, "Robosuite's definitions"): the Panda with
// its two-finger gripper on a mount, driven by the OSC_POSE controller (7-D action) at 20 Hz over
// 2 ms physics steps, robosuite's init posture with 0.02 rad Gaussian joint noise, the 500-step
// horizon, and the proprioceptive part of the flat observation, robosuite's end-effector and
// gripper observables (docs/robosuite.md, "Observation"):
//   eef_pos (3), eef_quat (4, xyzw), gripper_qpos (2), gripper_qvel (2), then the task's object
//   part from kProprioObs on.
// The control step and state() are ArmTask's (lwm/arm_task.hpp). A task adds its scene, how it
// places objects, the object observation, and its reward (robosuite's shaped reward, scaled to at
// most 1) and success (ArmTask::evaluate).
#include "osc_pose_controller.hpp"

#include <lwm/arm_task.hpp>
#include <lwm/physics.hpp>
#include <lwm/task.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <random>
#include <string>

namespace lwm::robosuite {

/// Family-wide options (from the family plugin's Params).
struct FamilyOptions {
  std::filesystem::path assets;
};

/// What differs between tasks in the shared part.
struct TaskConfig {
  std::string name;            ///< e.g. "lift"
  std::string scene;           ///< relative to the assets folder
  Box workspace;               ///< where the commanded tcp may go (TaskSpec::workspace)
  double object_floor_z = 0.8; ///< TaskSpec::object_floor_z
  std::string object;          ///< the body the gripper works (allowed contact)
  /// N per finger. 40 by default: robosuite's actuators push with 20 N, but MuJoCo's soft
  /// contacts squeeze deeper; the light nuts keep robosuite's 20 N (nut_assembly_task.cpp).
  double finger_force = 40.0;
  int object_obs = 0;          ///< size of the task's object observation
  Eigen::VectorXd object_obs_low, object_obs_high;
};

class PandaOscTask : public ArmTask {
 public:
  static constexpr int kHorizon = 500;
  static constexpr int kSubsteps = 25;         ///< 20 Hz control
  static constexpr double kTimestep = 0.002;   ///< robosuite's SIMULATION_TIMESTEP
  static constexpr double kInitNoise = 0.02;   ///< rad, Gaussian, per joint
  static constexpr int kSettleSteps = 50;      ///< physics steps after placing objects
  /// Size of the proprioceptive part; the task's object part starts here.
  static constexpr int kProprioObs = 3 + 4 + 2 + 2;

  PandaOscTask(const FamilyOptions& family, TaskConfig config);
  ~PandaOscTask() override;

  const TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t seed) override;

  /// Robosuite's Panda init_qpos.
  static Eigen::VectorXd init_qpos();

 protected:
  /// Places objects and sets goal_ for a new episode (the arm is placed already).
  virtual void reset_model(std::mt19937_64& rng) = 0;
  /// The task's part of the observation (config.object_obs values).
  virtual Eigen::VectorXd object_observation() const = 0;
  /// Called before the physics world is rebuilt for a new episode; a task may edit the scene
  /// (e.g. the cube's size) and return true to rebuild, false to keep the scene as it is.
  virtual bool edit_scene(SceneDesc& scene, std::mt19937_64& rng);

  PhysicsWorld& world() { return *world_; }
  const PhysicsWorld& world() const { return *world_; }
  const TaskConfig& config() const { return config_; }
  const SceneDesc& scene() const { return scene_; }
  Vec3 tcp() const { return arm_->tcp_position(); }
  Eigen::Quaterniond tcp_orientation() const;
  /// Both finger pads touch scene body `body` (contacts of the last physics step).
  bool pads_touch(int body) const;
  /// Teleports free body `id` to `pos` with yaw `yaw` about z, at rest.
  void place_free(int id, const Vec3& pos, double yaw);
  /// Body id, or lwm::Error naming the task.
  int require_body(const std::string& name) const;
  int require_joint(const std::string& name) const;
  /// Adds a scene body the gripper is meant to touch (TaskSpec::allowed_contacts).
  void allow_contact(const std::string& body) { spec_.allowed_contacts.push_back(body); }
  /// Sets the texts: the task's own sentence(s) and its geometry for the detailed variant.
  void describe(const std::string& task_text, const std::string& obj_text,
                const std::string& goal_text, const std::string& geometry);
  /// Adds a line to the state-space text after describe() (e.g. the elements of a task with
  /// several parts).
  void add_state_text(const std::string& line) { spec_.state_space += "\n" + line; }

  /// Uniform in [lo, hi), from 53 random bits (identical on every platform).
  static double uniform(std::mt19937_64& rng, double lo, double hi);
  /// Standard normal (Box-Muller on two uniforms), identical on every platform.
  static double gaussian(std::mt19937_64& rng);

 private:
  /// The proprioceptive part, then object_observation(), clipped to the declared bounds.
  Eigen::VectorXd observe() override;
  void build_world();

  FamilyOptions family_;
  TaskConfig config_;
  TaskSpec spec_;
  SceneDesc scene_;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<Arm> arm_;
  std::unique_ptr<OscPoseController> controller_;
  Eigen::VectorXd q_start_;  ///< init_qpos turned so that the gripper points down
  int tcp_body_ = -1;
  int fingers_[2] = {-1, -1};
  int finger_joints_[2] = {-1, -1};
};

}  // namespace lwm::robosuite
