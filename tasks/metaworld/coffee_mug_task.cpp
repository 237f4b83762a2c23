// coffee-push, coffee-pull (sawyer_coffee_push_v3, sawyer_coffee_pull_v3;
// docs/metaworld-definitions.md): slide the mug over the table to under the coffee machine's spout,
// or out from under it to a goal in front of the machine. The object is the mug's centre of mass
// (the scene's site "mug_com"); ranges, the machine's place and the radius: task_ranges.hpp; the
// machine and the mug: assets/scenes/metaworld/coffee_machine.xml.
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/error.hpp>
#include <lwm/text.hpp>

#include <string>
#include <tuple>

namespace lwm::metaworld {

namespace {

class CoffeeMugTask final : public SawyerGraspTask {
 public:
  /// `push`: coffee-push (the goal under the spout); else coffee-pull (the mug starts there).
  CoffeeMugTask(const FamilyOptions& family, bool push)
      : SawyerGraspTask(family, make_config(push)), push_(push), r_(push ? kCoffeePush : kCoffeePull) {
    com_ = world().site_id("mug_com");
    if (com_ < 0) throw Error("metaworld/" + config().name + ": scene lacks site 'mug_com'");
    const std::string under = "the spot under the spout, machine - " + fmt(kCoffeeMachineFromSpout);
    describe(
        push ? "Coffee push: slide the mug standing on the table to under the coffee machine's "
               "spout; goal is the spot on the table under the spout."
             : "Coffee pull: slide the mug standing under the coffee machine's spout out, towards "
               "the robot, to the goal on the table.",
        "The mug (its origin the middle of its bottom) is drawn with " +
            fmt_ranges(r_.object, "xy") + " and the goal, on the table, with " +
            fmt_ranges(r_.goal, "xy") + ", at least " + fmt(r_.apart) + " m apart in x-y. The "
            "coffee machine (0.2 m wide, 0.196 m deep, 0.37 m tall) stands with its centre at " +
            (push ? "goal" : "the mug's start") + " + " + fmt(kCoffeeMachineFromSpout) + ", so " +
            (push ? "goal" : "the mug") + " is " + under + "; its spout, a cylinder of radius "
            "0.016 m, hangs 0.079 m behind that spot from 0.111 m up; its head overhangs the "
            "spot from 0.23 m up, the button (a cylinder along y of radius 0.032 m, 0.3 m up) "
            "right above it: with ee over the spot keep ee below 0.085 m, since the wrist rises "
            "to 0.18 m above ee. The mug is a cup of radius 0.028 m and 0.066 m tall (0.1 kg) with a "
            "small handle on its +x side; obj is its centre of mass, origin + " +
            fmt(kCoffeeMugCom) + ". Success: |obj - goal| <= " + fmt(r_.success) +
            " (the goal is on the table, so obj within about 0.06 m of it in x-y). The claws close "
            "along y: open around the cup's middle (ee 0.04 m above the mug's origin, the palm "
            "then just above the cup's rim) they hold it by friction; the palm reaches 0.065 m "
            "ahead of ee, so with the cup held it meets the spout once the mug is within 0.014 m "
            "of the spot under it: there, hold the cup 0.01 m behind its middle, or stop short." +
            std::string(kGripperShape));
  }

 private:
  static TaskConfig make_config(bool push) {
    TaskConfig c;
    c.name = push ? "coffee-push" : "coffee-pull";
    c.scene = push ? "scenes/metaworld/coffee-push.xml" : "scenes/metaworld/coffee-pull.xml";
    c.hand_init = {0.0, 0.4, 0.2};
    c.goal_space = push ? kCoffeePush.goal : kCoffeePull.goal;
    c.object = "mug";  // observation 7:11 is the mug's orientation
    return c;
  }

  Vec3 object_position() const override { return world().site_position(com_); }

  void reset_model(std::mt19937_64& rng) override {
    Vec3 mug;
    std::tie(mug, goal_) = uniform_apart(rng, r_.object, r_.goal, r_.apart);
    place_body("coffee_machine", (push_ ? goal_ : mug) + kCoffeeMachineFromSpout);
    place_body("mug", mug);
    obj_init_ = object_position();
  }

  void evaluate(const Action& a, StepResult& r) override {
    // Meta-World's coffee push and pull reward: the Hamacher product of the medium-density
    // caging term and the mug's progress (x and y counted twice, long-tailed within 0.05 m),
    // plus 1 + 5 times the progress with the tcp within 0.04 m of obj and the gripper not shut;
    // 10 within 0.05 m, weighted.
    const Vec3 obj = object_position();
    const double to_target = (obj - goal_).norm();
    const double weighted = (obj - goal_).cwiseProduct(kCoffeeMugScale).norm();
    const double in_place =
        tolerance(weighted, 0.0, 0.05, (obj_init_ - goal_).cwiseProduct(kCoffeeMugScale).norm());
    const double tcp_to_obj = (obj - tcp()).norm();
    const double grasp = gripper_caging_reward(
        a, obj, obj_init_,
        {.obj_radius = 0.02, .pad_success_thresh = 0.05, .object_reach_radius = 0.04,
         .xz_thresh = 0.05, .desired_gripper_effort = 0.7, .medium_density = true});
    double reward = hamacher_product(grasp, in_place);
    if (tcp_to_obj < 0.04 && r.obs[3] > 0) reward += 1.0 + 5.0 * in_place;
    r.success = to_target <= r_.success;
    r.reward = weighted < 0.05 ? 10.0 : reward;
    r.info["obj_to_target"] = to_target;
    r.info["tcp_to_obj"] = tcp_to_obj;
    r.info["near_object"] = tcp_to_obj <= 0.03 ? 1.0 : 0.0;
    report_grasp(r, grasp, in_place);
  }

  bool push_;
  const DrawnRanges& r_;
  int com_ = -1;
  Vec3 obj_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_coffee_push(const FamilyOptions& family) {
  return std::make_unique<CoffeeMugTask>(family, true);
}

std::unique_ptr<Task> make_coffee_pull(const FamilyOptions& family) {
  return std::make_unique<CoffeeMugTask>(family, false);
}

}  // namespace lwm::metaworld
