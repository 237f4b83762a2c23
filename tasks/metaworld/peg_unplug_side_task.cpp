// peg-unplug-side (sawyer_peg_unplug_side_v3; docs/metaworld-definitions.md): a
// plug sits in a socket in a wall standing across x; grasp it and pull it out along +x to a goal.
// The object is the site "pegEnd" on the plug; ranges, the plug's place, goal and radius:
// task_ranges.hpp; the socket and the plug: assets/scenes/metaworld/peg-unplug-side.xml. The grasp
// holds by pad friction alone.
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/error.hpp>
#include <lwm/text.hpp>

#include <string>

namespace lwm::metaworld {

namespace {

class PegUnplugSideTask final : public SawyerGraspTask {
 public:
  explicit PegUnplugSideTask(const FamilyOptions& family) : SawyerGraspTask(family, make_config()) {
    end_ = world().site_id("pegEnd");
    if (end_ < 0) throw Error("metaworld/peg-unplug-side: scene lacks site 'pegEnd'");
    describe(
        "Peg unplug side: pull the plug out of the socket in the wall, along +x, to the goal. obj "
        "is a point on the plug's body, goal where it must come.",
        "The socket wall (0.05 m thick in x, 0.2 m wide in y, 0.2 m tall) has the middle of its "
        "foot drawn with " + fmt_ranges(kPegUnplugSide.fixture, "xy") + "; a square hole "
        "0.044 x 0.044 m runs through it along x, its centre 0.131 m up. The plug lies in the "
        "hole along +x, its origin at socket + " + fmt(kPlugInSocket) + ": inside the wall a pin "
        "fitting the hole, against the wall's +x face a disc of radius 0.045 m, then a box from "
        "0.01 m behind to 0.06 m in front of the origin, 0.076 m square, and a knob of radius "
        "0.04 m centred 0.06 m in front of it. obj = plug origin + " + fmt(kPlugEnd) + "; goal = plug origin + " +
            fmt(kPlugGoal) + " at the start, so the plug must come out along +x by about 0.04 m "
            "or more. Success: |obj - goal| <= " + fmt(kPegUnplugSide.success) + ". Grip the box "
            "across its 0.076 m (y) with the pads, ee 0.01 m behind obj and 0.008 m above it (the "
            "palm then clears the box's top and the knob), and pull along +x." +
            std::string(kGripperShape));
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "peg-unplug-side";
    c.scene = "scenes/metaworld/peg-unplug-side.xml";
    c.goal_space = {kPegUnplugSide.fixture.lo + kPlugInSocket + kPlugGoal,
                    kPegUnplugSide.fixture.hi + kPlugInSocket + kPlugGoal};
    c.object = "plug";  // observation 7:11 is the plug's orientation
    return c;
  }

  Vec3 object_position() const override { return world().site_position(end_); }

  void reset_model(std::mt19937_64& rng) override {
    const Vec3 socket = uniform(rng, kPegUnplugSide.fixture.lo, kPegUnplugSide.fixture.hi);
    place_body("socket", socket);
    place_body("plug", socket + kPlugInSocket);
    goal_ = socket + kPlugInSocket + kPlugGoal;
    obj_init_ = object_position();
  }

  void evaluate(const Action& a, StepResult& r) override {
    // Meta-World's unplug reward: twice the high-density caging term; with the gripper more than
    // half open (as Meta-World's rule reads the observation) and the plug 0.015 m on its way,
    // and the tcp within 0.035 m of obj, 1 + that + 5 for obj near the goal (long-tailed within
    // 0.05 m); 10 within 0.05 m.
    const Vec3 obj = object_position();
    const double to_goal = (obj - goal_).norm();
    const double tcp_to_obj = (obj - tcp()).norm();
    const double grasp = gripper_caging_reward(
        a, obj, obj_init_,
        {.obj_radius = 0.025, .pad_success_thresh = 0.05, .object_reach_radius = 0.01,
         .xz_thresh = 0.005, .desired_gripper_effort = 0.8, .high_density = true});
    const double in_place = tolerance(to_goal, 0.0, 0.05, (obj_init_ - goal_).norm());
    const bool pulling = r.obs[3] > 0.5 && obj.x() - obj_init_.x() > 0.015;
    double reward = 2.0 * grasp;
    if (pulling && tcp_to_obj < 0.035) reward = 1.0 + 2.0 * grasp + 5.0 * in_place;
    r.success = to_goal <= kPegUnplugSide.success;
    r.reward = to_goal <= 0.05 ? 10.0 : reward;
    r.info["obj_to_target"] = to_goal;
    r.info["tcp_to_obj"] = tcp_to_obj;
    r.info["near_object"] = tcp_to_obj <= 0.03 ? 1.0 : 0.0;
    r.info["grasp_success"] = pulling ? 1.0 : 0.0;
    report_grasp(r, grasp, in_place);
  }

  int end_ = -1;
  Vec3 obj_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_peg_unplug_side(const FamilyOptions& family) {
  return std::make_unique<PegUnplugSideTask>(family);
}

}  // namespace lwm::metaworld
