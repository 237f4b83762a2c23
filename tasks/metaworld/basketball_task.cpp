// basketball (sawyer_basketball_v3; docs/metaworld-definitions.md): grasp the ball
// and bring it into the hoop's rim; the hoop stands at a place drawn per episode.
#include "reward_shaping.hpp"
#include "sawyer_grasp_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <algorithm>

namespace lwm::metaworld {

namespace {

class BasketballTask final : public SawyerGraspTask {
 public:
  explicit BasketballTask(const FamilyOptions& family) : SawyerGraspTask(family, make_config()) {
    goal_site_ = world().site_id("goal");
    allow_contact("basket_goal");
    describe(
        "Basketball: grasp the ball lying on the table, lift it and put it into the hoop's rim "
        "(the goal is the centre of the rim).",
        "Success: the ball's centre is within " + fmt(kBasketball.success) + " m of the goal. The "
        "ball is a sphere of radius 0.03 m (0.1 kg) resting on the table, drawn with " +
            fmt_ranges(kBasketball.object, "xy") + ". The hoop stands on the table at a point "
            "drawn with " + fmt_ranges(kBasketballHoop, "xy") + ", at least " +
            fmt(kBasketball.apart) + " m from the ball in x-y: a backboard 0.2 m wide (x), 0.01 m "
            "thick and "
        "spanning z [0.22, 0.36] on a post, and the rim, a horizontal ring of radius 0.05 m "
        "(0.09 m clear inside, its tube 0.01 m thick) whose centre, the goal, is 0.083 m in "
        "front of the board (-y) and 0.25 m above the table. The claws close along y and hold by "
        "friction: close them with ee at the ball's centre; the ball is 0.06 m wide, so the "
        "claws stop at a closure of about 0.28. The hand is bulky: above the claws its palm "
        "spans x +-0.025 m, y +-0.065 m from 0.035 to 0.105 m above ee, and the wrist rises "
        "above that; keep them clear of the rim and the board (over them, the held ball's "
        "bottom is 0.03 m below ee).");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "basketball";
    c.scene = "scenes/metaworld/basketball.xml";
    c.goal_space = kBasketball.goal;  // the rim over the hoop's range
    c.object = "ball";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const auto [ball, hoop] =
        uniform_apart(rng, kBasketball.object, kBasketballHoop, kBasketball.apart);
    place_body("basket_goal", hoop);
    place_body("ball", ball);
    obj_init_ = ball;
    goal_ = world().site_position(goal_site_);
  }

  void evaluate(const Action& a, StepResult& r) override {
    const Vec3 obj = object_position();
    const double to_goal = (obj - goal_).norm();
    // Meta-World aims the in-place term slightly above the rim.
    const Vec3 aim(goal_.x(), goal_.y(), 0.3);
    const double in_place =
        tolerance((obj - aim).norm(), 0.0, kInPlaceRadius, (aim - obj_init_).norm());
    const double tcp_to_obj = (obj - tcp()).norm();
    const CagingParams cp{.obj_radius = 0.025, .pad_success_thresh = 0.06, .high_density = true};
    double grasp = gripper_caging_reward(a, obj, obj_init_, cp);
    const bool held = tcp_to_obj < 0.035 && r.obs[3] > 0 && obj.z() - 0.01 > obj_init_.z();
    if (held) grasp = 1.0;
    double reward = hamacher_product(grasp, in_place);
    if (held) reward += 1.0 + 5.0 * in_place;
    if ((obj - aim).norm() < kInPlaceRadius) reward = 10.0;
    r.reward = std::min(reward, 10.0);
    r.success = to_goal <= kBasketball.success;
    r.info["obj_to_target"] = to_goal;
    r.info["tcp_to_obj"] = tcp_to_obj;
    report_grasp(r, grasp, in_place);
  }

  static constexpr double kInPlaceRadius = 0.08;
  int goal_site_ = -1;
  Vec3 obj_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_basketball(const FamilyOptions& family) {
  return std::make_unique<BasketballTask>(family);
}

}  // namespace lwm::metaworld
