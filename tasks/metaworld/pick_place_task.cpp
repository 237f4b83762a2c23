// pick-place (sawyer_pick_place_v3; docs/metaworld-definitions.md): grasp the puck
// on the table and bring it near a goal point in the air (ranges and radius: task_ranges.hpp). The
// grasp holds by pad friction alone.
#include "reward_shaping.hpp"
#include "sawyer_grasp_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

namespace lwm::metaworld {

namespace {

class PickPlaceTask final : public SawyerGraspTask {
 public:
  explicit PickPlaceTask(const FamilyOptions& family) : SawyerGraspTask(family, make_config()) {
    describe(
        "Pick and place: grasp the puck standing on the table, lift it and carry it to the goal "
        "position in the air, and hold it there.",
        "Success: the puck's centre is within " + fmt(kPickPlace.success) + " m of the goal. The "
        "puck is a cylinder of radius 0.02 m and height 0.04 m (centre 0.02 m above the table, "
        "0.75 kg), drawn with " + fmt_ranges(kPickPlace.object, "xy") + "; the goal with " +
            fmt_ranges(kPickPlace.goal, "xyz") + ", at least " + fmt(kPickPlace.apart) +
            " m from the puck in x-y. The claws close along y and hold by friction: close them "
            "with the pads around the puck's middle (ee about 0.005 m "
        "above the puck's centre) and let the grip settle before lifting.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "pick-place";
    c.scene = "scenes/metaworld/pick-place.xml";
    c.goal_space = kPickPlace.goal;
    c.object = "puck";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const auto [obj, goal] =
        uniform_apart(rng, kPickPlace.object, config().goal_space, kPickPlace.apart);
    place_body("puck", obj);
    obj_init_ = obj;
    goal_ = goal;
  }

  void evaluate(const Action& a, StepResult& r) override {
    const Vec3 obj = object_position();
    const double to_goal = (obj - goal_).norm();
    const double tcp_to_obj = (obj - tcp()).norm();
    const double in_place = tolerance(to_goal, 0.0, kTargetRadius, (obj_init_ - goal_).norm());
    const double grasp = gripper_caging_reward(a, obj, obj_init_, {.high_density = true});
    double reward = hamacher_product(grasp, in_place);
    const bool lifted = obj.z() - 0.01 > obj_init_.z();
    if (tcp_to_obj < 0.02 && r.obs[3] > 0 && lifted) reward += 1.0 + 5.0 * in_place;
    if (to_goal < kTargetRadius) reward = 10.0;
    r.reward = reward;
    r.success = to_goal <= kPickPlace.success;
    r.info["obj_to_target"] = to_goal;
    r.info["tcp_to_obj"] = tcp_to_obj;
    report_grasp(r, grasp, in_place);
  }

  static constexpr double kTargetRadius = 0.05;  // the reward's full marks
  Vec3 obj_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_pick_place(const FamilyOptions& family) {
  return std::make_unique<PickPlaceTask>(family);
}

}  // namespace lwm::metaworld
