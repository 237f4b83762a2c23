// window-open and window-close (sawyer_window_open_v3, sawyer_window_close_v3;
// docs/metaworld-definitions.md): slide a window's pane along x by its handle, open (+x) or shut
// (-x). The object is a site beside the handle on the side the hand pushes from; success is that
// site within a threshold of the goal in x (ranges, travel and threshold: task_ranges.hpp).
#include "reward_shaping.hpp"
#include "sawyer_fixture_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <cmath>
#include <string>

namespace lwm::metaworld {

namespace {

/// The frame and the pane, as the scene (assets/scenes/metaworld/window.xml) draws them.
const char* const kWindowGeometry =
    " The window stands on the table facing the robot: a frame 0.46 m wide and 0.36 m tall "
    "(posts at frame x +- 0.216, 0.03 m wide; rails at frame z +- 0.166; all 0.06 m deep, so "
    "their front faces are at frame y - 0.03) round two panes. The fixed pane fills the +x half; "
    "the sliding pane (front face at frame y - 0.025) fills x -0.2..0 of the frame when shut and "
    "slides along +x by up to 0.2 m. Its handle is a vertical bar (radius 0.008 m, 0.09 m long, "
    "centred at the frame's height) 0.095 m in front of the frame's centre plane, held to the "
    "pane by two stand-offs along y at bar z +- 0.045.";

class WindowTask final : public SawyerFixtureTask {
 public:
  /// `open`: window-open (obj on the bar's -x side, pushed +x); else window-close.
  WindowTask(const FamilyOptions& family, bool open)
      : SawyerFixtureTask(family, make_config(open), "window", "window_slide",
                          open ? "handleOpenStart" : "handleCloseStart"),
        open_(open), ranges_(open ? kWindowOpen : kWindowClose) {
    const std::string side = open ? "-x" : "+x";
    const std::string bar = open ? "obj + (0.026, 0, 0)" : "obj - (0.024, 0, 0)";
    describe(
        std::string(open ? "Window open: slide the window's pane open along +x by its handle."
                         : "Window close: the window's pane stands open; slide it shut along -x "
                           "by its handle.") +
            " obj is a point beside the handle, on its " + side + " side; goal is where obj "
            "must be brought in x.",
        "The frame's centre is drawn with " + fmt_ranges(ranges_.fixture, "xy") + ", z = " +
            fmt(ranges_.fixture.lo.z()) + "." + kWindowGeometry +
            (open ? " The pane starts shut; goal = frame centre + (0.2, 0, 0)."
                  : " The pane starts open by " + fmt(kWindowCloseOpened) +
                        " m (its whole travel); goal = the frame's centre.") +
            " obj is at the bar's height and depth, beside it on its " + side + " side: the bar "
            "is at " + bar + ". Success: |obj x - goal x| <= " + fmt(ranges_.success) + " (" +
            (open ? "the pane opened by at least 0.19 m" : "the pane shut to within 0.04 m") +
            "). Push the bar along " + (open ? "+x" : "-x") + " with the closed claws from its " +
            side + " side, ee 0.01 m below the bar's middle (clear of the stand-offs) and 0.01 m "
            "in front of it (the palm then clears the frame); approach from the front (-y)." +
            kGripperShape);
  }

 private:
  static TaskConfig make_config(bool open) {
    TaskConfig c;
    c.name = open ? "window-open" : "window-close";
    c.scene = open ? "scenes/metaworld/window-open.xml" : "scenes/metaworld/window-close.xml";
    c.hand_init = {0.0, 0.4, 0.2};
    c.goal_space = c.hand_box;  // as Meta-World declares it
    c.object = "window_pane";
    return c;
  }

  void reset_model(std::mt19937_64& rng) override {
    const Vec3 frame = uniform(rng, ranges_.fixture.lo, ranges_.fixture.hi);
    place_fixture(frame, open_ ? 0.0 : kWindowCloseOpened);
    goal_ = open_ ? Vec3(frame + kWindowOpenGoal) : frame;
  }

  void evaluate(const Action&, StepResult& r) override {
    // Meta-World's window rewards: 10 times the Hamacher product of reaching obj (within 0.02 m;
    // long-tailed for open, Gaussian for close) and obj's progress to the goal in x.
    const Vec3 obj = object_position();
    const double to_target = std::abs(obj.x() - goal_.x());
    const double start_to_target = std::abs(object_init().x() - goal_.x());
    const double in_place = tolerance(to_target, 0.0, ranges_.success,
                                      std::abs(start_to_target - ranges_.success));
    const double handle_radius = 0.02;
    const double tcp_to_obj = (obj - tcp()).norm();
    const double reach =
        tolerance(tcp_to_obj, 0.0, handle_radius,
                  std::abs((object_init() - init_tcp()).norm() - handle_radius), 0.1,
                  open_ ? Sigmoid::long_tail : Sigmoid::gaussian);
    r.success = to_target <= ranges_.success;
    r.reward = 10.0 * hamacher_product(reach, in_place);
    r.info["obj_to_target"] = to_target;
    r.info["tcp_to_obj"] = tcp_to_obj;
    r.info["window_q"] = joint_position();
    r.info["near_object"] = reach;
    r.info["in_place_reward"] = in_place;
  }

  bool open_;
  const FixtureRanges& ranges_;
};

}  // namespace

std::unique_ptr<Task> make_window_open(const FamilyOptions& family) {
  return std::make_unique<WindowTask>(family, true);
}

std::unique_ptr<Task> make_window_close(const FamilyOptions& family) {
  return std::make_unique<WindowTask>(family, false);
}

}  // namespace lwm::metaworld
