// The Meta-World tasks with a puck, a plate or a fixture (push, push-wall, reach-wall, the four
// button tasks and coffee-button, door-open, door-close, door-lock, door-unlock, drawer-open,
// drawer-close, window-open, window-close, faucet-open, faucet-close, lever-pull, dial-turn, the
// four handle tasks, the four plate tasks) through the family plugin, as the runner loads them: reset ranges
// over many seeds, the success rule against the observation on every step of real episodes, the
// fixture's joint moving only when the hand works it, walls left untouched, and the reference
// programs succeeding through the whole LWM pipeline.
#include <lwm/episode_runner.hpp>
#include <lwm/physics.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>
#include <lwm/task.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <tuple>

#include "metaworld/task_ranges.hpp"
#include "support/param_name.hpp"
#include "support/plugins.hpp"
#include "support/reference_episodes.hpp"

namespace {

using lwm::Vec3;
namespace mw = lwm::metaworld;


std::unique_ptr<lwm::Task> make(const std::string& name) { return lwm_test::make_task("metaworld/" + name); }

/// What a test knows of a task: its ranges and thresholds from the task's one definition of them
/// (metaworld/task_ranges.hpp), the rest written from docs/metaworld-definitions.md,
/// and the scene files, not from the task's code.
struct Case {
  std::string name;
  /// The randomised origin (puck or fixture) from the initial state, and its range.
  std::function<Vec3(const lwm::State&)> origin;
  Vec3 lo, hi;
  /// The goal the task must report for that origin (NaN components: drawn, see goal_lo/hi).
  std::function<Vec3(const Vec3& origin)> goal_of;
  Vec3 goal_lo, goal_hi;  ///< for drawn goals
  double reject = 0.0;    ///< x-y rejection radius between origin and goal (0: none)
  /// Meta-World's success rule, from the observation (and the tcp where it needs it).
  std::function<bool(const Eigen::VectorXd& obs, const lwm::State& s)> success;
  std::string joint;      ///< info key of the fixture's joint ("" for puck tasks)
  double pushed = 0.0;    ///< the joint is at least this far from its start after a success
  bool wall = false;      ///< the task reports wall_contact
  double joint_start = 0.0;  ///< the fixture's joint on reset
  double travel = 0.1;    ///< puck tasks: the puck moved at least this far in a success
  double hand_to_obj = 0.1;  ///< fixture tasks: the hand ends a success within this of obj
};

Vec3 obj(const Eigen::VectorXd& o) { return o.segment<3>(4); }
Vec3 goal(const Eigen::VectorXd& o) { return o.segment<3>(36); }
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const Vec3 kDrawn(kNaN, kNaN, kNaN);

// The button's travel (the scenes' joint range): pressed by at least this minus the threshold.
constexpr double kButtonTravel = 0.06;

/// A handle task as assets/scenes/metaworld/handle.xml builds it, in world axes.
struct HandleCase {
  std::string name;
  const mw::FixtureRanges& r;
  Vec3 site;         ///< the object site from the box's origin, with the handle at `start`
  Vec3 target;       ///< the goal site from the box's origin
  double start;      ///< the handle's joint on reset
  double threshold;  ///< the joint position at which Meta-World's rule starts to hold
  bool all_axes;     ///< the rule bounds |obj - goal| (else |obj z - goal z|)
  double full_reward_radius;  ///< the reward is 10 with obj_to_target within this
};

std::vector<std::tuple<const char*, mw::DrawnRanges, Vec3>> plate_cases() {
  return {{"plate-slide", mw::kPlateSlide, mw::kPlateSlideStart},
          {"plate-slide-side", mw::kPlateSlideSide, mw::kPlateSlideStart},
          {"plate-slide-back", mw::kPlateSlideBack, mw::kPlateSlideBackStart},
          {"plate-slide-back-side", mw::kPlateSlideBackSide, mw::kPlateSlideBackSideStart}};
}

std::vector<HandleCase> handle_cases() {
  const double press = mw::kHandlePressStart, pull = mw::kHandlePullStart;
  // Joint q puts the grip's axis at z 0.15 + q; the press site is 0.022 m above it, the pull
  // site 0.014 m; pull-side's site is 0.046 m behind the axis at its height.
  const double side_dz = std::sqrt(std::pow(mw::kHandlePullSide.success, 2) - std::pow(0.046, 2));
  return {
      {"handle-press", mw::kHandlePress, {0, -0.216, 0.172 + press}, {0, -0.216, 0.075}, press,
       0.075 + mw::kHandlePress.success - 0.172, false, mw::kHandlePress.success},
      {"handle-press-side", mw::kHandlePressSide, {0.216, 0, 0.172 + press}, {0.216, 0, 0.075},
       press, 0.075 + mw::kHandlePressSide.success - 0.172, false, mw::kHandlePressSide.success},
      {"handle-pull", mw::kHandlePull, {0.05, -0.216, 0.164 + pull}, {0, -0.216, 0.172}, pull,
       0.172 - mw::kHandlePull.success - 0.164, false, mw::kHandlePullRadius},
      {"handle-pull-side", mw::kHandlePullSide, {0.17, 0, 0.15 + pull}, {0.216, 0, 0.172}, pull,
       0.172 - side_dz - 0.15, true, mw::kHandlePullRadius},
  };
}

std::vector<Case> cases() {
  auto at = [](const lwm::State& s) { return s.obj; };
  auto drawn = [](const Vec3&) { return kDrawn; };
  // The puck tasks: the puck (or, for reach-wall, the tcp) within the radius of a drawn goal.
  auto puck = [&](const char* name, const mw::DrawnRanges& r, bool tcp, bool wall) {
    const double radius = r.success;
    std::function<bool(const Eigen::VectorXd&, const lwm::State&)> success;
    if (tcp)
      success = [radius](const auto& o, const lwm::State& s) {
        return (s.ee - goal(o)).norm() <= radius;
      };
    else
      success = [radius](const auto& o, const auto&) {
        return (obj(o) - goal(o)).norm() <= radius;
      };
    return Case{name, at, r.object.lo, r.object.hi, drawn, r.goal.lo, r.goal.hi, r.apart, success,
                "", 0, wall};
  };
  // The fixture tasks: the object within the threshold of the goal along one axis (or all).
  auto along = [](int axis, double threshold) {
    return [axis, threshold](const Eigen::VectorXd& o, const lwm::State&) {
      return std::abs(obj(o)[axis] - goal(o)[axis]) <= threshold;
    };
  };
  std::vector<Case> c;
  c.push_back(puck("push", mw::kPush, false, false));
  c.push_back(puck("push-wall", mw::kPushWall, false, true));
  c.push_back(puck("reach-wall", mw::kReachWall, true, true));
  // Buttons: the object is the cap face, 0.194 m in front of (or above) the box centre; the goal
  // is where the face sits after the full travel.
  auto front = [](const lwm::State& s) { return Vec3(s.obj + Vec3(0, 0.194, 0)); };
  auto top = [](const lwm::State& s) { return Vec3(s.obj - Vec3(0, 0, 0.194)); };
  auto pressed_in = [](const Vec3& b) { return Vec3(b + Vec3(0, -0.194 + kButtonTravel, 0)); };
  auto pressed_down = [](const Vec3& b) { return Vec3(b + Vec3(0, 0, 0.194 - kButtonTravel)); };
  for (const auto& [name, r, wall] :
       {std::tuple{"button-press", mw::kButtonPress, false},
        std::tuple{"button-press-wall", mw::kButtonPressWall, true}})
    c.push_back({name, front, r.fixture.lo, r.fixture.hi, pressed_in, {}, {}, 0,
                 along(1, r.success), "button_q", kButtonTravel - r.success, wall});
  for (const auto& [name, r, wall] :
       {std::tuple{"button-press-topdown", mw::kButtonPressTopdown, false},
        std::tuple{"button-press-topdown-wall", mw::kButtonPressTopdownWall, true}})
    c.push_back({name, top, r.fixture.lo, r.fixture.hi, pressed_down, {}, {}, 0,
                 along(2, r.success), "button_q", kButtonTravel - r.success, wall});
  // coffee-button: the face 0.22 m in front of the machine's base centre, 0.3 m up; it travels
  // kCoffeeButtonTravel into the machine.
  const double coffee = mw::kCoffeeButton.success;
  c.push_back({"coffee-button", [](const lwm::State& s) { return Vec3(s.obj - Vec3(0, -0.22, 0.3)); },
               mw::kCoffeeButton.fixture.lo, mw::kCoffeeButton.fixture.hi,
               [](const Vec3& m) { return Vec3(m + Vec3(0, -0.22 + mw::kCoffeeButtonTravel, 0.3)); },
               {}, {}, 0, along(1, coffee), "button_q", mw::kCoffeeButtonTravel - coffee, false});
  // door-open: the handle site is at hinge + (0.3, -0.08, 0), the hinge at door + (-0.185, -0.1, 0).
  c.push_back({"door-open", [](const lwm::State& s) { return Vec3(s.obj - Vec3(0.115, -0.18, 0)); },
               mw::kDoorOpen.fixture.lo, mw::kDoorOpen.fixture.hi,
               [](const Vec3& d) { return Vec3(d + mw::kDoorOpenGoal); }, {}, {}, 0,
               along(0, mw::kDoorOpen.success), "door_angle", 1.4, false});
  // door-close: the same door, turned open by kDoorCloseOpened about its hinge on reset.
  const Vec3 open_handle =
      Vec3(-0.185, -0.1, 0) + Eigen::AngleAxisd(-mw::kDoorCloseOpened, Vec3::UnitZ()) * Vec3(0.3, -0.08, 0);
  const double door_shut = mw::kDoorClose.success;
  // The program pushes the panel near its top, 0.03 m beyond the handle and 0.095 m above it.
  Case door_close{"door-close", [open_handle](const lwm::State& s) { return Vec3(s.obj - open_handle); },
                  mw::kDoorClose.fixture.lo, mw::kDoorClose.fixture.hi,
                  [](const Vec3& d) { return Vec3(d + mw::kDoorCloseGoal); }, {}, {}, 0,
                  [door_shut](const auto& o, const auto&) { return (obj(o) - goal(o)).norm() <= door_shut; },
                  "door_angle", 1.35, false, -mw::kDoorCloseOpened};
  door_close.hand_to_obj = 0.13;
  c.push_back(door_close);
  // door-lock: the pin at door + (0, -0.185, -0.01), the object 0.09 m out along the lever, on its
  // top front edge; the goal relative to the pin.
  c.push_back({"door-lock", [](const lwm::State& s) { return Vec3(s.obj - Vec3(0.09, -0.2, 0.0)); },
               mw::kDoorLock.fixture.lo, mw::kDoorLock.fixture.hi,
               [](const Vec3& d) { return Vec3(d + Vec3(0, -0.185, -0.01) + mw::kDoorLockGoal); },
               {}, {}, 0, along(2, mw::kDoorLock.success), "lock_angle", 1.15, false});
  // door-unlock: the lever on its pin at Meta-World's height, hanging down at the start, the
  // object on its -x face 0.09 m below the pin; the goal beside the pin in x. The program turns
  // it with the palm's upper edge, 0.108 m from ee, so ee ends up to 0.17 m from the object.
  const double q0 = mw::kDoorUnlockStart;  // the site (0.09, -0.015, -0.01) turned about y by q0
  const Vec3 unlock_obj = mw::kDoorUnlockPin + Vec3(0.09 * std::cos(q0) - 0.01 * std::sin(q0), -0.015,
                                                    -0.09 * std::sin(q0) - 0.01 * std::cos(q0));
  Case unlock{"door-unlock", [unlock_obj](const lwm::State& s) { return Vec3(s.obj - unlock_obj); },
              mw::kDoorUnlock.fixture.lo, mw::kDoorUnlock.fixture.hi,
              [](const Vec3& d) { return Vec3(d + mw::kDoorUnlockPin + mw::kDoorUnlockGoal); }, {}, {}, 0,
              along(0, mw::kDoorUnlock.success), "lock_angle", 1.2, false, mw::kDoorUnlockStart};
  unlock.hand_to_obj = 0.18;
  c.push_back(unlock);
  // drawer-open: the handle 0.21 m in front of the cabinet centre, 0.09 m up.
  const double drawer = mw::kDrawerOpen.success;
  c.push_back({"drawer-open", [](const lwm::State& s) { return Vec3(s.obj - Vec3(0, -0.21, 0.09)); },
               mw::kDrawerOpen.fixture.lo, mw::kDrawerOpen.fixture.hi,
               [](const Vec3& d) { return Vec3(d + mw::kDrawerOpenGoal); }, {}, {}, 0,
               [drawer](const auto& o, const auto&) { return (obj(o) - goal(o)).norm() <= drawer; },
               "drawer_q", 0.12, false});
  // drawer-close: the front site 0.16 m in front of the cabinet centre, 0.09 m up, once shut; it
  // starts pulled out by kDrawerCloseOpened.
  const double shut = mw::kDrawerClose.success;
  c.push_back({"drawer-close",
               [](const lwm::State& s) { return Vec3(s.obj - Vec3(0, -0.16 - mw::kDrawerCloseOpened, 0.09)); },
               mw::kDrawerClose.fixture.lo, mw::kDrawerClose.fixture.hi,
               [](const Vec3& d) { return Vec3(d + mw::kDrawerCloseGoal); }, {}, {}, 0,
               [shut](const auto& o, const auto&) { return (obj(o) - goal(o)).norm() <= shut; },
               "drawer_q", mw::kDrawerCloseOpened - shut, false, -mw::kDrawerCloseOpened});
  // window-open / -close: the site 0.026 m on the -x side (open) or 0.024 m on the +x side (close)
  // of the handle bar, which is at pane x -0.014, 0.095 m in front of the frame's centre; the
  // pane starts shut (open) or at its full 0.2 m travel (close). Success along x.
  c.push_back({"window-open", [](const lwm::State& s) { return Vec3(s.obj - Vec3(-0.04, -0.095, 0)); },
               mw::kWindowOpen.fixture.lo, mw::kWindowOpen.fixture.hi,
               [](const Vec3& f) { return Vec3(f + mw::kWindowOpenGoal); }, {}, {}, 0,
               along(0, mw::kWindowOpen.success), "window_q", 0.19, false});
  c.push_back({"window-close",
               [](const lwm::State& s) {
                 return Vec3(s.obj - Vec3(0.01 + mw::kWindowCloseOpened, -0.095, 0));
               },
               mw::kWindowClose.fixture.lo, mw::kWindowClose.fixture.hi,
               [](const Vec3& f) { return f; }, {}, {}, 0, along(0, mw::kWindowClose.success),
               "window_q", mw::kWindowCloseOpened - 0.04, false, mw::kWindowCloseOpened});
  // faucet-open / -close: the site 0.175 m out along the handle (which points -y at first),
  // 0.015 m to its -x (open) or +x (close) side and 0.114 m above the base; the goal where the
  // handle's end is after a quarter turn. faucet-open measures the site shifted by
  // kFaucetOpenOffset. Success needs about 1.38 (open) and 1.26 rad (close).
  for (const double dir : {1.0, -1.0}) {
    const mw::FixtureRanges& r = dir > 0 ? mw::kFaucetOpen : mw::kFaucetClose;
    const Vec3 site(-dir * 0.015, -0.175, 0.114);
    const Vec3 shift = dir > 0 ? mw::kFaucetOpenOffset : Vec3::Zero();
    const double radius = r.success;
    c.push_back({dir > 0 ? "faucet-open" : "faucet-close",
                 [site](const lwm::State& s) { return Vec3(s.obj - site); }, r.fixture.lo, r.fixture.hi,
                 [dir](const Vec3& b) { return Vec3(b + Vec3(dir * mw::kFaucetHandleLength, 0, 0.125)); },
                 {}, {}, 0,
                 [shift, radius](const auto& o, const auto&) { return (obj(o) + shift - goal(o)).norm() <= radius; },
                 "faucet_angle", dir > 0 ? 1.3 : 1.2, false});
  }
  // lever-pull: the ball 0.2 m along -y from the axis at stand + (0.12, 0, 0.25); the rule holds
  // with the lever within kLeverPullTolerance of vertical, i.e. the ball within
  // 0.2 sin(tolerance) of the goal in y (it cannot pass the vertical). The program lifts the ball
  // with the top of the palm, ee 0.15 m from it.
  Case lever{"lever-pull", [](const lwm::State& s) { return Vec3(s.obj - Vec3(0.12, -mw::kLeverRadius, 0.25)); },
             mw::kLeverPull.fixture.lo, mw::kLeverPull.fixture.hi,
             [](const Vec3& st) { return Vec3(st + Vec3(0.12, 0, 0.25 + mw::kLeverRadius)); }, {}, {}, 0,
             [](const auto& o, const auto&) {
               return obj(o).y() >= goal(o).y() - mw::kLeverRadius * std::sin(mw::kLeverPullTolerance);
             },
             "lever_angle", 1.43, false};
  lever.hand_to_obj = 0.16;
  c.push_back(lever);
  // dial-turn: the rim point kDialRadius along -y from the axis at the table's height; the goal
  // above and behind the axis. The rule needs the knob turned by acos(0.2) rad either way.
  const double dial = mw::kDialTurn.success;
  Case dial_turn{"dial-turn", [](const lwm::State& s) { return Vec3(s.obj + Vec3(0, mw::kDialRadius, 0)); },
                 mw::kDialTurn.fixture.lo, mw::kDialTurn.fixture.hi,
                 [](const Vec3& d) { return Vec3(d + mw::kDialTurnGoal); }, {}, {}, 0,
                 [dial](const auto& o, const auto&) { return (obj(o) - goal(o)).norm() <= dial; },
                 "dial_angle", 1.36, false};
  dial_turn.hand_to_obj = 0.12;
  c.push_back(dial_turn);
  // The plate tasks: the plate starts at its channel plus the variant's joints and is held there
  // by them; success as for a puck. The nearest goal of plate-slide-back-side is 0.1 m away.
  for (const auto& [name, r, start] : plate_cases()) {
    Case k = puck(name, r, false, false);
    k.lo = k.hi = mw::kPlateChannel + start;
    k.travel = 0.02;
    c.push_back(k);
  }
  // The handle tasks: in the box's frame the grip's axis is 0.216 m in front (-y) and 0.15 m up
  // at joint 0; the side variants turn that frame +90 degrees about z (front = +x).
  for (const HandleCase& h : handle_cases()) {
    const Vec3 site = h.site, target = h.target;
    std::function<bool(const Eigen::VectorXd&, const lwm::State&)> success = along(2, h.r.success);
    if (h.all_axes) {
      const double radius = h.r.success;
      success = [radius](const auto& o, const auto&) { return (obj(o) - goal(o)).norm() <= radius; };
    }
    c.push_back({h.name, [site](const lwm::State& s) { return Vec3(s.obj - site); }, h.r.fixture.lo,
                 h.r.fixture.hi, [target](const Vec3& b) { return Vec3(b + target); }, {}, {}, 0,
                 success, "handle_q", std::abs(h.threshold - h.start), false, h.start});
  }
  return c;
}

using lwm_test::Recorder;

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Articulated : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(Articulated, ResetDrawsMetaWorldsRanges) {
  const Case& c = GetParam();
  auto task = make(c.name);
  Vec3 seen_lo = Vec3::Constant(1e9), seen_hi = Vec3::Constant(-1e9);
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Eigen::VectorXd o = task->reset(seed);
    const lwm::State s = task->state();
    const Vec3 p = c.origin(s);
    const double tol = c.joint.empty() ? 1e-3 : 1e-9;  // a puck settles; fixtures stand still
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(p[i], c.lo[i] - tol) << "axis " << i;
      EXPECT_LE(p[i], c.hi[i] + tol) << "axis " << i;
    }
    seen_lo = seen_lo.cwiseMin(p);
    seen_hi = seen_hi.cwiseMax(p);
    const Vec3 g = c.goal_of(p);
    if (std::isnan(g.x())) {
      for (int i = 0; i < 3; ++i) {
        EXPECT_GE(s.goal[i], c.goal_lo[i]);
        EXPECT_LE(s.goal[i], c.goal_hi[i]);
      }
    } else {
      EXPECT_LT((s.goal - g).norm(), 1e-9) << "goal " << s.goal.transpose() << " vs " << g.transpose();
    }
    if (c.reject > 0) {
      EXPECT_GE((p - s.goal).head<2>().norm(), c.reject - 1e-3) << "rejection";
    }
    EXPECT_LT((obj(o) - s.obj).norm(), 1e-12) << "observation 4:7 is the task's object";
    EXPECT_LT((goal(o) - s.goal).norm(), 1e-12) << "observation 36:39 is the goal";
    EXPECT_FALSE(c.success(o, s)) << "nothing is done at the start";
  }
  // The draws cover their ranges (a fixture that never moves would fail here).
  for (int i = 0; i < 3; ++i)
    if (c.hi[i] > c.lo[i]) {
      EXPECT_GT(seen_hi[i] - seen_lo[i], 0.6 * (c.hi[i] - c.lo[i])) << "axis " << i;
    }
}

TEST_P(Articulated, IdleArmLeavesTheSceneAlone) {
  // With zero actions the hand holds still: the fixture keeps its joint where the reset put it
  // against gravity and springs, the puck stays, and the success rule stays false.
  const Case& c = GetParam();
  auto task = make(c.name);
  const Eigen::VectorXd o0 = task->reset(3);
  const lwm::State s0 = task->state();
  for (int t = 0; t < 150; ++t) {
    const lwm::StepResult r = task->step(lwm::Action::Zero(4));
    ASSERT_FALSE(r.physics_fault);
    ASSERT_FALSE(r.success) << "step " << t;
    if (!c.joint.empty()) {
      ASSERT_LT(std::abs(r.info.at(c.joint) - c.joint_start), 2e-3) << c.joint << " at step " << t;
    }
    if (c.wall) {
      ASSERT_EQ(r.info.at("wall_contact"), 0.0);
    }
  }
  EXPECT_LT((task->state().obj - s0.obj).norm(), 2e-3);
  EXPECT_LT((task->state().ee - s0.ee).norm(), 2e-3);
}

TEST_P(Articulated, ReferenceProgramWorksTheFixtureAndMeetsTheRule) {
  // Episodes of the LWM pipeline with the shipped program: on every step the task's success flag
  // equals Meta-World's rule evaluated on the observation; each episode starts false and ends in
  // success; the fixture's joint (or the puck) has really moved; walls are never touched.
  const Case& c = GetParam();
  auto task = make(c.name);
  const int episodes = 6;
  const auto rule = [&](const Recorder& rec, std::size_t t) {
    if (c.wall) {
      EXPECT_EQ(rec.steps[t].info.at("wall_contact"), 0.0) << "the gripper brushed the wall at step " << t;
    }
    return c.success(rec.steps[t].obs, rec.states[t]);
  };
  const int successes = lwm_test::check_reference_episodes(*task, episodes, rule, [&](const Recorder& rec) {
    const lwm::StepResult& last = rec.steps.back();
    if (!c.joint.empty()) {
      EXPECT_GE(std::abs(last.info.at(c.joint) - c.joint_start), c.pushed) << c.joint;
      EXPECT_LT((rec.states.back().ee - rec.states.back().obj).norm(), c.hand_to_obj) << "the hand did it";
      if (last.info.count("grasped")) {
        EXPECT_EQ(last.info.at("grasped"), 1.0) << "pulled up between the pads";
      }
    } else if (c.name != "reach-wall") {
      EXPECT_GT((rec.states.back().obj - rec.start.obj).norm(), c.travel) << "the puck travelled";
    }
  });
  EXPECT_GE(successes, episodes - 1);
}

INSTANTIATE_TEST_SUITE_P(MetaWorld, Articulated, ::testing::ValuesIn(cases()), lwm_test::ParamName());

TEST(MetaWorldArticulated, HandleRuleHoldsPastItsThresholdAndNotBefore) {
  // The reset puts the handle where task_ranges.hpp says; with the handle set on either side of
  // the joint position at which Meta-World's rule starts to hold (from the scene's geometry), the
  // task's success follows it, through the whole travel.
  for (const HandleCase& h : handle_cases()) {
    SCOPED_TRACE(h.name);
    auto task = make(h.name);
    lwm::PhysicsWorld& w = *const_cast<lwm::PhysicsWorld*>(task->physics());
    const int joint = w.joint_id("handle");
    ASSERT_GE(joint, 0);
    task->reset(5);
    EXPECT_NEAR(w.joint_position(joint), h.start, 1e-12);
    const double towards = h.threshold < h.start ? -1.0 : 1.0;  // press: down; pull: up
    for (const double q : {h.start, h.threshold - 0.008 * towards, h.threshold + 0.008 * towards,
                           towards < 0 ? -0.1 : 0.0}) {
      task->reset(5);
      w.set_joint_state(joint, q, 0.0);
      const lwm::StepResult r = task->step(lwm::Action::Zero(4));
      EXPECT_NEAR(r.info.at("handle_q"), q, 1e-3) << "only the damper moves it";
      EXPECT_EQ(r.success, (q - h.threshold) * towards > 0) << "handle at " << q;
      EXPECT_EQ(r.info.at("obj_to_target") <= h.full_reward_radius, r.reward == 10.0);
    }
  }
}

TEST(MetaWorldArticulated, PlateRuleHoldsWithinItsRadiusAndNotBeyond) {
  // The plate set (through its two joints) at distances either side of the radius from the goal:
  // success follows Meta-World's rule and the reward is 10 within 0.05 m only.
  for (const auto& [name, r, start] : plate_cases()) {
    SCOPED_TRACE(name);
    auto task = make(name);
    lwm::PhysicsWorld& w = *const_cast<lwm::PhysicsWorld*>(task->physics());
    const int jx = w.joint_id("plate_x"), jy = w.joint_id("plate_y");
    ASSERT_GE(jx, 0);
    ASSERT_GE(jy, 0);
    task->reset(7);
    EXPECT_NEAR(w.joint_position(jx), start.x(), 1e-12);
    EXPECT_NEAR(w.joint_position(jy), start.y(), 1e-12);
    const Vec3 goal = task->state().goal;
    // The plate at the goal's y where its joint reaches it (y >= 0.6), offset along x towards
    // the middle of the table.
    const Vec3 near(goal.x(), std::max(goal.y(), mw::kPlateChannel.y()), mw::kPlateChannel.z());
    const double side = goal.x() > 0 ? -1.0 : 1.0, off = (near - goal).norm();
    int tried = 0;
    for (const double d : {0.04, r.success - 0.005, r.success + 0.005}) {
      if (d <= off) continue;  // a goal below y 0.6 is at least `off` from every plate position
      ++tried;
      task->reset(7);
      const Vec3 p = near + Vec3(side * std::sqrt(d * d - off * off), 0, 0);
      w.set_joint_state(jx, p.x() - mw::kPlateChannel.x(), 0.0);
      w.set_joint_state(jy, p.y() - mw::kPlateChannel.y(), 0.0);
      const lwm::StepResult res = task->step(lwm::Action::Zero(4));
      // Within 3 mm: a plate set against the net's side is pushed out of it in the step.
      EXPECT_NEAR(res.info.at("obj_to_target"), d, 3e-3);
      EXPECT_EQ(res.success, d <= r.success) << "at " << d;
      EXPECT_EQ(res.reward == 10.0, d < 0.05) << "at " << d;
    }
    EXPECT_GE(tried, 2) << "both sides of the radius";
  }
}

TEST(MetaWorldArticulated, DialRuleHoldsPastItsAngleEitherWay) {
  // With the knob set either side of acos(0.2), where the rim point comes within 0.07 m of the
  // goal (from the scene's geometry), turned either way, success follows; the knob stays put.
  auto task = make("dial-turn");
  lwm::PhysicsWorld& w = *const_cast<lwm::PhysicsWorld*>(task->physics());
  const int joint = w.joint_id("dial");
  ASSERT_GE(joint, 0);
  const double threshold = std::acos(0.2);
  for (const double sign : {1.0, -1.0})
    for (const double q : {0.0, threshold - 0.03, threshold + 0.03, 2.5}) {
      task->reset(4);
      w.set_joint_state(joint, sign * q, 0.0);
      const lwm::StepResult r = task->step(lwm::Action::Zero(4));
      EXPECT_NEAR(r.info.at("dial_angle"), sign * q, 1e-3);
      EXPECT_EQ(r.success, q > threshold) << "knob at " << sign * q;
      EXPECT_LE(r.reward, 10.0);
    }
}

TEST(MetaWorldArticulated, DoorLockLetsTheHandBelowTheTable) {
  // Meta-World's door-lock hand box reaches z = -0.15
  // (docs/metaworld-definitions.md); the tcp box is it shifted by the hand -> tcp
  // offset. The others keep z = 0.05.
  EXPECT_NEAR(make("door-lock")->spec().workspace.lo.z(), -0.175, 1e-9);
  EXPECT_NEAR(make("drawer-open")->spec().workspace.lo.z(), 0.025, 1e-9);
}

TEST(MetaWorldArticulated, DetailedTextsCarryTheGeometryThatMatters) {
  const std::vector<std::pair<std::string, std::string>> expect = {
      {"push-wall", "x [-0.02, 0.22], y [0.74, 0.76], z [0, 0.12]"},
      {"reach-wall", "x [-0.02, 0.22], y [0.74, 0.76], z [0, 0.12]"},
      {"button-press", "0.06 m"},
      {"button-press-wall", "y [0.59, 0.61]"},
      {"button-press-topdown-wall", "y [0.69, 0.71]"},
      {"coffee-button", "ee at z 0.337"},
      {"door-open", "goal + (0.115, 0.35, 0)"},
      {"door-close", "goal + (-0.36, 0.118, 0)"},
      {"faucet-open", "goal = axis + (0.175, 0, 0.125)"},
      {"faucet-close", "goal = axis + (-0.175, 0, 0.125)"},
      {"lever-pull", "ee at obj + (0, -0.062, -0.135)"},
      {"dial-turn", "axis = goal - (0, 0.03, 0.03)"},
      {"door-lock", "centre + (0, -0.185, -0.01)"},
      {"door-unlock", "pin = centre + (0, -0.185, 0.061)"},
      {"drawer-open", "0.16 m"},
      {"drawer-close", "pulled out along -y by 0.15 m"},
      {"window-open", "goal = frame centre + (0.2, 0, 0)"},
      {"window-close", "starts open by 0.2 m"},
      {"handle-press", "pressed down by at least 0.076 m"},
      {"handle-press-side", "turned so that its handle points +x"},
      {"handle-pull", "raised by at least 0.058 m"},
      {"handle-pull-side", "across its 0.064 m width"},
      {"plate-slide", "The net stands at the goal"},
      {"plate-slide-side", "x > -0.188"},
      {"plate-slide-back", "Drag it by friction"},
      {"plate-slide-back-side", "(-0.25, 0.6)"}};
  for (const auto& [name, text] : expect) {
    auto task = make(name);
    EXPECT_NE(task->spec().description_detailed.find(text), std::string::npos) << name;
    EXPECT_LT(task->spec().description.size(), task->spec().description_detailed.size()) << name;
  }
}
