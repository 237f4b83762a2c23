// box-close (sawyer_box_close_v3; docs/metaworld-definitions.md): pick the lid up
// by its handle and put it on the box; the box stands where the goal is drawn.
#include "reward_shaping.hpp"
#include "sawyer_grasp_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <algorithm>

namespace lwm::metaworld {

namespace {

class BoxCloseTask final : public SawyerGraspTask {
 public:
  explicit BoxCloseTask(const FamilyOptions& family) : SawyerGraspTask(family, make_config()) {
    goal_site_ = world().site_id("goal");
    handle_site_ = world().site_id("handle_grip");
    allow_contact("box");
    describe(
        "Box close: pick the lid lying on the table up by its handle, carry it to the open box "
        "and put it on the box (the goal is where the lid's reference point is when it closes "
        "the box).",
        "Success: obj, the middle of the lid's top face, is within " + fmt(kBoxClose.success) +
            " m of the goal. The lid is a plate 0.14 x 0.14 m and 0.02 m thick (0.2 kg) lying "
            "flat, obj drawn with " + fmt_ranges(kBoxClose.object, "xy") + " at z " +
            fmt(kBoxClose.object.lo.z()) + "; on it stands the handle, a bar 0.1 m long "
        "in x, 0.02 m thick in y and 0.04 m high, centred on obj. The box is 0.14 x 0.14 m "
        "outside with walls 0.01 m thick and 0.113 m high, centred under the goal, which is "
        "drawn with " + fmt_ranges(kBoxClose.goal, "xy") + " at z " + fmt(kBoxClose.goal.lo.z()) +
            ", at least " + fmt(kBoxClose.apart) + " m from the lid in x-y. Grip the handle with "
            "the claws (they close along y) with ee 0.02 m above obj, "
        "where the pads cover the bar and the claws' tips stay 5 mm above the plate; the 0.02 m "
        "bar stops the claws at a closure of about 0.78. A held lid's plate hangs 0.02-0.04 m "
        "below ee: carry it with ee above z 0.17 to clear the box's walls.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "box-close";
    c.scene = "scenes/metaworld/box-close.xml";
    c.goal_space = kBoxClose.goal;
    c.object = "top_link";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const auto [lid, goal] =
        uniform_apart(rng, kBoxClose.object, config().goal_space, kBoxClose.apart);
    place_body("box", Vec3(goal.x(), goal.y(), 0.0));
    place_body("top_link", lid);
    obj_init_ = lid;
    goal_ = world().site_position(goal_site_);
  }

  void evaluate(const Action& a, StepResult& r) override {
    const Vec3 obj = object_position();
    const Vec3 handle = world().site_position(handle_site_);
    const double to_goal = (obj - goal_).norm();
    // The lid counts as placed only when it lies flat: its normal's cosine to world up.
    const Eigen::Quaterniond q = object_orientation();
    const double upright = std::clamp((q * Vec3::UnitZ()).z(), 0.0, 1.0);
    const double in_place =
        tolerance(to_goal, 0.0, kBoxClose.success, (obj_init_ - goal_).norm());
    const CagingParams cp{.obj_radius = 0.02, .medium_density = true};
    const double grab = gripper_caging_reward(a, handle, obj_init_ + Vec3(0, 0, 0.02), cp);
    double reward = 2.0 * hamacher_product(grab, upright) + 8.0 * in_place * upright;
    r.success = to_goal < kBoxClose.success;
    if (r.success) reward = 10.0;
    r.reward = std::clamp(reward, 0.0, 10.0);
    r.info["obj_to_target"] = to_goal;
    r.info["upright"] = upright;
    report_grasp(r, grab, in_place);
  }

  int goal_site_ = -1, handle_site_ = -1;
  Vec3 obj_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_box_close(const FamilyOptions& family) {
  return std::make_unique<BoxCloseTask>(family);
}

}  // namespace lwm::metaworld
