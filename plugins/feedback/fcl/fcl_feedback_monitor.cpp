// The feedback stage of the paper's loop: before execution, the gripper is swept along the
// planned path through the FCL mirror of the task's scene; during execution, every step is
// watched for a stall (the tool centre point stops following the plan), a jam (a large net
// contact force on the robot, as when a gripper pushes a door lock the wrong way) and a lost
// object (a held object leaves the gripper while the plan keeps it closed).
#include <lwm/error.hpp>
#include <lwm/param_table.hpp>
#include <lwm/physics.hpp>
#include <lwm/planning.hpp>
#include <lwm/stage.hpp>
#include <lwm/text.hpp>

#include <algorithm>
#include <memory>
#include <set>

namespace {

using lwm::fmt;
using lwm::split_names;
using lwm::Vec3;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

std::string extent(const lwm::Box& b) {
  return "x [" + fmt(b.lo.x(), 3) + ", " + fmt(b.hi.x(), 3) + "], y [" + fmt(b.lo.y(), 3) + ", " + fmt(b.hi.y(), 3) +
         "], z [" + fmt(b.lo.z(), 3) + ", " + fmt(b.hi.z(), 3) + "]";
}

/// The plugin's parameters as declared.
struct Options {
  bool sweep, resweep;
  double sweep_step, padding, tolerance;
  std::string gripper_bodies, allowed_contacts;
  bool carry_held_object;
  double hold_radius, hold_closure, stall_distance;
  int stall_steps;
  double jam_force;
  int jam_steps;
  double lost_distance;
};

const lwm::ParamTable<Options>& options_table() {
  using O = Options;
  static const lwm::ParamTable<Options> t =
      lwm::ParamTable<Options>()
          .add("sweep", &O::sweep, "true", "", "check every plan before execution by sweeping the gripper along it")
          .add("resweep", &O::resweep, "true", "",
               "sweep the rest of the plan again when a body that is not the robot's, the gripper's or an allowed "
               "contact moves (an obstacle appears)")
          .add("sweep_step", &O::sweep_step, "0.005", "(0, inf)", "m between checked gripper poses along the planned path")
          .add("padding", &O::padding, "0", "", "m added to the gripper's shapes in the sweep (negative shrinks them)")
          .add("tolerance", &O::tolerance, "0.002", "[0, inf)", "m: contacts shallower than this are touching, not collisions")
          .add("gripper_bodies", &O::gripper_bodies, "", "", "comma-separated links swept besides the task's gripper bodies")
          .add("allowed_contacts", &O::allowed_contacts, "", "",
               "comma-separated bodies the gripper may touch besides the task's")
          .add("carry_held_object", &O::carry_held_object, "true", "", "sweep a held object along with the gripper")
          .add("hold_radius", &O::hold_radius, "0.03", "(0, inf)",
               "m: an object this close to the tcp with the gripper closed is held")
          .add("hold_closure", &O::hold_closure, "0.3", "(0, 1]", "gripper closure (0 open .. 1 closed) from which it holds")
          .add("stall_distance", &O::stall_distance, "0.03", "(0, inf)",
               "m: the tcp this far from the commanded sub-state is not following")
          .add("stall_steps", &O::stall_steps, "15", "[0, inf)", "consecutive steps not following that make a stall (0: off)")
          .add("jam_force", &O::jam_force, "150", "[0, inf)",
               "N: net contact force of the scene on the robot that makes a jam (0: off)")
          .add("jam_steps", &O::jam_steps, "3", "[1, inf)", "consecutive steps above jam_force that make a jam")
          .add("lost_distance", &O::lost_distance, "0.05", "[0, inf)", "m: a held object this far from the tcp is lost (0: off)");
  return t;
}

class FclFeedbackMonitor final : public lwm::FeedbackMonitor {
 public:
  FclFeedbackMonitor(const lwm::Params& p, const lwm::HostContext&) : FclFeedbackMonitor(options_table().parse(p)) {}
  explicit FclFeedbackMonitor(const Options& o)
      : sweep_(o.sweep),
        resweep_(o.resweep),
        sweep_step_(o.sweep_step),
        stall_distance_(o.stall_distance),
        stall_steps_(o.stall_steps),
        jam_force_(o.jam_force),
        jam_steps_(o.jam_steps),
        lost_distance_(o.lost_distance) {
    scene_options_.extra_gripper_bodies = split_names(o.gripper_bodies);
    scene_options_.extra_allowed = split_names(o.allowed_contacts);
    scene_options_.padding = o.padding;
    scene_options_.tolerance = o.tolerance;
    scene_options_.carry_held_object = o.carry_held_object;
    scene_options_.hold_radius = o.hold_radius;
    scene_options_.hold_closure = o.hold_closure;
  }

  // Configure time: what begin_episode would find wrong with the task, found before any episode.
  void prepare(const lwm::Task& task) override {
    if (task.physics() == nullptr) {
      if (sweep_)
        throw lwm::ParamError("sweep", "task " + task.spec().full_name() +
                                           " has no physics world to sweep the gripper through (set "
                                           "feedback.sweep=false to watch execution only)");
      return;
    }
    try {
      lwm::GripperScene::check(task, scene_options_);
    } catch (const lwm::Error& e) {
      throw lwm::Error(std::string("feedback/fcl: ") + e.what());
    }
  }

  void begin_episode(const lwm::Task& task) override {
    reset_watch();
    if (task.physics() == nullptr) {  // prepare() accepted it: sweep is off
      scene_.reset();
      robot_.clear();
      return;
    }
    // The mirror is built once per task instance; episodes only move its bodies.
    if (!scene_ || scene_task_ != &task) {
      scene_ = std::make_unique<lwm::GripperScene>(task, scene_options_);
      scene_task_ = &task;
      watched_.clear();
      poses_.clear();
      watched_built_ = false;
      const lwm::PhysicsWorld& w = *task.physics();
      robot_.assign(static_cast<std::size_t>(w.body_count()), 0);
      for (const lwm::RobotRef& r : w.scene().robots)
        for (const lwm::Body& link : r.links)
          if (int id = w.body_id(link.name); id >= 0) robot_[static_cast<std::size_t>(id)] = 1;
    }
  }

  std::optional<lwm::Feedback> check_plan(const lwm::Task& task, const lwm::Upsampled& plan) override {
    reset_watch();
    plan_ = plan;
    if (!sweep_ || !scene_ || plan.substates.empty()) return std::nullopt;
    return sweep_rest(task, 0);
  }

  std::optional<lwm::Feedback> watch(const lwm::Task& task, const lwm::StepResult& result,
                                     const lwm::Waypoint& target, int step, int substate) override {
    // The scene changed (an obstacle appeared, something was moved): the rest of the plan is
    // swept again from where the gripper is now.
    if (resweep_ && sweep_ && scene_ && scene_moved(task)) {
      std::optional<lwm::Feedback> f = sweep_rest(task, std::max(0, substate));
      if (f) {
        f->step = step;
        f->text = "At step " + std::to_string(step) + " the scene changed. " + f->text;
        return f;
      }
    }
    return watch_execution(task, result, target, step, substate);
  }

 private:
  /// Sweeps the gripper from the tcp through plan_[first..] in the mirror at the task's current
  /// poses; feedback names what it hits. Remembers the poses, for scene_moved().
  std::optional<lwm::Feedback> sweep_rest(const lwm::Task& task, int first) {
    scene_->update(task);
    remember_poses(task);
    const lwm::Trajectory& subs = plan_.substates;
    const std::vector<int>& waypoint_of = plan_.waypoint_of;
    if (first >= static_cast<int>(subs.size())) return std::nullopt;
    std::vector<Vec3> path;
    path.reserve(subs.size() + 1 - static_cast<std::size_t>(first));
    path.push_back(scene_->tcp());
    for (std::size_t k = static_cast<std::size_t>(first); k < subs.size(); ++k) path.push_back(subs[k].ee);
    const lwm::PathHit hit = scene_->sweep(path, sweep_step_, true);
    if (!hit.hit) return std::nullopt;

    const int sub = first + std::max(0, hit.index - 1);
    const int wp = sub < static_cast<int>(waypoint_of.size()) ? waypoint_of[static_cast<std::size_t>(sub)] : -1;
    // Where the segment in trouble starts: the last sub-state of the waypoint before, or now.
    Vec3 from = scene_->tcp();
    for (int j = sub - 1; j >= 0; --j)
      if (j < static_cast<int>(waypoint_of.size()) && waypoint_of[static_cast<std::size_t>(j)] < wp) {
        from = subs[static_cast<std::size_t>(j)].ee;
        break;
      }
    const Vec3 to = subs[static_cast<std::size_t>(sub)].ee;
    lwm::Feedback f;
    f.kind = lwm::FeedbackKind::collision;
    f.waypoint = wp;
    f.bodies = hit.bodies;
    f.numbers = {{"substate", sub},       {"depth", hit.depth},    {"x", hit.tcp.x()},
                 {"y", hit.tcp.y()},      {"z", hit.tcp.z()},      {"contact_x", hit.point.x()},
                 {"contact_y", hit.point.y()}, {"contact_z", hit.point.z()}};
    std::string obstacles;
    for (const std::string& b : hit.bodies) obstacles += "; " + b + " occupies " + extent(scene_->body_box(b));
    const lwm::Box reach = lwm::bounding_box(scene_->gripper(), Eigen::Isometry3d::Identity());
    const std::string part = hit.gripper_part.substr(0, hit.gripper_part.find('/'));
    f.text = "The planned path runs the gripper" + (part.empty() ? "" : " (" + part + ")") + " into " +
             joined(hit.bodies) + " when ee reaches " + fmt(hit.tcp, 3) + " on the way from " + fmt(from, 3) +
             " to waypoint " + std::to_string(wp) + " at " + fmt(to, 3) + " (" + fmt(1000 * hit.depth, 0) +
             " mm deep)" + obstacles + "; the gripper extends " + fmt(-reach.lo.z(), 3) + " m below ee and " +
             fmt(std::max(-reach.lo.x(), reach.hi.x()), 3) + " m / " + fmt(std::max(-reach.lo.y(), reach.hi.y()), 3) +
             " m from it in x / y, so route ee around " + (hit.bodies.size() > 1 ? "them" : "it") +
             " with that clearance.";
    return f;
  }

  /// Poses of the bodies the gripper must avoid (not robot links, gripper bodies or allowed
  /// contacts), as the mirror was last updated with.
  void remember_poses(const lwm::Task& task) {
    const lwm::PhysicsWorld& w = *task.physics();
    if (!watched_built_) {
      std::set<std::string> skip(scene_->ignored().begin(), scene_->ignored().end());
      skip.insert(scene_->gripper_bodies().begin(), scene_->gripper_bodies().end());
      for (int id = 0; id < w.body_count(); ++id)
        if (robot_[static_cast<std::size_t>(id)] == 0 && skip.count(w.body_name(id)) == 0) watched_.push_back(id);
      watched_built_ = true;
    }
    poses_.clear();
    for (int id : watched_) poses_.push_back(w.body_pose(id));
  }

  /// True when a watched body moved by more than 1 mm or turned by more than 1 mrad since the
  /// last sweep.
  bool scene_moved(const lwm::Task& task) const {
    const lwm::PhysicsWorld& w = *task.physics();
    if (poses_.size() != watched_.size()) return false;
    for (std::size_t k = 0; k < watched_.size(); ++k) {
      const lwm::Pose now = w.body_pose(watched_[k]);
      const lwm::Pose& then = poses_[k];
      if ((now.pos - then.pos).norm() > 1e-3 || now.rot.angularDistance(then.rot) > 1e-3) return true;
    }
    return false;
  }

  std::optional<lwm::Feedback> watch_execution(const lwm::Task& task, const lwm::StepResult&,
                                               const lwm::Waypoint& target, int step, int substate) {
    const lwm::State s = task.state();
    // Stall: the tool centre point stays far from the commanded sub-state.
    if (stall_steps_ > 0) {
      const double d = (s.ee - target.ee).norm();
      stall_count_ = d > stall_distance_ ? stall_count_ + 1 : 0;
      if (stall_count_ >= stall_steps_) {
        stall_count_ = 0;
        lwm::Feedback f;
        f.kind = lwm::FeedbackKind::stall;
        f.step = step;
        f.bodies = touching(task);
        f.numbers = {{"distance", d}, {"steps", stall_steps_}, {"substate", substate},
                     {"x", s.ee.x()}, {"y", s.ee.y()},          {"z", s.ee.z()}};
        f.text = "At step " + std::to_string(step) + " the gripper stopped following the plan: ee stayed at " +
                 fmt(s.ee, 3) + ", more than " + fmt(stall_distance_, 3) + " m from the commanded " +
                 fmt(target.ee, 3) + ", for " + std::to_string(stall_steps_) + " steps" +
                 (f.bodies.empty() ? "" : "; it is touching " + joined(f.bodies)) +
                 ": something blocks the way, so go around it or approach from another side.";
        return f;
      }
    }
    // Jam: the net contact force the scene exerts on the robot. A grasp's squeeze cancels out;
    // pressing against something does not.
    if (jam_force_ > 0 && task.physics() != nullptr && !robot_.empty()) {
      std::vector<std::string> bodies;
      const Vec3 force = net_robot_force(*task.physics(), bodies);
      const double n = force.norm();
      if (n > jam_force_) {
        if (++jam_count_ >= jam_steps_) {
          jam_count_ = 0;
          lwm::Feedback f;
          f.kind = lwm::FeedbackKind::jam;
          f.step = step;
          f.bodies = bodies;
          f.numbers = {{"force", n},  {"force_x", force.x()}, {"force_y", force.y()},
                       {"force_z", force.z()}, {"substate", substate}, {"steps", jam_steps_}};
          f.text = "At step " + std::to_string(step) + " the gripper is jammed against " +
                   (bodies.empty() ? std::string("the scene") : joined(bodies)) + ": it pushes with " +
                   fmt(n, 0) + " N (more than " + fmt(jam_force_, 0) + " N) for " + std::to_string(jam_steps_) +
                   " steps at ee " + fmt(s.ee, 3) + " while heading for " + fmt(target.ee, 3) +
                   "; the push points the wrong way or the part is locked, so change the approach or the "
                   "direction of motion.";
          return f;
        }
      } else {
        jam_count_ = 0;
      }
    }
    // Lost object: it was between the pads with the gripper closed, and left while the plan
    // still keeps the gripper closed.
    if (lost_distance_ > 0) {
      const double closure = scene_options_.hold_closure;
      const double d = (s.obj - s.ee).norm();
      if (target.gripper < closure) {
        held_ = false;  // the plan releases it
      } else if (!held_ && s.gripper >= closure && d < scene_options_.hold_radius) {
        held_ = true;
      } else if (held_ && d > lost_distance_) {
        held_ = false;
        lwm::Feedback f;
        f.kind = lwm::FeedbackKind::lost_object;
        f.step = step;
        f.numbers = {{"distance", d},     {"substate", substate}, {"obj_x", s.obj.x()},
                     {"obj_y", s.obj.y()}, {"obj_z", s.obj.z()}};
        f.text = "At step " + std::to_string(step) + " the object slipped out of the gripper: it is at " +
                 fmt(s.obj, 3) + ", " + fmt(d, 3) + " m from ee " + fmt(s.ee, 3) +
                 ", while the plan keeps the gripper closed (" + fmt(target.gripper, 2) +
                 "); grasp it again: open, move above it, descend and close before carrying it on.";
        return f;
      }
    }
    return std::nullopt;
  }

  void reset_watch() {
    stall_count_ = 0;
    jam_count_ = 0;
    held_ = false;
  }

  bool known(const lwm::Contact& c) const {
    const int n = static_cast<int>(robot_.size());
    return c.body_a >= 0 && c.body_b >= 0 && c.body_a < n && c.body_b < n;
  }

  /// Scene bodies (not robot links) in contact with the robot after the last step.
  std::vector<std::string> touching(const lwm::Task& task) const {
    std::set<std::string> out;
    const lwm::PhysicsWorld* w = task.physics();
    if (w == nullptr || robot_.empty()) return {};
    for (const lwm::Contact& c : w->contacts()) {
      if (c.distance > 1e-3 || !known(c)) continue;
      const bool ra = robot_[static_cast<std::size_t>(c.body_a)] != 0;
      const bool rb = robot_[static_cast<std::size_t>(c.body_b)] != 0;
      if (ra != rb) out.insert(w->body_name(ra ? c.body_b : c.body_a));
    }
    return {out.begin(), out.end()};
  }

  /// Net force (N) of the scene on the robot's links in the last physics step, and the bodies
  /// pushing.
  Vec3 net_robot_force(const lwm::PhysicsWorld& w, std::vector<std::string>& bodies) const {
    Vec3 f = Vec3::Zero();
    std::set<std::string> who;
    const double dt = w.options().dt;
    for (const lwm::Contact& c : w.contacts()) {
      if (!known(c)) continue;
      const bool ra = robot_[static_cast<std::size_t>(c.body_a)] != 0;
      const bool rb = robot_[static_cast<std::size_t>(c.body_b)] != 0;
      if (ra == rb || c.impulse <= 0) continue;
      // The normal points from b towards a: the impulse pushes a along it and b against it.
      const Vec3 push = c.impulse / dt * c.normal;
      f += ra ? push : Vec3(-push);
      who.insert(w.body_name(ra ? c.body_b : c.body_a));
    }
    bodies.assign(who.begin(), who.end());
    return f;
  }

  bool sweep_, resweep_;
  double sweep_step_, stall_distance_;
  int stall_steps_;
  double jam_force_;
  int jam_steps_;
  double lost_distance_;
  lwm::GripperSceneOptions scene_options_;
  std::unique_ptr<lwm::GripperScene> scene_;
  const lwm::Task* scene_task_ = nullptr;
  std::vector<char> robot_;  ///< by physics body id: a robot link
  lwm::Upsampled plan_;      ///< the last checked plan
  std::vector<int> watched_;         ///< body ids resweep watches
  bool watched_built_ = false;
  std::vector<lwm::Pose> poses_;     ///< their poses at the last sweep
  int stall_count_ = 0, jam_count_ = 0;
  bool held_ = false;
};

}  // namespace

LWM_PLUGIN_TABLE(FclFeedbackMonitor, "feedback", "fcl", "1.0.0",
                 "Sweeps the gripper along planned paths through the FCL mirror; watches execution for stalls, "
                 "jams and lost objects",
                 options_table());
