// stack (robosuite stack.py; docs/robosuite.md, "Robosuite's definitions"): grasp the red cube and
// set it down on the green one; success when the red cube is lifted off the table, touches the
// green one and is no longer grasped (ranges and height: task_ranges.hpp). The grasp holds by pad
// friction alone.
#include "panda_osc_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>

namespace lwm::robosuite {

namespace {

class StackTask final : public PandaOscTask {
 public:
  static constexpr double kTableZ = 0.8;  ///< the table's top (the scene's)

  explicit StackTask(const FamilyOptions& family) : PandaOscTask(family, make_config()) {
    cube_a_ = require_body("cubeA");
    cube_b_ = require_body("cubeB");
    allow_contact("cubeB");
    const double on_top = kStack.half_b * 2 + kStack.half_a;
    describe(
        "Stack: grasp the red cube and set it down on the green cube, then let go.",
        "the centre of the red cube.",
        "where the red cube's centre is when it rests on the green cube: the green cube's centre "
        "at the start plus (0, 0, " + fmt(kStack.half_b + kStack.half_a) + ").",
        "Success: the red cube's centre is higher than z = " + fmt(kTableZ + kStack.lift) +
            ", it touches the green cube and the pads no longer hold it. The red cube's edge is " +
            fmt(2 * kStack.half_a, 3) + " m (64 g), the green cube's " + fmt(2 * kStack.half_b, 3) +
            " m (125 g); both stand within " + fmt(kStack.xy) + " m of (0, 0) on a 0.8 x 0.8 m "
            "table whose top is z = " + fmt(kTableZ) + ", apart, each turned by a random yaw. "
            "Resting on the green cube, the red cube's centre is " + fmt(on_top, 3) +
            " m above the table. The pads are 0.05 m tall and end 0.01 m below ee: grasp with "
            "ee about 0.002 m above the red cube's centre, carry it high enough to clear the "
            "green cube, lower it until it sits on it, and open the gripper.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "stack";
    c.scene = "scenes/robosuite/stack.xml";
    // ee at least 0.815: the finger tips 5 mm above the table (lift's floor)
    c.workspace = {{-0.3, -0.2, 0.815}, {0.12, 0.2, 1.25}};
    c.object_floor_z = 0.0;  // the table has no rim
    c.object = "cubeA";
    // cubeA_pos, cubeA_quat (xyzw), cubeB_pos, cubeB_quat, cubeA_to_cubeB, gripper_to_cubeA,
    // gripper_to_cubeB (robosuite's object observables, in its order)
    c.object_obs = 23;
    c.object_obs_low.resize(23);
    c.object_obs_high.resize(23);
    c.object_obs_low << -1.5, -1.5, 0.0, -1, -1, -1, -1, -1.5, -1.5, 0.0, -1, -1, -1, -1, -2, -2, -2,
        -2, -2, -2, -2, -2, -2;
    c.object_obs_high << 1.5, 1.5, 2.5, 1, 1, 1, 1, 1.5, 1.5, 2.5, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2,
        2;
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    // robosuite's UniformRandomSampler with ensure_valid_placement: each object drawn again
    // while its horizontal radius overlaps one placed before it.
    const double apart = std::sqrt(2.0) * (kStack.half_a + kStack.half_b);
    Vec3 a, b;
    do {
      a = {uniform(rng, -kStack.xy, kStack.xy), uniform(rng, -kStack.xy, kStack.xy), 0.0};
      b = {uniform(rng, -kStack.xy, kStack.xy), uniform(rng, -kStack.xy, kStack.xy), 0.0};
    } while ((a - b).norm() <= apart);
    place_free(cube_a_, {a.x(), a.y(), kTableZ + kStack.half_a}, uniform(rng, -M_PI, M_PI));
    place_free(cube_b_, {b.x(), b.y(), kTableZ + kStack.half_b}, uniform(rng, -M_PI, M_PI));
    goal_ = Vec3(b.x(), b.y(), kTableZ + 2 * kStack.half_b + kStack.half_a);
  }

  Vec3 object_position() const override { return world().body_pose(cube_a_).pos; }

  Eigen::VectorXd object_observation() const override {
    const Pose a = world().body_pose(cube_a_), b = world().body_pose(cube_b_);
    Eigen::VectorXd o(23);
    o << a.pos, a.rot.x(), a.rot.y(), a.rot.z(), a.rot.w(), b.pos, b.rot.x(), b.rot.y(), b.rot.z(),
        b.rot.w(), b.pos - a.pos, a.pos - tcp(), b.pos - tcp();
    return o;
  }

  // Robosuite's staged reward: the best of reaching (0.25 (1 - tanh(10 d)), plus 0.25 while
  // grasped), lifting (1 once lifted, plus 0.5 (1 - tanh(horizontal distance)) to cubeB) and
  // stacking (2), scaled by 1 / 2.
  void evaluate(const Action&, StepResult& r) override {
    const Vec3 a = world().body_pose(cube_a_).pos, b = world().body_pose(cube_b_).pos;
    const double d = (a - tcp()).norm();
    const bool grasped = pads_touch(cube_a_);
    const bool lifted = a.z() > kTableZ + kStack.lift;
    const bool touching = world().in_contact(cube_a_, cube_b_, 1e-3);
    const double reach = 0.25 * (1.0 - std::tanh(10.0 * d)) + (grasped ? 0.25 : 0.0);
    const double lift = lifted ? 1.0 + 0.5 * (1.0 - std::tanh((a - b).head<2>().norm())) : 0.0;
    r.success = !grasped && lifted && touching;
    const double stack = r.success ? 2.0 : 0.0;
    r.reward = std::max({reach, lift, stack}) / 2.0;
    r.info["cubeA_height"] = a.z() - kTableZ;
    r.info["tcp_to_cubeA"] = d;
    r.info["grasped"] = grasped ? 1.0 : 0.0;
    r.info["cubes_touch"] = touching ? 1.0 : 0.0;
  }

  int cube_a_ = -1, cube_b_ = -1;
};

}  // namespace

std::unique_ptr<Task> make_stack(const FamilyOptions& family) {
  return std::make_unique<StackTask>(family);
}

}  // namespace lwm::robosuite
