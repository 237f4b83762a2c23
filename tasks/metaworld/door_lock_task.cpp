// door-lock, door-unlock (sawyer_door_lock_v3, sawyer_door_unlock_v3;
// docs/metaworld-definitions.md): turn the lock lever on a safe's door down until its tip is near
// the target below the lever's pin, or, starting turned down, back up until it points +x again
// (ranges, pins, goals and thresholds: task_ranges.hpp; the safe: assets/scenes/metaworld/safe.xml).
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <cmath>
#include <string>

namespace lwm::metaworld {

namespace {

constexpr double kLockLength = 0.1;  // Meta-World's _lock_length, a reward margin

class DoorLockTask final : public SawyerFixtureTask {
 public:
  explicit DoorLockTask(const FamilyOptions& family)
      : SawyerFixtureTask(family, make_config(), "door", "lock", "lockStartLock") {
    lock_link_ = world().body_id("lock_link");
    describe(
        "Door lock: turn the lock lever on the safe's door down, from pointing sideways (+x) to "
        "pointing down. obj is a point near the lever's tip; goal is the point below the lever's pin "
        "whose height the tip must come down to.",
        std::string(
            "The safe (0.44 m wide, 0.3 m tall, standing on the table) has its centre drawn with " +
            fmt_ranges(kDoorLock.fixture, "xy") + ", z = " + fmt(kDoorLock.fixture.lo.z()) +
            "; its door does not move and its front is at centre y - 0.11. The lever turns about a "
            "pin along y at pin = centre + (0, -0.185, -0.01), 0.075 m in front of the door; it "
            "reaches 0.12 m out from the pin along +x (and 0.01 m behind it), is 0.03 m wide in y "
            "and 0.02 m thick, and turns by up to 1.57 rad, its tip going down then towards -x; it "
            "stays where it is left. The pin itself is a rod of radius 0.006 m from the lever back "
            "to the door. obj is the lever's top front edge 0.09 m from the pin: pin + (0.09, "
            "-0.015, 0.01) at the start. goal = pin + "
            "" +
            fmt(kDoorLockGoal) + ". Success: |goal z - obj z| <= " + fmt(kDoorLock.success) +
            ", i.e. the lever turned by about 1.2 rad or more. Push the lever down with the closed "
            "claws: from above, lower them onto the lever's top at about pin x + 0.04 (the palm "
            "then stays clear of the pin) "
            "and keep going down until ee is about 0.08 m below the pin.") + kGripperShape);
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "door-lock";
    c.scene = "scenes/metaworld/door-lock.xml";
    c.hand_box = {{-0.5, 0.40, -0.15}, {0.5, 1.0, 0.5}};
    c.goal_space = c.hand_box;  // as Meta-World declares it
    c.object = "lock_link";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    place_fixture(uniform(rng, kDoorLock.fixture.lo, kDoorLock.fixture.hi));
    goal_ = world().body_pose(lock_link_).pos + kDoorLockGoal;
  }

  void evaluate(const Action&, StepResult& r) override {
    // Meta-World's door-lock reward: 2 for the gripper at the lever (x counts a quarter, z a
    // half), 8 for how far the lever's tip has come down to the target; no override on success.
    const Vec3 obj = object_position();
    const Vec3 scale(0.25, 1.0, 0.5);
    const double tcp_to_obj = (obj - tcp()).cwiseProduct(scale).norm();
    const double tcp_to_obj_init = (object_init() - init_tcp()).cwiseProduct(scale).norm();
    const double to_target = std::abs(goal_.z() - obj.z());
    const double near = tolerance(tcp_to_obj, 0.0, 0.01, tcp_to_obj_init);
    const double pressed = tolerance(to_target, 0.0, 0.005, kLockLength);
    r.reward = 2.0 * hamacher_product(state().gripper, near) + 8.0 * pressed;
    r.success = to_target <= kDoorLock.success;
    r.info["obj_to_target"] = to_target;
    r.info["tcp_to_obj"] = tcp_to_obj;
    r.info["lock_angle"] = joint_position();
    r.info["near_object"] = near;
    r.info["in_place_reward"] = pressed;
  }

  int lock_link_ = -1;
};

class DoorUnlockTask final : public SawyerFixtureTask {
 public:
  explicit DoorUnlockTask(const FamilyOptions& family)
      : SawyerFixtureTask(family, make_config(), "door", "lock", "lockStartUnlock") {
    lock_link_ = world().body_id("lock_link");
    describe(
        "Door unlock: the lock lever on the safe's door points down; turn it back up until it "
        "points sideways (+x). obj is a point near the lever's tip; goal is the point beside the "
        "lever's pin that the tip must come out to in x.",
        "The safe (0.44 m wide, 0.3 m tall, standing on the table) has its centre drawn with " +
            fmt_ranges(kDoorUnlock.fixture, "xy") + ", z = " + fmt(kDoorUnlock.fixture.lo.z()) +
            "; its door does not move and its front is at centre y - 0.11. The lever turns about a "
            "pin along y at pin = centre + " + fmt(kDoorUnlockPin) + ", 0.075 m in front of the "
            "door; it is 0.12 m long, 0.03 m wide in y and 0.02 m thick, and turns by up to "
            "1.57 rad: at first it hangs straight down from the pin, and turned back up by that "
            "much it points +x; it stays where it is left. The pin itself is a rod of radius "
            "0.006 m from the lever back to the door. obj is the lever's front edge 0.09 m from "
            "the pin, on its -x side while it hangs: pin + (-0.01, -0.015, -0.09) at the start. "
            "goal = pin + " + fmt(kDoorUnlockGoal) + ". Success: |goal x - obj x| <= " +
            fmt(kDoorUnlock.success) + ", i.e. the lever within about 0.37 rad of pointing +x. "
            "Push it with the palm's upper +x edge (ee + (0.025, 0, 0.105)): ee 0.052 m in front of "
            "the pin in y, so that the back of the palm's top is under the lever and the wrist "
            "(radius 0.035 m round ee's axis) in front of it; start beside the hanging lever 0.08 m "
            "below the pin and carry that edge round the circle about the pin as the lever turns "
            "up." +
            std::string(kGripperShape));
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "door-unlock";
    c.scene = "scenes/metaworld/door-unlock.xml";
    // 0.07 m higher than Meta-World's start: the open claws would overlap the hanging lever's top
    // for safes near x 0 (docs/metaworld-tasks.md).
    c.hand_init = {0.0, 0.6, 0.27};
    c.hand_box = {{-0.5, 0.40, -0.15}, {0.5, 1.0, 0.5}};
    c.goal_space = kDoorUnlockGoalSpace;
    c.object = "lock_link";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    place_fixture(uniform(rng, kDoorUnlock.fixture.lo, kDoorUnlock.fixture.hi), kDoorUnlockStart);
    goal_ = world().body_pose(lock_link_).pos + kDoorUnlockGoal;
  }

  void evaluate(const Action&, StepResult& r) override {
    // Meta-World's door-unlock reward: 2 for the hand's "shoulder" (hand + (0, 0.055, 0.07)) at
    // obj (x counting a quarter, z a half; within 0.02 m) plus 8 for obj's progress towards the
    // goal in x (within 5 mm), both long-tailed; no success bonus.
    const Vec3 obj = object_position();
    const Vec3 offset(0.0, 0.055, 0.07), scale(0.25, 1.0, 0.5);
    const double shoulder = (hand() + offset - obj).cwiseProduct(scale).norm();
    const double shoulder_init = (init_tcp() + offset - object_init()).cwiseProduct(scale).norm();
    const double ready = tolerance(shoulder, 0.0, 0.02, shoulder_init);
    const double to_target = std::abs(goal_.x() - obj.x());
    const double pushed = tolerance(to_target, 0.0, 0.005, kLockLength);
    r.reward = 2.0 * ready + 8.0 * pushed;
    r.success = to_target <= kDoorUnlock.success;
    r.info["obj_to_target"] = to_target;
    r.info["lock_angle"] = joint_position();
    r.info["near_object"] = (obj - tcp()).norm() <= 0.05 ? 1.0 : 0.0;
    r.info["in_place_reward"] = pushed;
  }

  int lock_link_ = -1;
};

}  // namespace

std::unique_ptr<Task> make_door_lock(const FamilyOptions& family) {
  return std::make_unique<DoorLockTask>(family);
}

std::unique_ptr<Task> make_door_unlock(const FamilyOptions& family) {
  return std::make_unique<DoorUnlockTask>(family);
}

}  // namespace lwm::metaworld
