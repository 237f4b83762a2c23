// drawer-close (sawyer_drawer_close_v3; docs/metaworld-definitions.md): the drawer
// starts pulled out of its cabinet; push it shut until a point on its front is near where it is
// with the drawer closed (ranges, travel and radius: task_ranges.hpp).
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

namespace lwm::metaworld {

namespace {

class DrawerCloseTask final : public SawyerFixtureTask {
 public:
  explicit DrawerCloseTask(const FamilyOptions& family)
      : SawyerFixtureTask(family, make_config(), "drawer", "drawer", "front") {
    describe(
        "Drawer close: the drawer stands pulled out of its cabinet; push it back in (+y) until it "
        "is shut. obj is a point on the drawer's front; goal is where that point is with the "
        "drawer closed.",
        std::string(
            "The cabinet (0.236 m wide, 0.2 m deep, 0.168 m tall, standing on the table) has its "
            "centre drawn with " + fmt_ranges(kDrawerClose.fixture, "x") + " at y = " +
            fmt(kDrawerClose.fixture.lo.y()) + "; its front is at y = 0.8. The drawer starts "
            "pulled out along -y by " + fmt(kDrawerCloseOpened) + " m (of its 0.16 m travel) and "
            "slides back in along +y. obj is the middle of the drawer's handle posts, 0.05 m "
            "behind the handle: the handle is a horizontal bar along x (radius 0.01 m, 0.12 m "
            "long) at obj + (0, -0.05, 0), held by two posts at obj x +- 0.05 that reach the "
            "drawer front at obj y + 0.06. goal = (cabinet x, " +
            fmt(kDrawerClose.fixture.lo.y() + kDrawerCloseGoal.y()) + ", " +
            fmt(kDrawerCloseGoal.z()) + "). Success: |obj - goal| <= " +
            fmt(kDrawerClose.success) + ", i.e. the drawer pushed in to within that of shut. "
            "Push the bar's front face with the closed claws: lower them in front of it to "
            "obj + (0, -0.085, 0) (bar radius 0.01 and the claws' half depth 0.015 m, plus "
            "0.01 m) from above, then move along +y.") + kGripperShape);
  }

 private:
  static TaskConfig make_config() {
    TaskConfig c;
    c.name = "drawer-close";
    c.scene = "scenes/metaworld/drawer-close.xml";
    c.goal_space = c.hand_box;  // as Meta-World declares it
    c.object = "drawer_link";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const Vec3 cabinet = uniform(rng, kDrawerClose.fixture.lo, kDrawerClose.fixture.hi);
    place_fixture(cabinet, -kDrawerCloseOpened);
    goal_ = cabinet + kDrawerCloseGoal;
  }

  void evaluate(const Action&, StepResult& r) override {
    // Meta-World's drawer-close reward: the product of reaching the front (a Gaussian of 5 mm,
    // with the gripper term) and how far it has come to the target; 10 on success.
    const Vec3 front = object_position();
    const double to_target = (front - goal_).norm();
    const double tcp_to_front = (front - tcp()).norm();
    const double start_to_target = (object_init() - goal_).norm();
    const double in_place =
        tolerance(to_target, 0.0, 0.04, std::abs(start_to_target - 0.04));
    const double reach_radius = 0.005;
    const double reach = tolerance(tcp_to_front, 0.0, reach_radius,
                                   std::abs((object_init() - init_tcp()).norm() - reach_radius), 0.1,
                                   Sigmoid::gaussian);
    r.success = to_target <= kDrawerClose.success;
    r.reward = r.success ? 10.0 : 10.0 * hamacher_product(hamacher_product(reach, state().gripper), in_place);
    r.info["obj_to_target"] = to_target;
    r.info["tcp_to_obj"] = tcp_to_front;
    r.info["drawer_q"] = joint_position();
    r.info["near_object"] = reach;
    r.info["in_place_reward"] = in_place;
  }
};

}  // namespace

std::unique_ptr<Task> make_drawer_close(const FamilyOptions& family) {
  return std::make_unique<DrawerCloseTask>(family);
}

}  // namespace lwm::metaworld
