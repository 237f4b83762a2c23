#pragma once
// Planning for the gripper in the FCL mirror of a task's scene (collision.hpp):
//  - GripperScene: the mirror at the task's current body poses, and the gripper (plus a held
//    object) as loose geometry in a frame at the tool centre point; collision checks and sweeps
//    of that geometry along tool-centre-point paths;
//  - plan_path: a collision-free path of a point (the tool centre point) carrying such geometry,
//    through OMPL, with the planner chosen by name;
//  - detour_waypoints: repairs a waypoint list by splicing planned detours around obstacles.
// The gripper keeps its orientation (the Meta-World controllers hold it), so the configuration
// space is the tool-centre-point position alone: R^3 within the task's workspace.
// OMPL stays out of this header.
#include <lwm/collision.hpp>
#include <lwm/outcomes.hpp>
#include <lwm/state.hpp>
#include <lwm/task.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lwm {

/// `shapes` grown by `margin` (m) on every side (negative shrinks; sizes stay positive).
std::vector<Shape> inflate(std::vector<Shape> shapes, double margin);

/// World-frame bounding box of shapes placed by `world_from_frame`.
Box bounding_box(const std::vector<Shape>& shapes, const Eigen::Isometry3d& world_from_frame);

struct GripperSceneOptions {
  std::vector<std::string> extra_gripper_bodies;  ///< added to TaskSpec::gripper_bodies
  std::vector<std::string> extra_allowed;         ///< added to TaskSpec::allowed_contacts
  /// m added to every gripper shape (negative shrinks it, which forgives grazing contacts).
  double padding = 0.0;
  /// Contacts shallower than this (m) are not collisions: touching a surface is not hitting it.
  double tolerance = 0.002;
  /// A held object moves with the gripper, so it is swept with it (and may hit things itself).
  bool carry_held_object = true;
  double hold_radius = 0.03;  ///< m: an allowed free body this close to the tcp ...
  double hold_closure = 0.3;  ///< ... with the gripper at least this closed counts as held
};

/// Where a swept path first hits something.
struct PathHit {
  bool hit = false;
  int index = -1;         ///< first path point whose pose, or the segment arriving at it, collides
  Vec3 tcp = Vec3::Zero();  ///< the colliding tcp position
  std::vector<std::string> bodies;  ///< scene bodies hit, sorted, unique
  double depth = 0.0;     ///< deepest penetration there (m)
  Vec3 point = Vec3::Zero();  ///< the deepest contact point (world)
  std::string gripper_part;   ///< "body/shape" of the gripper that hit first
};

/// Not thread-safe to update(); the const queries may run concurrently (OMPL may call them so).
class GripperScene {
 public:
  /// Builds the mirror from task.physics()->scene() and takes the gripper from the task's current
  /// state. Throws lwm::Error when the task has no physics, no gripper bodies, or names bodies its
  /// scene lacks.
  explicit GripperScene(const Task& task, GripperSceneOptions options = {});
  /// Throws the lwm::Error the constructor would throw for `task` and `options`, without building
  /// anything or reading the task's state: for configure time, before the task's first reset.
  static void check(const Task& task, const GripperSceneOptions& options);
  /// For tests and tools: a scene without a task. `gripper` is in a frame at the tcp with world
  /// axes; `ignored` bodies never collide with it.
  GripperScene(const SceneDesc& scene, std::vector<Shape> gripper, std::vector<std::string> ignored,
               GripperSceneOptions options = {});
  ~GripperScene();
  GripperScene(GripperScene&&) noexcept;
  GripperScene& operator=(GripperScene&&) noexcept;

  /// Moves every mirrored body to its pose in the task's physics and retakes the gripper's
  /// geometry (and the held object's) at the current tool centre point. Only for a scene built
  /// from a task, with that task or one of its kind (LWM_DEMAND).
  void update(const Task& task);

  /// Contacts deeper than the tolerance, deepest first, of the gripper with its tcp at `tcp`
  /// against everything not ignored. A held object comes along; it is not checked against what
  /// it rested on at the last update (a ball on the table while the claws close on it).
  std::vector<CollisionContact> contacts(const Vec3& tcp, int max_contacts = 8) const;
  /// The same for other gripper geometry in the tcp frame, e.g. inflate(gripper(), 0.01); the
  /// held object still comes along as it is.
  std::vector<CollisionContact> contacts(const std::vector<Shape>& shapes, const Vec3& tcp,
                                         int max_contacts = 8) const;
  bool collides(const Vec3& tcp) const;
  bool collides(const std::vector<Shape>& shapes, const Vec3& tcp) const;
  /// Moves the gripper along `tcp_path`, checking poses at most `max_step` apart (0: only the
  /// given points), and reports the first collision. With `leave_start_contacts`, bodies the
  /// gripper touches at tcp_path[0] do not count until the first free pose: moving out of a
  /// contact is not a collision.
  PathHit sweep(const std::vector<Vec3>& tcp_path, double max_step, bool leave_start_contacts = false) const;

  /// World-frame bounding box of a mirrored body (for feedback text). Throws for unknown names.
  Box body_box(const std::string& body) const;

  const CollisionMirror& mirror() const;
  CollisionMirror& mirror();  ///< e.g. to move bodies of a scene built without a task
  const std::vector<Shape>& gripper() const;        ///< tcp frame, padding applied, without a held object
  const std::vector<std::string>& ignored() const;  ///< robot links, allowed contacts
  const std::vector<std::string>& gripper_bodies() const;
  const std::vector<std::string>& allowed() const;
  const GripperSceneOptions& options() const;
  Vec3 tcp() const;                 ///< at the last update
  const std::string& held() const;  ///< the held body at the last update ("" when none)
  const std::vector<Shape>& held_shapes() const;  ///< its shapes in the tcp frame

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// OMPL planners by name: RRTConnect (the default), RRT, RRTstar, InformedRRTstar, LazyRRT,
/// BiTRRT, TRRT, PRM, PRMstar, LazyPRM, LazyPRMstar, KPIECE1, BKPIECE1, LBKPIECE1, EST, BiEST,
/// SBL, STRIDE, BITstar, ABITstar, FMT, BFMT.
const std::vector<std::string>& path_planner_names();
/// Throws lwm::Error for an unknown name: "unknown OMPL planner 'X'; did you mean 'Y'? (known: ...)".
void check_path_planner(const std::string& name);

struct PathPlannerOptions {
  std::string planner = "RRTConnect";
  /// s for planning and simplification together (simplification gets what planning left).
  double time_limit = 1.0;
  bool simplify = true;
  /// Termination after this many checks of the termination condition (about one per planner
  /// iteration), on top of the time limit; 0: none. Anytime planners (RRTstar, BITstar, ...) use
  /// their whole budget, so only an iteration cap makes their paths independent of machine speed.
  long max_iterations = 0;
  double range = 0.0;  ///< m, the planner's "range" when it has one; 0: OMPL's default
  double resolution = 0.0025;  ///< m: motions are checked at states at most this far apart
  /// m the gripper is grown by while planning, so paths keep clear of obstacles; within
  /// `clearance_taper` of the start or the goal only the plain geometry must be free (those may
  /// lie close to surfaces, e.g. a grasp above the table).
  double clearance = 0.01;
  double clearance_taper = 0.03;
  bool allow_approximate = false;  ///< APPROXIMATE_SOLUTION counts as failure unless set
  /// Seeds OMPL's process-global generator of RNG seeds (ompl::RNG::setSeed) before every plan,
  /// so that a plan depends only on its inputs; 0 is replaced by 1 (OMPL refuses 0).
  std::uint32_t seed = 1;
  bool verbose = false;  ///< let OMPL print its messages (otherwise silenced during the plan)
};

struct PathPlanResult {
  bool ok = false;
  /// OMPL's status, or not_run when the request was refused before OMPL was called.
  PathPlanStatus status = PathPlanStatus::not_run;
  std::string error;       ///< why not ok, one sentence
  std::vector<Vec3> path;  ///< start ... goal, simplified when asked
  double length = 0.0;     ///< m
  double goal_gap = 0.0;   ///< m between the path's end and the goal (approximate solutions)
  double plan_s = 0.0, simplify_s = 0.0;  ///< not deterministic
};

/// A collision-free path for the gripper's tcp from `start` to `goal` within `bounds`.
/// Thread safety: calls are serialised by a process-wide mutex, because reseeding OMPL's global
/// seed generator and constructing the planner must not interleave with another plan. Anything
/// else in the process that creates OMPL RNGs concurrently breaks the determinism guarantee.
/// Throws lwm::Error only for an unknown planner name or non-finite input.
PathPlanResult plan_path(const GripperScene& scene, const Vec3& start, const Vec3& goal,
                         const Box& bounds, const PathPlannerOptions& options = {});

struct DetourOptions {
  PathPlannerOptions planner;
  double check_step = 0.005;      ///< m between checked poses on straight segments
  double escape_distance = 0.05;  ///< m: how far to look for a free point when starting in collision
  int max_detours = 8;            ///< planned detours per call at most
};

struct DetourResult {
  bool ok = false;
  Trajectory waypoints;  ///< starts at `now`; collision-free straight segments between them
  std::string note;      ///< what was done, or why it could not be
  int detours = 0;       ///< segments replaced by planned paths
  int dropped = 0;       ///< waypoints left out because the gripper would collide there
  bool escaped = false;  ///< `now` was in collision and the plan first backs out of it
  std::vector<PathPlanResult> plans;
  double plan_s = 0.0;   ///< not deterministic
};

/// Repairs the rest of a plan: from `now` through waypoints[at_waypoint..], every segment the
/// gripper cannot follow straight is replaced by a planned path to the next waypoint it can be
/// at without collision (waypoints in collision are dropped; a final one in collision fails).
/// When `now` itself is in collision, it first escapes to the nearest free point within
/// escape_distance (up first, then sideways). Detour points keep the gripper closure of the
/// waypoint before them.
DetourResult detour_waypoints(const GripperScene& scene, const State& now, const Trajectory& waypoints,
                              int at_waypoint, const Box& bounds, const DetourOptions& options = {});

}  // namespace lwm
