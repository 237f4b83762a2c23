// door (robosuite door.py with use_latch; docs/robosuite.md, "Robosuite's definitions"): turn the
// handle to release the latch, then pull the door open; success when the hinge is open far enough
// (ranges and angle: task_ranges.hpp).
//
// The latch: how robosuite's door model blocks the door was not traced. Here the hinge is held
// shut (a stiff servo at 0) until the handle has been turned past kUnlatch; from then on the door
// swings freely for the rest of the episode (the bolt stays back).
#include "panda_osc_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/error.hpp>
#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>

namespace lwm::robosuite {

namespace {

class DoorTask final : public PandaOscTask {
 public:
  static constexpr double kUnlatch = 0.35;  ///< rad of the handle that releases the latch
  static constexpr double kHandleZ = 0.12;   ///< handle above the table top (door frame origin)

  explicit DoorTask(const FamilyOptions& family) : PandaOscTask(family, make_config()) {
    frame_ = require_body("door_frame");
    allow_contact("door");
    hinge_ = require_joint("door_hinge");
    latch_ = require_joint("door_latch");
    handle_ = world().site_id("handle");
    centre_ = world().site_id("door_centre");
    if (handle_ < 0 || centre_ < 0) throw Error("robosuite/door: the scene lacks its sites");
    describe(
        "Door: turn the door's lever handle down to release the latch, then pull the door open "
        "towards the robot.",
        "the middle of the handle's bar.",
        "the point on the door's hinge axis at the handle's height (the door turns about the "
        "vertical line through it).",
        "Success: the door is open more than " + fmt(kDoor.success) + " rad (it opens up to "
        "0.4 rad). The door panel (0.44 m wide, 0.04 m thick) faces the robot 0.1 m behind the "
        "vertical line through goal and spans 0.44 m from it, roughly along +y; it opens towards "
        "the robot (-x), turning counter-clockwise seen from above when the handle lies at +y from "
        "the hinge. The handle is a lever: a spindle sticks 0.1 m out of the panel, 0.4 m from the "
        "hinge line, and a bar of radius 0.012 m runs from it 0.1 m back towards the hinge, in the "
        "plane through the hinge line (obj is the bar's middle, 0.35 m from the hinge line). The "
        "latch holds the door shut until the bar's free end has been pushed down so that the lever "
        "turns more than 0.35 rad (0.03 m down at 0.085 m from the spindle); a spring turns it "
        "back up when let go, and the door stays unlatched. Between the bar and the panel is a "
        "0.088 m gap: with the fingers closed (a 0.02 x 0.036 m block) the gripper fits into it "
        "(its palm, 0.06 m thick, 0.048 m above ee, passes over the bar) and can "
        "pull the bar along the door's circle. The finger tips are 0.01 m below ee.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "door";
    c.scene = "scenes/robosuite/door.xml";
    c.workspace = {{-0.4, -0.25, 0.85}, {0.05, 0.2, 1.3}};
    c.object_floor_z = 0.8;  // obj is the handle, on the door
    c.object = "handle";
    // door_pos, handle_pos, door_to_eef_pos, handle_to_eef_pos, hinge_qpos, handle_qpos
    c.object_obs = 14;
    c.object_obs_low.resize(14);
    c.object_obs_high.resize(14);
    c.object_obs_low << -1.5, -1.5, 0.0, -1.5, -1.5, 0.0, -2, -2, -2, -2, -2, -2, -0.1, -0.1;
    c.object_obs_high << 1.5, 1.5, 2.5, 1.5, 1.5, 2.5, 2, 2, 2, 2, 2, 2, 0.5, 1.1;
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    Pose p;
    const Box& d = kDoor.offset;
    p.pos = Vec3(kDoor.origin.x() + uniform(rng, d.lo.x(), d.hi.x()),
                 kDoor.origin.y() + uniform(rng, d.lo.y(), d.hi.y()), kDoor.origin.z());
    p.rot = Eigen::Quaterniond(
        Eigen::AngleAxisd(uniform(rng, kDoor.yaw_lo, kDoor.yaw_hi), Vec3::UnitZ()));
    world().set_body_pose(frame_, p);
    goal_ = p.pos + Vec3(0, 0, kHandleZ);
    latched_ = true;
    world().set_joint_servo(hinge_, 0.0, 0.0, kLatchTorque, 0.5);
  }

  Vec3 object_position() const override { return world().site_position(handle_); }

  Eigen::VectorXd object_observation() const override {
    const Vec3 door = world().site_position(centre_), handle = object_position();
    Eigen::VectorXd o(14);
    o << door, handle, door - tcp(), handle - tcp(), world().joint_position(hinge_),
        world().joint_position(latch_);
    return o;
  }

  // Robosuite's shaped reward: 0.25 (1 - tanh(10 d)) for the tcp near the handle plus
  // 0.25 |handle| / (pi/2) for turning it (at most 0.25); 1 on success.
  // The latch lets go as soon as the handle passes kUnlatch, within a control step too.
  void after_physics_step() override {
    if (latched_ && world().joint_position(latch_) > kUnlatch) {
      latched_ = false;
      world().clear_joint_servo(hinge_);
    }
  }

  void evaluate(const Action&, StepResult& r) override {
    const double hinge = world().joint_position(hinge_);
    const double handle = world().joint_position(latch_);
    const double d = (object_position() - tcp()).norm();
    r.success = hinge > kDoor.success;
    const double reach = 0.25 * (1.0 - std::tanh(10.0 * d));
    const double turn = std::clamp(0.25 * std::abs(handle) / (M_PI / 2), -0.25, 0.25);
    r.reward = r.success ? 1.0 : reach + turn;
    r.info["hinge_qpos"] = hinge;
    r.info["handle_qpos"] = handle;
    r.info["latched"] = latched_ ? 1.0 : 0.0;
    r.info["tcp_to_handle"] = d;
  }

  static constexpr double kLatchTorque = 1000.0;  ///< N m: nothing the arm does opens it
  int frame_ = -1, hinge_ = -1, latch_ = -1, handle_ = -1, centre_ = -1;
  bool latched_ = true;
};

}  // namespace

std::unique_ptr<Task> make_door(const FamilyOptions& family) {
  return std::make_unique<DoorTask>(family);
}

}  // namespace lwm::robosuite
