// pick-place-wall (sawyer_pick_place_wall_v3; docs/metaworld-definitions.md):
// pick-place with a wall between the puck and the goal; the puck has to be carried over it.
#include "reward_shaping.hpp"
#include "sawyer_grasp_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <algorithm>

namespace lwm::metaworld {

namespace {

class PickPlaceWallTask final : public SawyerGraspTask {
 public:
  explicit PickPlaceWallTask(const FamilyOptions& family)
      : SawyerGraspTask(family, make_config()) {
    describe(
        "Pick and place over a wall: grasp the puck standing on the table, lift it over the wall "
        "that stands between it and the goal, carry it to the goal position in the air and hold "
        "it there.",
        "Success: the puck's centre is within " + fmt(kPickPlaceWall.success) + " m of the goal. "
        "The puck is a cylinder of radius 0.02 m and height 0.04 m (centre 0.02 m above the table, "
        "0.75 kg), drawn with " + fmt_ranges(kPickPlaceWall.object, "xy") + "; the goal with " +
            fmt_ranges(kPickPlaceWall.goal, "xyz") + ". The wall is a box spanning x [-0.02, "
            "0.22], y [0.74, 0.76], z [0, 0.12]: "
        "the gripper and the held puck (which hangs about 0.025 m below ee) must pass above "
        "z = 0.12 between y 0.74 and 0.76 or go round its ends. The claws close along y and hold "
        "by friction: close them with the pads around the puck's middle (ee about 0.005 m above "
        "the puck's centre) and let the grip settle before lifting.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "pick-place-wall";
    c.scene = "scenes/metaworld/pick-place-wall.xml";
    c.goal_space = kPickPlaceWall.goal;
    c.object = "puck";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const auto [obj, goal] =
        uniform_apart(rng, kPickPlaceWall.object, config().goal_space, kPickPlaceWall.apart);
    place_body("puck", obj);
    obj_init_ = obj;
    goal_ = goal;
  }

  void evaluate(const Action& a, StepResult& r) override {
    const Vec3 obj = object_position();
    const double to_goal = (obj - goal_).norm();
    const double tcp_to_obj = (obj - tcp()).norm();
    // Two stages, as Meta-World shapes this task: first to a point over the wall, then on to
    // the goal.
    const Vec3 over_wall(goal_.x(), 0.77, 0.25);
    const double in_place_1 =
        tolerance((obj - over_wall).norm(), 0.0, kTargetRadius, (obj_init_ - over_wall).norm());
    const double in_place_2 = tolerance(to_goal, 0.0, kTargetRadius, (over_wall - goal_).norm());
    const double grasp = gripper_caging_reward(a, obj, obj_init_, {.high_density = true});
    const double grasped_in_place = hamacher_product(grasp, in_place_1);
    double reward = grasped_in_place;
    const bool lifted = obj.z() - 0.015 > obj_init_.z();
    if (tcp_to_obj < 0.02 && r.obs[3] > 0 && lifted) {
      reward = 1.0 + grasped_in_place + 5.0 * in_place_1;
      if (obj.y() > 0.75) reward = 1.0 + grasped_in_place + 2.0 + 6.0 * in_place_2;
    }
    if (to_goal < kTargetRadius) reward = 10.0;
    r.reward = std::min(reward, 10.0);
    r.success = to_goal <= kPickPlaceWall.success;
    r.info["obj_to_target"] = to_goal;
    r.info["tcp_to_obj"] = tcp_to_obj;
    report_grasp(r, grasp, in_place_2);
  }

  static constexpr double kTargetRadius = 0.05;  // the reward's full marks
  Vec3 obj_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_pick_place_wall(const FamilyOptions& family) {
  return std::make_unique<PickPlaceWallTask>(family);
}

}  // namespace lwm::metaworld
