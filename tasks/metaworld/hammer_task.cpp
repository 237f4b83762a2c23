// hammer (sawyer_hammer_v3; docs/metaworld-definitions.md): pick the hammer up by
// its handle and drive the nail into its box with the head.
#include "reward_shaping.hpp"
#include "sawyer_grasp_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>

namespace lwm::metaworld {

namespace {

class HammerTask final : public SawyerGraspTask {
 public:
  explicit HammerTask(const FamilyOptions& family) : SawyerGraspTask(family, make_config()) {
    nail_ = world().joint_id("NailSlideJoint");
    nail_head_ = world().site_id("nail_head");
    allow_contact("nail_box");
    allow_contact("nail");
    describe(
        "Hammer: pick up the hammer lying on the table by its handle and drive the nail, which "
        "sticks out of a box towards the robot, into the box with the hammer's head (the goal is "
        "the nail head).",
        "Success: the nail is driven in more than " + fmt(kHammerDriven) + " m (of 0.1). obj is "
        "the middle of the hammer's handle, drawn with " + fmt_ranges(kHammer.object, "xy") + ", " +
            fmt(kHammer.object.lo.z()) + " m above the table: "
        "the handle is a rod of radius 0.02 m along x, from 0.16 m before obj to 0.16 m after; "
        "the head is a block centred 0.16 m along +x from obj, 0.05 m long in x, 0.08 m in y "
        "and 0.04 m high, whose face at +y (0.04 m from the handle's axis) strikes. The hammer "
        "weighs 0.3 kg; its centre of mass is on the handle's axis 0.047 m along +x from obj. "
        "The nail lies along y at z 0.11; the goal is its head's face, " +
            fmt(kHammerGoal) + " while it is out, and it slides +y into the box (front face at "
        "y 0.81, spanning x [0.18, 0.3] and z [0, 0.24]) against 3 N of friction. Grip the "
        "handle with ee 0.005 m above its axis (the claws close along y; the 0.04 m handle "
        "stops them at a closure of about 0.53) near the centre of mass, or the head's weight "
        "turns the hammer between the pads; held level, the head's centre is on the grip's "
        "line along +x. Keep the palm (y +-0.065 m around ee, from 0.035 m above it) away from "
        "the box's front.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "hammer";
    c.scene = "scenes/metaworld/hammer.xml";
    c.hand_init = Vec3(0.0, 0.4, 0.2);
    c.goal_space = kHammer.goal;
    c.object = "hammer";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const Vec3 hammer = uniform(rng, kHammer.object.lo, kHammer.object.hi);
    place_body("hammer", hammer);
    world().set_joint_state(nail_, 0.0, 0.0);
    obj_init_ = hammer;
    goal_ = world().site_position(nail_head_);
  }

  void evaluate(const Action& a, StepResult& r) override {
    const Vec3 obj = object_position();
    const Eigen::Quaterniond q = object_orientation();
    const Vec3 head = world().body_pose(world().body_id("hammer")).iso() * Vec3(0.16, 0.04, 0.0);
    const Vec3 target = world().site_position(nail_head_);
    // The caging term treats objects as spheres; along the handle, any grip counts.
    Vec3 threshed = obj;
    if (std::abs(obj.x() - tcp().x()) < 0.14) threshed.x() = tcp().x();
    const double quat = std::max(1.0 - (q.coeffs() - Eigen::Quaterniond::Identity().coeffs()).norm() / 0.4, 0.0);
    const CagingParams cp{.pad_success_thresh = 0.02, .xz_thresh = 0.01, .high_density = true};
    const double grab = gripper_caging_reward(a, threshed, obj_init_, cp);
    const bool lifted = head.z() > 0.03;
    const double in_place =
        0.1 * (lifted ? 1.0 : 0.0) + 0.9 * tolerance((target - head).norm(), 0.0, 0.02, 0.2);
    double reward = (2.0 * grab + 6.0 * in_place) * quat;
    const double driven = world().joint_position(nail_);
    r.success = driven > kHammerDriven;
    if (r.success && reward > 5.0) reward = 10.0;
    r.reward = std::clamp(reward, 0.0, 10.0);
    r.info["nail_driven"] = driven;
    report_grasp(r, grab, in_place);
  }

  int nail_ = -1, nail_head_ = -1;
  Vec3 obj_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_hammer(const FamilyOptions& family) {
  return std::make_unique<HammerTask>(family);
}

}  // namespace lwm::metaworld
