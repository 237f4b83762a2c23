// reach and reach-wall (sawyer_reach_v3, sawyer_reach_wall_v3;
// docs/metaworld.md, "Meta-World's definitions"): bring the tool centre point within 5 cm of a goal
// in the air, in reach-wall behind a wall; the puck on the table is only a distractor.
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "tasks.hpp"

namespace lwm::metaworld {

namespace {

struct ReachVariant {
  const char* name;
  const char* scene;
  Box obj_box, goal_space;
  const char* text;
  const char* geometry;
};

const ReachVariant kReach{
    "reach", "scenes/metaworld/reach.xml",
    {{-0.1, 0.6, 0.02}, {0.1, 0.7, 0.02}}, {{-0.1, 0.8, 0.05}, {0.1, 0.9, 0.3}},
    "Reach: move the gripper's tool centre point (ee) to the goal position, a point in the "
    "air above the table, and keep it there. The puck on the table plays no part; the "
    "gripper may stay open.",
    "Success: the distance between ee and goal is at most 0.05 m. The goal is drawn with "
    "x in [-0.1, 0.1], y in [0.8, 0.9], z in [0.05, 0.3]; the puck (a cylinder of radius "
    "0.02 m and height 0.04 m standing on the table) with x in [-0.1, 0.1], y in [0.6, 0.7], "
    "at least 0.15 m from the goal in x-y."};

const ReachVariant kReachWall{
    "reach-wall", "scenes/metaworld/reach-wall.xml",
    {{-0.05, 0.6, 0.015}, {0.05, 0.65, 0.015}}, {{-0.05, 0.85, 0.05}, {0.05, 0.9, 0.3}},
    "Reach with a wall: move the gripper's tool centre point (ee) to the goal position, a "
    "point in the air behind a wall, without touching the wall, and keep it there. The puck "
    "on the table plays no part; the gripper may stay open.",
    "Success: the distance between ee and goal is at most 0.05 m. A wall (a box) stands on "
    "the table spanning x [-0.02, 0.22], y [0.74, 0.76], z [0, 0.12]; the gripper reaches "
    "0.015 m below ee, so cross the wall with ee above z = 0.15. The goal is drawn with x in "
    "[-0.05, 0.05], y in [0.85, 0.9], z in [0.05, 0.3]; the puck (a cylinder of radius 0.03 m "
    "and height 0.03 m standing on the table) with x in [-0.05, 0.05], y in [0.6, 0.65], at "
    "least 0.15 m from the goal in x-y."};

class ReachTask final : public SawyerXyzTask {
 public:
  ReachTask(const FamilyOptions& family, const ReachVariant& v)
      : SawyerXyzTask(family, make_config(v)), v_(v) {
    describe(v.text, v.geometry);
    wall_ = world().body_id("wall");  // reach-wall only
  }

 private:
  static TaskConfig make_config(const ReachVariant& v) {
    TaskConfig c;
    c.name = v.name;
    c.scene = v.scene;
    c.goal_space = v.goal_space;
    c.object = "puck";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const auto [obj, goal] = uniform_apart(rng, v_.obj_box, config().goal_space, 0.15);
    place_body("puck", obj);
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
    if (wall_ >= 0) r.info["wall_contact"] = robot_touches(world(), wall_) ? 1.0 : 0.0;
  }

  static constexpr double kTargetRadius = 0.05;
  ReachVariant v_;
  int wall_ = -1;
};

}  // namespace

std::unique_ptr<Task> make_reach(const FamilyOptions& family) {
  return std::make_unique<ReachTask>(family, kReach);
}

std::unique_ptr<Task> make_reach_wall(const FamilyOptions& family) {
  return std::make_unique<ReachTask>(family, kReachWall);
}

}  // namespace lwm::metaworld
