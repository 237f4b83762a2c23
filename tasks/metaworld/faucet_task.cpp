// faucet-open, faucet-close (sawyer_faucet_open_v3, sawyer_faucet_close_v3;
// docs/metaworld-definitions.md): turn a faucet's handle, which starts pointing at the robot, a
// quarter turn towards +x (open) or -x (close). The object is a site beside the handle's end on
// the side the hand pushes from; success is it within a radius of the point the handle's end
// reaches (ranges, goal and radius: task_ranges.hpp; the faucet: assets/scenes/metaworld/faucet.xml).
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <cmath>
#include <string>

namespace lwm::metaworld {

namespace {

class FaucetTask final : public SawyerFixtureTask {
 public:
  /// `open`: faucet-open (turned towards +x, obj on the handle's -x side); else faucet-close.
  FaucetTask(const FamilyOptions& family, bool open)
      : SawyerFixtureTask(family, make_config(open), "faucet_base", "faucet",
                          open ? "handleStartOpen" : "handleStartClose"),
        open_(open), ranges_(open ? kFaucetOpen : kFaucetClose) {
    allow_contact("faucet_handle");
    const std::string to = open ? "+x" : "-x", from = open ? "-x" : "+x";
    describe(
        std::string(open ? "Faucet open" : "Faucet close") + ": turn the faucet's handle, which "
            "points at the robot, a quarter turn about the faucet's vertical axis so that it "
            "points " + to + ". obj is a point beside the handle's end; goal is where the handle's "
            "end must come.",
        "The faucet's axis is drawn with " + fmt_ranges(ranges_.fixture, "xy") + " on the table. "
            "Its head turns about that axis 0.124 m up: a drum of radius 0.032 m (top 0.145 m up) "
            "and the handle, a horizontal capsule of radius 0.017 m from 0.048 to 0.192 m off the "
            "axis, at first along -y (towards the robot). It turns by up to 1.57 rad either way "
            "(damping 2 N m s). obj is 0.175 m out along the handle, 0.015 m to its " + from +
            " side and 0.01 m below its axis; goal = axis + (" + (open ? "" : "-") +
            fmt(kFaucetHandleLength) + ", 0, 0.125). Success: |" +
            (open ? "obj + (-0.04, 0, 0.03)" : "obj") + " - goal| <= " + fmt(ranges_.success) +
            ", i.e. the handle turned by about " + (open ? "1.38" : "1.26") + " rad or more. Push "
            "the handle's " + from + " side with the closed claws at its height (ee 0.01 m below "
            "its axis: the palm then passes over the drum), 0.16 m from the axis, and carry them "
            "round the circle about the axis." + kGripperShape);
  }

 private:
  static TaskConfig make_config(bool open) {
    TaskConfig c;
    c.name = open ? "faucet-open" : "faucet-close";
    c.scene = open ? "scenes/metaworld/faucet-open.xml" : "scenes/metaworld/faucet-close.xml";
    c.hand_init = {0.0, 0.4, 0.2};
    c.hand_box = {{-0.5, 0.40, -0.15}, {0.5, 1.0, 0.5}};
    c.goal_space = c.hand_box;  // as Meta-World declares it
    c.object = "faucet_base";   // observation 7:11 is the base's orientation, as Meta-World's
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    base_ = uniform(rng, ranges_.fixture.lo, ranges_.fixture.hi);
    place_fixture(base_);
    goal_ = base_ + Vec3(open_ ? kFaucetHandleLength : -kFaucetHandleLength, 0.0, 0.125);
  }

  void evaluate(const Action&, StepResult& r) override {
    // Meta-World's faucet rewards: twice (2 for reaching obj, a Gaussian within 0.01 m, plus 3 for
    // obj near the goal, long-tailed within the radius); margins from the faucet's base, its
    // initial object position; 10 on success.
    const Vec3 point = object_position() + (open_ ? kFaucetOpenOffset : Vec3::Zero());
    const double to_target = (point - goal_).norm();
    const double in_place = tolerance(to_target, 0.0, ranges_.success,
                                      std::abs((base_ - goal_).norm() - ranges_.success));
    const double reach_radius = 0.01;
    const double tcp_to_obj = (point - tcp()).norm();
    const double reach =
        tolerance(tcp_to_obj, 0.0, reach_radius,
                  std::abs((base_ - init_tcp()).norm() - reach_radius), 0.1, Sigmoid::gaussian);
    r.success = to_target <= ranges_.success;
    r.reward = r.success ? 10.0 : 2.0 * (2.0 * reach + 3.0 * in_place);
    r.info["obj_to_target"] = to_target;
    r.info["tcp_to_obj"] = tcp_to_obj;
    r.info["faucet_angle"] = joint_position();
    r.info["near_object"] = tcp_to_obj <= reach_radius ? 1.0 : 0.0;
    r.info["in_place_reward"] = in_place;
  }

  bool open_;
  const FixtureRanges& ranges_;
  Vec3 base_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_faucet_open(const FamilyOptions& family) {
  return std::make_unique<FaucetTask>(family, true);
}

std::unique_ptr<Task> make_faucet_close(const FamilyOptions& family) {
  return std::make_unique<FaucetTask>(family, false);
}

}  // namespace lwm::metaworld
