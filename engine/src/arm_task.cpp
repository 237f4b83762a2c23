// The control step and state shared by the arm tasks (lwm/arm_task.hpp).
#include <lwm/arm_task.hpp>
#include <lwm/demand.hpp>

#include <utility>

namespace lwm {

ArmTask::ArmTask() = default;
ArmTask::~ArmTask() = default;

void ArmTask::bind(PhysicsWorld& world, Arm& arm, Controller& controller, std::string task) {
  LWM_DEMAND(world_ == nullptr);        // bound once
  LWM_DEMAND(&arm.world() == &world);   // the arm stands in that world
  LWM_DEMAND(spec().horizon > 0);
  world_ = &world;
  arm_ = &arm;
  controller_ = &controller;
  task_ = std::move(task);
  last_obs_ = Eigen::VectorXd::Zero(spec().obs_low.size());
}

Eigen::VectorXd ArmTask::begin_episode() {
  LWM_DEMAND(world_ != nullptr);
  steps_ = 0;
  last_obs_ = observe();
  LWM_DEMAND(last_obs_.size() == spec().obs_low.size());
  return last_obs_;
}

StepResult ArmTask::step(const Action& action) {
  LWM_DEMAND(world_ != nullptr);
  const Action a = controller_->run_step(*world_, action, task_, [this] { after_physics_step(); });
  ++steps_;
  StepResult r;
  r.truncated = steps_ >= spec().horizon;
  if (!world_->healthy()) {
    r.physics_fault = true;
    r.obs = last_obs_;  // the world holds NaNs or runaway values; keep the last good frame
    return r;
  }
  after_control_step(r);
  r.obs = observe();
  LWM_DEMAND(r.obs.size() == spec().obs_low.size());
  last_obs_ = r.obs;
  evaluate(a, r);
  r.info["success"] = r.success ? 1.0 : 0.0;
  controller_->add_diagnostics(r.info);
  return r;
}

State ArmTask::state() const {
  LWM_DEMAND(arm_ != nullptr);
  State s;
  s.ee = arm_->tcp_position();
  s.obj = object_position();
  s.goal = goal_;
  s.gripper = arm_->closure();
  s.elements = elements();
  return s;
}

const ActionModel& ArmTask::action_model() const {
  LWM_DEMAND(controller_ != nullptr);
  return *controller_;
}

}  // namespace lwm
