// handle-press, handle-press-side, handle-pull, handle-pull-side (sawyer_handle_press_v3,
// _press_side_v3, _pull_v3, _pull_side_v3; docs/metaworld-definitions.md): a
// handle that slides up and down out of a housing, pressed down from the top of its travel or
// pulled up from the bottom; the housing faces the robot or, for the side variants, stands on the
// -x side turned to face +x (assets/scenes/metaworld/handle.xml). The object is a site on the
// handle, the goal a site of the housing; success is the object within a threshold of the goal in
// z (pull-side: in all three axes). Ranges, starts and thresholds: task_ranges.hpp.
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <cmath>
#include <string>

namespace lwm::metaworld {

namespace {

enum class HandleMotion { press, pull };

struct HandleVariant {
  const char* name;
  const FixtureRanges& ranges;
  HandleMotion motion;
  bool side;         ///< the housing turned +90 degrees about z, its handle pointing +x
  const char* site;  ///< the object: a site on the handle (handle.xml)
};

const HandleVariant kHandlePressVariant{"handle-press", kHandlePress, HandleMotion::press, false,
                                        "handleStart"};
const HandleVariant kHandlePressSideVariant{"handle-press-side", kHandlePressSide,
                                            HandleMotion::press, true, "handleStart"};
const HandleVariant kHandlePullVariant{"handle-pull", kHandlePull, HandleMotion::pull, false,
                                       "handleRight"};
const HandleVariant kHandlePullSideVariant{"handle-pull-side", kHandlePullSide,
                                           HandleMotion::pull, true, "handleCenter"};

/// The housing and the handle, as handle.xml draws them, in world axes for the variant.
std::string geometry_text(const HandleVariant& v) {
  const std::string out = v.side ? "+x" : "-y";        // where the handle points
  const std::string along = v.side ? "y" : "x";        // the grip's axis
  const std::string across = v.side ? "x" : "y";
  return std::string(v.side ? " The handle press stands on the table's -x side, turned so that "
                              "its handle points +x, towards the middle of the table."
                            : " The handle press stands on the table facing the robot.") +
         " Its housing (0.234 m wide along " + along + ", 0.22 m deep along " + across +
         ", 0.22 m tall) has the centre of its base drawn with " + fmt_ranges(v.ranges.fixture, "xy") +
         ", z = 0 (to +-0.001); its front face is 0.11 m from the centre along " + out +
         ". The handle slides vertically by 0.1 m, from its top (joint 0) to its bottom (-0.1); a "
         "damper (30 N s/m) resists its motion, and a little friction holds it where it is left. It is a lever (0.064 m "
         "wide along " + along + ", 0.022 m thick) that comes out of a slot in the front face and "
         "ends in a grip, a horizontal cylinder along " + along + " (radius 0.022 m, 0.14 m long) "
         "whose axis is 0.216 m from the housing's centre along " + out + " and 0.15 m above the "
         "table at the top of the travel (0.05 m at the bottom). The pads of the claws close "
         "along y; open, they are 0.082 m apart.";
}

std::string press_text(const HandleVariant& v) {
  return " obj is the top of the grip's middle, 0.022 m above its axis; goal is the point over "
         "the grip's axis 0.075 m above the table. The handle starts at the top of its travel "
         "(joint " + fmt(kHandlePressStart) + "). Success: |obj z - goal z| <= " +
         fmt(v.ranges.success) + ", i.e. the handle pressed down by at least 0.076 m. Press the "
         "grip's top down with the closed claws centred on obj, at no more than 5 mm per step "
         "(the damper).";
}

std::string pull_text(const HandleVariant& v) {
  const std::string start = " The handle starts at the bottom of its travel (joint " +
                            fmt(kHandlePullStart) + "), the grip's axis 0.05 m above the table.";
  if (!v.side)
    return " obj is a point of the grip 0.05 m along +x from its middle and 0.014 m above its "
           "axis; goal is the point over the grip's axis 0.172 m above the table." + start +
           " Success: |obj z - goal z| <= " + fmt(v.ranges.success) + ", i.e. the handle raised "
           "by at least 0.058 m. Grip the cylinder at obj x, where the lever (0.032 m either side "
           "of the middle) leaves room for the pads: open claws around it, ee at the axis's "
           "height (obj z - 0.014), close, and lift at no more than 5 mm per step (the damper).";
  return " obj is the middle of the lever 0.046 m behind the grip's axis (towards the housing), "
         "at the lever's height; goal is the point over the grip's axis 0.172 m above the table." +
         start + " Success: |obj - goal| <= " + fmt(v.ranges.success) + ", i.e. the handle "
         "raised by about 0.057 m. Grip the lever across its 0.064 m width at obj: open claws "
         "around it, ee at obj, close, and lift at no more than 5 mm per step (the damper).";
}

class HandleTask final : public SawyerFixtureTask {
 public:
  HandleTask(const FamilyOptions& family, const HandleVariant& v)
      : SawyerFixtureTask(family, make_config(v), "box", "handle", v.site), v_(v) {
    target_ = site(v.motion == HandleMotion::press ? "goalPress" : "goalPull");
    const std::string action = v.motion == HandleMotion::press ? "Handle press: press the handle "
                                                                 "down to the bottom of its travel."
                                                               : "Handle pull: pull the handle up "
                                                                 "to the top of its travel.";
    describe(action + std::string(v.side ? " The handle press stands on the table's side, its "
                                           "handle pointing +x."
                                         : "") +
                 " obj is a point on the handle; goal is the height it must be brought to.",
             geometry_text(v) + (v.motion == HandleMotion::press ? press_text(v) : pull_text(v)) +
                 kGripperShape);
  }

 private:
  static TaskConfig make_config(const HandleVariant& v) {
    TaskConfig c;
    c.name = v.name;
    c.scene = std::string("scenes/metaworld/") + v.name + ".xml";
    // 2 cm above Meta-World's start: there the open claws would reach 1 cm into the grip of a
    // housing facing the robot at the top of the handle's travel.
    if (!v.side) c.hand_init = {0.0, 0.6, 0.22};
    if (v.side) {
      c.goal_space = c.hand_box;  // as Meta-World declares it
    } else {
      // Meta-World's declared goal range (the observation's bounds).
      c.goal_space = {{-0.1, 0.55, 0.04},
                      {0.1, 0.70, v.motion == HandleMotion::press ? 0.08 : 0.18}};
    }
    c.object = "handle_link";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    box_ = uniform(rng, v_.ranges.fixture.lo, v_.ranges.fixture.hi);
    place_fixture(box_, v_.motion == HandleMotion::press ? kHandlePressStart : kHandlePullStart);
    goal_ = site_position(target_);
  }

  void evaluate(const Action& a, StepResult& r) override {
    const Vec3 obj = object_position();
    const double tcp_to_obj = (obj - tcp()).norm();
    const double to_target =
        v_.motion == HandleMotion::pull && v_.side ? (obj - goal_).norm() : std::abs(obj.z() - goal_.z());
    r.success = to_target <= v_.ranges.success;
    if (v_.motion == HandleMotion::press) {
      // Meta-World's handle-press reward: 10 times the Hamacher product of reaching obj (within
      // 0.02 m) and obj's progress down to the goal's height; 10 on success.
      const double start = std::abs(object_init().z() - goal_.z());
      const double in_place =
          tolerance(to_target, 0.0, v_.ranges.success, std::abs(start - v_.ranges.success));
      const double radius = 0.02;
      const double reach = tolerance(tcp_to_obj, 0.0, radius,
                                     std::abs((object_init() - init_tcp()).norm() - radius));
      r.reward = r.success ? 10.0 : 10.0 * hamacher_product(reach, in_place);
      r.info["near_object"] = reach;
      r.info["in_place_reward"] = in_place;
    } else {
      // Meta-World's handle-pull rewards: the Hamacher product of the caging term and the
      // progress up to the goal, plus 1 + 5 x that progress with the tcp at the handle; 10 within
      // kHandlePullRadius. Meta-World's initial object is the drawn box for handle-pull (so the
      // progress margin is the goal's height) and the handle's site for handle-pull-side.
      const Vec3 init = v_.side ? object_init() : box_;
      const double start = v_.side ? (init - goal_).norm() : std::abs(goal_.z() - init.z());
      const double in_place = tolerance(to_target, 0.0, kHandlePullRadius, start);
      const double grasp = gripper_caging_reward(
          a, obj, init,
          {.obj_radius = v_.side ? 0.032 : 0.022, .pad_success_thresh = v_.side ? 0.06 : 0.05,
           .xz_thresh = 0.01, .high_density = true});
      double reward = hamacher_product(grasp, in_place);
      // Meta-World also asks for a positive gripper observation (always) and, for the side
      // variant, the handle raised by 1 cm (handle-pull compares obj y with the box's z: always).
      if (tcp_to_obj < 0.035 && (!v_.side || obj.z() - 0.01 > init.z())) reward += 1.0 + 5.0 * in_place;
      r.reward = to_target < kHandlePullRadius ? 10.0 : reward;
      report_grasp(r, grasp, in_place);
    }
    r.info["obj_to_target"] = to_target;
    r.info["tcp_to_obj"] = tcp_to_obj;
    r.info["handle_q"] = joint_position();
  }

  const HandleVariant& v_;
  int target_ = -1;
  Vec3 box_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_handle_press(const FamilyOptions& family) {
  return std::make_unique<HandleTask>(family, kHandlePressVariant);
}
std::unique_ptr<Task> make_handle_press_side(const FamilyOptions& family) {
  return std::make_unique<HandleTask>(family, kHandlePressSideVariant);
}
std::unique_ptr<Task> make_handle_pull(const FamilyOptions& family) {
  return std::make_unique<HandleTask>(family, kHandlePullVariant);
}
std::unique_ptr<Task> make_handle_pull_side(const FamilyOptions& family) {
  return std::make_unique<HandleTask>(family, kHandlePullSideVariant);
}

}  // namespace lwm::metaworld
