// reach (sawyer_reach_v3, task-suites.md A.3): bring the tool centre point within 5 cm of a goal
// in the air; the puck on the table is only a distractor.
#include "reward_shaping.hpp"
#include "tasks.hpp"

namespace lwm::metaworld {

namespace {

class ReachTask final : public SawyerXyzTask {
 public:
  explicit ReachTask(const FamilyOptions& family) : SawyerXyzTask(family, make_config()) {
    describe(
        "Reach: move the gripper's tool centre point (ee) to the goal position, a point in the "
        "air above the table, and keep it there. The puck on the table plays no part; the "
        "gripper may stay open.",
        "Success: the distance between ee and goal is at most 0.05 m. The goal is drawn with "
        "x in [-0.1, 0.1], y in [0.8, 0.9], z in [0.05, 0.3]; the puck (a cylinder of radius "
        "0.02 m and height 0.04 m standing on the table) with x in [-0.1, 0.1], y in [0.6, 0.7], "
        "at least 0.15 m from the goal in x-y.");
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "reach";
    c.scene = "scenes/metaworld/reach.xml";
    c.goal_space = {{-0.1, 0.8, 0.05}, {0.1, 0.9, 0.3}};
    c.object = "puck";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    // Puck and goal are drawn together and redrawn while they are closer than 0.15 m in x-y.
    Vec3 obj, goal;
    do {
      obj = uniform(rng, {-0.1, 0.6, 0.02}, {0.1, 0.7, 0.02});
      goal = uniform(rng, config().goal_space.lo, config().goal_space.hi);
    } while ((obj - goal).head<2>().norm() < 0.15);
    Pose puck;
    puck.pos = obj;
    world().set_body_pose(world().body_id(config().object), puck);
    goal_ = goal;
  }

  void evaluate(const Action&, StepResult& r) override {
    const double d = (tcp() - goal_).norm();
    const double margin = (config().hand_init - goal_).norm();
    const double in_place = tolerance(d, 0.0, kTargetRadius, margin);
    r.reward = 10.0 * in_place;
    r.success = d <= kTargetRadius;
    r.info["tcp_to_goal"] = d;
    r.info["in_place_reward"] = in_place;
    r.info["success"] = r.success ? 1.0 : 0.0;
  }

  static constexpr double kTargetRadius = 0.05;
};

}  // namespace

std::unique_ptr<Task> make_reach(const FamilyOptions& family) {
  return std::make_unique<ReachTask>(family);
}

}  // namespace lwm::metaworld
