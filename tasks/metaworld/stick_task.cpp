// stick-push, stick-pull (sawyer_stick_push_v3, sawyer_stick_pull_v3;
// docs/metaworld-definitions.md): grip the stick lying on the table and use it as a tool on the
// thermos, which slides on the table: push it along +x with the stick's end, or put the stick
// through the loop on its side and drag it. The object is the stick; the thermos is the
// observation's second object (11:18) and what the rule measures. Ranges, the thermos's start and
// the radii: task_ranges.hpp; the stick and the thermos: assets/scenes/metaworld/stick_and_thermos.xml.
// The grasp holds by pad friction alone.
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/error.hpp>
#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <tuple>

namespace lwm::metaworld {

namespace {

const char* const kStickAndThermos =
    " The stick is a box 0.1 m long along x with a 0.04 x 0.04 m section (0.1 kg), lying on the "
    "table (its centre 0.02 m up); obj is its centre and its +x end is obj + (0.05, 0, 0). The "
    "thermos (3.3 kg) stands on the table and slides along x and y without turning, on 1 N s/m "
    "dampers and nothing else (pushed, it coasts). It is a cylinder of radius 0.06 m from z 0.04 "
    "to 0.24 on a foot of radius 0.062 m, under a cap up to z 0.33. On its -y side stands a loop "
    "for the stick, 0.02 m thick in x: a post 0.18 m from the axis joined to the body by two bars "
    "at z 0.069 and 0.195, which leave an opening over axis + (y -0.175..-0.06, z 0.074..0.19); "
    "its middle (site 'insertion') is axis + ";

class StickTask final : public SawyerGraspTask {
 public:
  /// `push`: stick-push; else stick-pull.
  StickTask(const FamilyOptions& family, bool push)
      : SawyerGraspTask(family, make_config(push)), push_(push), r_(push ? kStickPush : kStickPull) {
    stick_ = world().body_id("stick");
    end_ = world().site_id("stick_end");
    loop_ = world().site_id("insertion");
    axis_ = world().site_id("thermos_axis");
    com_ = world().site_id("thermos_com");
    slide_[0] = world().joint_id("obj_slidex");
    slide_[1] = world().joint_id("obj_slidey");
    if (end_ < 0 || loop_ < 0 || axis_ < 0 || com_ < 0 || slide_[0] < 0 || slide_[1] < 0)
      throw Error("metaworld/" + config().name + ": scene '" + config().scene +
                  "' lacks the stick's or the thermos's sites or slides");
    allow_contact("thermos");
    const Vec3 axis = kThermosRail + slides();
    const Vec3 loop_start = axis + kLoopFromAxis;
    const std::string start = fmt(axis) + ", and it slides over x [0, 0.5], y [0.4, 0.8].";
    describe(
        push ? "Stick push: grasp the stick and, holding it lifted, push the thermos with the "
               "stick's +x end along +x to the goal."
             : "Stick pull: grasp the stick, put it through the loop on the thermos's side and "
               "drag the thermos with it to the goal.",
        "The stick's centre is drawn with " + fmt_ranges(r_.object, "xy") + "; the goal with " +
            fmt_ranges(r_.goal, "xy") + "." + kStickAndThermos + fmt(kLoopFromAxis) +
            ". The thermos's axis starts at " + start +
            (push ? " Success: the thermos's axis point at z 0.132 within " + fmt(r_.success) +
                    " m of the goal, with the stick held between both pads, lifted (its centre "
                    "above z 0.03). Grip the stick across its width (the claws close along y) "
                    "0.005 m ahead of its centre, ee 0.01 m above it, lift it to ee z 0.1, bring "
                    "its +x end to 2 cm behind the thermos at the axis's y and push along +x (the "
                    "loop is not in the way)."
                  : " So the loop's middle starts at " + fmt(loop_start) + ". Success: the loop's "
                    "middle within " + fmt(r_.success) + " m of the goal (which lies on the "
                    "table, so within about 0.04 m of it in x-y) with the stick's +x end through "
                    "the loop: at least level with its middle in x, within " +
                    fmt(kStickInLoop.y()) + " m of it in y and " + fmt(kStickInLoop.z()) +
                    " m in z. Grip the stick across its width (the claws close along y) 0.01 m "
                    "behind its centre, ee 0.01 m above it, lift it, slide it in along +x at the "
                    "loop's middle until its end is 0.015 m past it (the palm must stay behind "
                    "the loop, and ee's y no more than the loop's middle, or the palm meets the "
                    "body), lay it on the lower bar pressing 2 mm so that friction holds the "
                    "thermos to it, and drag the thermos at about 3 mm per step, slowing down at "
                    "the end.") +
            std::string(kGripperShape));
  }

 private:
  static TaskConfig make_config(bool push) {
    TaskConfig c;
    c.name = push ? "stick-push" : "stick-pull";
    c.scene = push ? "scenes/metaworld/stick-push.xml" : "scenes/metaworld/stick-pull.xml";
    if (!push) c.hand_box.lo.y() = 0.35;  // Meta-World's stick-pull hand box
    const DrawnRanges& r = push ? kStickPush : kStickPull;
    c.goal_space = {r.goal.lo - Vec3(0, 0, 1e-4), r.goal.hi + Vec3(0, 0, 1e-4)};
    c.object = "stick";  // observation 7:11 is the stick's orientation
    return c;
  }

  Vec3 slides() const { return push_ ? kStickPushSlides : kStickPullSlides; }
  Vec3 loop() const { return world().site_position(loop_); }
  /// What the rule measures: stick-push the thermos's axis point, stick-pull the loop's middle.
  Vec3 thermos_point() const { return push_ ? world().site_position(axis_) : loop(); }

  std::optional<SecondObject> second_object() const override {
    // Meta-World reports the thermos's point and a quaternion of zeros.
    return SecondObject{thermos_point(), Eigen::Vector4d::Zero()};
  }

  void reset_model(std::mt19937_64& rng) override {
    Vec3 stick;
    std::tie(stick, goal_) = uniform_apart(rng, r_.object, r_.goal, r_.apart);
    place_body("stick", stick);
    for (int i = 0; i < 2; ++i) world().set_joint_state(slide_[i], slides()[i], 0.0);
    stick_init_ = stick;
    thermos_init_ = world().site_position(com_);
  }

  bool stick_through_loop(const Vec3& end, const Vec3& loop) const {
    return end.x() >= loop.x() && std::abs(end.y() - loop.y()) <= kStickInLoop.y() &&
           std::abs(end.z() - loop.z()) <= kStickInLoop.z();
  }

  void evaluate(const Action& a, StepResult& r) override {
    const Vec3 stick = object_position();
    const Vec3 point = thermos_point();
    const double to_target = (point - goal_).norm();
    const bool lifted = stick.z() - 0.01 > stick_init_.z() && r.obs[3] > 0;
    if (push_) {
      evaluate_push(a, r, stick, point, lifted);
    } else {
      evaluate_pull(a, r, stick, point, lifted);
    }
    r.reward = std::clamp(r.reward, 0.0, 10.0);
    r.info["obj_to_target"] = to_target;
  }

  void evaluate_push(const Action& a, StepResult& r, const Vec3& stick, const Vec3& axis, bool lifted) {
    // Meta-World's stick-push reward: the high-density caging term at the stick (measured
    // 0.015 m along +x from its centre); with the tcp within 0.02 m of that point, the gripper
    // not shut and the stick lifted, 2 + 5 for the stick near the goal + 3 for the thermos near
    // it (both long-tailed within 0.12 m); 10 with the thermos within 0.12 m.
    const double radius = r_.success;
    const Vec3 held = stick + Vec3(0.015, 0, 0);
    const double tcp_to_stick = (held - tcp()).norm();
    const double to_target = (axis - goal_).norm();
    const double stick_in_place =
        tolerance((held - goal_).norm(), 0.0, radius, (stick_init_ - goal_).norm() - radius);
    const double thermos_in_place =
        tolerance(to_target, 0.0, radius, (thermos_init_ - goal_).norm() - radius);
    const double grasp = gripper_caging_reward(
        a, held, stick_init_,
        {.obj_radius = 0.04, .pad_success_thresh = 0.05, .object_reach_radius = 0.01,
         .xz_thresh = 0.01, .high_density = true});
    double reward = grasp;
    if (tcp_to_stick < 0.02 && lifted) {
      reward = 2.0 + 5.0 * stick_in_place + 3.0 * thermos_in_place;
      if (to_target <= radius) reward = 10.0;
    }
    const bool held_up = lifted && pads_touch(stick_);
    r.success = held_up && to_target <= radius;
    r.reward = reward;
    r.info["tcp_to_obj"] = tcp_to_stick;
    r.info["near_object"] = tcp_to_stick <= 0.03 ? 1.0 : 0.0;
    r.info["grasp_success"] = held_up ? 1.0 : 0.0;
    report_grasp(r, grasp, stick_in_place);
  }

  void evaluate_pull(const Action& a, StepResult& r, const Vec3& stick, const Vec3& loop, bool lifted) {
    // Meta-World's stick-pull reward: the Hamacher product of the high-density caging term (1
    // once the stick is held lifted with the tcp within 0.02 m of its centre) and the stick near
    // a point 0.05 m along +x from the loop (z counted twice); held, 1 + that + 5 for the stick
    // there; with the stick's end through the loop, 1 + that + 5 + 2 for the stick near the goal
    // + 1 for that point near it (all long-tailed within 0.05 m); 10 with the loop within 0.12 m.
    const double radius = 0.05;
    const Vec3 yz(1.0, 1.0, 2.0);
    const Vec3 end = world().site_position(end_);
    const Vec3 beyond = loop + Vec3(0.05, 0, 0), beyond_init = thermos_init_ + Vec3(0.05, 0, 0);
    const double tcp_to_stick = (stick - tcp()).norm();
    const double to_target = (loop - goal_).norm();
    const double stick_in_place = tolerance((stick - beyond).cwiseProduct(yz).norm(), 0.0, radius,
                                            (stick_init_ - beyond_init).cwiseProduct(yz).norm());
    const double stick_at_goal =
        tolerance((stick - goal_).norm(), 0.0, radius, (stick_init_ - goal_).norm());
    const double beyond_at_goal =
        tolerance((beyond - goal_).norm(), 0.0, radius, (thermos_init_ - goal_).norm());
    double grasp = gripper_caging_reward(
        a, stick, stick_init_,
        {.obj_radius = 0.014, .pad_success_thresh = 0.05, .object_reach_radius = 0.01,
         .xz_thresh = 0.01, .high_density = true});
    const bool held = tcp_to_stick < 0.02 && lifted;
    if (held) grasp = 1.0;
    const double joined = hamacher_product(grasp, stick_in_place);
    const bool through = stick_through_loop(end, loop);
    double reward = joined;
    if (held) {
      reward = 1.0 + joined + 5.0 * stick_in_place;
      if (through) {
        reward = 1.0 + joined + 5.0 + 2.0 * stick_at_goal + beyond_at_goal;
        if (to_target <= r_.success) reward = 10.0;
      }
    }
    r.success = through && to_target <= r_.success;
    r.reward = reward;
    r.info["tcp_to_obj"] = tcp_to_stick;
    r.info["near_object"] = tcp_to_stick <= 0.03 ? 1.0 : 0.0;
    r.info["grasp_success"] = lifted && pads_touch(stick_) ? 1.0 : 0.0;
    r.info["stick_through_loop"] = through ? 1.0 : 0.0;
    report_grasp(r, grasp, stick_in_place);
  }

  bool push_;
  const DrawnRanges& r_;
  int stick_ = -1, end_ = -1, loop_ = -1, axis_ = -1, com_ = -1;
  int slide_[2] = {-1, -1};
  Vec3 stick_init_ = Vec3::Zero(), thermos_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_stick_push(const FamilyOptions& family) {
  return std::make_unique<StickTask>(family, true);
}

std::unique_ptr<Task> make_stick_pull(const FamilyOptions& family) {
  return std::make_unique<StickTask>(family, false);
}

}  // namespace lwm::metaworld
