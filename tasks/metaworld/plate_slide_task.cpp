// plate-slide, plate-slide-side, plate-slide-back, plate-slide-back-side (sawyer_plate_slide_v3,
// _side_v3, _back_v3, _back_side_v3; docs/metaworld-definitions.md): a plate that
// slides on the table on two joints, pushed into a goal net (plate-slide: the net stands at the
// goal, mouth towards the robot; -side: on the -x side, mouth towards +x) or dragged back out of
// it. The object is the plate's centre; success is it within a radius of the goal. Ranges,
// starts and radius: task_ranges.hpp; the plate and the net: assets/scenes/metaworld/plate_slide.xml.
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/error.hpp>
#include <lwm/text.hpp>

#include <string>

namespace lwm::metaworld {

namespace {

struct PlateVariant {
  const char* name;
  const DrawnRanges& ranges;
  const Vec3& start;  ///< the plate's offset from its channel on reset (its joints x, y)
  bool moves_net;     ///< plate-slide: the net is placed at the goal on every reset
  /// The reward of the side and back variants (1.5 near the plate, 2 + 7 x in place with the tcp
  /// low at it); plate-slide's is 8 times a product.
  bool staged;
  const char* text;
  const char* geometry;
};

const char* const kPlate =
    " The plate is a box 0.1 x 0.1 m, 0.03 m thick, lying on the table (its top at z = 0.03); it "
    "slides along x and y but does not turn: its centre stays within x [-0.3, 0.2], "
    "y [0.6, 0.9]. The net's opening is 0.184 m wide between its posts, under a crossbar 0.174 m "
    "up (capsules of radius 0.008 m); a roof covers the front 0.107 m of the net at that height "
    "and its back is 0.078 m behind the net's origin at the table.";

const PlateVariant kPlateSlideVariant{
    "plate-slide", kPlateSlide, kPlateSlideStart, true, false,
    "Plate slide: slide the plate on the table forward (+y) into the goal net. obj is the plate's "
    "centre; goal is the net's origin on the table.",
    " The plate starts at (0, 0.6). The net stands at the goal, its opening towards the robot "
    "(-y) at goal y - 0.0685. Push the plate's -y face with the closed claws low (ee z 0.025), "
    "first to in front of the opening lined up with the goal in x, then in until the plate's "
    "centre is 0.02 m short of the goal."};

const PlateVariant kPlateSlideSideVariant{
    "plate-slide-side", kPlateSlideSide, kPlateSlideStart, false, true,
    "Plate slide sideways: slide the plate on the table along -x into the goal net on the -x "
    "side. obj is the plate's centre; goal is a point inside the net, on the table.",
    " The plate starts at (0, 0.6). The net stands at (-0.3, 0.6), its opening towards +x at "
    "x = -0.2315 (the crossbar along y there). Push the plate's +x face with the closed claws "
    "low (ee z 0.025) along -x; the wrist (radius 0.035 m, from 0.08 m above ee up) must stay "
    "at x > -0.188 to clear the crossbar, so the plate's centre gets to x = -0.25 at most."};

const PlateVariant kPlateSlideBackVariant{
    "plate-slide-back", kPlateSlideBack, kPlateSlideBackStart, false, true,
    "Plate slide back: the plate lies half inside the goal net; slide it back out (-y) to the "
    "goal on the table. obj is the plate's centre; goal is where it must be brought.",
    " The net stands at (0, 0.85), its opening towards the robot at y = 0.7815; the plate starts "
    "at (0, 0.75), its back 2 cm inside the net, under the roof, so nothing fits behind it. Drag "
    "it by friction: press the closed claws' bottom onto the plate's top 0.03 m from its front "
    "edge (ee z 0.042, 3 mm into it) and move along -y until it is out, then to the goal."};

const PlateVariant kPlateSlideBackSideVariant{
    "plate-slide-back-side", kPlateSlideBackSide, kPlateSlideBackSideStart, false, true,
    "Plate slide back sideways: the plate lies half inside the goal net on the -x side; slide it "
    "out along +x to the goal on the table. obj is the plate's centre; goal is where it must be "
    "brought.",
    " The net stands at (-0.25, 0.6), its opening towards +x at x = -0.1815; the plate starts "
    "at (-0.15, 0.6), its -x end 2 cm inside the net, under the roof, so nothing fits behind "
    "it. Drag it by friction: press the closed claws' bottom onto the plate's top 0.03 m from "
    "its +x edge (ee z 0.042, 3 mm into it) and move along +x to the goal."};

class PlateSlideTask final : public SawyerXyzTask {
 public:
  PlateSlideTask(const FamilyOptions& family, const PlateVariant& v)
      : SawyerXyzTask(family, make_config(v)), v_(v) {
    joint_[0] = world().joint_id("plate_x");
    joint_[1] = world().joint_id("plate_y");
    if (joint_[0] < 0 || joint_[1] < 0 || world().body_id("puck_goal") < 0)
      throw Error("metaworld/" + config().name + ": scene '" + config().scene +
                  "' lacks joint 'plate_x' or 'plate_y' or body 'puck_goal'");
    describe(v.text, std::string(" The goal is drawn with ") + fmt_ranges(v.ranges.goal, "xyz") +
                         "." + kPlate + v.geometry + " Success: |obj - goal| <= " +
                         fmt(v.ranges.success) + "." + kGripperShape);
  }

 private:
  static TaskConfig make_config(const PlateVariant& v) {
    TaskConfig c;
    c.name = v.name;
    c.scene = std::string("scenes/metaworld/") + v.name + ".xml";
    c.goal_space = v.ranges.goal;  // as Meta-World declares it
    c.object = "plate";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    goal_ = uniform(rng, v_.ranges.goal.lo, v_.ranges.goal.hi);
    if (v_.moves_net) place_body("puck_goal", goal_);
    for (int i = 0; i < 2; ++i) world().set_joint_state(joint_[i], v_.start[i], 0.0);
  }

  void evaluate(const Action&, StepResult& r) override {
    // Meta-World's plate rewards: how near the tcp is to the plate and how near the plate is to
    // the goal (both long-tailed within 0.05 m; margins from its nominal object position), 10
    // within 0.05 m of the goal.
    const double radius = 0.05;
    const Vec3 obj = object_position(), nominal = v_.ranges.object.lo;
    const double to_target = (obj - goal_).norm(), tcp_to_obj = (tcp() - obj).norm();
    const double slack = v_.staged ? radius : 0.0;
    const double in_place = tolerance(to_target, 0.0, radius, (nominal - goal_).norm() - slack);
    const double near = tolerance(tcp_to_obj, 0.0, radius, (init_tcp() - nominal).norm() - slack);
    double reward = 8.0 * hamacher_product(near, in_place);
    if (v_.staged) {
      reward = 1.5 * near;
      if (tcp().z() <= 0.03 && tcp_to_obj < 0.07) reward = 2.0 + 7.0 * in_place;
    }
    r.reward = to_target < radius ? 10.0 : reward;
    r.success = to_target <= v_.ranges.success;
    r.info["obj_to_target"] = to_target;
    r.info["tcp_to_obj"] = tcp_to_obj;
    r.info["near_object"] = tcp_to_obj <= 0.03 ? 1.0 : 0.0;
    r.info["grasp_reward"] = near;
    r.info["in_place_reward"] = in_place;
  }

  const PlateVariant& v_;
  int joint_[2] = {-1, -1};
};

}  // namespace

std::unique_ptr<Task> make_plate_slide(const FamilyOptions& family) {
  return std::make_unique<PlateSlideTask>(family, kPlateSlideVariant);
}
std::unique_ptr<Task> make_plate_slide_side(const FamilyOptions& family) {
  return std::make_unique<PlateSlideTask>(family, kPlateSlideSideVariant);
}
std::unique_ptr<Task> make_plate_slide_back(const FamilyOptions& family) {
  return std::make_unique<PlateSlideTask>(family, kPlateSlideBackVariant);
}
std::unique_ptr<Task> make_plate_slide_back_side(const FamilyOptions& family) {
  return std::make_unique<PlateSlideTask>(family, kPlateSlideBackSideVariant);
}

}  // namespace lwm::metaworld
