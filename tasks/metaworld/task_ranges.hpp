#pragma once
// Where each Meta-World task's reset puts its object (or fixture) and goal, and the radius or
// threshold of its success rule: the one definition that the task's reset, its success rule, its
// texts for the world model and the tests (tests/tasks/metaworld_*_test.cpp) all read. The values
// are Meta-World v3's (docs/metaworld-definitions.md) unless a task's file says
// otherwise. Boxes are drawn uniformly per axis; an axis with lo == hi is fixed. The geometry of
// objects and fixtures is the scene files' (assets/scenes/metaworld/).
#include <lwm/state.hpp>

namespace lwm::metaworld {

/// The ranges of a task that places an object and a goal on reset; most succeed when the object
/// (reach: the tool centre point) comes within `success` of the goal. The comment at each task
/// says what its rule bounds where it differs.
struct DrawnRanges {
  Box object;             ///< the object's centre on reset
  Box goal;               ///< the goal (Meta-World's goal_low / goal_high)
  double apart = 0.0;     ///< object and goal drawn again while closer than this in x-y (0: never)
  double success = 0.0;   ///< success radius (m)
};

/// A task that draws where its fixture stands; the goal follows from the fixture, and success is
/// its object (a point on the fixture) within a threshold of the goal, along what the rule
/// measures.
struct FixtureRanges {
  Box fixture;            ///< the fixture's root on reset
  double success = 0.0;   ///< success threshold (m)
};

// reach, reach-wall (reach_task.cpp): the tcp within `success` of the goal; the puck is only a
// distractor.
inline const DrawnRanges kReach{{{-0.1, 0.6, 0.02}, {0.1, 0.7, 0.02}},
                                {{-0.1, 0.8, 0.05}, {0.1, 0.9, 0.3}}, 0.15, 0.05};
inline const DrawnRanges kReachWall{{{-0.05, 0.6, 0.015}, {0.05, 0.65, 0.015}},
                                    {{-0.05, 0.85, 0.05}, {0.05, 0.9, 0.3}}, 0.15, 0.05};

// push, push-wall (push_task.cpp): the puck's centre within `success` of a goal on the table.
inline const DrawnRanges kPush{{{-0.1, 0.6, 0.02}, {0.1, 0.7, 0.02}},
                               {{-0.1, 0.8, 0.02}, {0.1, 0.9, 0.02}}, 0.15, 0.05};
inline const DrawnRanges kPushWall{{{-0.05, 0.6, 0.02}, {0.05, 0.65, 0.02}},
                                   {{-0.05, 0.85, 0.02}, {0.05, 0.9, 0.02}}, 0.15, 0.07};

// pick-place (pick_place_task.cpp), pick-place-wall (pick_place_wall_task.cpp): the puck's
// centre within `success` of a goal in the air.
inline const DrawnRanges kPickPlace{{{-0.1, 0.6, 0.02}, {0.1, 0.7, 0.02}},
                                    {{-0.1, 0.8, 0.05}, {0.1, 0.9, 0.3}}, 0.15, 0.07};
inline const DrawnRanges kPickPlaceWall{{{-0.05, 0.6, 0.02}, {0.05, 0.65, 0.02}},
                                        {{-0.05, 0.85, 0.05}, {0.05, 0.9, 0.3}}, 0.15, 0.07};

// hand-insert (hand_insert_task.cpp): the box's centre within `success` of a goal on the floor of
// the table's pocket.
inline const DrawnRanges kHandInsert{{{-0.1, 0.6, 0.02}, {0.1, 0.7, 0.02}},
                                     {{-0.04, 0.8, -0.02}, {0.04, 0.88, -0.02}}, 0.15, 0.05};

// bin-picking (bin_picking_task.cpp): the cube's centre within `success` of a fixed goal on bin
// B's floor (the scene's site "bin_goal"); nothing is drawn apart.
inline const Vec3 kBinPickingGoal{0.12, 0.7, 0.024};
inline const DrawnRanges kBinPicking{{{-0.21, 0.65, 0.024}, {-0.03, 0.75, 0.024}},
                                     {kBinPickingGoal, kBinPickingGoal}, 0.0, 0.05};

// box-close (box_close_task.cpp): the lid's reference point within `success` of the goal; the
// box stands under the goal.
inline const DrawnRanges kBoxClose{{{-0.05, 0.5, 0.02}, {0.05, 0.55, 0.02}},
                                   {{-0.1, 0.7, 0.133}, {0.1, 0.8, 0.133}}, 0.25, 0.08};

// assembly (assembly_task.cpp): the nut lies at a fixed place (`object`, its centre) and the peg's
// top, the goal, is drawn at least `apart` from it in x-y; success is the nut's centre within
// `success` of the peg's axis in x-y and below its top.
inline const DrawnRanges kAssembly{{{0.0, 0.6, 0.019}, {0.0, 0.6, 0.019}},
                                   {{-0.1, 0.75, 0.1}, {0.1, 0.85, 0.1}}, 0.1, 0.02};

// hammer (hammer_task.cpp): the hammer's handle centre is drawn, the goal is the nail head while
// the nail is out (fixed); success is the nail driven in more than kHammerDriven.
inline const Vec3 kHammerGoal{0.24, 0.68, 0.11};
inline const DrawnRanges kHammer{{{-0.1, 0.4, 0.02}, {0.1, 0.5, 0.02}}, {kHammerGoal, kHammerGoal}};
inline constexpr double kHammerDriven = 0.09;  ///< m of the nail's 0.1 m travel

// basketball (basketball_task.cpp): the ball is drawn in `object`, the hoop's origin on the table
// in kBasketballHoop, at least `apart` from the ball in x-y; the goal is the rim's centre, the hoop
// + kBasketballRim (so `goal` is the hoop's range shifted by it); success is the ball's centre
// within `success` of it.
inline const Box kBasketballHoop{{-0.1, 0.85, 0.0}, {0.1, 0.9, 0.0}};
inline const Vec3 kBasketballRim{0.0, -0.083, 0.25};
inline const DrawnRanges kBasketball{{{-0.1, 0.6, 0.03}, {0.1, 0.7, 0.03}},
                                     {kBasketballHoop.lo + kBasketballRim,
                                      kBasketballHoop.hi + kBasketballRim},
                                     0.15, 0.08};

// The button tasks (button_press_task.cpp): the box's centre is drawn; the goal is where the
// button's cap face sits fully pressed (the scene's site "hole"); success is the face within
// `success` of it along the press axis.
inline const FixtureRanges kButtonPress{{{-0.1, 0.85, 0.115}, {0.1, 0.9, 0.115}}, 0.02};
inline const FixtureRanges kButtonPressWall{{{-0.05, 0.85, 0.115}, {0.05, 0.9, 0.115}}, 0.03};
inline const FixtureRanges kButtonPressTopdown{{{-0.1, 0.8, 0.115}, {0.1, 0.9, 0.115}}, 0.024};
inline const FixtureRanges kButtonPressTopdownWall{{{-0.1, 0.8, 0.115}, {0.1, 0.9, 0.115}}, 0.024};
inline constexpr double kButtonTravel = 0.06;  ///< the box buttons' joint range -0.06..0
// coffee-button: the machine's base centre is drawn; its button travels kCoffeeButtonTravel
// (no spring) and the mug is put at machine + kCoffeeMug, under the spout.
inline const FixtureRanges kCoffeeButton{{{-0.1, 0.8, -0.001}, {0.1, 0.9, 0.001}}, 0.02};
inline constexpr double kCoffeeButtonTravel = 0.03;
inline const Vec3 kCoffeeMug{0.0, -0.22, 0.0};

// door-open (door_open_task.cpp): the safe's centre is drawn, goal = centre + kDoorOpenGoal;
// success is the handle within `success` of the goal in x. kDoorOpenGoalSpace is Meta-World's
// declared goal range (the observation's bounds).
inline const FixtureRanges kDoorOpen{{{0.0, 0.85, 0.15}, {0.1, 0.95, 0.15}}, 0.08};
inline const Vec3 kDoorOpenGoal{-0.3, -0.45, 0.0};
inline const Box kDoorOpenGoalSpace{{-0.3, 0.4, 0.15}, {-0.2, 0.5, 0.15}};

// door-close (door_close_task.cpp): the safe's centre is drawn as for door-open and the door
// starts open by kDoorCloseOpened rad; goal = centre + kDoorCloseGoal; success is the handle
// within `success` of the goal. Meta-World's goal is 0.071 m from its handle's closed position, at
// (0.06, -0.038, 0) from it; kDoorCloseGoal keeps that offset from this handle's closed position,
// centre + (0.115, -0.18, 0) (Meta-World's door + (0.2, -0.2, 0) would be 0.087 m from it).
inline const FixtureRanges kDoorClose{{{0.0, 0.85, 0.15}, {0.1, 0.95, 0.15}}, 0.08};
inline const Vec3 kDoorCloseGoal{0.115 + 0.06, -0.18 - 0.038, 0.0};
inline constexpr double kDoorCloseOpened = 1.5708;

// door-lock (door_lock_task.cpp): the safe's centre is drawn, goal = the lever's pin (body
// "lock_link") + kDoorLockGoal; success is the lever's tip within `success` of the goal in z.
inline const FixtureRanges kDoorLock{{{-0.1, 0.8, 0.15}, {0.1, 0.85, 0.15}}, 0.02};
inline const Vec3 kDoorLockGoal{0.0, -0.04, -0.1};
// door-unlock (door_lock_task.cpp): the same safe and range, the lever on its pin kDoorUnlockPin
// from the safe's centre (Meta-World's height) and turned down by kDoorUnlockStart on reset;
// goal = pin + kDoorUnlockGoal; success is the lever's bottom front edge within `success` of the
// goal in x.
inline const FixtureRanges kDoorUnlock{{{-0.1, 0.8, 0.15}, {0.1, 0.85, 0.15}}, 0.02};
inline const Vec3 kDoorUnlockPin{0.0, -0.185, 0.061};
inline const Vec3 kDoorUnlockGoal{0.1, -0.04, 0.0};
inline constexpr double kDoorUnlockStart = 1.5708;
// Meta-World's declared goal range (the observation's bounds), moved along -y by the 0.067 m this
// pin stands further off the door than Meta-World's.
inline const Box kDoorUnlockGoalSpace{{0.0, 0.64 - 0.067, 0.21}, {0.2, 0.7 - 0.067, 0.2111}};

// drawer-open (drawer_open_task.cpp): the cabinet (its origin on the table under its centre) is
// drawn, goal = cabinet + kDrawerOpenGoal (the handle's height, 0.36 m in front of the centre);
// success is the handle within `success` of the goal.
inline const FixtureRanges kDrawerOpen{{{-0.1, 0.9, 0.0}, {0.1, 0.9, 0.0}}, 0.03};
inline const Vec3 kDrawerOpenGoal{0.0, -0.16 - 0.2, 0.09};

// drawer-close (drawer_close_task.cpp): the cabinet is drawn as for drawer-open and the drawer
// starts pulled out by kDrawerCloseOpened; the object is the drawer's "front" site and goal =
// cabinet + kDrawerCloseGoal (where that site is with the drawer shut); success is the site within
// `success` of the goal (Meta-World's target radius 0.04 plus its 0.015 slack).
inline const FixtureRanges kDrawerClose{{{-0.1, 0.9, 0.0}, {0.1, 0.9, 0.0}}, 0.04 + 0.015};
inline const Vec3 kDrawerCloseGoal{0.0, -0.16, 0.09};
inline constexpr double kDrawerCloseOpened = 0.15;

// peg-insert-side (peg_insert_side_task.cpp): `object` is the peg's centre (lying on the table;
// the task's object is its site "pegGrasp", 0.03 m along +x and 0.01 m up), `goal` the block's
// origin, drawn again while closer than `apart` in x-y; the goal is block + kPegInsertSideGoal,
// inside the tunnel. Success is Meta-World's: the peg's head within `success` of the goal, with
// y and z counted twice (kPegInsertSideScale).
inline const DrawnRanges kPegInsertSide{{{0.0, 0.5, 0.015}, {0.2, 0.7, 0.015}},
                                        {{-0.35, 0.4, 0.0}, {-0.25, 0.7, 0.0}}, 0.1, 0.07};
inline const Vec3 kPegInsertSideGoal{0.03, 0.0, 0.13};
inline const Vec3 kPegInsertSideScale{1.0, 2.0, 2.0};

// window-open, window-close (window_task.cpp): the window frame's centre is drawn; success is
// the object (a site beside the sliding pane's handle) within `success` of the goal in x.
// window-open: goal = frame + kWindowOpenGoal, the pane starts shut. window-close: goal = the
// frame's centre, the pane starts open by kWindowCloseOpened (its whole travel).
inline const FixtureRanges kWindowOpen{{{-0.1, 0.7, 0.16}, {0.1, 0.9, 0.16}}, 0.05};
inline const Vec3 kWindowOpenGoal{0.2, 0.0, 0.0};
inline const FixtureRanges kWindowClose{{{0.0, 0.75, 0.2}, {0.0, 0.9, 0.2}}, 0.05};
inline constexpr double kWindowCloseOpened = 0.2;

// The handle tasks (handle_task.cpp): the handle press's box (its origin on the table under the
// housing) is drawn; the goal is a site of the box, "goalPress" or "goalPull". The handle starts
// at kHandlePressStart (press: just below the top of its travel) or kHandlePullStart (pull: at
// the bottom). Success: press and pull, the object within `success` of the goal in z; pull-side,
// within `success` of it (Meta-World's 0.08 there; its reward's radius stays
// kHandlePullRadius).
inline const FixtureRanges kHandlePress{{{-0.1, 0.8, -0.001}, {0.1, 0.9, 0.001}}, 0.02};
inline const FixtureRanges kHandlePressSide{{{-0.35, 0.65, -0.001}, {-0.25, 0.75, 0.001}}, 0.02};
inline const FixtureRanges kHandlePull{{{-0.1, 0.8, -0.001}, {0.1, 0.9, 0.001}}, 0.05};
inline const FixtureRanges kHandlePullSide{{{-0.35, 0.65, 0.0}, {-0.25, 0.75, 0.0}}, 0.08};
inline constexpr double kHandlePressStart = -0.001;
inline constexpr double kHandlePullStart = -0.1;
inline constexpr double kHandlePullRadius = 0.05;

// The plate tasks (plate_slide_task.cpp): the plate slides on two joints from its channel at
// kPlateChannel and starts offset from it by its variant's k*Start (its joints: x, y); `object` is
// Meta-World's nominal object position, a point (its rewards' margins are measured from there,
// which for the back variants is the net, not the plate), `goal` the drawn goal. Success: the
// plate's centre within `success` of the goal.
inline const Vec3 kPlateChannel{0.0, 0.6, 0.015};
inline const DrawnRanges kPlateSlide{{{0.0, 0.6, 0.0}, {0.0, 0.6, 0.0}},
                                     {{-0.1, 0.85, 0.0}, {0.1, 0.9, 0.0}}, 0.0, 0.07};
inline const DrawnRanges kPlateSlideSide{{{0.0, 0.6, 0.0}, {0.0, 0.6, 0.0}},
                                         {{-0.3, 0.54, 0.0}, {-0.25, 0.66, 0.0}}, 0.0, 0.07};
inline const DrawnRanges kPlateSlideBack{{{0.0, 0.85, 0.0}, {0.0, 0.85, 0.0}},
                                         {{-0.1, 0.6, 0.015}, {0.1, 0.6, 0.015}}, 0.0, 0.07};
inline const DrawnRanges kPlateSlideBackSide{{{-0.25, 0.6, 0.0}, {-0.25, 0.6, 0.0}},
                                             {{-0.05, 0.6, 0.015}, {0.15, 0.6, 0.015}}, 0.0, 0.07};
inline const Vec3 kPlateSlideStart{0.0, 0.0, 0.0};
inline const Vec3 kPlateSlideBackStart{0.0, 0.15, 0.0};
inline const Vec3 kPlateSlideBackSideStart{-0.15, 0.0, 0.0};

// faucet-open, faucet-close (faucet_task.cpp): the faucet's base is drawn; the goal is
// base + (+-kFaucetHandleLength, 0, 0.125), where the handle points once turned a quarter turn
// towards +x (open) or -x (close); success is the object (faucet-open: the site plus
// kFaucetOpenOffset, as Meta-World measures it) within `success` of the goal.
inline const FixtureRanges kFaucetOpen{{{-0.05, 0.8, 0.0}, {0.05, 0.85, 0.0}}, 0.07};
inline const FixtureRanges kFaucetClose{{{-0.1, 0.8, 0.0}, {0.1, 0.85, 0.0}}, 0.07};
inline constexpr double kFaucetHandleLength = 0.175;
inline const Vec3 kFaucetOpenOffset{-0.04, 0.0, 0.03};

// lever-pull (lever_pull_task.cpp): the stand's origin is drawn; the lever's ball starts at
// stand + (0.12, -kLeverRadius, 0.25) and the goal is stand + (0.12, 0, 0.25 + kLeverRadius), the
// ball with the lever straight up; success is the lever within kLeverPullTolerance rad of
// vertical.
inline const FixtureRanges kLeverPull{{{-0.1, 0.7, 0.0}, {0.1, 0.8, 0.0}}, 0.0};
inline constexpr double kLeverRadius = 0.2;
inline constexpr double kLeverPullTolerance = 3.141592653589793 / 24.0;

// dial-turn (dial_turn_task.cpp): the dial's origin (on the table under its axis) is drawn; the
// object is the point kDialRadius from the axis that turns with the knob, at first along -y; goal
// = dial + kDialTurnGoal; success is the object within `success` of the goal (the knob turned by
// about 1.37 rad or more either way).
inline const FixtureRanges kDialTurn{{{-0.1, 0.7, 0.0}, {0.1, 0.8, 0.0}}, 0.07};
inline constexpr double kDialRadius = 0.05;
inline const Vec3 kDialTurnGoal{0.0, 0.03, 0.03};

// push-back, sweep-into, sweep (pushed_object_task.cpp): the block's centre is drawn in `object`.
// push-back: the goal on the table in `goal`, drawn again while closer than `apart` in x-y;
// success is the block within `success` of it. sweep-into: the goal is fixed at the hole's
// centre, the block drawn again while closer than `apart` to it; success measures x-y only.
// sweep: the goal is (kSweepGoalX, the block's y at the start, kSweepGoalZ), near the table's
// +x edge, so `goal` bounds only x and z; success is the block within `success` of it.
inline const DrawnRanges kPushBack{{{-0.1, 0.8, 0.02}, {0.1, 0.85, 0.02}},
                                   {{-0.1, 0.6, 0.02}, {0.1, 0.7, 0.02}}, 0.15, 0.07};
inline const Vec3 kSweepIntoGoal{0.0, 0.84, 0.02};
inline const DrawnRanges kSweepInto{{{-0.1, 0.6, 0.02}, {0.1, 0.7, 0.02}},
                                    {kSweepIntoGoal, kSweepIntoGoal}, 0.15, 0.05};
inline constexpr double kSweepGoalX = 0.5, kSweepGoalZ = 0.01;
inline const DrawnRanges kSweep{{{-0.1, 0.6, 0.02}, {0.1, 0.7, 0.02}},
                                {{kSweepGoalX, 0.6, kSweepGoalZ}, {kSweepGoalX, 0.7, kSweepGoalZ}},
                                0.0, 0.05};

// soccer (pushed_object_task.cpp): the ball's centre is drawn in `object`, the goal (where the
// soccer goal's frame stands on the table) in `goal`, apart in x-y; success is the ball within
// `success` of the goal with x counted kSoccerScale.x() times.
inline const DrawnRanges kSoccer{{{-0.1, 0.6, 0.03}, {0.1, 0.7, 0.03}},
                                 {{-0.1, 0.8, 0.0}, {0.1, 0.9, 0.0}}, 0.15, 0.07};
inline const Vec3 kSoccerScale{3.0, 1.0, 1.0};

// coffee-push, coffee-pull (coffee_mug_task.cpp): the mug's origin (the middle of its bottom) and
// the goal are drawn in `object` and `goal`, apart in x-y; the machine stands at
// kCoffeeMachineFromSpout behind the goal (push) or the mug's start (pull), so that the spot under
// its spout is there. The object is the mug's centre of mass, kCoffeeMugCom above its origin (the
// handle pulls it towards +x); success is it within `success` of the goal, which is on the table.
inline const DrawnRanges kCoffeePush{{{-0.1, 0.55, 0.0}, {0.1, 0.65, 0.0}},
                                     {{-0.05, 0.7, 0.0}, {0.05, 0.75, 0.0}}, 0.15, 0.07};
inline const DrawnRanges kCoffeePull{{{-0.05, 0.7, 0.0}, {0.05, 0.75, 0.0}},
                                     {{-0.1, 0.55, 0.0}, {0.1, 0.65, 0.0}}, 0.15, 0.07};
inline const Vec3 kCoffeeMachineFromSpout{0.0, 0.22, 0.0};
inline const Vec3 kCoffeeMugCom{0.0031, 0.0, 0.0356};
inline const Vec3 kCoffeeMugScale{2.0, 2.0, 1.0};  ///< the reward's weights per axis

// pick-out-of-hole (pick_out_of_hole_task.cpp): the puck stands at `object` (fixed) on the floor of
// a hole in a raised layer kRaisedLayer thick; the goal in the air is drawn in `goal`, apart in
// x-y (always, from these ranges); success is the puck's centre within `success` of the goal.
inline const DrawnRanges kPickOutOfHole{{{0.0, 0.75, 0.02}, {0.0, 0.75, 0.02}},
                                        {{-0.1, 0.5, 0.15}, {0.1, 0.6, 0.3}}, 0.15, 0.07};
inline constexpr double kRaisedLayer = 0.054;

// shelf-place (shelf_place_task.cpp): the block's centre is drawn in `object`, the goal in `goal`,
// apart in x-y; the shelf stands under the goal, kShelfGoal below it, so the goal is 0.03 m above
// the centre of a block resting on its middle board; success is the block's centre within
// `success` of the goal.
inline const DrawnRanges kShelfPlace{{{-0.1, 0.5, 0.02}, {0.1, 0.6, 0.02}},
                                     {{-0.1, 0.8, 0.3}, {0.1, 0.9, 0.3}}, 0.1, 0.07};
inline const Vec3 kShelfGoal{0.0, 0.0, 0.3};

// peg-unplug-side (peg_unplug_side_task.cpp): the socket's origin is drawn in `fixture`; the plug
// lies in it at socket + kPlugInSocket, its object the site "pegEnd" kPlugEnd further along +x;
// goal = plug + kPlugGoal; success is the object within `success` of the goal.
inline const FixtureRanges kPegUnplugSide{{{-0.25, 0.6, -0.001}, {-0.15, 0.8, 0.001}}, 0.07};
inline const Vec3 kPlugInSocket{0.044, 0.0, 0.131};
inline const Vec3 kPlugEnd{0.04, 0.0, 0.0};
inline const Vec3 kPlugGoal{0.15, 0.0, 0.0};

// disassemble (disassemble_task.cpp): the nut's centre is drawn in `object` and the peg stands
// under it; a point is drawn in `goal` only to be rejected while closer than `apart` to the nut in
// x-y (Meta-World's draw, which biases where the nut lies); the goal is nut + kDisassembleLift.
// Success: obj (the handle's site) above the goal.
inline const DrawnRanges kDisassemble{{{0.0, 0.6, 0.025}, {0.1, 0.75, 0.025}},
                                      {{-0.1, 0.6, 0.17}, {0.1, 0.75, 0.17}}, 0.1, 0.0};
inline const Vec3 kDisassembleLift{0.0, 0.0, 0.15};

// stick-push, stick-pull (stick_task.cpp): the stick's centre is drawn in `object` (lying on the
// table), the goal in `goal`, apart in x-y (always, from these ranges); the thermos stands on its
// slides from its rail at kThermosRail, set to kStickPushSlides / kStickPullSlides on reset.
// stick-push: success is the thermos's axis point at the loop's height (site "thermos_axis")
// within `success` of the goal, with the stick held by both pads, lifted 0.01 m and the gripper
// not shut. stick-pull: the loop's middle (site "insertion") within `success` of the goal, with
// the stick's end through the loop: at least level with it in x, within kStickInLoop of it in y
// and z. The loop stands kLoopStandOff further out from the thermos than Meta-World's
// (docs/metaworld-tasks.md), so stick-pull's y slide starts that much further out than Meta-World's
// 0.09 and the loop's middle starts where Meta-World's does.
inline const DrawnRanges kStickPush{{{-0.08, 0.58, 0.02}, {-0.03, 0.62, 0.02}},
                                    {{0.399, 0.55, 0.132}, {0.401, 0.6, 0.132}}, 0.1, 0.12};
inline const DrawnRanges kStickPull{{{-0.1, 0.55, 0.02}, {0.0, 0.65, 0.02}},
                                    {{0.35, 0.45, 0.02}, {0.45, 0.55, 0.02}}, 0.1, 0.12};
inline const Vec3 kThermosRail{0.2, 0.6, 0.0};
inline constexpr double kLoopStandOff = 0.045;
inline const Vec3 kLoopFromAxis{0.0, -0.09 - kLoopStandOff, 0.132};  ///< site "insertion"
inline const Vec3 kStickPushSlides{0.0, 0.0, 0.0};   ///< obj_slidex, obj_slidey
inline const Vec3 kStickPullSlides{0.0, 0.09 + kLoopStandOff, 0.0};
inline const Vec3 kStickInLoop{0.0, 0.04, 0.06};     ///< y and z bounds of stick-pull's rule

}  // namespace lwm::metaworld
