#pragma once
// One Franka-Kitchen task (docs/kitchen.md, "Franka Kitchen's definitions"): the Panda in the
// shared kitchen scene, driven by 9-D joint velocities (JointVelocityController, 2 ms physics, 40
// substeps, 280 steps per element), the 59-D observation (robot qpos/qvel, element qpos/qvel),
// and one element to operate, or several in one episode (kitchen/multi, docs/kitchen.md,
// "Multi-stage task"). The tasks differ only by their Element rows (kitchen_family.cpp): which
// joints count, their goals (OBS_ELEMENT_GOALS), the point a program works with, and the texts.
// The control step and state() are ArmTask's (lwm/arm_task.hpp); the goals, reset noise and
// success bound are task_ranges.hpp's.
#include "task_ranges.hpp"

#include <lwm/arm_task.hpp>
#include <lwm/controllers.hpp>
#include <lwm/physics.hpp>
#include <lwm/task.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace lwm::kitchen {

/// What one task operates and when it is done.
struct Element {
  std::string name;                 ///< task name, e.g. "microwave"
  std::vector<std::string> joints;  ///< the joints whose error counts (empty: the kettle)
  std::vector<double> goals;        ///< OBS_ELEMENT_GOALS for those joints
  /// The point reported as State::obj: a site on the element (its pin, fin tip, lever tip,
  /// handle), or the kettle body's origin when `site` is empty.
  std::string site;
  std::vector<std::string> bodies;  ///< scene bodies the gripper works on (allowed contacts)
  std::string description, geometry;  ///< terse text, and what the detailed text adds
};

class KitchenTask final : public ArmTask {
 public:
  static constexpr int kHorizon = 280;
  static constexpr int kFrameSkip = 40;
  static constexpr double kTimestep = 0.002;
  static constexpr double kActionScale = 2.0;   ///< rad/s (m/s for fingers) at |a| = 1

  /// A single-element task: spec().name is the element's name.
  KitchenTask(const std::filesystem::path& assets, Element element);
  /// A multi-element task named `name`: the elements in order (at least one, no repeats), 280
  /// steps per element. Franka Kitchen's rule: each element pays 1 the first time it is done
  /// and then stays done; the episode succeeds, and ends, once all are done.
  KitchenTask(const std::filesystem::path& assets, const std::string& name, std::vector<Element> elements);
  ~KitchenTask() override;

  const TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t seed) override;

 private:
  /// One element as the task works with it: its row, its joint ids, its site and goal point.
  struct Part {
    Element element;
    std::vector<int> joints;
    int site = -1;
    Vec3 goal = Vec3::Zero();
  };

  void build(const std::filesystem::path& assets);
  /// L2 distance of part i's joints from their goals (the kettle: of its position from
  /// kKettleGoal); part i is done once error(i) < kSuccessError.
  double error(std::size_t i) const;
  Vec3 part_position(std::size_t i) const;
  /// The part the task works on now: the first not yet done (the last when all are); always 0
  /// for a single element.
  std::size_t current() const;
  /// State::obj and State::goal are the current part's.
  Vec3 object_position() const override;
  std::vector<StateElement> elements() const override;
  void couple_indicators();
  /// The indicator joints follow their knob or switch after every control step.
  void after_control_step(StepResult& r) override;
  /// The 59-D observation: robot qpos and qvel, element qpos and qvel.
  Eigen::VectorXd observe() override;
  /// One element: shaped reward on Meta-World's 0-10 scale, success once error(0) <
  /// kSuccessError. Several: Franka Kitchen's sparse reward (see the constructor).
  void evaluate(const Action& a, StepResult& r) override;
  void evaluate_multi(StepResult& r);

  std::string who_;  ///< "kitchen/<name>", for errors
  bool multi_ = false;
  std::vector<Part> parts_;
  /// Which parts are done in this episode: cleared by reset(), and a part once done stays done.
  /// Step results carry copies of it, never a reference.
  std::vector<bool> done_;
  TaskSpec spec_;
  SceneDesc scene_;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<Arm> arm_;
  std::unique_ptr<JointVelocityController> controller_;
  Eigen::VectorXd q_init_;
  std::vector<int> robot_joints_;   ///< arm joints, then fingers
  std::vector<int> object_joints_;  ///< all element joints of the scene, Franka Kitchen's order
  std::vector<std::pair<int, int>> indicators_;  ///< (driver, follower) joint ids
  int kettle_ = -1;
  double initial_error_ = 1.0;
};

}  // namespace lwm::kitchen
