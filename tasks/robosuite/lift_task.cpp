// lift (robosuite lift.py; docs/robosuite.md, "Robosuite's definitions"): grasp the cube on the
// table and lift it; success when its centre is high enough above the table top (ranges and
// height: task_ranges.hpp). The grasp holds by pad friction alone.
#include "panda_osc_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <cmath>

namespace lwm::robosuite {

namespace {

class LiftTask final : public PandaOscTask {
 public:
  static constexpr double kTableZ = 0.8;  ///< the table's top (the scene's)

  explicit LiftTask(const FamilyOptions& family) : PandaOscTask(family, make_config()) {
    cube_ = require_body("cube");
    describe(
        "Lift: grasp the cube standing on the table and lift it.",
        "the centre of the cube.",
        "a point " + fmt(kLift.lift) + " m above the cube's start (the cube counts as lifted once "
        "its centre is more than " + fmt(kLift.lift) + " m above the table's top).",
        "Success: the cube's centre is higher than z = " + fmt(kTableZ + kLift.lift) + " (" +
            fmt(kLift.lift) + " m above the table top at z = " + fmt(kTableZ) + "). The cube's "
            "edge is " + fmt(2 * kLift.half_lo, 3) + "-" + fmt(2 * kLift.half_hi, 3) + " m; it "
            "stands within " + fmt(kLift.xy) + " m of (0, 0) on a 0.8 x 0.8 m table centred at "
            "(0, 0), turned by a random yaw. The pads are 0.05 m tall "
        "and end 0.01 m below ee: grasp with ee about 0.002 m above the cube's centre.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "lift";
    c.scene = "scenes/robosuite/lift.xml";
    // ee at least 0.815: the finger tips 5 mm above the table (pressed into it, a finger can
    // be forced past its limit)
    c.workspace = {{-0.3, -0.2, 0.815}, {0.12, 0.2, 1.25}};
    // The table has no rim: a cube knocked off it lands on the floor.
    c.object_floor_z = 0.0;
    c.object = "cube";
    c.object_obs = 10;  // cube_pos, cube_quat (xyzw), gripper_to_cube_pos
    c.object_obs_low.resize(10);
    c.object_obs_high.resize(10);
    c.object_obs_low << -1.5, -1.5, 0.0, -1, -1, -1, -1, -2, -2, -2;
    c.object_obs_high << 1.5, 1.5, 2.5, 1, 1, 1, 1, 2, 2, 2;
    return c;
  }

  // The cube's size is drawn per episode, so its shape (and mass, density 1000) change.
  bool edit_scene(SceneDesc& scene, std::mt19937_64& rng) override {
    half_ = uniform(rng, kLift.half_lo, kLift.half_hi);
    for (Body& b : scene.bodies)
      if (b.name == "cube") {
        b.shapes.front().size = Vec3::Constant(half_);
        b.mass = 1000.0 * std::pow(2.0 * half_, 3);
      }
    return true;
  }

  void reset_model(std::mt19937_64& rng) override {
    const double x = uniform(rng, -kLift.xy, kLift.xy), y = uniform(rng, -kLift.xy, kLift.xy);
    const double yaw = uniform(rng, -M_PI, M_PI);
    place_free(cube_, {x, y, kTableZ + half_}, yaw);
    goal_ = Vec3(x, y, kTableZ + half_ + kLift.lift);
  }

  Vec3 object_position() const override { return world().body_pose(cube_).pos; }

  Eigen::VectorXd object_observation() const override {
    const Pose p = world().body_pose(cube_);
    Eigen::VectorXd o(10);
    o << p.pos, p.rot.x(), p.rot.y(), p.rot.z(), p.rot.w(), p.pos - tcp();
    return o;
  }

  // Robosuite's shaped reward: reaching 1 - tanh(10 d) plus 0.25 while both pads touch the cube,
  // 2.25 on success, all scaled by 1 / 2.25.
  void evaluate(const Action&, StepResult& r) override {
    const Vec3 cube = object_position();
    const double d = (cube - tcp()).norm();
    const bool grasped = pads_touch(cube_);
    r.success = cube.z() > kTableZ + kLift.lift;
    double reward = 1.0 - std::tanh(10.0 * d) + (grasped ? 0.25 : 0.0);
    if (r.success) reward = 2.25;
    r.reward = reward / 2.25;
    r.info["cube_height"] = cube.z() - kTableZ;
    r.info["tcp_to_cube"] = d;
    r.info["grasped"] = grasped ? 1.0 : 0.0;
  }

  int cube_ = -1;
  double half_ = 0.021;
};

}  // namespace

std::unique_ptr<Task> make_lift(const FamilyOptions& family) {
  return std::make_unique<LiftTask>(family);
}

}  // namespace lwm::robosuite
