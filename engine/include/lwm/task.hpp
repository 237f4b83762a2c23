#pragma once
// Tasks and task families. A family plugin (kind "family") creates tasks by name.
#include <lwm/plugin.hpp>
#include <lwm/state.hpp>

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lwm {

class PhysicsWorld;  // physics.hpp

/// Static facts about a task: what prompts, programs, planners and runners need to know.
struct TaskSpec {
  std::string family;                ///< e.g. "metaworld"
  std::string name;                  ///< e.g. "reach"
  std::string description;           ///< terse task text for prompts
  std::string description_detailed;  ///< adds the geometry that matters
  std::string state_space;           ///< the state variables and their ranges, for prompts
  Box workspace;                     ///< where the end effector may be commanded to go
  double object_floor_z = 0.0;       ///< objects never go below this height (the table surface,
                                     ///< or the bottom of a hole the task uses)
  int horizon = 0;                   ///< steps per episode (truncation)
  double control_dt = 0.0;           ///< simulated seconds per step
  Eigen::VectorXd obs_low, obs_high;       ///< declared observation bounds
  Eigen::VectorXd action_low, action_high; ///< action box
  /// Robot links that move rigidly with the end effector (hand, claws, pads): the geometry the
  /// feedback stage sweeps along a planned path and OMPL plans for. Empty: none to check.
  std::vector<std::string> gripper_bodies;
  /// Scene bodies the gripper is meant to touch (the object it grasps, the fixture it operates):
  /// contacts with them are not collisions.
  std::vector<std::string> allowed_contacts;
  std::string full_name() const { return family + "/" + name; }
};

/// The task a dynamic-environment variant `<base>-dynamic` (docs/dynamic.md) varies: `<base>`;
/// any other name as it is. The variant asks its program what the base task asks, so a world
/// model serves it the base's reference program and never shows that one as another task's.
std::string base_task_name(const std::string& name);

/// One environment step.
struct StepResult {
  Eigen::VectorXd obs;
  double reward = 0.0;
  bool success = false;     ///< the task's success rule holds after this step
  bool terminated = false;  ///< the episode ended for a reason inside the task (not the horizon)
  bool truncated = false;   ///< the horizon was reached
  bool physics_fault = false;  ///< the simulation blew up (NaN, runaway speed): episode failed
  std::map<std::string, double> info;  ///< named diagnostics (distances, joint values)
};

/// What an action planner may know of a task's controller: a one-step model from an action to the
/// tool-centre-point position the controller will drive to, and its Jacobian. Implemented by each
/// task for its own action space (end-effector deltas, OSC deltas, joint velocities). Every
/// action channel is normalised to [-1, 1]. Valid until the next reset() or step() of the task
/// that owns it.
class ActionModel {
 public:
  virtual ~ActionModel();
  virtual int dim() const = 0;
  /// Tool-centre-point position the controller will command after one step with action `a`.
  virtual Vec3 predict_tcp(const Action& a) const = 0;
  /// d predict_tcp / d a, 3 × dim().
  virtual Eigen::MatrixXd jacobian(const Action& a) const = 0;
  /// Writes the gripper channel(s) of `a` for a closure in [0, 1] (0 open, 1 closed).
  virtual void set_gripper(Action& a, double closure) const = 0;
};

/// One task instance: owns its physics world. Not thread-safe; one instance per thread.
class Task {
 public:
  virtual ~Task();
  virtual const TaskSpec& spec() const = 0;
  /// Starts an episode. The same seed gives the same episode, bit for bit, on the same build.
  virtual Eigen::VectorXd reset(std::uint64_t seed) = 0;
  /// Applies one action (clipped to the action box). Never throws for bad physics: it reports
  /// physics_fault instead.
  virtual StepResult step(const Action& a) = 0;
  /// The current program-level state (ee = tool centre point).
  virtual State state() const = 0;
  virtual const ActionModel& action_model() const = 0;
  /// The physics world the task runs in, read by feedback (scene geometry, body poses, contacts);
  /// nullptr when the task has none. Valid for the task's lifetime; never step it from outside.
  virtual const PhysicsWorld* physics() const { return nullptr; }
};

/// A named list of a family's tasks, such as a benchmark's (Meta-World's MT10). Experiment files
/// select one with <task set="family/name"/>.
struct TaskSet {
  std::string name;                ///< without the family, e.g. "mt10"
  std::string doc;                 ///< one line
  std::vector<std::string> tasks;  ///< names of the family's tasks, in the set's order
};

/// A family of tasks in one shared library. Its tasks run code of that library, which the family
/// (a product of PluginHost::create) holds: keep it until its tasks are gone.
class TaskFamily : public Plugin {
 public:
  ~TaskFamily() override;
  virtual std::vector<std::string> task_names() const = 0;
  /// Throws lwm::Error for an unknown name (listing the known ones).
  virtual std::unique_ptr<Task> make_task(const std::string& name) const = 0;
  /// The family's named task sets; each lists only names task_names() has.
  virtual std::vector<TaskSet> task_sets() const { return {}; }
};

}  // namespace lwm
