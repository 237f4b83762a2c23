// door-open (sawyer_door_v3; docs/metaworld-definitions.md): swing a safe's door
// open by its handle until the handle is near the target to the robot's left.
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <cmath>

namespace lwm::metaworld {

namespace {

class DoorOpenTask final : public SawyerFixtureTask {
 public:
  explicit DoorOpenTask(const FamilyOptions& family)
      : SawyerFixtureTask(family, make_config(), "door", "door", "handle") {
    door_link_ = world().body_id("door_link");
    describe(
        "Door open: pull the safe's door open by its handle, swinging it towards the robot and "
        "to the left (-x) through about a quarter turn. obj is the door's handle; goal is the point "
        "the handle must come near in x.",
        std::string(
            "The safe (0.44 m wide, 0.2 m deep, 0.3 m tall, standing on the table) has its centre "
            "drawn with " + fmt_ranges(kDoorOpen.fixture, "xy") + ", z = " +
            fmt(kDoorOpen.fixture.lo.z()) + "; goal = centre + " + fmt(kDoorOpenGoal) + ". The "
            "door hangs on a vertical hinge at centre + (-0.185, -0.1, 0), i.e. at goal + (0.115, "
            "0.35, 0); it opens by turning about that hinge with its free edge (0.365 m from the "
            "hinge) moving towards -y, then -x (-2 rad at most). obj is the handle, at hinge + "
            "(0.3, -0.08, 0) when closed: an L of a post 0.14 m out from the panel (towards -y) "
            "and a horizontal bar (radius 0.012 m) along the panel at hinge + "
            "(0.28 .. 0.36, -0.15, 0). Success: |obj x - goal x| <= " + fmt(kDoorOpen.success) +
            ", which needs the door turned by about 1.45 rad or more. Hook the closed claws into "
            "the gap between the bar and the panel, e.g. lower them from above to hinge + (0.33, "
            "-0.1, -0.005) (the palm then passes over the bar and stays 2.5 cm off the panel), and "
            "move them along the "
            "circle about the hinge on which that point turns as the door opens.") + kGripperShape);
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "door-open";
    c.scene = "scenes/metaworld/door-open.xml";
    c.goal_space = kDoorOpenGoalSpace;
    c.object = "door_link";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const Vec3 door = uniform(rng, kDoorOpen.fixture.lo, kDoorOpen.fixture.hi);
    place_fixture(door);
    goal_ = door + kDoorOpenGoal;
  }

  void evaluate(const Action&, StepResult& r) override {
    // Meta-World's door reward in spirit: 2 for the closed claws in the gap between handle bar and
    // panel, 8 for how far the handle has come towards the target in x; 10 on success.
    const Vec3 handle = object_position();
    const Vec3 hook = world().body_pose(door_link_).iso() * kHook;
    const double tcp_to_hook = (tcp() - hook).norm();
    const double ready = tolerance(tcp_to_hook, 0.0, 0.02, 0.5);
    const double to_target = std::abs(handle.x() - goal_.x());
    const double opened =
        tolerance(to_target, 0.0, kDoorOpen.success, std::abs(object_init().x() - goal_.x()));
    r.success = to_target <= kDoorOpen.success;
    r.reward = r.success ? 10.0 : 2.0 * hamacher_product(ready, state().gripper) + 8.0 * opened;
    r.info["obj_to_target"] = to_target;
    r.info["tcp_to_hook"] = tcp_to_hook;
    r.info["door_angle"] = joint_position();
    r.info["near_object"] = ready;
    r.info["in_place_reward"] = opened;
  }

  inline static const Vec3 kHook{0.33, -0.1, -0.005};  // in the door panel's frame (the hinge)
  int door_link_ = -1;
};

}  // namespace

std::unique_ptr<Task> make_door_open(const FamilyOptions& family) {
  return std::make_unique<DoorOpenTask>(family);
}

}  // namespace lwm::metaworld
