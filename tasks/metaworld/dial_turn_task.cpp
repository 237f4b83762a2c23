// dial-turn (sawyer_dial_turn_v3; docs/metaworld-definitions.md): turn a dial's
// knob about its vertical axis until a point on its rim comes near a goal above the dial's far
// side. The object is that rim point (the scene's site "dialStart"); ranges, goal and radius:
// task_ranges.hpp; the dial: assets/scenes/metaworld/dial-turn.xml.
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace lwm::metaworld {

namespace {

// Meta-World's reward measures the tcp against this point, fixed to the object.
const Vec3 kDialPushOffset{0.05, 0.02, 0.09};

class DialTurnTask final : public SawyerFixtureTask {
 public:
  explicit DialTurnTask(const FamilyOptions& family)
      : SawyerFixtureTask(family, make_config(), "dial", "dial", "dialStart") {
    allow_contact("dial_knob");
    describe(
        "Dial turn: turn the dial's knob about its vertical axis by about a quarter turn or more "
        "(either way). obj is a point on the dial's rim that turns with the knob; goal is a point "
        "above the dial, behind its axis.",
        "The dial's axis is drawn with " + fmt_ranges(kDialTurn.fixture, "xy") + " on the table. "
        "The knob turns about it (damping 1 N m s, no stop within half a turn either way): a disc "
        "of radius 0.05 m, 0.036 m tall, with a grip bar on top, 0.03 m across in x, reaching "
        "0.046 m from the axis along +-y at first, its top 0.066 m above the table. obj = axis + " +
        fmt(kDialRadius) + " m * (sin a, -cos a, 0), a the knob's angle (0 at first, positive "
        "turning towards +x); goal = axis + " + fmt(kDialTurnGoal) + ", so axis = goal - " +
        fmt(kDialTurnGoal) + ". Success: |obj - goal| <= " + fmt(kDialTurn.success) +
        ", i.e. |a| >= about 1.37 rad. Push the grip bar's -y end on its -x side with the closed "
        "claws, ee 0.055 m above the table (the claws then clear the disc and the palm the bar), "
        "0.032 m from the axis, and carry them round the circle about the axis." +
        std::string(kGripperShape));
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "dial-turn";
    c.scene = "scenes/metaworld/dial-turn.xml";
    c.goal_space = {kDialTurn.fixture.lo + kDialTurnGoal - Vec3(0, 0, 0.0001),
                    kDialTurn.fixture.hi + kDialTurnGoal + Vec3(0, 0, 0.0001)};
    c.object = "dial_knob";  // observation 7:11 is the knob's orientation
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const Vec3 dial = uniform(rng, kDialTurn.fixture.lo, kDialTurn.fixture.hi);
    place_fixture(dial);
    goal_ = dial + kDialTurnGoal;
  }

  void evaluate(const Action& a, StepResult& r) override {
    // Meta-World's dial reward: 10 times the Hamacher product of reaching (the tcp at a point
    // fixed to the object, a Gaussian within 5 mm, joined with the grip's closure) and the
    // object near the goal (long-tailed within the radius); margins from the start; no success
    // bonus.
    const Vec3 obj = object_position();
    const double to_target = (obj - goal_).norm();
    const Vec3 push_init = object_init() + kDialPushOffset;
    const double in_place = tolerance(to_target, 0.0, kDialTurn.success,
                                      std::abs((push_init - goal_).norm() - kDialTurn.success));
    const double reach_radius = 0.005;
    const double tcp_to_push = (obj + kDialPushOffset - tcp()).norm();
    const double near =
        tolerance(tcp_to_push, 0.0, reach_radius,
                  std::abs((push_init - init_tcp()).norm() - reach_radius), 0.1, Sigmoid::gaussian);
    const double reach = hamacher_product(near, std::clamp(a[3], 0.0, 1.0));
    r.success = to_target <= kDialTurn.success;
    r.reward = 10.0 * hamacher_product(reach, in_place);
    r.info["obj_to_target"] = to_target;
    r.info["tcp_to_obj"] = tcp_to_push;
    r.info["dial_angle"] = joint_position();
    r.info["near_object"] = tcp_to_push <= 0.01 ? 1.0 : 0.0;
    r.info["grasp_reward"] = reach;
    r.info["in_place_reward"] = in_place;
  }
};

}  // namespace

std::unique_ptr<Task> make_dial_turn(const FamilyOptions& family) {
  return std::make_unique<DialTurnTask>(family);
}

}  // namespace lwm::metaworld
