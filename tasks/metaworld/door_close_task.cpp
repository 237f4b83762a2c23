// door-close (sawyer_door_close_v3; docs/metaworld-definitions.md): the safe's
// door starts open by a quarter turn; swing it shut until its handle is near the target in front
// of the closed door (ranges, opening, goal and radius: task_ranges.hpp).
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

namespace lwm::metaworld {

namespace {

class DoorCloseTask final : public SawyerFixtureTask {
 public:
  explicit DoorCloseTask(const FamilyOptions& family)
      : SawyerFixtureTask(family, make_config(), "door", "door", "handle") {
    describe(
        "Door close: the safe's door stands open by a quarter turn, its free edge towards the "
        "robot; swing it shut. obj is the door's handle; goal is the point the handle must come "
        "near, in front of the closed door.",
        std::string(
            "The safe (0.44 m wide, 0.2 m deep, 0.3 m tall, standing on the table) has its centre "
            "drawn with " + fmt_ranges(kDoorClose.fixture, "xy") + ", z = " +
            fmt(kDoorClose.fixture.lo.z()) + "; goal = centre + " + fmt(kDoorCloseGoal) + ". The "
            "door hangs on a vertical hinge at centre + (-0.185, -0.1, 0), i.e. at goal + "
            "(-0.36, 0.118, 0); shut, its panel (0.02 m thick, 0.246 m tall, its top 0.123 m above "
            "the hinge's centre) runs along +x from the hinge to its free edge 0.365 m away. It "
            "starts turned by -" + fmt(kDoorCloseOpened) + " rad about the hinge: the panel runs "
            "along -y from the hinge, its front (the handle's side) facing -x, and shutting turns "
            "it back (+ about z). obj is the handle, at hinge + (0.3, -0.08, 0) in the shut door's "
            "frame: an L of a post 0.14 m out from the panel's front and a bar along the panel at "
            "the hinge's height. Success: |obj - goal| <= " + fmt(kDoorClose.success) + ", i.e. the "
            "door shut to within about 0.18 rad. Push the panel's front near its top with the "
            "closed claws (ee 0.095 m above the hinge's centre, so that the palm passes over the "
            "panel and the claws clear the handle), 0.33 m from the hinge, and carry them along "
            "the circle about the hinge until the door is shut.") + kGripperShape);
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "door-close";
    c.scene = "scenes/metaworld/door-close.xml";
    c.hand_init = {-0.5, 0.6, 0.2};
    // Meta-World declares the range its goals take; these are moved with kDoorCloseGoal.
    c.goal_space = {kDoorClose.fixture.lo + kDoorCloseGoal, kDoorClose.fixture.hi + kDoorCloseGoal};
    c.object = "door_link";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    door_ = uniform(rng, kDoorClose.fixture.lo, kDoorClose.fixture.hi);
    place_fixture(door_, -kDoorCloseOpened);
    goal_ = door_ + kDoorCloseGoal;
  }

  void evaluate(const Action&, StepResult& r) override {
    // Meta-World's door-close reward: 3 for the tcp at the goal (a Gaussian within 0.0125 m) and
    // 6 for the handle there (a Gaussian within 0.05 m; its margin measured from the safe's
    // centre, Meta-World's initial object position), 10 within 0.05 m.
    const double radius = 0.05;
    const Vec3 handle = object_position();
    const double to_target = (handle - goal_).norm();
    const double in_place = tolerance(to_target, 0.0, radius, (door_ - goal_).norm(), 0.1,
                                      Sigmoid::gaussian);
    const double hand_margin = (config().hand_init - handle).norm() + 0.1;
    const double hand_in_place = tolerance((tcp() - goal_).norm(), 0.0, 0.25 * radius,
                                           hand_margin, 0.1, Sigmoid::gaussian);
    r.success = to_target <= kDoorClose.success;
    r.reward = to_target < radius ? 10.0 : 3.0 * hand_in_place + 6.0 * in_place;
    r.info["obj_to_target"] = to_target;
    r.info["door_angle"] = joint_position();
    r.info["near_object"] = hand_in_place;
    r.info["in_place_reward"] = in_place;
  }

  Vec3 door_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_door_close(const FamilyOptions& family) {
  return std::make_unique<DoorCloseTask>(family);
}

}  // namespace lwm::metaworld
