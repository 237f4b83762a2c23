// push and push-wall (sawyer_push_v3, sawyer_push_wall_v3;
// docs/metaworld-definitions.md): move the puck over the table to a goal point on
// the table, in push-wall around a wall that stands between them. Meta-World's scripted policies
// close the claws on the puck (grip 0.6) and slide it; so does the reference program.
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <string>

namespace lwm::metaworld {

namespace {

struct PushVariant {
  const char* name;
  const char* scene;
  const DrawnRanges& ranges;
  const char* text;
  std::string geometry;
};

const PushVariant kPushVariant{
    "push", "scenes/metaworld/push.xml", kPush,
    "Push: move the puck standing on the table to the goal position on the table.",
    "Success: the puck's centre is within " + fmt(kPush.success) + " m of the goal. The puck is "
    "a cylinder of radius 0.02 m and height 0.04 m (its centre 0.02 m above the table, 0.75 kg), "
    "drawn with " + fmt_ranges(kPush.object, "xy") + "; the goal (z = " + fmt(kPush.goal.lo.z()) +
        ", the puck's centre height) with " + fmt_ranges(kPush.goal, "xy") + ", at least " +
        fmt(kPush.apart) + " m from the puck in x-y. The claws close along y; closed around the "
        "puck with ee about 0.01 m above its centre they hold it while it slides. The gripper's "
        "lowest point is 0.015 m below ee."};

const PushVariant kPushWallVariant{
    "push-wall", "scenes/metaworld/push-wall.xml", kPushWall,
    "Push with a wall: move the puck standing on the table to the goal position on the table; a "
    "wall stands between them.",
    "Success: the puck's centre is within " + fmt(kPushWall.success) + " m of the goal. A wall (a "
    "box) stands on the table spanning x [-0.02, 0.22], y [0.74, 0.76], z [0, 0.12]; keep the puck "
    "and the gripper clear of it, e.g. pass it on the -x side. The puck is a cylinder of radius "
    "0.02 m and height 0.04 m (its centre 0.02 m above the table, 0.75 kg), drawn with " +
        fmt_ranges(kPushWall.object, "xy") + "; the goal (z = " + fmt(kPushWall.goal.lo.z()) +
        ") with " + fmt_ranges(kPushWall.goal, "xy") + ". The claws close along y; closed around "
        "the puck with ee about 0.01 m above its centre they hold it while it slides. Around ee "
        "the gripper spans x +-0.025 m and y +-0.065 m (the palm, from 0.035 m above ee up) and "
        "reaches 0.015 m below ee."};

class PushTask final : public SawyerXyzTask {
 public:
  PushTask(const FamilyOptions& family, const PushVariant& v)
      : SawyerXyzTask(family, make_config(v)), v_(v) {
    describe(v.text, v.geometry);
    wall_ = world().body_id("wall");  // push-wall only
  }

 private:
  static TaskConfig make_config(const PushVariant& v) {
    TaskConfig c;
    c.name = v.name;
    c.scene = v.scene;
    c.goal_space = v.ranges.goal;
    c.object = "puck";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const auto [obj, goal] = uniform_apart(rng, v_.ranges.object, v_.ranges.goal, v_.ranges.apart);
    place_body("puck", obj);
    obj_init_ = obj;
    goal_ = goal;
  }

  void evaluate(const Action&, StepResult& r) override {
    // Meta-World's push reward: being at the puck (2), then, with the hand at the puck, 1 + that
    // again + 5 for the puck's closeness to the goal; 10 on success.
    const Vec3 obj = object_position();
    const double to_goal = (obj - goal_).norm();
    const double tcp_to_obj = (tcp() - obj).norm();
    const double at_obj = tolerance(tcp_to_obj, 0.0, 0.02, (init_tcp() - obj_init_).norm());
    const double in_place =
        tolerance(to_goal, 0.0, v_.ranges.success, (obj_init_ - goal_).norm());
    double reward = 2.0 * at_obj;
    if (tcp_to_obj < 0.02) reward += 1.0 + reward + 5.0 * in_place;
    r.success = to_goal <= v_.ranges.success;
    r.reward = r.success ? 10.0 : reward;
    r.info["obj_to_target"] = to_goal;
    r.info["tcp_to_obj"] = tcp_to_obj;
    r.info["near_object"] = tcp_to_obj <= 0.05 ? 1.0 : 0.0;
    r.info["in_place_reward"] = in_place;
    if (wall_ >= 0) r.info["wall_contact"] = robot_touches(world(), wall_) ? 1.0 : 0.0;
  }

  const PushVariant& v_;
  int wall_ = -1;
  Vec3 obj_init_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Task> make_push(const FamilyOptions& family) {
  return std::make_unique<PushTask>(family, kPushVariant);
}

std::unique_ptr<Task> make_push_wall(const FamilyOptions& family) {
  return std::make_unique<PushTask>(family, kPushWallVariant);
}

}  // namespace lwm::metaworld
