#pragma once
// In-process fakes for the episode runner's and the planner oracle's tests: a point "robot" whose
// commanded target moves by the action, stages whose behaviour the tests choose, and a feedback
// monitor and replanner that fire when told.
#include <lwm/episode_runner.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace runner_fakes {

using lwm::Action;
using lwm::Vec3;

/// A point tool whose commanded target moves 1 cm per unit action and which lags behind it.
class PointTask : public lwm::Task, public lwm::ActionModel {
 public:
  PointTask() {
    spec_.family = "fake";
    spec_.name = "point";
    spec_.horizon = 100;
    spec_.workspace = {Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  }
  int fault_at = -1;   // step at which the physics "blows up"
  int steps = 0;
  const lwm::TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t seed) override {
    steps = 0;
    target_ = tcp_ = Vec3::Zero();
    goal_ = Vec3(0.1 + 0.001 * static_cast<double>(seed % 50), 0.05, 0);
    return Eigen::VectorXd::Zero(3);
  }
  lwm::StepResult step(const Action& a) override {
    target_ += 0.01 * a.head<3>().cwiseMax(-1).cwiseMin(1);
    tcp_ += 0.5 * (target_ - tcp_);
    ++steps;
    lwm::StepResult r;
    r.success = (tcp_ - goal_).norm() < 0.005;
    r.reward = r.success ? 10 : 0;
    r.truncated = steps >= spec_.horizon;
    r.physics_fault = steps == fault_at;
    return r;
  }
  lwm::State state() const override {
    lwm::State s;
    s.ee = tcp_;
    s.goal = goal_;
    return s;
  }
  const lwm::ActionModel& action_model() const override { return *this; }
  int dim() const override { return 4; }
  Vec3 predict_tcp(const Action& a) const override { return target_ + 0.01 * a.head<3>(); }
  Eigen::MatrixXd jacobian(const Action&) const override {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 4);
    J.leftCols<3>() = 0.01 * Eigen::Matrix3d::Identity();
    return J;
  }
  void set_gripper(Action& a, double c) const override { a[3] = 2 * c - 1; }

 private:
  lwm::TaskSpec spec_;
  Vec3 target_, tcp_, goal_;
};

struct FixedWorldModel : lwm::WorldModel {
  bool ok = true;
  lwm::WorldModelReply propose(const lwm::ProgramRequest&) override {
    lwm::WorldModelReply r;
    r.ok = ok;
    r.error = "no model";
    r.program.origin = "fixed";
    return r;
  }
  std::string label() const override { return "fixed"; }
};

/// Goes straight to the goal; throws or fails on chosen calls.
struct StraightFn : lwm::TrajectoryFn {
  int calls = 0;
  std::set<int> throw_on, fail_on;
  double hold_gripper = -1.0;  // >= 0: first hold the start at this closure (the point task's stays 0)
  double then_gripper = -1.0;  // >= 0 (with hold_gripper): and then at this one
  lwm::CallResult call(const lwm::State& s) override {
    int k = calls++;
    if (throw_on.count(k)) throw std::runtime_error("boom in call " + std::to_string(k));
    lwm::CallResult r;
    if (fail_on.count(k)) {
      r.feedback = "waypoint 1: bad";
      return r;
    }
    r.ok = true;
    lwm::Waypoint a = s, b = s;
    b.ee = s.goal;
    r.waypoints = {a, b};
    if (then_gripper >= 0) {
      r.waypoints.insert(r.waypoints.begin(), a);
      r.waypoints.front().gripper = then_gripper;
    }
    if (hold_gripper >= 0) {
      r.waypoints.insert(r.waypoints.begin(), a);
      r.waypoints.front().gripper = hold_gripper;
    }
    return r;
  }
};

struct FakeCodeSpace : lwm::CodeSpace {
  std::shared_ptr<StraightFn> fn = std::make_shared<StraightFn>();
  lwm::CompileResult compile(const lwm::Program&, const lwm::TaskSpec&) override { return {fn, ""}; }
};

/// Ten sub-states per leg: waypoint k, then nine on the way to k + 1 (which they head for).
struct Densify : lwm::Upsampler {
  lwm::Upsampled upsample(const lwm::Trajectory& w) const override {
    lwm::Upsampled out;
    if (w.empty()) return out;
    for (std::size_t k = 0; k + 1 < w.size(); ++k)
      for (int j = 0; j < 10; ++j) {
        lwm::Waypoint s = w[k];
        s.ee = w[k].ee + (w[k + 1].ee - w[k].ee) * (j / 10.0);
        out.substates.push_back(s);
        out.waypoint_of.push_back(static_cast<int>(j == 0 ? k : k + 1));
      }
    out.substates.push_back(w.back());
    out.waypoint_of.push_back(static_cast<int>(w.size()) - 1);
    return out;
  }
};

struct DeltaPlanner : lwm::ActionPlanner {
  Action plan(const lwm::ActionModel& m, const lwm::State&, const lwm::Waypoint& t) const override {
    Action a = (t.ee - m.predict_tcp(Action::Zero(4))) / 0.01;
    Action out = Action::Zero(4);
    out.head<3>() = a.head<3>() / std::max(1.0, a.head<3>().cwiseAbs().maxCoeff());
    m.set_gripper(out, t.gripper);
    return out;
  }
};

struct Fixture {
  PointTask task;
  std::shared_ptr<FixedWorldModel> wm = std::make_shared<FixedWorldModel>();
  std::shared_ptr<FakeCodeSpace> cs = std::make_shared<FakeCodeSpace>();
  lwm::RunConfig run;
  lwm::EpisodeRunner runner() {
    return lwm::EpisodeRunner(task, {wm, cs, std::make_shared<Densify>(), std::make_shared<DeltaPlanner>()}, run);
  }
};

/// Flags the first `flag_plans` checked plans as colliding, and fires a stall at step `stall_at`.
struct FakeMonitor : lwm::FeedbackMonitor {
  int flag_plans = 0, stall_at = -1;
  int prepares = 0, begins = 0, checks = 0, watches = 0;
  std::vector<std::size_t> checked_sizes;
  void prepare(const lwm::Task&) override { ++prepares; }
  void begin_episode(const lwm::Task&) override {
    EXPECT_GE(prepares, 1) << "prepare() before the first episode";
    ++begins;
  }
  std::optional<lwm::Feedback> check_plan(const lwm::Task&, const lwm::Upsampled& plan) override {
    ++checks;
    checked_sizes.push_back(plan.substates.size());
    EXPECT_EQ(plan.waypoint_of.size(), plan.substates.size());
    if (checks > flag_plans) return std::nullopt;
    lwm::Feedback f;
    f.kind = lwm::FeedbackKind::collision;
    f.bodies = {"wall"};
    f.text = "the plan runs into the wall";
    return f;
  }
  std::optional<lwm::Feedback> watch(const lwm::Task&, const lwm::StepResult&, const lwm::Waypoint&, int step,
                                     int) override {
    ++watches;
    if (step != stall_at) return std::nullopt;
    lwm::Feedback f;
    f.kind = lwm::FeedbackKind::stall;
    f.text = "stuck";
    return f;
  }
};

/// Replans to the goal through a side point; or fails, or throws, or writes a new program.
struct FakeReplanner : lwm::Replanner {
  enum class Mode { detour, fail, fail_then_throw, new_program } mode = Mode::detour;
  std::vector<lwm::FeedbackKind> kinds;
  std::vector<int> at;
  std::vector<std::size_t> waypoint_counts;
  std::vector<bool> had_program;
  std::shared_ptr<StraightFn> fn = std::make_shared<StraightFn>();
  Vec3 side{0.05, -0.05, 0};
  lwm::ReplanResult replan(const lwm::ReplanRequest& r) override {
    kinds.push_back(r.feedback.kind);
    at.push_back(r.at_waypoint);
    waypoint_counts.push_back(r.waypoints.size());
    had_program.push_back(r.program != nullptr);
    lwm::ReplanResult out;
    if (mode == Mode::fail || (mode == Mode::fail_then_throw && kinds.size() == 1)) {
      out.note = "cannot";
      return out;
    }
    if (mode == Mode::fail_then_throw) throw std::runtime_error("replanner exploded");
    lwm::Waypoint a = r.now, b = r.now, c = r.now;
    b.ee = side;
    c.ee = r.now.goal;
    out.ok = true;
    out.waypoints = {a, b, c};
    out.note = "detour";
    out.llm_calls = 2;
    if (mode == Mode::new_program) {
      out.fn = fn;
      out.program.origin = "fixed-by-replanner";
      out.program.source = "-- new";
    }
    return out;
  }
};

struct FeedbackFixture : Fixture {
  std::shared_ptr<FakeMonitor> monitor = std::make_shared<FakeMonitor>();
  std::shared_ptr<FakeReplanner> replanner = std::make_shared<FakeReplanner>();
  bool with_replanner = true;
  lwm::EpisodeRunner runner() {
    return lwm::EpisodeRunner(task, {wm, cs, std::make_shared<Densify>(), std::make_shared<DeltaPlanner>(), monitor,
                                     with_replanner ? replanner : nullptr},
                              run);
  }
};

inline bool passes_near(const std::vector<Vec3>& path, const Vec3& p, double d) {
  for (const auto& x : path)
    if ((x - p).norm() < d) return true;
  return false;
}

}  // namespace runner_fakes
