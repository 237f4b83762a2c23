#include "sawyer_xyz_task.hpp"

#include <lwm/error.hpp>
#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lwm::metaworld {

namespace {

// The gripper points down with the claws opening along world y, as Meta-World's mocap quat
// (1, 0, 1, 0) holds it: hand z (approach) = -world z, hand y = world y.
Eigen::Matrix3d gripper_down() { return Vec3(-1.0, 1.0, -1.0).asDiagonal(); }

// An elbow-up posture near the hand's start; IK refines it into the rest posture.
Eigen::VectorXd sawyer_seed() {
  Eigen::VectorXd q(7);
  q << 1.57, -1.0, 0.0, 1.5, 0.0, 1.0, 0.0;
  return q;
}

// Observation bounds of Meta-World's _HAND_SPACE; objects get finite bounds around the table
// (Meta-World leaves them infinite) so that learners can normalise.
const Vec3 kHandObsLow(-0.525, 0.348, -0.0525), kHandObsHigh(0.525, 1.025, 0.7);
const Vec3 kObjObsLow(-1.0, -0.5, -0.5), kObjObsHigh(1.0, 1.5, 1.5);
// Where a dynamic variant's obstacle waits until it appears: under the table, clear of everything.
const Vec3 kParkedObstacle(0.0, 0.3, -1.0);

}  // namespace

SawyerXyzTask::SawyerXyzTask(const FamilyOptions& family, TaskConfig config)
    : family_(family), config_(std::move(config)) {
  scene_ = load_scene(family_.assets / config_.scene, family_.assets);
  if (scene_.robots.empty())
    throw Error("metaworld/" + config_.name + ": scene '" + config_.scene + "' has no robot");
  if (family_.dynamic) {
    dynamic_ = family_.dynamic();
    add_obstacle_body();
  }
  const RobotRef& robot = scene_.robots.front();
  PhysicsOptions physics = family_.physics;
  physics.dt = kTimestep;
  // The claws move as one (sawyer.urdf: l_close mimics r_close), as a real parallel gripper's
  // do; two independent force-limited claws let a squeezed object drift sideways in the hand.
  physics.enforce_mimic = true;
  // Grasped objects hold by static friction (pads 2, as in Meta-World); anchored contacts keep
  // it from creeping under the solver's iterations (a 10 g box was squeezed out otherwise).
  physics.friction_anchors = true;
  world_ = std::make_unique<PhysicsWorld>(scene_, physics);

  ArmSpec arm = arm_spec(robot, "hand", "tcp");
  // Meta-World's hand is a mocap body, not torque-limited; servos with five times the Sawyer's
  // rated torques keep the hand within 6 mm of a target that moves 1 cm per axis per step, even
  // through sudden reversals (1-3 mm on smooth paths).
  arm.force_scale = 5.0;
  // Grasps hold by pad friction alone. 60 N per claw holds the 0.75 kg puck and the 10 g box
  // within 5 mm through 1 cm-per-step carries; 40 N lets the puck slip up to 1.8 cm, 100 N makes
  // the light box jitter out of the pads (docs/metaworld.md). Meta-World's kp=400 position
  // actuators squeeze harder, but MuJoCo's soft contacts take that without jitter. The family
  // option finger_force sets it (60 N by default, docs/metaworld.md).
  arm.finger_force = family_.finger_force;
  arm.rest = sawyer_seed();
  {
    Arm probe(*world_, robot.links, arm);
    Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
    start.linear() = gripper_down();
    start.translation() = config_.hand_init;
    IkOptions ik;
    ik.max_iterations = 300;
    ik.rest_gain = 0.0;
    const IkResult r = solve_ik(probe.chain(), start, sawyer_seed(), ik);
    if (!r.converged)
      throw Error("metaworld/" + config_.name + ": the arm cannot reach hand_init " +
                  fmt(config_.hand_init));
    q_init_ = r.q;
  }
  arm.rest = q_init_;
  arm_ = std::make_unique<Arm>(*world_, robot.links, arm);

  EndEffectorDeltaController::Config c;
  c.scale = kActionScale;
  c.box = config_.hand_box;
  c.rotation = gripper_down();
  c.substeps = kFrameSkip;
  c.ik.max_iterations = 10;
  c.ik.position_tolerance = 1e-5;
  c.ik.orientation_tolerance = 1e-4;
  controller_ = std::make_unique<EndEffectorDeltaController>(*arm_, c);

  if (dynamic_.leg) obstacle_ = world_->body_id("obstacle");
  object_ = world_->body_id(config_.object);
  right_claw_ = world_->body_id("rightclaw");
  left_claw_ = world_->body_id("leftclaw");
  if (object_ < 0 || right_claw_ < 0 || left_claw_ < 0)
    throw Error("metaworld/" + config_.name + ": scene lacks body '" + config_.object +
                "' or the claws");

  spec_.family = "metaworld";
  spec_.name = config_.name + (dynamic_.leg ? "-dynamic" : "");
  spec_.description = config_.description;
  spec_.description_detailed = config_.description_detailed;
  const Vec3 offset = controller_->tcp_offset_world();
  spec_.workspace = {config_.hand_box.lo + offset, config_.hand_box.hi + offset};
  spec_.object_floor_z = config_.object_floor_z;
  // What feedback sweeps along planned paths (everything below the wrist), and what it may touch.
  spec_.gripper_bodies = {"hand", "rightclaw", "rightpad", "leftclaw", "leftpad"};
  spec_.allowed_contacts = {config_.object};
  spec_.horizon = kHorizon;
  spec_.control_dt = kFrameSkip * kTimestep;
  spec_.action_low = -Eigen::VectorXd::Ones(4);
  spec_.action_high = Eigen::VectorXd::Ones(4);
  Eigen::VectorXd lo(18), hi(18);
  lo << kHandObsLow, -1.0, kObjObsLow, -Eigen::VectorXd::Ones(4), kObjObsLow,
      -Eigen::VectorXd::Ones(4);
  hi << kHandObsHigh, 1.0, kObjObsHigh, Eigen::VectorXd::Ones(4), kObjObsHigh,
      Eigen::VectorXd::Ones(4);
  spec_.obs_low.resize(39);
  spec_.obs_high.resize(39);
  const Vec3 goal_lo = family_.partially_observable ? Vec3::Zero() : config_.goal_space.lo;
  const Vec3 goal_hi = family_.partially_observable ? Vec3::Zero() : config_.goal_space.hi;
  spec_.obs_low << lo, lo, goal_lo;
  spec_.obs_high << hi, hi, goal_hi;
  previous_ = Eigen::VectorXd::Zero(18);
  bind(*world_, *arm_, *controller_, "metaworld/" + config_.name);
}

SawyerXyzTask::~SawyerXyzTask() = default;

void SawyerXyzTask::describe(const std::string& task_text_base, const std::string& task_geometry) {
  const Box& w = spec_.workspace;
  const Vec3 panel = 2.0 * dynamic_.half_size;
  const std::string task_text =
      task_text_base +
      (obstacle_ < 0 ? ""
                     : " The environment is dynamic: while the episode runs, an obstacle (a " +
                           fmt(panel.x()) + " m x " + fmt(panel.z()) + " m panel, " + fmt(panel.y()) +
                           " m thick) may appear across the path; go around it without touching it.");
  spec_.description = task_text;
  spec_.state_space =
      "All positions are (x, y, z) in metres in the world frame: x to the robot's right, y "
      "forward away from the robot, z up; the table surface is z = 0.\n"
      "- ee: the gripper's tool centre point (between the finger pads). The controller keeps it "
      "in x [" + fmt(w.lo.x()) + ", " + fmt(w.hi.x()) + "], y [" + fmt(w.lo.y()) + ", " +
      fmt(w.hi.y()) + "], z [" + fmt(w.lo.z()) + ", " + fmt(w.hi.z()) + "] and moves it at "
      "most " + fmt(kActionScale) + " m per axis per control step (" +
      fmt(1.0 / spec_.control_dt) + " steps per second, " + std::to_string(kHorizon) +
      " steps per episode).\n"
      "- obj: the centre of the task object.\n"
      "- goal: the target position.\n"
      "- gripper: closure in [0, 1]; 0 fully open (claws 0.1 m apart), 1 closed.";
  spec_.description_detailed =
      task_text + "\n" + task_geometry +
      "\nScene: a table whose surface is z = 0, spanning x [-0.7, 0.7], y [0.2, 1.0], with "
      "0.12 m high retaining walls along its edges. A Sawyer-like 7-joint arm stands on a riser "
      "at (0, 0.25, 0.15), reaching forward (+y); its two-claw gripper points straight down and "
      "its claws close along y. The hand starts at " + fmt(config_.hand_init) +
      ", so ee starts near " + fmt(Vec3(config_.hand_init + controller_->tcp_offset_world())) +
      ".";
}

Vec3 SawyerXyzTask::uniform(std::mt19937_64& rng, const Vec3& lo, const Vec3& hi) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1), 53 bits
    out[i] = lo[i] + u * (hi[i] - lo[i]);
  }
  return out;
}

std::pair<Vec3, Vec3> SawyerXyzTask::uniform_apart(std::mt19937_64& rng, const Box& first,
                                                   const Box& second, double min_xy) {
  Vec3 a, b;
  do {
    a = uniform(rng, first.lo, first.hi);
    b = uniform(rng, second.lo, second.hi);
  } while ((a - b).head<2>().norm() < min_xy);
  return {a, b};
}

void SawyerXyzTask::place_body(const std::string& name, const Vec3& pos,
                               const Eigen::Quaterniond& rot) {
  const int id = world_->body_id(name);
  if (id < 0) throw Error("metaworld/" + config_.name + ": no body '" + name + "'");
  Pose p;
  p.pos = pos;
  p.rot = rot;
  world_->set_body_pose(id, p);
}

Vec3 SawyerXyzTask::object_position() const { return world_->body_pose(object_).pos; }

Eigen::Quaterniond SawyerXyzTask::object_orientation() const {
  return world_->body_pose(object_).rot;
}

Eigen::VectorXd SawyerXyzTask::reset(std::uint64_t seed) {
  world_->reset();
  arm_->place(q_init_, 0.0);
  controller_->reset();
  std::mt19937_64 rng(seed);
  reset_model(rng);
  // Meta-World's _reset_hand: hold the hand target at hand_init, gripper open, for 50 steps.
  for (int i = 0; i < kSettleIterations; ++i) {
    controller_->set_target(config_.hand_init, -1.0);
    for (int k = 0; k < kFrameSkip; ++k) {
      controller_->substep(k);
      world_->step();
    }
  }
  init_tcp_ = tcp();
  if (obstacle_ >= 0) draw_obstacle(rng);
  previous_ = current_obs_part();
  return begin_episode();
}

void SawyerXyzTask::after_control_step(StepResult& r) {
  if (obstacle_ < 0) return;
  maybe_place_obstacle();
  r.info["obstacle"] = obstacle_episode_.placed ? 1.0 : 0.0;
}

void SawyerXyzTask::add_obstacle_body() {
  Body b;
  b.name = "obstacle";
  b.pose.pos = kParkedObstacle;
  Shape panel;
  panel.type = Shape::Type::box;
  panel.size = dynamic_.half_size;
  panel.name = "obstacle";
  b.shapes.push_back(panel);
  scene_.bodies.push_back(b);
}

void SawyerXyzTask::draw_obstacle(std::mt19937_64& rng) {
  ObstacleEpisode& e = obstacle_episode_;
  e = ObstacleEpisode{};
  // Drawn after the base task's own draws, so the variant's episodes start as the base task's do.
  const Vec3 u = uniform(rng, {0.0, 0.45, -0.02}, {4.0, 0.55, 0.02});  // delay, fraction, offset
  e.delay = std::min(3, static_cast<int>(u.x()));
  e.fraction = u.y();
  e.offset_u = u.z();
  e.offset_v = uniform(rng, Vec3::Constant(-0.02), Vec3::Constant(0.02)).x();
  dynamic_.leg(state(), e.from, e.to);
  e.pending = true;
}

void SawyerXyzTask::maybe_place_obstacle() {
  ObstacleEpisode& e = obstacle_episode_;
  if (!e.pending) return;
  const Vec3 now = tcp();
  if (e.waited == 0 && (now - e.from).norm() > dynamic_.arrive) return;
  if (e.waited++ < e.delay) return;
  e.pending = false;
  const Vec3 ahead = e.to - now;
  if (ahead.norm() < dynamic_.min_length) return;  // too little of the leg left to block
  const Eigen::Quaterniond facing = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitY(), ahead.normalized());
  Pose p;
  p.rot = facing;
  p.pos = now + e.fraction * ahead + facing * Vec3(e.offset_u, 0.0, e.offset_v);
  world_->set_body_pose(obstacle_, p);
  e.placed = true;
}

Eigen::VectorXd SawyerXyzTask::current_obs_part() const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(18);
  f.head<3>() = hand();
  const double apart = (world_->body_pose(right_claw_).pos - world_->body_pose(left_claw_).pos).norm();
  f[3] = std::clamp(apart / 0.1, 0.0, 1.0);
  f.segment<3>(4) = object_position();
  const Eigen::Quaterniond q = object_orientation();
  f.segment<4>(7) << q.x(), q.y(), q.z(), q.w();  // scipy order, xyzw
  if (obstacle_ >= 0) {
    // A dynamic variant's panel takes the second object's slots, so that a learned policy can
    // see what it has to avoid (docs/dynamic.md); parked below the table until it appears.
    const Pose p = world_->body_pose(obstacle_);
    f.segment<3>(11) = p.pos;
    f.segment<4>(14) << p.rot.x(), p.rot.y(), p.rot.z(), p.rot.w();
  } else if (const std::optional<SecondObject> second = second_object()) {
    f.segment<3>(11) = second->pos;
    f.segment<4>(14) = second->quat_xyzw;
  }
  return f;  // otherwise 11..17 stay zero: no second object
}

Eigen::VectorXd SawyerXyzTask::observe() {
  const Eigen::VectorXd now = current_obs_part();
  Eigen::VectorXd obs(39);
  obs << now, previous_, (family_.partially_observable ? Vec3::Zero() : goal_);
  previous_ = now;
  return obs.cwiseMax(spec_.obs_low).cwiseMin(spec_.obs_high);
}

}  // namespace lwm::metaworld
