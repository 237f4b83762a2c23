// door-lock (sawyer_door_lock_v3; docs/metaworld.md, "Meta-World's definitions"): turn the lock
// lever on a safe's door down until its tip is near the target below the lever's pin.
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <cmath>

namespace lwm::metaworld {

namespace {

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
    const double pressed = tolerance(to_target, 0.0, 0.005, kLeverLength);
    r.reward = 2.0 * hamacher_product(state().gripper, near) + 8.0 * pressed;
    r.success = to_target <= kDoorLock.success;
    r.info["obj_to_target"] = to_target;
    r.info["tcp_to_obj"] = tcp_to_obj;
    r.info["lock_angle"] = joint_position();
    r.info["near_object"] = near;
    r.info["in_place_reward"] = pressed;
  }

  static constexpr double kLeverLength = 0.1;  // Meta-World's _lock_length margin
  int lock_link_ = -1;
};

}  // namespace

std::unique_ptr<Task> make_door_lock(const FamilyOptions& family) {
  return std::make_unique<DoorLockTask>(family);
}

}  // namespace lwm::metaworld
