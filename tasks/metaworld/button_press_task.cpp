// The button tasks (sawyer_button_press_v3, _topdown_v3, _topdown_wall_v3, _wall_v3,
// sawyer_coffee_button_v3; docs/metaworld-definitions.md): press a button into
// its box (a spring-loaded one, 0.06 m of travel) or into the coffee machine (0.03 m, no spring).
// The task's object is the centre of the button's face, its goal the site "hole", where that face
// sits when the button is fully pressed, and success is the face within a threshold of the hole
// along the press axis.
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <cmath>
#include <string>

namespace lwm::metaworld {

namespace {

struct ButtonVariant {
  const char* name;
  const char* scene;
  const FixtureRanges& ranges;  ///< where the box's centre is drawn; the success threshold
  int axis;  ///< 1: the button faces -y and is pressed along +y; 2: faces up, pressed down
  const char* text;
  std::string geometry;
  const char* root = "box";  ///< the fixture's root body
  double travel = kButtonTravel;  ///< the scene's joint range
  bool mug = false;  ///< coffee-button: the mug is put under the machine's spout on reset
};

// "Success: |goal <axis> - obj <axis>| <= <threshold>, i.e. pressed by at least <the rest>."
std::string success_text(const FixtureRanges& r, const char* axis, double travel = kButtonTravel) {
  return "Success: |goal " + std::string(axis) + " - obj " + axis + "| <= " + fmt(r.success) +
         ", i.e. pressed by at least " + fmt(travel - r.success) + " m.";
}

const ButtonVariant kButtonPressVariant{
    "button-press", "scenes/metaworld/button-press.xml", kButtonPress, 1,
    "Button press: press the button on the front of the box, which faces the robot, into the box. "
    "obj is the centre of the button's cap face; goal is where that face is when fully pressed.",
    "The box (0.24 m wide, 0.23 m tall, standing on the table) has its centre drawn with " +
        fmt_ranges(kButtonPress.fixture, "xy") + ", z = " + fmt(kButtonPress.fixture.lo.z()) +
        "; its front face is at centre y - 0.06. obj is the centre of the button's cap face, 0.194 "
        "m in front of the box centre (-y) at the centre's height; the cap is a disc of radius "
        "0.043 m. The button slides into the box (+y) by up to 0.06 m; goal is where the "
        "cap face is when fully pressed (obj + (0, 0.06, 0) at the start). " +
        success_text(kButtonPress, "y") + " Press with the closed claws moving along +y, ee "
        "about 0.015 m above the cap's centre so that the palm clears the cap's top."};

const ButtonVariant kButtonPressWallVariant{
    "button-press-wall", "scenes/metaworld/button-press-wall.xml", kButtonPressWall, 1,
    "Button press with a wall: press the button on the front of the box, which faces the robot, "
    "into the box; a low wall stands between the robot and the button. obj is the centre of the "
    "button's cap face; goal is where that face is when fully pressed.",
    "A wall (a box) stands on the table spanning x [0, 0.2], y [0.59, 0.61], z [0, 0.15]. The "
    "button box (0.24 m wide, 0.23 m tall) has its centre drawn with " +
        fmt_ranges(kButtonPressWall.fixture, "xy") + ", z = " +
        fmt(kButtonPressWall.fixture.lo.z()) + "; its front face is at centre y - 0.06. obj is "
        "the centre of the button's cap face, 0.194 m in front of the box centre (-y) at the "
        "centre's height, so between 0.047 and 0.097 m behind the wall; the cap is a disc of "
        "radius 0.043 m. The button slides into the box (+y) by up to 0.06 m; goal is where the "
        "cap face is when fully pressed (obj + (0, 0.06, 0) at the start). " +
        success_text(kButtonPressWall, "y") + " Go over the wall, lower the closed claws into "
        "the gap between the wall and the cap with ee about 0.015 m above the cap's centre (the "
        "palm then clears the wall and the cap), and press along +y."};

// The top-down variants' box, cap and success rule, as the detailed texts describe them.
std::string topdown_box(const FixtureRanges& r) {
  return " (0.24 m wide in x, 0.17 m deep in y, its top at z = 0.175) has its centre drawn with " +
         fmt_ranges(r.fixture, "xy") + ", z = " + fmt(r.fixture.lo.z()) +
         ". obj is the centre of the button's cap face, 0.194 m above the box centre (z = 0.309); "
         "the cap is a disc of radius 0.043 m. The button slides down by up to 0.06 m; goal is "
         "where the cap face is when fully pressed (obj - (0, 0, 0.06) at the start). " +
         success_text(r, "z") + " ";
}

const ButtonVariant kButtonPressTopdownVariant{
    "button-press-topdown", "scenes/metaworld/button-press-topdown.xml", kButtonPressTopdown, 2,
    "Button press from the top: press the button on top of the box down into the box. obj is the "
    "centre of the button's cap face; goal is where that face is when fully pressed.",
    "The box" + topdown_box(kButtonPressTopdown) +
        "Press down with the closed claws centred over the cap."};

const ButtonVariant kButtonPressTopdownWallVariant{
    "button-press-topdown-wall", "scenes/metaworld/button-press-topdown-wall.xml",
    kButtonPressTopdownWall, 2,
    "Button press from the top with a wall: press the button on top of the box down into the box; "
    "a low wall stands in front of the box. obj is the centre of the button's cap face; goal is "
    "where that face is when fully pressed.",
    "A wall (a box) stands on the table spanning x [0, 0.2], y [0.69, 0.71], z [0, 0.15]. The "
    "button box" + topdown_box(kButtonPressTopdownWall) +
        "Stay above the wall, then press down with the closed claws centred over the cap."};

const ButtonVariant kCoffeeButtonVariant{
    "coffee-button", "scenes/metaworld/coffee-button.xml", kCoffeeButton, 1,
    "Coffee button: press the button on the front of the coffee machine, which faces the robot, "
    "into the machine. obj is the centre of the button's face; goal is where that face is when "
    "fully pressed.",
    "The coffee machine (0.2 m wide, 0.37 m tall, standing on the table) has the centre of its "
    "base drawn with " + fmt_ranges(kCoffeeButton.fixture, "xy") + ", z = 0 (to +-0.001). The "
    "button is a cylinder along y (radius 0.032 m) whose face, obj, is 0.22 m in front of the "
    "machine's centre (-y) at z 0.3, 0.037 m proud of the machine's head; the head's top is at "
    "z 0.37 and its opening round the button is 0.076 m wide and 0.068 m tall. The button slides "
    "into the machine (+y) by up to " + fmt(kCoffeeButtonTravel) + " m, with no spring; goal is "
    "where its face is when fully pressed (obj + (0, " + fmt(kCoffeeButtonTravel) + ", 0) at the "
    "start). " + success_text(kCoffeeButton, "y", kCoffeeButtonTravel) + " A mug stands on the "
    "table under the machine's spout, 0.22 m in front of the machine's centre. The palm, which "
    "reaches 0.05 m further forward than the closed claws, must pass over the head: press with "
    "the closed claws moving along +y and ee at z 0.337 (the palm then clears the head's top, "
    "the claws press the upper part of the button's face).",
    "coffee_machine", kCoffeeButtonTravel, true};

class ButtonPressTask final : public SawyerFixtureTask {
 public:
  ButtonPressTask(const FamilyOptions& family, const ButtonVariant& v)
      : SawyerFixtureTask(family, make_config(v), v.root, "button", "button_face"), v_(v) {
    hole_ = site("hole");
    wall_ = world().body_id("wall");  // the wall variants only
    describe(v.text, v.geometry + kGripperShape);
  }

 private:
  static TaskConfig make_config(const ButtonVariant& v) {
    TaskConfig c;
    c.name = v.name;
    c.scene = v.scene;
    c.hand_init = {0.0, 0.4, 0.2};
    // Meta-World declares the hand box as these tasks' goal space.
    c.goal_space = c.hand_box;
    c.object = "button";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const Vec3 root = uniform(rng, v_.ranges.fixture.lo, v_.ranges.fixture.hi);
    if (v_.mug) place_body("mug", root + kCoffeeMug);
    place_fixture(root);
    goal_ = site_position(hole_);
    to_target_init_ = std::abs(goal_[v_.axis] - object_init()[v_.axis]);
  }

  void evaluate(const Action&, StepResult& r) override {
    // Meta-World's button reward: near the button (2, with the gripper term), then 8 for how far
    // it is pressed while the hand is at it.
    const Vec3 obj = object_position();
    const double tcp_to_obj = (obj - tcp()).norm();
    const double to_target = std::abs(goal_[v_.axis] - obj[v_.axis]);
    const double near = tolerance(tcp_to_obj, 0.0, 0.05, (obj - init_tcp()).norm());
    const double pressed = tolerance(to_target, 0.0, 0.005, to_target_init_);
    double reward = 2.0 * hamacher_product(state().gripper, near);
    if (tcp_to_obj <= 0.05) reward += 8.0 * pressed;
    r.reward = reward;
    r.success = to_target <= v_.ranges.success;
    r.info["obj_to_target"] = to_target;
    r.info["tcp_to_obj"] = tcp_to_obj;
    r.info["button_q"] = joint_position();
    r.info["near_object"] = tcp_to_obj <= 0.05 ? 1.0 : 0.0;
    r.info["in_place_reward"] = pressed;
    if (wall_ >= 0) r.info["wall_contact"] = robot_touches(world(), wall_) ? 1.0 : 0.0;
  }

  const ButtonVariant& v_;
  int hole_ = -1, wall_ = -1;
  double to_target_init_ = 0.06;
};

}  // namespace

std::unique_ptr<Task> make_button_press(const FamilyOptions& family) {
  return std::make_unique<ButtonPressTask>(family, kButtonPressVariant);
}
std::unique_ptr<Task> make_button_press_wall(const FamilyOptions& family) {
  return std::make_unique<ButtonPressTask>(family, kButtonPressWallVariant);
}
std::unique_ptr<Task> make_button_press_topdown(const FamilyOptions& family) {
  return std::make_unique<ButtonPressTask>(family, kButtonPressTopdownVariant);
}
std::unique_ptr<Task> make_button_press_topdown_wall(const FamilyOptions& family) {
  return std::make_unique<ButtonPressTask>(family, kButtonPressTopdownWallVariant);
}
std::unique_ptr<Task> make_coffee_button(const FamilyOptions& family) {
  return std::make_unique<ButtonPressTask>(family, kCoffeeButtonVariant);
}

}  // namespace lwm::metaworld
