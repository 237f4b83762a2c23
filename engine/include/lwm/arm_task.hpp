#pragma once
// ArmTask: the control step and the program-level state that every task with a robot arm in a
// PhysicsWorld shares (tasks/metaworld/sawyer_xyz_task.hpp, tasks/robosuite/panda_osc_task.hpp,
// tasks/kitchen/kitchen_task.hpp). A task builds its world, its Arm and its Controller (which is
// also its ActionModel, lwm/controllers.hpp), hands them to bind(), and supplies the hooks below;
// ArmTask implements step(), state(), action_model() and physics() on them.
//
// step(action), in this order:
//   1. Controller::run_step: non-finite entries of `action` become 0, the rest is clipped to
//      [-1, 1] and applied, and the world runs the controller's substeps with
//      after_physics_step() after each. An action of the wrong size throws lwm::Error naming the
//      task, before anything moves.
//   2. The step is counted: truncated is set once spec().horizon steps have run since the reset.
//   3. A world that is no longer healthy (PhysicsWorld::healthy) ends the step there:
//      physics_fault, the last good observation (of the previous step, or of the reset), no
//      reward, no success, no info.
//   4. Otherwise after_control_step(r), then r.obs = observe() (kept as the last good
//      observation), evaluate(clipped action, r), info["success"] (1 or 0, from r.success), and
//      the controller's own diagnostics (Controller::add_diagnostics).
// state(): ee = the arm's tool centre point, obj = object_position(), goal = goal_, gripper = the
// arm's measured closure, elements = elements().
#include <lwm/controllers.hpp>
#include <lwm/physics.hpp>
#include <lwm/task.hpp>

#include <string>
#include <vector>

namespace lwm {

class ArmTask : public Task {
 public:
  ~ArmTask() override;

  StepResult step(const Action& action) final;
  State state() const final;
  const ActionModel& action_model() const final;
  const PhysicsWorld* physics() const final { return world_; }

 protected:
  ArmTask();
  /// Binds the world, the arm in it and the controller that drives that arm; `task` names the
  /// task in errors (e.g. "metaworld/reach"). Call once, from the constructor, after spec() is
  /// complete: the last good observation starts as zeros of spec()'s observation size. All three
  /// must stay at their addresses for the task's lifetime (a world may be rebuilt in place).
  void bind(PhysicsWorld& world, Arm& arm, Controller& controller, std::string task);
  /// Ends a reset(): no step counted yet, and the last good observation is observe()'s, which it
  /// returns.
  Eigen::VectorXd begin_episode();

  /// After each physics step of a control step (e.g. a latch that lets go at once).
  virtual void after_physics_step() {}
  /// After a healthy control step, before the observation (e.g. moving a dynamic obstacle,
  /// coupling indicator joints to their drivers); may add to r.info.
  virtual void after_control_step(StepResult& r) {}
  /// The observation now, spec().obs_low.size() values; may advance a frame history.
  virtual Eigen::VectorXd observe() = 0;
  /// Reward, success and the task's diagnostics after a healthy step; `a` is the clipped action.
  virtual void evaluate(const Action& a, StepResult& r) = 0;
  /// State::obj: the point the task's program works with.
  virtual Vec3 object_position() const = 0;
  /// State::elements: a task with several parts lists them all (lwm/state.hpp); others none.
  virtual std::vector<StateElement> elements() const { return {}; }

  /// State::goal; the task sets it on every reset.
  Vec3 goal_ = Vec3::Zero();

 private:
  PhysicsWorld* world_ = nullptr;
  Arm* arm_ = nullptr;
  Controller* controller_ = nullptr;
  std::string task_;
  int steps_ = 0;
  Eigen::VectorXd last_obs_;
};

}  // namespace lwm
