// peg-insert-side (sawyer_peg_insertion_side_v3; docs/metaworld-definitions.md):
// pick up the square peg lying on the table and push its head end sideways into the tunnel of a
// block (ranges, goal offset and radius: task_ranges.hpp). The grasp holds by pad friction alone.
#include "reward_shaping.hpp"
#include "sawyer_grasp_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

namespace lwm::metaworld {

namespace {

class PegInsertSideTask final : public SawyerGraspTask {
 public:
  explicit PegInsertSideTask(const FamilyOptions& family) : SawyerGraspTask(family, make_config()) {
    grasp_site_ = world().site_id("pegGrasp");
    head_site_ = world().site_id("pegHead");
    allow_contact("box");
    describe(
        "Peg insert side: pick up the square peg lying on the table and push its head end "
        "sideways into the square tunnel of the block; the goal is a point inside the tunnel.",
        "The peg is 0.24 m long along x with a 0.03 x 0.03 m section (0.1 kg), lying flat with "
        "its centre 0.015 m above the table, drawn with " +
            fmt_ranges(kPegInsertSide.object, "xy") + ". obj is a point on it 0.03 m along +x "
            "from its centre and 0.01 m up; its head, the end that goes in, is 0.1 m along -x "
            "from the centre (obj - (0.13, 0, 0.01)). The block (0.192 m in x, 0.2 m in y, 0.2 m "
            "tall) stands with its origin drawn with " + fmt_ranges(kPegInsertSide.goal, "xy") +
            ", at least " + fmt(kPegInsertSide.apart) + " m from the peg in x-y. The tunnel runs "
            "along x all through it, 0.06 m wide and 0.06 m high (z 0.1..0.16), its mouth facing "
            "+x at block + (0.096, 0, 0.13); goal = block + " + fmt(kPegInsertSideGoal) +
            ", 0.066 m inside. Success: |(head - goal) * (1, 2, 2)| <= " +
            fmt(kPegInsertSide.success) + " (y and z count twice). The claws close along y: grip "
            "the peg across its width with ee 0.01 m above its centre, near the centre so that "
            "it stays level, let the grip settle, lift it, line it up with the tunnel from the "
            "+x side (its centre at the tunnel's height) and push it in along -x. Keep the palm "
            "(x +-0.025 m around ee, from 0.035 m above it) off the block's face.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "peg-insert-side";
    c.scene = "scenes/metaworld/peg-insert-side.xml";
    c.goal_space = {kPegInsertSide.goal.lo + kPegInsertSideGoal,
                    kPegInsertSide.goal.hi + kPegInsertSideGoal};
    c.object = "peg";
    return c;
  }

  Vec3 object_position() const override { return world().site_position(grasp_site_); }

  void reset_model(std::mt19937_64& rng) override {
    const auto [peg, box] =
        uniform_apart(rng, kPegInsertSide.object, kPegInsertSide.goal, kPegInsertSide.apart);
    place_body("peg", peg);
    place_body("box", box);
    box_ = box;
    obj_init_ = object_position();
    head_init_ = world().site_position(head_site_);
    goal_ = box + kPegInsertSideGoal;
  }

  double scaled_to_goal(const Vec3& head) const {
    return (head - goal_).cwiseProduct(kPegInsertSideScale).norm();
  }

  void evaluate(const Action& a, StepResult& r) override {
    // Meta-World's v2 reward: the caging term, and the head's (scaled) progress to the goal, cut
    // where the head is in front of the block below or above the tunnel's mouth; 1 + 5 x that
    // once the peg is lifted near the hand; 10 on success.
    const Vec3 obj = object_position();
    const Vec3 head = world().site_position(head_site_);
    const double to_goal = scaled_to_goal(head);
    double in_place = tolerance(to_goal, 0.0, kPegInsertSide.success, scaled_to_goal(head_init_));
    const double below = prism_tolerance(head, box_ + Vec3(0.11, 0.1, 0.01), box_ + Vec3(0.15, -0.1, 0.096));
    const double above = prism_tolerance(head, box_ + Vec3(0.11, 0.1, 0.16), box_ + Vec3(0.17, -0.1, 0.19));
    in_place = hamacher_product(in_place, hamacher_product(above, below));
    const double tcp_to_obj = (obj - tcp()).norm();
    double grasp = gripper_caging_reward(
        a, obj, obj_init_,
        {.obj_radius = 0.0075, .pad_success_thresh = 0.03, .object_reach_radius = 0.01,
         .xz_thresh = 0.005, .high_density = true});
    const bool lifted = tcp_to_obj < 0.08 && r.obs[3] > 0 && obj.z() - 0.01 > obj_init_.z();
    if (lifted) grasp = 1.0;
    double reward = hamacher_product(grasp, in_place);
    if (lifted) reward += 1.0 + 5.0 * in_place;
    r.success = to_goal <= kPegInsertSide.success;
    if (r.success) reward = 10.0;
    r.reward = reward;
    r.info["obj_to_target"] = to_goal;
    r.info["tcp_to_obj"] = tcp_to_obj;
    report_grasp(r, grasp, in_place);
  }

  int grasp_site_ = -1, head_site_ = -1;
  Vec3 box_ = Vec3::Zero(), obj_init_ = Vec3::Zero(), head_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_peg_insert_side(const FamilyOptions& family) {
  return std::make_unique<PegInsertSideTask>(family);
}

}  // namespace lwm::metaworld
