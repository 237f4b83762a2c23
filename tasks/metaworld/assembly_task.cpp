// assembly (sawyer_assembly_peg_v3; docs/metaworld-definitions.md), "nut on peg":
// pick the round nut up by its handle and put it over the peg, down around it.
#include "reward_shaping.hpp"
#include "sawyer_grasp_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>

namespace lwm::metaworld {

namespace {

class AssemblyTask final : public SawyerGraspTask {
 public:
  explicit AssemblyTask(const FamilyOptions& family) : SawyerGraspTask(family, make_config()) {
    handle_ = world().site_id("RoundNut-8");
    centre_ = world().site_id("RoundNut");
    peg_top_ = world().site_id("pegTop");
    allow_contact("peg");
    describe(
        "Assembly: pick the round nut up by its handle, carry it over the peg and put it down "
        "around the peg (the goal is the peg's top).",
        "Success: the nut's centre is within " + fmt(kAssembly.success) + " m of the peg's axis "
        "(in x-y) and below the peg's top. obj is a point on the handle. The nut lies flat at a "
        "fixed place: its centre at " + fmt(kAssembly.object.lo) + ". It is a ring 0.038 m thick "
        "whose hole has a radius of 0.029 m (outside 0.067 m), with a handle, a bar along +x from "
        "the ring, 0.02 m thick in y and 0.03 m high, out to 0.16 m from the centre; obj is on the "
        "handle's axis 0.13 m along +x from the centre, level with it. The peg is a cylinder of "
        "radius 0.02 m standing 0.1 m "
        "tall; the goal, its top's centre, is drawn with " + fmt_ranges(kAssembly.goal, "xy") +
            " at z " + fmt(kAssembly.goal.lo.z()) + ". Grip the handle at obj with ee 0.005 m "
            "above it (the claws close along y; the "
        "0.02 m bar stops them at a closure of about 0.78); held so, the nut's centre stays "
        "0.13 m along -x from ee, 0.005 m below it, and the ring hangs 0.024 m below ee. Over "
        "the peg, lower it straight down: the hole leaves 0.009 m around the peg.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "assembly";
    c.scene = "scenes/metaworld/assembly.xml";
    c.goal_space = kAssembly.goal;
    c.object = "RoundNut";
    return c;
  }

  Vec3 object_position() const override { return world().site_position(handle_); }

  void reset_model(std::mt19937_64& rng) override {
    const Vec3 nut = kAssembly.object.lo;
    Vec3 peg_top;
    do {
      peg_top = uniform(rng, config().goal_space.lo, config().goal_space.hi);
    } while ((peg_top - nut).head<2>().norm() < kAssembly.apart);
    place_body("peg", Vec3(peg_top.x(), peg_top.y(), 0.0));
    place_body("RoundNut", nut);
    handle_init_ = world().site_position(handle_);
    goal_ = world().site_position(peg_top_);
  }

  void evaluate(const Action& a, StepResult& r) override {
    const Vec3 handle = object_position();
    const Vec3 centre = world().site_position(centre_);
    Vec3 error = goal_ - centre;
    const double radius = error.head<2>().norm();
    r.success = radius < kAssembly.success && error.z() > 0.0;
    // Meta-World's shaping: a funnel over the peg for the nut's centre, a caging term for the
    // handle, both weighted by how flat the nut is.
    const double threshold = r.success ? 0.02 : 0.01;
    const double target_height = radius > threshold ? 0.02 * std::log(radius - threshold) + 0.2 : 0.0;
    error.z() = target_height - centre.z();
    const bool lifted = centre.z() > 0.04 || radius < threshold;
    const double in_place =
        0.1 * (lifted ? 1.0 : 0.0) +
        0.9 * tolerance(Vec3(error.x(), error.y(), 3.0 * error.z()).norm(), 0.0, 0.02, 0.4);
    const CagingParams cp{.pad_success_thresh = 0.02, .xz_thresh = 0.01, .medium_density = true};
    const double grab = gripper_caging_reward(a, handle, handle_init_, cp);
    const Eigen::Quaterniond q = object_orientation();
    const double quat =
        std::max(1.0 - (q.coeffs() - Eigen::Quaterniond::Identity().coeffs()).norm() / 0.4, 0.0);
    double reward = (2.0 * grab + 6.0 * in_place) * quat;
    if (r.success) reward = 10.0;
    r.reward = std::clamp(reward, 0.0, 10.0);
    r.info["nut_to_peg_xy"] = radius;
    r.info["nut_below_top"] = goal_.z() - centre.z();
    report_grasp(r, grab, in_place);
  }

  int handle_ = -1, centre_ = -1, peg_top_ = -1;
  Vec3 handle_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_assembly(const FamilyOptions& family) {
  return std::make_unique<AssemblyTask>(family);
}

}  // namespace lwm::metaworld
