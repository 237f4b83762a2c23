// drawer-open (sawyer_drawer_open_v3; docs/metaworld-definitions.md): pull a drawer
// out of its cabinet by the handle until the handle is near the target in front of the cabinet
// (ranges and radius: task_ranges.hpp).
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

namespace lwm::metaworld {

namespace {

class DrawerOpenTask final : public SawyerFixtureTask {
 public:
  explicit DrawerOpenTask(const FamilyOptions& family)
      : SawyerFixtureTask(family, make_config(), "drawer", "drawer", "handle") {
    describe(
        "Drawer open: pull the drawer out of the cabinet by its handle, towards the robot (-y). obj "
        "is the middle of the handle; goal is where the handle must be brought.",
        std::string(
            "The cabinet (0.236 m wide, 0.2 m deep, 0.168 m tall, standing on the table) has its "
            "centre drawn with " + fmt_ranges(kDrawerOpen.fixture, "x") + " at y = " +
            fmt(kDrawerOpen.fixture.lo.y()) + "; its front is at y = 0.8. The drawer "
            "slides out along -y by up to 0.16 m. obj is the middle of the handle, a horizontal "
            "bar along x (radius 0.01 m, 0.12 m long) 0.11 m in front of the drawer front, held "
            "by two posts at obj x +- 0.05: at (cabinet x, 0.69, 0.09) when closed. goal = (cabinet "
            "x, " + fmt(kDrawerOpen.fixture.lo.y() + kDrawerOpenGoal.y()) + ", " +
            fmt(kDrawerOpenGoal.z()) + "). Success: |obj - goal| <= " + fmt(kDrawerOpen.success) +
            ", i.e. the drawer pulled out by at least 0.12 m. Hook the closed claws behind the bar "
            "(between bar and drawer front): lower them from above to obj + (0, 0.033, -0.005) "
            "(the palm passes over the bar) and pull "
            "along -y.") + kGripperShape);
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "drawer-open";
    c.scene = "scenes/metaworld/drawer-open.xml";
    c.goal_space = c.hand_box;  // as Meta-World declares it
    c.object = "drawer_link";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const Vec3 cabinet = uniform(rng, kDrawerOpen.fixture.lo, kDrawerOpen.fixture.hi);
    place_fixture(cabinet);
    goal_ = cabinet + kDrawerOpenGoal;
  }

  void evaluate(const Action&, StepResult& r) override {
    // Meta-World's drawer-open reward: 5 for the hand at the handle (with the gripper term), 5
    // for how far the handle has come to the target; 10 on success.
    const Vec3 handle = object_position();
    const double to_target = (handle - goal_).norm();
    const double tcp_to_handle = (handle - tcp()).norm();
    const double reach = tolerance(tcp_to_handle, 0.0, 0.05, (object_init() - init_tcp()).norm());
    const double opened = tolerance(to_target, 0.0, 0.02, (object_init() - goal_).norm());
    r.success = to_target <= kDrawerOpen.success;
    r.reward = r.success ? 10.0 : 5.0 * hamacher_product(reach, state().gripper) + 5.0 * opened;
    r.info["obj_to_target"] = to_target;
    r.info["tcp_to_obj"] = tcp_to_handle;
    r.info["drawer_q"] = joint_position();
    r.info["near_object"] = reach;
    r.info["in_place_reward"] = opened;
  }
};

}  // namespace

std::unique_ptr<Task> make_drawer_open(const FamilyOptions& family) {
  return std::make_unique<DrawerOpenTask>(family);
}

}  // namespace lwm::metaworld
