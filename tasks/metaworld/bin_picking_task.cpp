// bin-picking (sawyer_bin_picking_v3; docs/metaworld-definitions.md): pick the cube
// out of bin A and put it into bin B; the target is a fixed point on bin B's floor.
#include "reward_shaping.hpp"
#include "sawyer_grasp_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>

namespace lwm::metaworld {

namespace {

class BinPickingTask final : public SawyerGraspTask {
 public:
  explicit BinPickingTask(const FamilyOptions& family) : SawyerGraspTask(family, make_config()) {
    allow_contact("binA");
    allow_contact("binB");
    describe(
        "Bin picking: grasp the cube in the left bin (A), lift it out over the bin walls, move it "
        "over the right bin (B) and put it down there.",
        "Success: the cube's centre is within " + fmt(kBinPicking.success) + " m of the goal, a "
        "fixed point " + fmt(kBinPickingGoal) + " where the cube rests on the middle of bin B's "
        "floor. The cube (half size 0.02 m, 0.1 kg) starts upright with " +
            fmt_ranges(kBinPicking.object, "xy") + ", its centre " +
            fmt(kBinPicking.object.lo.z()) + " m above the table. Bin A spans x [-0.235, -0.005], "
            "bin B x [0.005, 0.235], both y [0.6, 0.8]; "
        "their walls are 0.06 m high and 0.005 m thick, and their floors 0.004 m thick. The hand "
        "may not go lower than ee z = 0.045, so grasp the cube's upper half. Open, the claws span "
        "y +-0.055 m around ee: keep ee y within [0.665, 0.735] inside a bin so that they clear "
        "its near and far walls (closing then centres the cube between the pads); the claws "
        "reach 0.015 m below ee and a held cube hangs about 0.045 m below ee, so move between "
        "the bins with ee above z = 0.13.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "bin-picking";
    c.scene = "scenes/metaworld/bin-picking.xml";
    c.hand_box = {{-0.5, 0.40, 0.07}, {0.5, 1.0, 0.5}};
    c.goal_space = kBinPicking.goal;
    c.object = "cube";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const Vec3 obj = uniform(rng, kBinPicking.object.lo, kBinPicking.object.hi);
    place_body("cube", obj);
    obj_init_ = obj;
    goal_ = world().site_position(world().site_id("bin_goal"));
  }

  void evaluate(const Action& a, StepResult& r) override {
    const Vec3 obj = object_position();
    const Vec3 h = hand();
    const double to_goal = (obj - goal_).norm();
    const double in_place =
        tolerance(to_goal, 0.0, kBinPicking.success, (obj_init_ - goal_).norm());
    // A floor made of two funnels around the start and the target keeps the hand above the
    // bin walls while it travels between them.
    double floor = 1e9;
    for (const Vec3& c : {obj_init_, goal_}) {
      const double radius = (h - c).head<2>().norm();
      floor = std::min(floor, radius > 0.03 ? 0.02 * std::log(radius - 0.03) + 0.2 : 0.0);
    }
    const double above_floor =
        h.z() >= floor ? 1.0 : tolerance(std::max(floor - h.z(), 0.0), 0.0, 0.01, 0.05);
    const double grasp =
        gripper_caging_reward(a, obj, obj_init_, {.xz_thresh = 0.01, .high_density = true});
    double reward = hamacher_product(grasp, in_place);
    const bool near_object = (obj - h).norm() < 0.07;
    const bool pinched_without_object = r.obs[3] < 0.3;
    const bool lifted = obj.z() - 0.02 > obj_init_.z();
    const bool grasp_success = near_object && lifted && !pinched_without_object;
    if (grasp_success) reward += 1.0 + 5.0 * hamacher_product(above_floor, in_place);
    if (to_goal < kBinPicking.success) reward = 10.0;
    r.reward = std::min(reward, 10.0);
    r.success = to_goal <= kBinPicking.success;
    r.info["obj_to_target"] = to_goal;
    r.info["grasp_success"] = grasp_success ? 1.0 : 0.0;
    report_grasp(r, grasp, in_place);
  }

  Vec3 obj_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_bin_picking(const FamilyOptions& family) {
  return std::make_unique<BinPickingTask>(family);
}

}  // namespace lwm::metaworld
