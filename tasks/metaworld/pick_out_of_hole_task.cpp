// pick-out-of-hole (sawyer_pick_out_of_hole_v3; docs/metaworld-definitions.md):
// a light puck stands on the floor of a hole in a raised layer on the table; grasp it, lift it out
// and bring it to a goal in the air (ranges and radius: task_ranges.hpp; the layer and the hole:
// assets/scenes/metaworld/pick-out-of-hole.xml). The grasp holds by pad friction alone.
#include "reward_shaping.hpp"
#include "sawyer_grasp_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace lwm::metaworld {

namespace {

class PickOutOfHoleTask final : public SawyerGraspTask {
 public:
  explicit PickOutOfHoleTask(const FamilyOptions& family) : SawyerGraspTask(family, make_config()) {
    describe(
        "Pick out of hole: the puck stands at the bottom of a square hole in a raised layer on the "
        "table; grasp it, lift it out and carry it to the goal position in the air.",
        "Success: the puck's centre within " + fmt(kPickOutOfHole.success) + " m of the goal. A "
        "layer " + fmt(kRaisedLayer) + " m thick lies on the table (its top z = " +
            fmt(kRaisedLayer) + ") with a square hole 0.3 x 0.3 m centred at (0, 0.8) down to the "
            "table (x [-0.15, 0.15], y [0.65, 0.95]). The puck, a cylinder of radius 0.02 m and "
            "height 0.04 m (0.01 kg), stands on the hole's floor at " +
            fmt(kPickOutOfHole.object.lo) + "; the goal is drawn with " +
            fmt_ranges(kPickOutOfHole.goal, "xyz") + ". The claws close along y and hold by "
            "friction: close them with the pads around the puck's middle (ee about 0.005 m above "
            "its centre), let the grip settle, and lift straight up out of the hole before "
            "carrying it.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "pick-out-of-hole";
    c.scene = "scenes/metaworld/pick-out-of-hole.xml";
    c.hand_box = {{-0.5, 0.40, -0.05}, {0.5, 1.0, 0.5}};
    c.goal_space = kPickOutOfHole.goal;
    c.object = "puck";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    std::tie(obj_init_, goal_) =
        uniform_apart(rng, kPickOutOfHole.object, kPickOutOfHole.goal, kPickOutOfHole.apart);
    place_body("puck", obj_init_);
  }

  void evaluate(const Action& a, StepResult& r) override {
    // Meta-World's pick-out-of-hole reward: the Hamacher product of the high-density caging term
    // and the puck near the goal (long-tailed within 0.02 m); with the puck grasped and lifted,
    // add 1 + 5 times that progress joined with the hand above a funnel-shaped floor round the
    // hole; 10 within 0.05 m.
    const Vec3 obj = object_position(), t = tcp();
    const double to_goal = (obj - goal_).norm();
    const double tcp_to_obj = (obj - t).norm();
    const double radius = (t.head<2>() - obj_init_.head<2>()).norm();
    const double floor = radius <= 0.03 ? 0.0 : 0.015 * std::log(radius - 0.03) + 0.15;
    const double above_floor =
        t.z() >= floor ? 1.0 : tolerance(std::max(floor - t.z(), 0.0), 0.0, 0.01, 0.02);
    const double grasp = gripper_caging_reward(
        a, obj, obj_init_,
        {.obj_radius = 0.015, .pad_success_thresh = 0.02, .object_reach_radius = 0.01,
         .xz_thresh = 0.03, .desired_gripper_effort = 0.1, .high_density = true});
    const double in_place = tolerance(to_goal, 0.0, 0.02, (obj_init_ - goal_).norm());
    double reward = hamacher_product(grasp, in_place);
    const bool grasped = tcp_to_obj < 0.04 && obj.z() - 0.02 > obj_init_.z() && r.obs[3] >= 0.33;
    if (grasped) reward += 1.0 + 5.0 * hamacher_product(in_place, above_floor);
    r.success = to_goal <= kPickOutOfHole.success;
    r.reward = to_goal < 0.05 ? 10.0 : reward;
    r.info["obj_to_target"] = to_goal;
    r.info["tcp_to_obj"] = tcp_to_obj;
    r.info["near_object"] = tcp_to_obj <= 0.03 ? 1.0 : 0.0;
    r.info["grasp_success"] = grasped ? 1.0 : 0.0;
    report_grasp(r, grasp, in_place);
  }

  Vec3 obj_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_pick_out_of_hole(const FamilyOptions& family) {
  return std::make_unique<PickOutOfHoleTask>(family);
}

}  // namespace lwm::metaworld
