// LWM-DPO+'s mechanisms of the learning loop on tiny tasks: the previous action and the elapsed
// time as inputs, held action channels, and the final choice between the trained policy and the
// expert.
#include "learner_support.hpp"
#include "noisy_demos.hpp"
#include "point_task.hpp"
#include "sac_core.hpp"

#include <lwm/error.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace fs = std::filesystem;
using namespace lwm::sac;
using namespace lwm::sac::testing;

/// The frame of the tasks below: the observation is always 1, the action 1-D in [-1, 1], no tool
/// centre point moves. A subclass says when an action completes the task and how its expert acts.
class ConstantObservationTask : public lwm::Task, public lwm::ActionModel {
 public:
  ConstantObservationTask(const std::string& name, int horizon) {
    spec_.family = "test";
    spec_.name = name;
    spec_.horizon = horizon;
    spec_.action_low = Eigen::VectorXd::Constant(1, -1.0);
    spec_.action_high = Eigen::VectorXd::Constant(1, 1.0);
  }
  const lwm::TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t) override {
    t_ = 0;
    restart();
    return Eigen::VectorXd::Ones(1);
  }
  lwm::StepResult step(const lwm::Action& a) override {
    lwm::StepResult r;
    r.success = succeeds(a[0]);
    ++t_;
    r.obs = Eigen::VectorXd::Ones(1);
    r.reward = r.success ? 1.0 : 0.0;
    r.truncated = t_ >= spec_.horizon;
    return r;
  }
  lwm::State state() const override { return {}; }
  const lwm::ActionModel& action_model() const override { return *this; }
  int dim() const override { return 1; }
  lwm::Vec3 predict_tcp(const lwm::Action&) const override { return lwm::Vec3::Zero(); }
  Eigen::MatrixXd jacobian(const lwm::Action&) const override { return Eigen::MatrixXd::Zero(3, 1); }
  void set_gripper(lwm::Action&, double) const override {}
  /// `episodes` episodes of the expert, each until success or the horizon.
  std::vector<lwm::EpisodeTransitions> demonstrations(int episodes) {
    std::vector<lwm::EpisodeTransitions> out(episodes);
    for (int e = 0; e < episodes; ++e) {
      Eigen::VectorXd o = reset(0);
      for (int t = 0;; ++t) {
        const lwm::Action a = Eigen::VectorXd::Constant(1, expert(e, t));
        const lwm::StepResult r = step(a);
        out[e].push_back({o, a, r.obs, r.reward, r.success, r.truncated, r.success});
        o = r.obs;
        if (r.success || r.truncated) break;
      }
    }
    return out;
  }

 protected:
  /// At a reset: the rule's own state starts over.
  virtual void restart() = 0;
  /// Takes action `a`; whether the task is now complete.
  virtual bool succeeds(double a) = 0;
  /// The expert's action at step `t` of its episode `episode`.
  virtual double expert(int episode, int t) const = 0;

 private:
  lwm::TaskSpec spec_;
  int t_ = 0;
};

/// Horizon 20, in one of two rules that no policy of the (constant) observation alone can meet:
/// - Alternate: success once 8 steps in a row have reversed the action before them
///   (a·a_prev < −0.25); its expert alternates ±0.8;
/// - Wait: success once 5 steps below −0.25 are followed by 5 above 0.25 (any other action
///   starts over); its expert waits at −0.8 for 5 steps, then moves at +0.8.
class Blind final : public ConstantObservationTask {
 public:
  enum class Rule { Alternate, Wait };
  explicit Blind(Rule rule) : ConstantObservationTask("blind", 20), rule_(rule) {}

 private:
  void restart() override { run_ = 0, prev_ = 0; }
  bool succeeds(double a) override {
    if (rule_ == Rule::Alternate) {
      run_ = a * prev_ < -0.25 ? run_ + 1 : 0;
    } else {
      const bool wait = run_ < 5;  // the first five of the run wait, the next five move
      run_ = (wait ? a < -0.25 : a > 0.25) ? run_ + 1 : (a < -0.25 ? 1 : 0);
    }
    prev_ = a;
    return rule_ == Rule::Alternate ? run_ >= 8 : run_ >= 10;
  }
  double expert(int, int t) const override {
    const bool up = rule_ == Rule::Alternate ? t % 2 == 0 : t >= 5;
    return up ? 0.8 : -0.8;
  }

  Rule rule_;
  int run_ = 0;
  double prev_ = 0;
};

/// The BC expert's final success on a Blind task, with prev_action_input or time_input, and the
/// exported actor's input width.
std::pair<double, long> blind_bc(Blind::Rule rule, bool prev_action_input, bool time_input) {
  LearnerOptions o = small("dpo");
  o.prev_action_input = prev_action_input;
  o.time_input = time_input;
  o.normalise_obs = true;  // the elapsed time spans [0, 0.45] here: standardised, a step apart is 0.25
  o.actor_from_expert = true;  // the evaluated policy is the expert
  o.bc_epochs = 300;
  o.final_eval_episodes = 3;
  Blind task(rule);
  lwm::LearnRequest r = request(task, task.demonstrations(4), fresh_dir("blind"));
  r.budget = r.used;  // BC and one evaluation, no SAC steps
  const lwm::LearnResult res = learn(o, r);
  EXPECT_TRUE(res.ok) << res.error;
  EXPECT_EQ(res.updates, 0);
  const long inputs = import_actor(res.policy_file)->obs_mean.size(0);
  fs::remove_all(r.checkpoint_dir);
  return {res.curve.back().success_rate, inputs};
}

TEST(Learner, ThePreviousActionAsInputLetsBcCopyAnExpertThatActsOnIt) {
  EXPECT_EQ(blind_bc(Blind::Rule::Alternate, false, false).first, 0.0);
  const auto [success, inputs] = blind_bc(Blind::Rule::Alternate, true, false);
  EXPECT_EQ(success, 1.0);
  EXPECT_EQ(inputs, 2) << "the observation and the previous action";
}

TEST(Learner, TheElapsedTimeAsInputLetsBcCopyAnExpertThatWaits) {
  EXPECT_EQ(blind_bc(Blind::Rule::Wait, false, false).first, 0.0);
  const auto [success, inputs] = blind_bc(Blind::Rule::Wait, false, true);
  EXPECT_EQ(success, 1.0);
  EXPECT_EQ(inputs, 2) << "the observation and the elapsed time";
  EXPECT_EQ(blind_bc(Blind::Rule::Wait, true, true).second, 3);
}

TEST(Learner, ChannelsThePlannerNeverMovesAreHeldByThePolicy) {
  // The demonstrations' second channel is always 0.3 (as robosuite's orientation is always 0).
  auto run = [](bool hold) {
    LearnerOptions o = small("dpo");
    o.hold_unused_channels = hold;
    o.trace_episodes = 2;
    lwm::test::PointTask demo_task, task;
    std::vector<lwm::EpisodeTransitions> demos = demo_task.demonstrations(3, 100);
    for (auto& ep : demos)
      for (auto& t : ep) t.action[1] = 0.3;
    lwm::LearnRequest r = request(task, std::move(demos), fresh_dir("hold"));
    const lwm::LearnResult res = learn(o, r);
    EXPECT_TRUE(res.ok) << res.error;
    fs::remove_all(r.checkpoint_dir);
    return res;
  };
  const lwm::LearnResult held = run(true), free = run(false);
  EXPECT_EQ(held.stats.at("held_channels"), 1.0);
  EXPECT_EQ(free.stats.at("held_channels"), 0.0);
  long other = 0;
  for (const auto& tr : held.traces)
    for (const auto& a : tr.actions) {
      EXPECT_DOUBLE_EQ(a[1], 0.3);
      other += a[0] != 0.3;
    }
  EXPECT_GT(other, 0) << "the first channel stays the policy's";
  long off = 0;
  for (const auto& tr : free.traces)
    for (const auto& a : tr.actions) off += a[1] != 0.3;
  EXPECT_GT(off, 0) << "without the option the policy chooses every channel";
}

TEST(Learner, TheFinalPolicyIsTheBetterOfTheTrainedOneAndTheExpertOnValidationStarts) {
  auto run = [](int select_episodes) {
    LearnerOptions o = small("dpo");
    o.actor_from_expert = false;  // the actor stays random: no updates before the end
    o.learning_starts = 100000;
    o.bc_epochs = 300;
    o.normalise_obs = true;
    o.select_episodes = select_episodes;
    lwm::test::PointTask demo_task, task;
    lwm::LearnRequest r = request(task, demo_task.demonstrations(20, 100), fresh_dir("select"));
    const lwm::LearnResult res = learn(o, r);
    EXPECT_TRUE(res.ok) << res.error;
    const double log_std_min = import_actor(res.policy_file)->log_std_min;
    fs::remove_all(r.checkpoint_dir);
    return std::make_pair(res, log_std_min);
  };
  const auto [chosen, exported_floor] = run(5);
  EXPECT_GT(chosen.stats.at("select_expert_success"), chosen.stats.at("select_policy_success"));
  EXPECT_EQ(chosen.stats.at("selected_expert"), 1.0);
  EXPECT_EQ(exported_floor, -2.0) << "the exported policy is the expert (its log sigma floor)";
  const auto [plain, plain_floor] = run(0);
  EXPECT_EQ(plain.stats.count("selected_expert"), 0u);
  EXPECT_EQ(plain_floor, -5.0);
  EXPECT_GT(chosen.curve.back().success_rate, plain.curve.back().success_rate)
      << "the final evaluation is the chosen policy's";
}

/// The point task with declared observation bounds: the point in [-1, 1]², the goal in a narrow
/// box of width 0.1 (as a finger's opening is narrow next to a workspace).
class BoundedPoint final : public lwm::test::PointTask {
 public:
  BoundedPoint() : spec_(PointTask::spec()) {
    spec_.obs_low = (Eigen::VectorXd(4) << -1, -1, -0.05, -0.05).finished();
    spec_.obs_high = (Eigen::VectorXd(4) << 1, 1, 0.05, 0.05).finished();
  }
  const lwm::TaskSpec& spec() const override { return spec_; }

 private:
  lwm::TaskSpec spec_;
};

TEST(Learner, ObservationFloorsFollowEachInputsDeclaredRange) {
  BoundedPoint task;
  Env env{task, task.spec().action_low, task.spec().action_high, 30, true};
  ASSERT_EQ(task.reset(0).size(), 4);
  EXPECT_EQ(env.std_floors(4, 0.0, 0.2), Eigen::VectorXd::Constant(4, 0.2)) << "share 0: the one floor";
  const Eigen::VectorXd f = env.std_floors(4, 0.05, 0.2);
  EXPECT_NEAR(f[0], 0.1, 1e-15);  // 5 % of a range of 2
  EXPECT_NEAR(f[2], 0.005, 1e-15) << "a narrow range gets a small floor, so its changes stay visible";
  env.prev_action_input = env.time_input = true;
  const Eigen::VectorXd g = env.std_floors(4, 0.05, 0.2);
  ASSERT_EQ(g.size(), 4 + 2 + 1);
  EXPECT_NEAR(g[4], 0.1, 1e-15) << "a previous action spans [-1, 1]";
  EXPECT_NEAR(g[6], 0.05, 1e-15) << "the time spans [0, 1]";
  lwm::test::PointTask undeclared;
  Env bare{undeclared, undeclared.spec().action_low, undeclared.spec().action_high, 30, true};
  EXPECT_EQ(bare.std_floors(4, 0.05, 0.2), Eigen::VectorXd::Constant(4, 0.2)) << "no bounds: the one floor";

  // Applied: a column that never varies in the data is scaled by 1 / its floor.
  AgentConfig ac;
  ac.obs_dim = 2;
  ac.act_dim = 1;
  ac.hidden = 8;
  Agent agent(ac);
  const torch::Tensor obs = torch::tensor({{0.0, 0.01}, {1.0, 0.01}, {2.0, 0.01}, {3.0, 0.01}}, torch::kFloat64);
  agent.set_obs_normaliser(obs, torch::tensor({0.2, 0.005}, torch::kFloat64));
  EXPECT_NEAR(agent.actor->obs_scale[0].item<double>(), 1.0 / std::sqrt(1.25), 1e-6) << "its std, above the floor (float32)";
  EXPECT_NEAR(agent.actor->obs_scale[1].item<double>(), 200.0, 1e-4);
}

/// Horizon 40: success once the actions add up to at least 2 in either direction. Half of its
/// expert's episodes push at +0.8, half at -0.8, so the BC expert's mean action is about 0 and
/// stalls, while its samples drift away and often succeed.
class Fork final : public ConstantObservationTask {
 public:
  Fork() : ConstantObservationTask("fork", 40) {}

 private:
  void restart() override { sum_ = 0; }
  bool succeeds(double a) override {
    sum_ += a;
    return std::abs(sum_) >= 2;
  }
  double expert(int episode, int) const override { return episode % 2 == 0 ? 0.8 : -0.8; }

  double sum_ = 0;
};

/// The expert (actor_from_expert, no updates) on Fork, acting as `act_mode` says.
lwm::LearnResult fork_run(const std::string& act_mode) {
  LearnerOptions o = small("dpo");
  o.actor_from_expert = true;
  o.utd = 0;  // no updates: the policy stays the BC expert
  o.critic_warmup_steps = 0;
  o.bc_epochs = 2000;  // one step per epoch here: the fit of sigma takes that long
  o.act_mode = act_mode;
  o.select_episodes = act_mode == "choose" ? 10 : 0;
  o.final_eval_episodes = 20;
  Fork task;
  lwm::LearnRequest r = request(task, task.demonstrations(8), fresh_dir("fork-" + act_mode));
  r.budget = r.used + 40;
  const lwm::LearnResult res = learn(o, r);
  EXPECT_TRUE(res.ok) << res.error;
  fs::remove_all(r.checkpoint_dir);
  return res;
}

TEST(Learner, ASampledPolicyLeavesWhereItsMeanActionStallsAndChooseTakesTheBetter) {
  const lwm::LearnResult mean = fork_run("mean"), sample = fork_run("sample"), again = fork_run("sample");
  EXPECT_EQ(mean.curve.back().success_rate, 0.0) << "the mean action of a symmetric expert stalls";
  EXPECT_GT(sample.curve.back().success_rate, 0.1);

  EXPECT_EQ(again.curve.back().success_rate, sample.curve.back().success_rate) << "draws are seeded by the starts";
  EXPECT_EQ(again.curve.back().mean_return, sample.curve.back().mean_return);
  const lwm::LearnResult chosen = fork_run("choose");
  EXPECT_EQ(chosen.stats.at("selected_sample"), 1.0);
  EXPECT_EQ(chosen.stats.at("select_policy_success"), 0.0);
  EXPECT_GT(chosen.stats.at("select_policy_sample_success"), 0.0);
  EXPECT_GT(chosen.curve.back().success_rate, 0.1) << "the final evaluation acts as chosen";
}
