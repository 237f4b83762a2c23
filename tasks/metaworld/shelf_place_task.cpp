// shelf-place (sawyer_shelf_place_v3; docs/metaworld-definitions.md): grasp the
// block on the table and put it on the shelf's middle board, near a goal there (ranges, the
// shelf's place and the radius: task_ranges.hpp; the shelf: assets/scenes/metaworld/shelf-place.xml).
// The grasp holds by pad friction alone.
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

class ShelfPlaceTask final : public SawyerGraspTask {
 public:
  explicit ShelfPlaceTask(const FamilyOptions& family) : SawyerGraspTask(family, make_config()) {
    describe(
        "Shelf place: grasp the block standing on the table and put it on the shelf's middle "
        "board, at the goal.",
        "Success: the block's centre within " + fmt(kShelfPlace.success) + " m of the goal. The "
        "block is a cube of half size 0.02 m (0.01 kg) drawn with " +
            fmt_ranges(kShelfPlace.object, "xy") + "; the goal with " +
            fmt_ranges(kShelfPlace.goal, "xyz") + ", at least " + fmt(kShelfPlace.apart) +
            " m from the block in x-y. The shelf stands on the table under the goal, open towards "
            "-y (the robot): side walls at goal x +-0.11 (inside +-0.1) and a back wall from goal y "
            "+ 0.08, up to z 0.31; the middle board's top at z 0.25, its front edge 0.11 m in "
            "front of goal. A block resting on the middle board has its centre "
            "0.03 m below goal. The claws close along y and hold by friction: close them with the "
            "pads around the block's middle (ee about 0.005 m above its centre), lift it with its "
            "bottom clear of the board (ee z 0.3 or more) and carry it in from the front.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "shelf-place";
    c.scene = "scenes/metaworld/shelf-place.xml";
    c.goal_space = kShelfPlace.goal;
    c.object = "block";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    std::tie(obj_init_, goal_) =
        uniform_apart(rng, kShelfPlace.object, kShelfPlace.goal, kShelfPlace.apart);
    place_body("shelf", goal_ - kShelfGoal);
    place_body("block", obj_init_);
  }

  void evaluate(const Action& a, StepResult& r) override {
    // Meta-World's shelf reward: the Hamacher product of the caging term and the block near the
    // goal (long-tailed within 0.05 m); the progress is cut down below the board's height in
    // front of the shelf and zeroed behind the goal; with the tcp at the lifted block and the
    // gripper not shut, add 1 + 5 times the progress; 10 within 0.05 m.
    const Vec3 obj = object_position();
    const double to_goal = (obj - goal_).norm();
    const double tcp_to_obj = (obj - tcp()).norm();
    double in_place = tolerance(to_goal, 0.0, 0.05, (obj_init_ - goal_).norm());
    const double grasp = gripper_caging_reward(a, obj, obj_init_, {.obj_radius = 0.02, .xz_thresh = 0.01});
    const double reward_radius = 0.05;
    const bool low = obj.z() > 0.0 && obj.z() < 0.24 && std::abs(obj.x() - goal_.x()) < 0.15;
    const double front = goal_.y() - 3.0 * reward_radius;
    if (low && obj.y() > front && obj.y() < goal_.y()) {
      const double loss = hamacher_product((obj.y() - front) / (3.0 * reward_radius), (0.24 - obj.z()) / 0.24);
      in_place = std::clamp(in_place - loss, 0.0, 1.0);
    }
    if (low && obj.y() > goal_.y()) in_place = 0.0;
    double reward = hamacher_product(grasp, in_place);
    if (tcp_to_obj < 0.025 && r.obs[3] > 0 && obj.z() - 0.01 > obj_init_.z())
      reward += 1.0 + 5.0 * in_place;
    r.success = to_goal <= kShelfPlace.success;
    r.reward = to_goal < reward_radius ? 10.0 : reward;
    r.info["obj_to_target"] = to_goal;
    r.info["tcp_to_obj"] = tcp_to_obj;
    r.info["near_object"] = tcp_to_obj <= 0.03 ? 1.0 : 0.0;
    report_grasp(r, grasp, in_place);
  }

  Vec3 obj_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_shelf_place(const FamilyOptions& family) {
  return std::make_unique<ShelfPlaceTask>(family);
}

}  // namespace lwm::metaworld
