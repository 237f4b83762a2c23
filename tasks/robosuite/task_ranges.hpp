#pragma once
// Where each Robosuite task's reset puts its object and what its success rule asks: the one
// definition that the task's reset, its success rule, its texts for the world model and the tests
// (tests/tasks/robosuite_test.cpp) all read. The values are robosuite's (docs/robosuite.md,
// "Robosuite's definitions") unless a task's file says otherwise; the geometry of tables, bins and
// objects is the scene files' (assets/scenes/robosuite/).
#include <lwm/state.hpp>

#include <cmath>

namespace lwm::robosuite {

/// lift (lift_task.cpp): the cube's size and place, drawn uniformly; success is its centre more
/// than `lift` above the table top.
struct LiftRanges {
  double xy;                  ///< the cube's centre within +-xy of the table's centre in x and y
  double half_lo, half_hi;    ///< the cube's half size (m)
  double lift;                ///< m above the table top
};
inline constexpr LiftRanges kLift{0.03, 0.020, 0.022, 0.04};

/// stack (stack_task.cpp): both cubes' centres drawn within +-xy of the table's centre, at any
/// yaw, again while their horizontal radii (half size x sqrt 2) overlap; success is cubeA lifted
/// more than `lift` above the table top, touching cubeB, and not grasped.
struct StackRanges {
  double xy;                  ///< each centre within +-xy in x and y
  double half_a, half_b;      ///< cubeA's (red, moved) and cubeB's (green) half size (m)
  double lift;                ///< m above the table top
};
inline constexpr StackRanges kStack{0.08, 0.02, 0.025, 0.04};

/// door (door_task.cpp): the door frame (the hinge's axis at the table top) is drawn at `origin`
/// + a uniform offset in `offset`, turned by a yaw in [yaw_lo, yaw_hi] about z; success is the
/// hinge open more than `success`.
struct DoorRanges {
  Vec3 origin;                ///< robosuite's door placement
  Box offset;                 ///< x and y drawn uniformly, z fixed
  double yaw_lo, yaw_hi;      ///< rad
  double success;             ///< rad of the hinge
};
inline const DoorRanges kDoor{
    {-0.2, -0.35, 0.8}, {{0.07, -0.01, 0.0}, {0.09, 0.01, 0.0}}, -0.25, 0.0, 0.3};

/// The pick-place tasks (pick_place_task.cpp): one of robosuite's PickPlace objects, drawn here
/// as a primitive (robosuite uses meshes), is drawn upright in bin1 with its whole footprint in
/// kBin1 (its centre `radius` in from each side), at a yaw in [-yaw_range, yaw_range]. Success:
/// its centre strictly inside its quadrant of bin2 (x, y and the z range) and the tcp more than
/// kReleased from it.
struct PickObject {
  const char* name;     ///< task suffix and body name
  const char* shape;    ///< for the texts
  double half_height;   ///< centre above the bin floor when standing
  double yaw_range;     ///< yaw drawn in [-yaw_range, yaw_range]
  double radius;        ///< horizontal bounding radius: the centre stays this far inside kBin1
  Vec3 quadrant_lo, quadrant_hi;  ///< target quadrant of bin2 (x, y) and z range
};

/// robosuite's bin1 sampling range: within half_x of x and half_y of y.
struct BinRange {
  double x, y, half_x, half_y;
};
inline constexpr BinRange kBin1{0.1, -0.25, 0.145, 0.195};
inline constexpr double kReleased = 0.0424;  ///< m: robosuite's 1 - tanh(10 d) < 0.6

// Boxes stand with their thin side across the fingers (y), turned at most 5 degrees (robosuite:
// any yaw). Programs speak positions only, so the gripper cannot turn to meet a box, and pads of
// friction 2 keep a box gripped across its corners as it was gripped instead of squaring it up;
// its width between the pads, hence the closure at which the fingers stop, would then vary with
// the yaw (docs/robosuite.md). The can is round and takes any yaw.
inline constexpr double kBoxYaw = M_PI / 36;
inline const PickObject kMilk{"milk", "a carton, a box 0.046 x 0.046 x 0.16 m (34 g)", 0.08,
                              kBoxYaw, 0.0325, {-0.095, 0.035, 0.8}, {0.1, 0.28, 0.9}};
inline const PickObject kBread{"bread", "a loaf, a box 0.08 (x) x 0.04 (y) x 0.07 m (11 g)", 0.035,
                               kBoxYaw, 0.0447, {0.1, 0.035, 0.8}, {0.295, 0.28, 0.9}};
inline const PickObject kCereal{"cereal", "a box 0.08 (x) x 0.04 (y) x 0.13 m (62 g)", 0.065,
                                kBoxYaw, 0.0447, {-0.095, 0.28, 0.8}, {0.1, 0.525, 0.9}};
inline const PickObject kCan{"can", "a cylinder of radius 0.03 m, 0.1 m tall (28 g)", 0.05, M_PI,
                             0.03, {0.1, 0.28, 0.8}, {0.295, 0.525, 0.9}};

/// The nut-assembly tasks (nut_assembly_task.cpp): robosuite's two nuts, each with its own peg.
/// Reset draws a nut's centre in x [x_lo, x_hi] and y [y_lo, y_hi], resting on the table, the
/// round nut drawn again while its horizontal radius overlaps the square one's (robosuite's
/// ensure_valid_placement; the single-nut tasks draw both and keep theirs). A nut is on its peg
/// when its centre is within `on_peg_xy` of the peg's axis in x and in y, lower than `below` above
/// the table top, and the tcp more than kReleased from its centre (robosuite's on_peg and its
/// release test).
struct NutSpec {
  const char* name;           ///< body name (robosuite's), and the prefix of its sites
  const char* shape;          ///< for the texts
  const char* peg;            ///< its peg's body
  Vec3 peg_pos;               ///< the peg body's centre (robosuite's body_xpos)
  double y_lo, y_hi;          ///< the nut's centre at reset
  double handle;              ///< robosuite's handle site, m from the centre along the handle
  double grip;                ///< the grip point (State::obj), m from the centre along the handle
  double radius;              ///< robosuite's horizontal radius (its horizontal_radius_site)
};

struct NutRanges {
  double table_z;             ///< the table's top (robosuite's table offset)
  double x_lo, x_hi;          ///< every nut's centre at reset
  // The nut's yaw is pi (its handle towards the robot) + U[-yaw, yaw]; robosuite draws any yaw.
  // The gripper cannot turn (programs speak positions only), its fingers close along y, and the
  // far side of the pegs is out of the Panda's reach: the handle must lie along x, on the
  // robot's side. 10 degrees leaves the closing fingers 4-7 mm clear of the ring
  // (docs/robosuite.md).
  double yaw;
  double on_peg_xy;           ///< |dx|, |dy| from the peg's axis
  double below;               ///< the nut's centre lower than table_z + below
  double half_thickness;      ///< resting, a nut's centre is this above the table
};
inline constexpr NutRanges kNuts{0.82, -0.115, -0.11, M_PI / 18, 0.03, 0.05, 0.01};
inline const NutSpec kSquareNut{"SquareNut",
                                "a square ring of four walls, 0.0875 m across outside, round a "
                                "square hole 0.0455 m across, 0.02 m thick, with a handle 0.05 m "
                                "long and 0.032 m wide sticking out of one wall (15.8 g)",
                                "peg1", {0.23, 0.1, 0.85}, 0.11, 0.225, 0.054, 0.066, 0.1253};
inline const NutSpec kRoundNut{"RoundNut",
                               "a ring of eight blocks, about 0.11 m across outside, round an "
                               "octagonal hole 0.0624 m across, 0.02 m thick, with a handle "
                               "0.05 m long and 0.032 m wide sticking out of it (19.4 g)",
                               "peg2", {0.23, -0.1, 0.85}, -0.225, -0.11, 0.06, 0.072, 0.1208};

}  // namespace lwm::robosuite
