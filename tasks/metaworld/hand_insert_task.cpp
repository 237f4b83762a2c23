// hand-insert (sawyer_hand_insert_v3; docs/metaworld-definitions.md): carry the box
// to a hole in the table and put it in; the goal lies below the table surface, on the floor of the
// hole's pocket.
#include "reward_shaping.hpp"
#include "sawyer_grasp_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <algorithm>

namespace lwm::metaworld {

namespace {

class HandInsertTask final : public SawyerGraspTask {
 public:
  explicit HandInsertTask(const FamilyOptions& family) : SawyerGraspTask(family, make_config()) {
    describe(
        "Hand insert: grasp the box standing on the table, carry it to the hole in the table and "
        "put it into the hole, down onto the goal at the hole's bottom.",
        "Success: the box's centre is within " + fmt(kHandInsert.success) + " m of the goal. The "
        "box is a cube of half size 0.02 m (0.01 kg) standing on the table, drawn with " +
            fmt_ranges(kHandInsert.object, "xy") + ". The hole is a square pocket spanning "
            "x [-0.1, 0.1], y [0.74, 0.94] whose floor is 0.04 m below the table surface (z = "
            "-0.04); the goal, drawn with " + fmt_ranges(kHandInsert.goal, "xy") + " at least " +
            fmt(kHandInsert.apart) + " m from the box in x-y, is at z = " +
            fmt(kHandInsert.goal.lo.z()) + ", where the box's centre rests on that floor. ee may "
            "go down to z = -0.175, but only inside the hole: "
        "elsewhere the table stops the claws, which reach 0.015 m below ee. The claws close "
        "along y and hold by friction: close them with the pads around the box's middle (ee "
        "about 0.005 m above its centre) and let the grip settle before lifting.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "hand-insert";
    c.scene = "scenes/metaworld/hand-insert.xml";
    c.hand_box = {{-0.5, 0.40, -0.15}, {0.5, 1.0, 0.5}};
    c.goal_space = kHandInsert.goal;
    c.object = "box";
    c.object_floor_z = kPocketFloorZ;
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const auto [obj, goal] =
        uniform_apart(rng, kHandInsert.object, config().goal_space, kHandInsert.apart);
    place_body("box", obj);
    obj_init_ = obj;
    goal_ = goal;
  }

  void evaluate(const Action& a, StepResult& r) override {
    const Vec3 obj = object_position();
    const double to_goal = (obj - goal_).norm();
    const double tcp_to_obj = (obj - tcp()).norm();
    const double in_place =
        tolerance(to_goal, 0.0, kHandInsert.success, (obj_init_ - goal_).norm());
    const double grasp = gripper_caging_reward(a, obj, obj_init_, {.high_density = true});
    double reward = hamacher_product(grasp, in_place);
    if (tcp_to_obj < 0.02 && a[3] > 0) reward += 1.0 + 7.0 * in_place;
    if (to_goal < kHandInsert.success) reward = 10.0;
    r.reward = std::min(reward, 10.0);
    r.success = to_goal <= kHandInsert.success;
    r.info["obj_to_target"] = to_goal;
    r.info["tcp_to_obj"] = tcp_to_obj;
    report_grasp(r, grasp, in_place);
  }

  static constexpr double kPocketFloorZ = -0.04;
  Vec3 obj_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_hand_insert(const FamilyOptions& family) {
  return std::make_unique<HandInsertTask>(family);
}

}  // namespace lwm::metaworld
