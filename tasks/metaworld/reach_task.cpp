// reach and reach-wall (sawyer_reach_v3, sawyer_reach_wall_v3;
// docs/metaworld-definitions.md): bring the tool centre point near a goal in the
// air (ranges and radius: task_ranges.hpp), in reach-wall behind a wall; the puck on the table is
// only a distractor.
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <string>

namespace lwm::metaworld {

namespace {

struct ReachVariant {
  const char* name;
  const char* scene;
  const DrawnRanges& ranges;
  const char* text;
  std::string geometry;
};

const ReachVariant kReachVariant{
    "reach", "scenes/metaworld/reach.xml", kReach,
    "Reach: move the gripper's tool centre point (ee) to the goal position, a point in the "
    "air above the table, and keep it there. The puck on the table plays no part; the "
    "gripper may stay open.",
    "Success: the distance between ee and goal is at most " + fmt(kReach.success) + " m. The "
    "goal is drawn with " + fmt_ranges(kReach.goal, "xyz") + "; the puck (a cylinder of radius "
    "0.02 m and height 0.04 m standing on the table) with " + fmt_ranges(kReach.object, "xy") +
        ", at least " + fmt(kReach.apart) + " m from the goal in x-y."};

const ReachVariant kReachWallVariant{
    "reach-wall", "scenes/metaworld/reach-wall.xml", kReachWall,
    "Reach with a wall: move the gripper's tool centre point (ee) to the goal position, a "
    "point in the air behind a wall, without touching the wall, and keep it there. The puck "
    "on the table plays no part; the gripper may stay open.",
    "Success: the distance between ee and goal is at most " + fmt(kReachWall.success) + " m. A "
    "wall (a box) stands on the table spanning x [-0.02, 0.22], y [0.74, 0.76], z [0, 0.12]; the "
    "gripper reaches 0.015 m below ee, so cross the wall with ee above z = 0.15. The goal is "
    "drawn with " + fmt_ranges(kReachWall.goal, "xyz") + "; the puck (a cylinder of radius 0.03 m "
    "and height 0.03 m standing on the table) with " + fmt_ranges(kReachWall.object, "xy") +
        ", at least " + fmt(kReachWall.apart) + " m from the goal in x-y."};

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
    c.goal_space = v.ranges.goal;
    c.object = "puck";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const auto [obj, goal] =
        uniform_apart(rng, v_.ranges.object, config().goal_space, v_.ranges.apart);
    place_body("puck", obj);
    goal_ = goal;
  }

  void evaluate(const Action&, StepResult& r) override {
    const double d = (tcp() - goal_).norm();
    const double margin = (config().hand_init - goal_).norm();
    const double in_place = tolerance(d, 0.0, v_.ranges.success, margin);
    r.reward = 10.0 * in_place;
    r.success = d <= v_.ranges.success;
    r.info["tcp_to_goal"] = d;
    r.info["in_place_reward"] = in_place;
    if (wall_ >= 0) r.info["wall_contact"] = robot_touches(world(), wall_) ? 1.0 : 0.0;
  }

  const ReachVariant& v_;
  int wall_ = -1;
};

}  // namespace

std::unique_ptr<Task> make_reach(const FamilyOptions& family) {
  return std::make_unique<ReachTask>(family, kReachVariant);
}

std::unique_ptr<Task> make_reach_wall(const FamilyOptions& family) {
  return std::make_unique<ReachTask>(family, kReachWallVariant);
}

}  // namespace lwm::metaworld
