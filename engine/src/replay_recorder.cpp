// Recording replays (lwm/replay.hpp): the scene's bodies with colours by role, the per-step poses,
// plans and feedback of an episode, and learner traces replayed from their actions.
#include <lwm/replay.hpp>

#include <lwm/episode_runner.hpp>
#include <lwm/error.hpp>
#include <lwm/outcomes.hpp>
#include <lwm/physics.hpp>
#include <lwm/task.hpp>

#include <algorithm>
#include <set>

namespace lwm {

EpisodeObserver::~EpisodeObserver() = default;

namespace {

// Colours by role: the arm red like the Sawyer, the hand dark, objects in bright distinct
// colours, jointed fixtures blue, everything fixed to the world a light wood.
constexpr std::array<float, 4> kRobot{0.72f, 0.16f, 0.12f, 1.0f};
constexpr std::array<float, 4> kGripper{0.22f, 0.22f, 0.25f, 1.0f};
constexpr std::array<float, 4> kFixture{0.22f, 0.40f, 0.78f, 1.0f};
constexpr std::array<float, 4> kStatic{0.74f, 0.64f, 0.50f, 1.0f};
constexpr std::array<std::array<float, 4>, 4> kObjects{{{0.10f, 0.78f, 0.22f, 1.0f},
                                                         {0.98f, 0.55f, 0.05f, 1.0f},
                                                         {0.60f, 0.22f, 0.85f, 1.0f},
                                                         {0.05f, 0.75f, 0.85f, 1.0f}}};

/// The joint type that decides how `b` moves: its own, or that of the nearest ancestor with a
/// moving joint.
Joint::Type moving_joint(const SceneDesc& scene, const Body& b) {
  const Body* at = &b;
  for (int guard = 0; at != nullptr && guard < 1000; ++guard) {
    if (at->joint.type != Joint::Type::fixed) return at->joint.type;
    at = at->parent.empty() ? nullptr : scene.find(at->parent);
  }
  return Joint::Type::fixed;
}

}  // namespace

std::vector<ReplayBody> replay_bodies(const Task& task) {
  std::vector<ReplayBody> out;
  const PhysicsWorld* world = task.physics();
  if (world == nullptr) return out;
  const SceneDesc& scene = world->scene();
  std::set<std::string> robot_links;
  for (const RobotRef& r : scene.robots)
    for (const Body& l : r.links) robot_links.insert(l.name);
  const std::vector<std::string>& grip = task.spec().gripper_bodies;
  int objects = 0;
  for (int id = 0; id < world->body_count(); ++id) {
    const Body& b = world->body(id);
    ReplayBody rb;
    rb.name = b.name;
    rb.shapes = b.shapes;
    if (std::find(grip.begin(), grip.end(), b.name) != grip.end()) {
      rb.role = "gripper";
      rb.rgba = kGripper;
    } else if (robot_links.count(b.name) != 0) {
      rb.role = "robot";
      rb.rgba = kRobot;
    } else {
      const Joint::Type j = moving_joint(scene, b);
      if (j == Joint::Type::free) {
        rb.role = "object";
        rb.rgba = kObjects[objects++ % kObjects.size()];
      } else if (j == Joint::Type::fixed) {
        rb.role = "static";
        rb.rgba = kStatic;
      } else {
        rb.role = "fixture";
        rb.rgba = kFixture;
      }
    }
    out.push_back(std::move(rb));
  }
  return out;
}

void ReplayRecorder::capture(const Task& task, double reward) {
  const State s = task.state();
  r_.ee.push_back(s.ee);
  r_.gripper.push_back(s.gripper);
  r_.reward.push_back(reward);
  std::vector<Pose> poses;
  if (const PhysicsWorld* world = task.physics()) {
    poses.reserve(static_cast<std::size_t>(world->body_count()));
    for (int id = 0; id < world->body_count(); ++id) poses.push_back(world->body_pose(id));
  }
  r_.poses.push_back(std::move(poses));
}

void ReplayRecorder::reset(const Task& task) {
  r_ = Replay{};
  r_.task = task.spec().full_name();
  r_.source = "planner";
  r_.control_dt = task.spec().control_dt;
  r_.goal = task.state().goal;
  r_.bodies = replay_bodies(task);
  capture(task, 0.0);
}

void ReplayRecorder::plan(const Task&, const Trajectory& waypoints, const Trajectory& substates, int step) {
  r_.plans.push_back({step, waypoints, substates});
}

void ReplayRecorder::stepped(const Task& task, int step, const StepResult& result) {
  capture(task, result.reward);
  if (result.success && r_.success_step < 0) r_.success_step = step + 1;
}

void ReplayRecorder::feedback(const Task& task, const FeedbackRecord& fr, int step) {
  ReplayEvent e;
  e.kind = std::string(to_string(fr.feedback.kind));
  e.step = fr.feedback.step >= 0 ? fr.feedback.step + 1 : step;
  e.waypoint = fr.feedback.waypoint;
  e.where = task.state().ee;
  e.bodies = fr.feedback.bodies;
  e.numbers = fr.feedback.numbers;
  e.text = fr.feedback.text;
  e.note = fr.note;
  e.replanned = fr.replanned;
  e.replan_ok = fr.replan_ok;
  r_.events.push_back(std::move(e));
}

Replay ReplayRecorder::finish(const EpisodeRecord& rec) {
  Replay out = std::move(r_);
  r_ = Replay{};
  out.episode = rec.index;
  out.seed = rec.seed;
  out.status = std::string(to_string(rec.status));
  out.success = rec.success;
  out.length = static_cast<int>(out.poses.empty() ? 0 : out.poses.size() - 1);
  out.ret = rec.ret;
  return out;
}

Replay replay_trace(Task& task, const PolicyTrace& trace, int index, bool planner) {
  const std::vector<Action>& actions = planner ? trace.planner_actions : trace.actions;
  ReplayRecorder rec;
  task.reset(trace.seed);
  rec.reset(task);
  if (planner && !trace.planned.empty()) {
    Trajectory subs;
    for (const Vec3& p : trace.planned) {
      Waypoint w;
      w.ee = p;
      subs.push_back(w);
    }
    rec.plan(task, {}, subs, 0);
  }
  EpisodeRecord er;
  er.index = index;
  er.seed = trace.seed;
  for (std::size_t t = 0; t < actions.size(); ++t) {
    StepResult r = task.step(actions[t]);
    er.ret += r.reward;
    rec.stepped(task, static_cast<int>(t), r);
    if (r.physics_fault) break;
  }
  er.success = planner ? trace.planner_success : trace.success;
  er.status = er.success ? EpisodeStatus::success : EpisodeStatus::failure;
  Replay out = rec.finish(er);
  out.source = planner ? "planner-trace" : "policy";
  return out;
}

}  // namespace lwm
