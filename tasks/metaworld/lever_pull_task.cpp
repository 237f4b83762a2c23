// lever-pull (sawyer_lever_pull_v3; docs/metaworld-definitions.md): a lever on a
// stand points at the robot; pull it up until it points straight up. The object is the ball at
// the lever's end; success is the lever within a tolerance of vertical (ranges, radius and
// tolerance: task_ranges.hpp; the stand and the lever: assets/scenes/metaworld/lever-pull.xml).
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <cmath>
#include <string>

namespace lwm::metaworld {

namespace {

constexpr double kPi = 3.141592653589793;

class LeverPullTask final : public SawyerFixtureTask {
 public:
  explicit LeverPullTask(const FamilyOptions& family)
      : SawyerFixtureTask(family, make_config(), "lever", "lever", "leverStart") {
    describe(
        "Lever pull: the lever on the stand points at the robot; pull it up until it points "
        "straight up. obj is the ball at the lever's end; goal is where the ball is with the "
        "lever straight up.",
        "The stand (0.082 m wide, 0.166 m deep, 0.25 m tall to the axis of its round top, radius "
        "0.083 m) has its foot drawn with " + fmt_ranges(kLeverPull.fixture, "xy") + " on the "
        "table. The lever turns about an axis along x at stand + (0.12, 0, 0.25), by up to "
        "1.57 rad: a rod (radius 0.012 m) from a hub (radius 0.038 m) on the axis to a ball of "
        "radius 0.03 m, obj, " + fmt(kLeverRadius) + " m from the axis, at first along -y. "
        "goal = stand + (0.12, 0, " + fmt(0.25 + kLeverRadius) + "). Success: the lever within " +
        fmt(kLeverPullTolerance, 3) + " rad of vertical, i.e. obj within 0.026 m of goal in y. "
        "Lift the ball from below and behind with the top of the palm (the palm's top is 0.105 m "
        "above ee and spans y +-0.065 m; the wrist above it, a vertical capsule of radius "
        "0.035 m round ee's axis, rises to 0.18 m above ee): ee at obj + (0, -0.062, -0.135), "
        "the ball resting against the front of the wrist, then carry ee round the circle about "
        "the lever's axis with the ball." + std::string(kGripperShape));
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "lever-pull";
    c.scene = "scenes/metaworld/lever-pull.xml";
    c.hand_init = {0.0, 0.4, 0.2};
    c.hand_box = {{-0.5, 0.40, -0.15}, {0.5, 1.0, 0.5}};
    c.goal_space = c.hand_box;  // as Meta-World declares it
    c.object = "lever_link";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const Vec3 stand = uniform(rng, kLeverPull.fixture.lo, kLeverPull.fixture.hi);
    place_fixture(stand);
    goal_ = stand + Vec3(0.12, 0.0, 0.25 + kLeverRadius);
  }

  void evaluate(const Action&, StepResult& r) override {
    // Meta-World's lever reward: 10 times the Hamacher product of the hand's "shoulder" (hand +
    // (0, 0.055, 0.07)) under the ball, with x and z counted four times (within 0.02 m), and the
    // ball near the goal (within 0.04 m); both long-tailed, no success bonus.
    const Vec3 ball = object_position();
    const Vec3 offset(0.0, 0.055, 0.07), scale(4.0, 1.0, 4.0);
    const double shoulder = (hand() + offset - ball).cwiseProduct(scale).norm();
    const double shoulder_init = (init_tcp() + offset - object_init()).cwiseProduct(scale).norm();
    const double ready = tolerance(shoulder, 0.0, 0.02, shoulder_init);
    const double error = std::abs(joint_position() - kPi / 2.0);
    const double to_target = (ball - goal_).norm();
    const double in_place = tolerance(to_target, 0.0, 0.04, (object_init() - goal_).norm());
    r.success = error <= kLeverPullTolerance;
    r.reward = 10.0 * hamacher_product(ready, in_place);
    r.info["obj_to_target"] = to_target;
    r.info["lever_angle"] = joint_position();
    r.info["lever_engagement"] =
        tolerance(error, 0.0, kPi / 48.0, kPi / 2.0 - kPi / 12.0);
    r.info["near_object"] = ready;
    r.info["in_place_reward"] = in_place;
  }
};

}  // namespace

std::unique_ptr<Task> make_lever_pull(const FamilyOptions& family) {
  return std::make_unique<LeverPullTask>(family);
}

}  // namespace lwm::metaworld
