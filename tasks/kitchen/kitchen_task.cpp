#include "kitchen_task.hpp"

#include <lwm/error.hpp>
#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>

namespace lwm::kitchen {

namespace {

// Franka Kitchen's element joints in qpos order 9..22
// (docs/kitchen.md, "Franka Kitchen's definitions"); the kettle follows.
const char* const kObjectJoints[] = {
    "knob_Joint_1", "bottom_right_burner", "knob_Joint_2", "bottom_left_burner",
    "knob_Joint_3", "top_right_burner",    "knob_Joint_4", "top_left_burner",
    "light_switch", "light_joint",         "slide_cabinet", "left_hinge_cabinet",
    "right_hinge_cabinet", "microwave"};
// The indicator slides follow their knob or switch in proportion over both ranges (visual in
// Franka Kitchen too: the flame and the light).
const std::pair<const char*, const char*> kIndicators[] = {
    {"knob_Joint_1", "bottom_right_burner"}, {"knob_Joint_2", "bottom_left_burner"},
    {"knob_Joint_3", "top_right_burner"},    {"knob_Joint_4", "top_left_burner"},
    {"light_switch", "light_joint"}};

// Where the tool centre point starts, above the middle of the counter, gripper pointing down.
const Vec3 kTcpStart{0.0, 0.35, 2.0};
// Gripper down, fingers closing along world x: hand x = world y, hand y = world x, z = -world z.
Eigen::Matrix3d gripper_down() {
  Eigen::Matrix3d r;
  r << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  return r;
}
// An elbow-up seed with the gripper pointing down in front of the robot (base yaw 1.57).
Eigen::VectorXd panda_seed() {
  Eigen::VectorXd q(7);
  q << 0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.785;
  return q;
}

const Box kWorkspace{{-0.75, -0.35, 1.63}, {0.75, 0.9, 2.3}};
const Vec3 kKettleObsLow(-1.5, -1.0, 0.0), kKettleObsHigh(1.5, 2.0, 3.0);
constexpr double kLimitMargin = 0.1;  // rad or m
constexpr double kArmSpeedBound = 10.0, kFingerSpeedBound = 1.0, kObjectSpeedBound = 20.0;

/// Uniform in [lo, hi] from 53 bits of the generator, identical on every platform.
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + static_cast<double>(rng() >> 11) * 0x1.0p-53 * (hi - lo);
}

}  // namespace

KitchenTask::KitchenTask(const std::filesystem::path& assets, Element element)
    : who_("kitchen/" + element.name) {
  parts_.push_back(Part{std::move(element), {}, -1, Vec3::Zero()});
  build(assets);
}

KitchenTask::KitchenTask(const std::filesystem::path& assets, const std::string& name,
                         std::vector<Element> elements)
    : who_("kitchen/" + name), multi_(true) {
  if (elements.empty()) throw Error(who_ + ": no elements to complete");
  for (std::size_t i = 0; i < elements.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (elements[i].name == elements[j].name)
        throw Error(who_ + ": element '" + elements[i].name + "' is listed twice");
  for (Element& e : elements) parts_.push_back(Part{std::move(e), {}, -1, Vec3::Zero()});
  build(assets);
}

void KitchenTask::build(const std::filesystem::path& assets) {
  const std::string& who = who_;
  for (const Part& p : parts_)
    if (p.element.joints.size() != p.element.goals.size())
      throw Error(who + ": " + p.element.name + " has " + std::to_string(p.element.joints.size()) +
                  " joints but " + std::to_string(p.element.goals.size()) + " goals");
  scene_ = load_scene(assets / "scenes/kitchen/kitchen.xml", assets);
  if (scene_.robots.empty()) throw Error(who + ": the kitchen scene has no robot");
  const RobotRef& robot = scene_.robots.front();
  PhysicsOptions physics;
  physics.dt = kTimestep;
  world_ = std::make_unique<PhysicsWorld>(scene_, physics);

  ArmSpec arm = arm_spec(robot, "panda_hand", "panda_hand_tcp");
  arm.rest = panda_seed();
  {
    Arm probe(*world_, robot.links, arm);
    Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
    start.linear() = gripper_down();
    start.translation() = kTcpStart;
    IkOptions ik;
    ik.max_iterations = 300;
    ik.rest_gain = 0.0;
    const IkResult r = solve_ik(probe.tcp_chain(), start, panda_seed(), ik);
    if (!r.converged) throw Error(who + ": the arm cannot reach its start " + fmt(kTcpStart));
    q_init_ = r.q;
  }
  arm.rest = q_init_;
  arm_ = std::make_unique<Arm>(*world_, robot.links, arm);
  controller_ = std::make_unique<JointVelocityController>(
      *arm_, JointVelocityController::Config{kActionScale, kFrameSkip});

  auto joint = [&](const std::string& name) {
    const int id = world_->joint_id(name);
    if (id < 0) throw Error(who + ": the kitchen scene lacks joint '" + name + "'");
    return id;
  };
  for (const std::string& name : arm_->chain().joint_names()) robot_joints_.push_back(joint(name));
  for (const std::string& name : arm_->spec().fingers) robot_joints_.push_back(joint(name));
  for (const char* name : kObjectJoints) object_joints_.push_back(joint(name));
  for (const auto& [driver, follower] : kIndicators) indicators_.emplace_back(joint(driver), joint(follower));
  kettle_ = world_->body_id("kettle");
  if (kettle_ < 0) throw Error(who + ": the kitchen scene lacks body 'kettle'");
  for (Part& p : parts_) {
    for (const std::string& name : p.element.joints) p.joints.push_back(joint(name));
    if (!p.element.site.empty()) {
      p.site = world_->site_id(p.element.site);
      if (p.site < 0) throw Error(who + ": the kitchen scene lacks site '" + p.element.site + "'");
    }
    for (const std::string& b : p.element.bodies)
      if (world_->body_id(b) < 0) throw Error(who + ": the kitchen scene lacks body '" + b + "'");
  }

  // The goal points: each element's point with its joints at their goals (the fixtures never
  // move, so they are the same in every episode).
  for (Part& p : parts_) {
    if (p.joints.empty()) {
      p.goal = kKettleGoal;
    } else {
      for (std::size_t i = 0; i < p.joints.size(); ++i) world_->set_joint_state(p.joints[i], p.element.goals[i]);
      couple_indicators();
      p.goal = world_->site_position(p.site);
      world_->reset();
    }
  }
  goal_ = parts_.front().goal;
  done_.assign(parts_.size(), false);

  const int horizon = kHorizon * static_cast<int>(parts_.size());
  const Element& first = parts_.front().element;
  std::string list, descriptions, geometry;
  for (const Part& p : parts_) {
    list += (list.empty() ? "" : ", ") + p.element.name;
    descriptions += (descriptions.empty() ? "" : "\n") + p.element.description;
    geometry += (geometry.empty() ? "" : "\n") + p.element.geometry;
  }
  spec_.family = "kitchen";
  spec_.name = who_.substr(who_.find('/') + 1);
  spec_.description =
      multi_ ? "Complete " + std::to_string(parts_.size()) + " kitchen elements in one episode (" + list +
                   "); each counts once, the first time it is done, and the task succeeds when all are "
                   "done. The elements:\n" + descriptions
             : first.description;
  spec_.workspace = kWorkspace;
  spec_.object_floor_z = 0.0;  // the kitchen floor: a kettle knocked off the counter lands there
  spec_.horizon = horizon;
  spec_.control_dt = kFrameSkip * kTimestep;
  spec_.action_low = -Eigen::VectorXd::Ones(controller_->dim());
  spec_.action_high = Eigen::VectorXd::Ones(controller_->dim());
  spec_.gripper_bodies = {"panda_hand", "panda_leftfinger", "panda_rightfinger"};
  for (const Part& p : parts_)
    spec_.allowed_contacts.insert(spec_.allowed_contacts.end(), p.element.bodies.begin(), p.element.bodies.end());
  const Box& w = spec_.workspace;
  spec_.state_space =
      "All positions are (x, y, z) in metres in the world frame: z up; the robot stands at the "
      "origin facing +y; the counter top is z = 1.6.\n"
      "- ee: the gripper's tool centre point (between the fingertips, 1 cm above their lower "
      "ends). Keep it in x [" + fmt(w.lo.x()) + ", " + fmt(w.hi.x()) + "], y [" + fmt(w.lo.y()) +
      ", " + fmt(w.hi.y()) + "], z [" + fmt(w.lo.z()) + ", " + fmt(w.hi.z()) + "]. It starts near " +
      fmt(kTcpStart) + " with the gripper pointing down; the controller moves the arm's joints "
      "(the gripper's orientation is not held and may tilt as the arm moves). " +
      std::to_string(horizon) + " control steps per episode, " + fmt(1.0 / spec_.control_dt) +
      " per second; plan about 1 cm of ee motion per step.\n" +
      std::string(multi_ ? "- obj: the point of the first element in the list not yet done (see the task text).\n"
                           "- goal: where obj is once that element is done.\n"
                         : "- obj: the point of the element the task works on (see the task text).\n"
                           "- goal: where obj is once the task is done.\n") +
      "- gripper: closure in [0, 1]; 0 fully open (fingertips 8 cm apart), 1 closed." +
      (multi_ ? "\n- elements (the program's fifth argument): every element in the list's order, "
                "{ {name = \"microwave\", obj = {x, y, z}, goal = {x, y, z}}, ... }, obj its point "
                "and goal where that point is once the element is done."
              : "");
  spec_.description_detailed =
      spec_.description + "\n" + geometry +
      "\nScene: a Franka Panda on a 1.8 m pedestal at the origin faces +y over a counter (top z = "
      "1.6, x [-1, 0.9], y [0.25, 1.1], and a wing x [0.5, 0.9], y [-0.35, 0.25] to the robot's "
      "right). On it: a stove slab (top z 1.626, x [-0.35, 0.06], y [0.25, 0.85]) with the kettle; "
      "a control panel (x [0.1, 0.5], y [0.26, 0.56], top z 1.64) with four burner knobs and the "
      "light switch; a slide cabinet (x [0.05, 0.55], y [0.62, 0.92], z up to 1.95); a hinge "
      "cabinet on the wing facing the robot (front face x = 0.55, y [-0.25, 0.25], z up to 1.95); "
      "a microwave (top z 1.9) to the left. Closed, the two fingers form a block about 3.6 cm "
      "along x, 2 cm along y and 5 cm tall above ee's 1 cm below it; the hand above them is "
      "20 cm along x, 6 cm along y, from 5 to 10 cm above ee. To work an element, put the closed "
      "fingertips against it from the side it must move away from and move ee along the path "
      "the contact point takes.";

  const int n = arm_->dof(), f = static_cast<int>(arm_->spec().fingers.size());
  const int dim = 2 * (n + f) + 21 + 20;
  spec_.obs_low.resize(dim);
  spec_.obs_high.resize(dim);
  int k = 0;
  for (int i = 0; i < n; ++i, ++k) {
    spec_.obs_low[k] = arm_->chain().lower()[i] - kLimitMargin;
    spec_.obs_high[k] = arm_->chain().upper()[i] + kLimitMargin;
  }
  for (int i = 0; i < f; ++i, ++k) {
    const Joint& j = world_->joint(world_->joint_id(arm_->spec().fingers[i]));
    spec_.obs_low[k] = j.lower - kLimitMargin;
    spec_.obs_high[k] = j.upper + kLimitMargin;
  }
  for (int i = 0; i < n + f; ++i, ++k) {
    const double b = i < n ? kArmSpeedBound : kFingerSpeedBound;
    spec_.obs_low[k] = -b;
    spec_.obs_high[k] = b;
  }
  for (int id : object_joints_) {  // joint limits are soft: leave room for overshoot
    spec_.obs_low[k] = world_->joint(id).lower - kLimitMargin;
    spec_.obs_high[k++] = world_->joint(id).upper + kLimitMargin;
  }
  spec_.obs_low.segment<3>(k) = kKettleObsLow;
  spec_.obs_high.segment<3>(k) = kKettleObsHigh;
  k += 3;
  spec_.obs_low.segment<4>(k).setConstant(-1.0);
  spec_.obs_high.segment<4>(k).setConstant(1.0);
  k += 4;
  spec_.obs_low.tail(20).setConstant(-kObjectSpeedBound);
  spec_.obs_high.tail(20).setConstant(kObjectSpeedBound);
  bind(*world_, *arm_, *controller_, who);
}

KitchenTask::~KitchenTask() = default;

void KitchenTask::couple_indicators() {
  for (const auto& [driver, follower] : indicators_) {
    const double lo = world_->joint(driver).lower;
    const double s = lo != 0.0 ? world_->joint_position(driver) / lo : 0.0;
    world_->set_joint_state(follower, s * world_->joint(follower).lower, 0.0);
  }
}

Eigen::VectorXd KitchenTask::reset(std::uint64_t seed) {
  world_->reset();
  std::mt19937_64 rng(seed);
  Eigen::VectorXd q = q_init_;
  for (int i = 0; i < q.size(); ++i) q[i] += uniform(rng, -kArmNoise, kArmNoise);
  arm_->place(q, 0.0);
  // Element joints start closed, up to kElementNoise towards where they open.
  for (int id : object_joints_) {
    const Joint& j = world_->joint(id);
    const double u = uniform(rng, 0.0, kElementNoise);
    world_->set_joint_state(id, j.upper > 0.0 ? u : -u, 0.0);
  }
  couple_indicators();
  Pose kettle;
  kettle.pos = kKettleStart + Vec3(uniform(rng, -kKettleNoise, kKettleNoise),
                                   uniform(rng, -kKettleNoise, kKettleNoise), 0.0);
  world_->set_body_pose(kettle_, kettle);
  controller_->reset();
  done_.assign(parts_.size(), false);  // every episode starts with nothing done
  goal_ = parts_.front().goal;
  initial_error_ = std::max(error(0), 1e-6);
  return begin_episode();
}

void KitchenTask::after_control_step(StepResult&) { couple_indicators(); }

void KitchenTask::evaluate(const Action&, StepResult& r) {
  if (multi_) return evaluate_multi(r);
  // Shaped reward on Meta-World's 0-10 scale: 2 for the fingertips at the element's point,
  // 8 for the fraction of the initial error removed; 10 on success (Franka Kitchen's own reward
  // is the sparse count of completed tasks).
  const Part& part = parts_.front();
  const double err = error(0);
  const double d = (arm_->tcp_position() - object_position()).norm();
  const double near = 1.0 / (1.0 + (d / 0.05) * (d / 0.05));
  const double progress = std::clamp(1.0 - err / initial_error_, 0.0, 1.0);
  r.success = err < kSuccessError;
  r.reward = r.success ? 10.0 : 2.0 * near + 8.0 * progress;
  r.info["element_error"] = err;
  r.info["tcp_to_obj"] = d;
  for (std::size_t i = 0; i < part.joints.size(); ++i)
    r.info[part.element.joints[i]] = world_->joint_position(part.joints[i]);
}

void KitchenTask::evaluate_multi(StepResult& r) {
  // Franka Kitchen's sparse reward: 1 per element done for the first time in this step; an
  // element once done stays done, whatever happens to it later in the episode.
  int newly = 0, done = 0;
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    const double err = error(i);
    if (!done_[i] && err < kSuccessError) {
      done_[i] = true;
      ++newly;
    }
    done += done_[i] ? 1 : 0;
    const std::string& name = parts_[i].element.name;
    r.info[name + ".done"] = done_[i] ? 1.0 : 0.0;
    r.info[name + ".error"] = err;
  }
  const std::size_t c = current();
  goal_ = parts_[c].goal;
  r.success = done == static_cast<int>(parts_.size());
  r.terminated = r.success;  // Franka Kitchen ends the episode once its list is empty
  r.reward = newly;
  r.info["completed"] = done;
  r.info["element_error"] = error(c);
  r.info["tcp_to_obj"] = (arm_->tcp_position() - part_position(c)).norm();
}

std::size_t KitchenTask::current() const {
  for (std::size_t i = 0; i < parts_.size(); ++i)
    if (!done_[i]) return i;
  return parts_.size() - 1;
}

double KitchenTask::error(std::size_t p) const {
  const Part& part = parts_[p];
  if (part.joints.empty()) return (world_->body_pose(kettle_).pos - kKettleGoal).norm();
  double sum = 0.0;
  for (std::size_t i = 0; i < part.joints.size(); ++i) {
    const double e = world_->joint_position(part.joints[i]) - part.element.goals[i];
    sum += e * e;
  }
  return std::sqrt(sum);
}

Vec3 KitchenTask::part_position(std::size_t p) const {
  const int site = parts_[p].site;
  return site >= 0 ? world_->site_position(site) : world_->body_pose(kettle_).pos;
}

Vec3 KitchenTask::object_position() const { return part_position(current()); }

std::vector<StateElement> KitchenTask::elements() const {
  std::vector<StateElement> out;
  if (multi_)
    for (std::size_t i = 0; i < parts_.size(); ++i)
      out.push_back(StateElement{parts_[i].element.name, part_position(i), parts_[i].goal});
  return out;
}

Eigen::VectorXd KitchenTask::observe() {
  const int n = arm_->dof(), f = static_cast<int>(arm_->spec().fingers.size());
  Eigen::VectorXd o(spec_.obs_low.size());
  int k = 0;
  o.segment(k, n) = arm_->q();
  k += n;
  o.segment(k, f) = arm_->finger_q();
  k += f;
  for (int id : robot_joints_) o[k++] = world_->joint_velocity(id);
  for (int id : object_joints_) o[k++] = world_->joint_position(id);
  const Pose kettle = world_->body_pose(kettle_);
  o.segment<3>(k) = kettle.pos;
  k += 3;
  o.segment<4>(k) << kettle.rot.w(), kettle.rot.x(), kettle.rot.y(), kettle.rot.z();  // MuJoCo's wxyz
  k += 4;
  for (int id : object_joints_) o[k++] = world_->joint_velocity(id);
  o.segment<3>(k) = world_->body_linear_velocity(kettle_);
  k += 3;
  o.segment<3>(k) = world_->body_angular_velocity(kettle_);
  for (int i = 0; i < o.size(); ++i)
    if (!std::isfinite(o[i])) o[i] = 0.0;
  return o.cwiseMax(spec_.obs_low).cwiseMin(spec_.obs_high);
}

}  // namespace lwm::kitchen
