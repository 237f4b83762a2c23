// disassemble (sawyer_disassemble_peg_v3; docs/metaworld-definitions.md): the round
// nut sits around the peg; pick it up by its handle and lift it off the peg, above a goal height.
// The object is the site "RoundNut-8" on the handle; ranges and the lift: task_ranges.hpp; the nut
// and the peg: assets/scenes/metaworld/nut_and_peg.xml. The grasp holds by pad friction alone.
#include "reward_shaping.hpp"
#include "sawyer_grasp_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/error.hpp>
#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace lwm::metaworld {

namespace {

// The nut's centre when it lies on the table (its ring's capsules have radius 0.019 m).
constexpr double kNutRest = 0.019;

class DisassembleTask final : public SawyerGraspTask {
 public:
  explicit DisassembleTask(const FamilyOptions& family) : SawyerGraspTask(family, make_config()) {
    handle_ = world().site_id("RoundNut-8");
    centre_ = world().site_id("RoundNut");
    if (handle_ < 0 || centre_ < 0) throw Error("metaworld/disassemble: scene lacks the nut's sites");
    allow_contact("peg");
    describe(
        "Disassemble: the round nut sits around the peg; pick it up by its handle and lift it off "
        "the peg, obj above the goal's height.",
        "Success: obj's z above the goal's z. obj is a point on the handle. The nut is a ring "
        "0.038 m thick whose hole has a radius of 0.029 m (outside 0.067 m), with a handle, a bar "
        "along +x from the ring, 0.02 m thick in y and 0.03 m high, out to 0.16 m from the "
        "centre; obj is on the handle's axis 0.13 m along +x from the centre, level with it. The "
        "nut lies flat on the table around the peg (a cylinder of radius 0.02 m, 0.1 m tall), its "
        "centre drawn with " + fmt_ranges(kDisassemble.object, "xy") + ", " + fmt(kNutRest) +
            " m up; goal = the nut's centre + " + fmt(kDisassembleLift) + " with the centre taken "
            "at z " + fmt(kDisassemble.object.lo.z()) + ". Grip the handle 0.05 m from obj towards "
            "the ring, ee 0.005 m above the handle's axis (the claws close along y; the 0.02 m bar "
            "stops them at a closure of about 0.78), and lift straight up: the ring clears the "
            "peg's top once the nut's centre is 0.12 m up.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "disassemble";
    c.scene = "scenes/metaworld/disassemble.xml";
    c.hand_init = {0.0, 0.4, 0.2};
    c.goal_space = {kDisassemble.goal.lo + Vec3(0, 0, 0.005), kDisassemble.goal.hi + Vec3(0, 0, 0.005)};
    c.object = "RoundNut";
    return c;
  }

  Vec3 object_position() const override { return world().site_position(handle_); }

  void reset_model(std::mt19937_64& rng) override {
    Vec3 nut, unused;
    std::tie(nut, unused) = uniform_apart(rng, kDisassemble.object, kDisassemble.goal, kDisassemble.apart);
    place_body("peg", Vec3(nut.x(), nut.y(), 0.0));
    place_body("RoundNut", Vec3(nut.x(), nut.y(), kNutRest));
    goal_ = nut + kDisassembleLift;
    handle_init_ = object_position();
  }

  void evaluate(const Action& a, StepResult& r) override {
    // Meta-World's disassemble reward: 2 for the caging term at the handle (its x taken at the
    // hand's while within 0.01 m of it) plus 6 for the nut's centre 0.1 m above the goal (0.1 once
    // the nut is off the table, 0.9 long-tailed within 0.02 m), both times how flat the nut is;
    // 10 on success.
    const Vec3 handle = object_position();
    const Vec3 centre = world().site_position(centre_);
    Vec3 caged = handle;
    if (std::abs(handle.x() - hand().x()) < 0.01) caged.x() = hand().x();
    const double grab = gripper_caging_reward(
        a, caged, handle_init_,
        {.obj_radius = 0.015, .pad_success_thresh = 0.02, .object_reach_radius = 0.01,
         .xz_thresh = 0.01, .high_density = true});
    const double lifted = centre.z() > 0.02 ? 1.0 : 0.0;
    const double in_place =
        0.1 * lifted + 0.9 * tolerance((goal_ + Vec3(0, 0, 0.1) - centre).norm(), 0.0, 0.02, 0.2);
    const Eigen::Quaterniond q = object_orientation();  // the nut rests at the identity
    const double flat =
        std::max(1.0 - (q.coeffs() - Eigen::Quaterniond::Identity().coeffs()).norm() / 0.4, 0.0);
    r.success = handle.z() > goal_.z();
    r.reward = r.success ? 10.0 : std::clamp((2.0 * grab + 6.0 * in_place) * flat, 0.0, 10.0);
    r.info["obj_to_target"] = (handle - goal_).norm();
    r.info["nut_height"] = centre.z();
    report_grasp(r, grab, in_place);
  }

  int handle_ = -1, centre_ = -1;
  Vec3 handle_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_disassemble(const FamilyOptions& family) {
  return std::make_unique<DisassembleTask>(family);
}

}  // namespace lwm::metaworld
