#pragma once
// A tiny deterministic task for learner tests: a point in the plane moved by a 2-D action towards
// a goal. Observation (x, y, goal x, goal y); reward −distance; success within 0.1; horizon 30.
#include <lwm/stage.hpp>
#include <lwm/task.hpp>

#include <random>

namespace lwm::test {

class PointTask : public Task, public ActionModel {
 public:
  PointTask() {
    spec_.family = "test";
    spec_.name = "point";
    spec_.horizon = 30;
    spec_.action_low = Eigen::VectorXd::Constant(2, -1.0);
    spec_.action_high = Eigen::VectorXd::Constant(2, 1.0);
  }
  long steps_taken = 0;  ///< every step() since construction, episodes of all kinds
  int episode_steps() const { return t_; }
  const TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t seed) override {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    p_ = {u(rng), u(rng)};
    g_ = {u(rng), u(rng)};
    t_ = 0;
    return obs();
  }
  StepResult step(const Action& a) override {
    ++steps_taken;
    p_ += 0.1 * a.head<2>().cwiseMax(-1.0).cwiseMin(1.0);
    ++t_;
    StepResult r;
    r.obs = obs();
    const double d = (p_ - g_).norm();
    r.reward = -d;
    r.success = d < 0.1;
    r.truncated = t_ >= spec_.horizon;
    return r;
  }
  /// ee = (x, y, 0) of the point, obj = the goal.
  State state() const override {
    State s;
    s.ee = Vec3(p_.x(), p_.y(), 0.0);
    s.obj = Vec3(g_.x(), g_.y(), 0.0);
    return s;
  }
  const ActionModel& action_model() const override { return *this; }
  int dim() const override { return 2; }
  Vec3 predict_tcp(const Action&) const override { return Vec3::Zero(); }
  Eigen::MatrixXd jacobian(const Action&) const override { return Eigen::MatrixXd::Zero(3, 2); }
  void set_gripper(Action&, double) const override {}

  /// A scripted expert: full speed towards the goal.
  Action expert_action() const {
    Eigen::Vector2d d = (g_ - p_) / 0.1;
    if (d.cwiseAbs().maxCoeff() > 1.0) d /= d.cwiseAbs().maxCoeff();
    return d;
  }

  /// `episodes` expert episodes, recorded as the episode runner records planner episodes.
  std::vector<EpisodeTransitions> demonstrations(int episodes, std::uint64_t seed) {
    std::vector<EpisodeTransitions> out;
    for (int e = 0; e < episodes; ++e) {
      EpisodeTransitions ep;
      Eigen::VectorXd o = reset(seed + static_cast<std::uint64_t>(e));
      for (int t = 0; t < spec_.horizon; ++t) {
        const Action a = expert_action();
        const StepResult r = step(a);
        ep.push_back({o, a, r.obs, r.reward, r.success, r.truncated, r.success});
        o = r.obs;
        if (r.success || r.truncated) break;
      }
      out.push_back(std::move(ep));
    }
    return out;
  }

 private:
  Eigen::VectorXd obs() const {
    Eigen::VectorXd o(4);
    o << p_, g_;
    return o;
  }
  TaskSpec spec_;
  Eigen::Vector2d p_ = Eigen::Vector2d::Zero(), g_ = Eigen::Vector2d::Zero();
  int t_ = 0;
};

/// The scripted expert as a planner oracle, with state of its own as the planner has (the
/// sub-state it is on): for the first 5 steps of an episode it asks for half speed.
class PointOracle final : public PlannerOracle {
 public:
  explicit PointOracle(const PointTask& task) : task_(task) {}
  int begins = 0;
  int out_of_step = 0;  ///< labels asked for while the oracle was not following the episode
  std::vector<Eigen::Vector4d> starts;  ///< (x, y, goal x, goal y) at each begin_episode
  bool begin_episode() override {
    ++begins;
    starts.emplace_back(task_.state().ee.x(), task_.state().ee.y(), task_.state().obj.x(), task_.state().obj.y());
    steps_ = 0;
    plan_ = {task_.state().ee, task_.state().obj};
    return true;
  }
  std::optional<Action> action() override {
    if (steps_ != task_.episode_steps()) ++out_of_step;
    return task_.expert_action() * (steps_ < 5 ? 0.5 : 1.0);
  }
  void stepped(const StepResult&) override { ++steps_; }
  /// Two sub-states: the start and the goal.
  std::vector<Vec3> planned() const override { return plan_; }

 private:
  const PointTask& task_;
  int steps_ = 0;
  std::vector<Vec3> plan_;
};

}  // namespace lwm::test
