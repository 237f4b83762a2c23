// push-back, sweep-into, sweep, soccer (sawyer_push_back_v3, sawyer_sweep_into_goal_v3,
// sawyer_sweep_v3, sawyer_soccer_v3; docs/metaworld-definitions.md): bring a block
// over the table to a goal on the table: back towards the robot, into the table's hole, or
// sideways to near the table's +x edge; or get a ball into a soccer goal.
// They share Meta-World's pushing caging term (SawyerGraspTask::pushing_caging_reward) and differ
// in their ranges (task_ranges.hpp), scenes and how the reward joins caging and progress.
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

namespace lwm::metaworld {

namespace {

/// How a variant's reward joins its caging term and the block's progress (Meta-World's shapes).
enum class PushReward {
  /// hamacher(caging, in_place), plus 1 + 5 in_place with the tcp at the block, the gripper
  /// partly closed and the block 1 cm on its way (push-back).
  hamacher_with_bonus,
  /// 2 caging + 6 hamacher(caging, in_place) (sweep, sweep-into).
  weighted,
  /// 3 caging + 6.5 in_place, in_place cut down for a ball beside the goal past its line (soccer).
  soccer,
};

/// Where a variant's goal comes from.
enum class PushGoal {
  drawn,             ///< from the ranges' goal box, apart from the block
  fixed,             ///< the goal box is a point; the block is drawn apart from it
  block_y,           ///< sweep: the box's x and z, the block's starting y
};

struct PushedVariant {
  const char* name;
  const char* scene;
  const DrawnRanges& ranges;
  PushGoal goal;
  bool planar;             ///< success and in_place measure x-y only (the goal at the block's z)
  PushCagingParams caging;
  PushReward reward;
  const char* object;      ///< the scene body slid
  const char* goal_body;   ///< a body moved to the goal on reset (nullptr: none)
  Vec3 scale;              ///< distances to the goal count each axis this many times
  const char* text;
  std::string geometry;
};

const std::string kBlock = "The block is a cube of half size 0.02 m (its centre 0.02 m above the table) of ";

const PushedVariant kPushBackVariant{
    "push-back", "scenes/metaworld/push-back.xml", kPushBack, PushGoal::drawn, false,
    {0.007, 0.003, 0.01}, PushReward::hamacher_with_bonus, "block", nullptr, {1, 1, 1},
    "Push back: bring the block from the far side of the table back towards the robot, to the "
    "goal position on the table.",
    "Success: the block's centre is within " + fmt(kPushBack.success) + " m of the goal. " +
        kBlock + "0.75 kg, friction 2, drawn with " + fmt_ranges(kPushBack.object, "xy") +
        "; the goal (z = " + fmt(kPushBack.goal.lo.z()) + ", the block's centre height) with " +
        fmt_ranges(kPushBack.goal, "xy") + ", at least " + fmt(kPushBack.apart) +
        " m from the block in x-y. The claws close along y; closed around the block with ee about "
        "0.01 m above its centre they hold it while it slides. The gripper's lowest point is "
        "0.015 m below ee."};

const PushedVariant kSweepIntoVariant{
    "sweep-into", "scenes/metaworld/sweep-into.xml", kSweepInto, PushGoal::fixed, true,
    {0.02, 0.005, 0.01}, PushReward::weighted, "block", nullptr, {1, 1, 1},
    "Sweep into: slide the block over the table into the square hole in the table; goal is the "
    "hole's centre.",
    "Success: the block's centre within " + fmt(kSweepInto.success) + " m of the goal in x-y "
        "(height does not count). The hole, 0.2 x 0.2 m, is centred at " +
        fmt(Vec3(kSweepIntoGoal.x(), kSweepIntoGoal.y(), 0.0)) + " with a pocket 0.04 m deep "
        "under it; goal = " + fmt(kSweepIntoGoal) + ". " + kBlock + "0.01 kg, drawn with " +
        fmt_ranges(kSweepInto.object, "xy") + ", at least " + fmt(kSweepInto.apart) +
        " m from the goal in x-y. The claws close along y; closed around the block with ee about "
        "0.01 m above its centre they hold it while it slides; the light block may be carried "
        "over the hole as well. The gripper's lowest point is 0.015 m below ee."};

const PushedVariant kSweepVariant{
    "sweep", "scenes/metaworld/sweep.xml", kSweep, PushGoal::block_y, false,
    {0.02, 0.01, 0.005}, PushReward::weighted, "block", nullptr, {1, 1, 1},
    "Sweep: slide the block sideways along the table towards its +x edge, to the goal position.",
    "Success: the block's centre within " + fmt(kSweep.success) + " m of the goal. " + kBlock +
        "0.1 kg, drawn with " + fmt_ranges(kSweep.object, "xy") + "; goal = (" +
        fmt(kSweepGoalX) + ", the block's starting y, " + fmt(kSweepGoalZ) + "). The claws close "
        "along y; closed around the block with ee about 0.01 m above its centre they hold it "
        "while it slides. The gripper's lowest point is 0.015 m below ee."};

const PushedVariant kSoccerVariant{
    "soccer", "scenes/metaworld/soccer.xml", kSoccer, PushGoal::drawn, false,
    {0.013, 0.01, 0.005}, PushReward::soccer, "ball", "soccer_goal", kSoccerScale,
    "Soccer: get the ball lying on the table into the soccer goal; goal is the middle of the "
    "goal's floor.",
    "Success: |(obj - goal) * (" + fmt(kSoccerScale.x()) + ", 1, 1)| <= " + fmt(kSoccer.success) +
        ", i.e. the ball inside the goal, within about 0.02 m of its middle in x. The ball is a "
        "sphere of radius 0.026 m (0.04 kg; it rolls freely), drawn with " +
        fmt_ranges(kSoccer.object, "xy") + "; the goal with " + fmt_ranges(kSoccer.goal, "xy") +
        ", at least " + fmt(kSoccer.apart) + " m from the ball in x-y. The soccer goal stands "
        "around goal, its mouth towards -y: side walls at goal x +-0.09, a roof from 0.154 m up "
        "reaching 0.064 m in front of goal, and a back leaning from goal y + 0.049 at the table "
        "to goal y - 0.001 at the top; a ball rolled in rests against the back with its centre "
        "about 0.014 m behind goal. The hand cannot follow the ball in: the wrist (a vertical "
        "capsule of radius 0.035 m round ee's axis, from 0.105 m above ee) meets the roof once ee "
        "is less than 0.1 m in front of goal. Carry the ball between the pads to in line with the "
        "goal, let go, and push it with the closed claws at full speed so that it rolls in." +
        std::string(kGripperShape)};

class PushedObjectTask final : public SawyerGraspTask {
 public:
  PushedObjectTask(const FamilyOptions& family, const PushedVariant& v)
      : SawyerGraspTask(family, make_config(v)), v_(v) {
    describe(v.text, v.geometry);
  }

 private:
  static TaskConfig make_config(const PushedVariant& v) {
    TaskConfig c;
    c.name = v.name;
    c.scene = v.scene;
    c.goal_space = v.ranges.goal;
    c.object = v.object;
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const DrawnRanges& r = v_.ranges;
    switch (v_.goal) {
      case PushGoal::drawn: std::tie(obj_init_, goal_) = uniform_apart(rng, r.object, r.goal, r.apart); break;
      case PushGoal::fixed:
        std::tie(obj_init_, goal_) = uniform_apart(rng, r.object, {r.goal.lo, r.goal.lo}, r.apart);
        break;
      case PushGoal::block_y:
        obj_init_ = uniform(rng, r.object.lo, r.object.hi);
        goal_ = {r.goal.lo.x(), obj_init_.y(), r.goal.lo.z()};
        break;
    }
    place_body(v_.object, obj_init_);
    if (v_.goal_body) place_body(v_.goal_body, goal_);
  }

  /// The block's distance to the goal (at the block's height when planar), axes scaled.
  double distance(const Vec3& obj, const Vec3& goal) const {
    return (obj - (v_.planar ? Vec3(goal.x(), goal.y(), obj.z()) : goal)).cwiseProduct(v_.scale).norm();
  }

  void evaluate(const Action&, StepResult& r) override {
    // Meta-World's rewards for these tasks: in_place long-tailed within 0.05 m (soccer: its
    // radius) with the block's starting distance as margin (soccer: how far the ball has come,
    // as Meta-World has it), the caging term of pushing_caging_reward, joined as PushReward says;
    // 10 within that radius.
    const Vec3 obj = object_position();
    const bool soccer = v_.reward == PushReward::soccer;
    const double to_target = distance(obj, goal_);
    const double start_to_target = distance(obj_init_, goal_);
    const double tcp_to_obj = (obj - tcp()).norm();
    const double radius = soccer ? v_.ranges.success : 0.05;
    double in_place = tolerance(to_target, 0.0, radius,
                                soccer ? distance(obj, obj_init_) : start_to_target);
    const double caging = pushing_caging_reward(obj, obj_init_, v_.caging);
    double reward = 0.0;
    switch (v_.reward) {
      case PushReward::hamacher_with_bonus:
        reward = hamacher_product(caging, in_place);
        if (tcp_to_obj < 0.01 && r.obs[3] > 0 && r.obs[3] < 0.55 && start_to_target - to_target > 0.01)
          reward += 1.0 + 5.0 * in_place;
        break;
      case PushReward::weighted: reward = 2.0 * caging + 6.0 * hamacher_product(caging, in_place); break;
      case PushReward::soccer: {
        const double goal_line = goal_.y() - 0.1;
        if (obj.y() > goal_line && std::abs(obj.x() - goal_.x()) > 0.1)
          in_place = std::clamp(in_place - 2.0 * (obj.y() - goal_line) / (1.0 - goal_line), 0.0, 1.0);
        reward = 3.0 * caging + 6.5 * in_place;
        break;
      }
    }
    r.success = to_target <= v_.ranges.success;
    r.reward = to_target < radius ? 10.0 : reward;
    r.info["obj_to_target"] = to_target;
    r.info["tcp_to_obj"] = tcp_to_obj;
    r.info["near_object"] = tcp_to_obj <= 0.03 ? 1.0 : 0.0;
    report_grasp(r, caging, in_place);
  }

  const PushedVariant& v_;
  Vec3 obj_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_push_back(const FamilyOptions& family) {
  return std::make_unique<PushedObjectTask>(family, kPushBackVariant);
}

std::unique_ptr<Task> make_sweep_into(const FamilyOptions& family) {
  return std::make_unique<PushedObjectTask>(family, kSweepIntoVariant);
}

std::unique_ptr<Task> make_sweep(const FamilyOptions& family) {
  return std::make_unique<PushedObjectTask>(family, kSweepVariant);
}

std::unique_ptr<Task> make_soccer(const FamilyOptions& family) {
  return std::make_unique<PushedObjectTask>(family, kSoccerVariant);
}

}  // namespace lwm::metaworld
