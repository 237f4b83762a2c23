// learner/sac_dpo's noise-injected demonstrations on tiny tasks: labelled by the planner, paid
// from the budget, with a late gripper, from spread starts, under the budget rule and adaptive
// noise.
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

TEST(Learner, NoisyDemonstrationsAreLabelledByThePlannerAndCountAgainstTheBudget) {
  // Returns the result and the number of noisy episodes run (plans made, less the traced ones).
  auto run = [](double noise, int episodes = 4, long step_cap = 0) {
    LearnerOptions o = small("dpo-noisy");
    o.noisy_demos = episodes;
    o.noisy_demo_budget = step_cap;
    o.demo_noise = noise;
    o.checkpoint_every = 0;
    lwm::test::PointTask demo_task, task;
    lwm::LearnRequest r = request(task, demo_task.demonstrations(3, 100), fresh_dir("noisy"));
    auto oracle = std::make_shared<lwm::test::PointOracle>(task);
    r.oracle = oracle;
    const lwm::LearnResult res = learn(o, r);
    EXPECT_TRUE(res.ok) << res.error;
    if (episodes > 0 && step_cap == 0) {
      EXPECT_EQ(oracle->begins, episodes + o.trace_episodes)
          << "one plan per noisy episode and per traced episode; the learner's own episodes need none";
    }
    EXPECT_EQ(oracle->out_of_step, 0);
    EXPECT_EQ(res.env_steps, r.budget);  // the noisy episodes' steps came out of the budget
    fs::remove_all(r.checkpoint_dir);
    return std::make_pair(res, oracle->begins - o.trace_episodes);
  };
  const lwm::LearnResult mild = run(0.2).first;
  const double steps = mild.stats.at("noisy_demo_steps"), labels = mild.stats.at("noisy_labels");
  EXPECT_GT(steps, 4.0);
  EXPECT_EQ(labels, steps) << "the expert reaches the goal through mild noise: every state is kept";
  EXPECT_EQ(run(0.2).first.stats, mild.stats);  // deterministic
  // Under noise that swamps the expert's action, episodes fail, and their labels are dropped.
  const lwm::LearnResult wild = run(20.0).first;
  EXPECT_LT(wild.stats.at("noisy_labels"), wild.stats.at("noisy_demo_steps"));

  // A step cap instead of a count: episodes start until the cap is reached, and the last one ends
  // on its own. So the capped run is the count-limited run of as many episodes, and one episode
  // fewer stays below the cap.
  const long cap = static_cast<long>(steps) + 1;  // more than four mild episodes take
  const auto [capped, n] = run(0.2, 0, cap);
  EXPECT_GT(n, 4);
  EXPECT_GE(capped.stats.at("noisy_demo_steps"), static_cast<double>(cap));
  EXPECT_EQ(run(0.2, n).first.stats, capped.stats);
  EXPECT_LT(run(0.2, n - 1).first.stats.at("noisy_demo_steps"), static_cast<double>(cap));
  // With both limits, the first one reached ends the noisy episodes.
  EXPECT_EQ(run(0.2, 2, cap).second, 2);
}

/// A point on a line with a gripper channel: action (move, grip), the move 0.1 per step towards
/// x = 1 from 0; the grip does nothing but is recorded. Every episode's executed actions are kept.
class LineWithGripper final : public lwm::Task, public lwm::ActionModel {
 public:
  LineWithGripper() {
    spec_.family = "test";
    spec_.name = "line-with-gripper";
    spec_.horizon = 30;
    spec_.action_low = Eigen::VectorXd::Constant(2, -1.0);
    spec_.action_high = Eigen::VectorXd::Constant(2, 1.0);
  }
  std::vector<std::vector<Eigen::VectorXd>> episodes;  ///< executed actions, one list per reset
  int t = 0;
  const lwm::TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t) override {
    x_ = 0;
    t = 0;
    episodes.emplace_back();
    return obs();
  }
  lwm::StepResult step(const lwm::Action& a) override {
    episodes.back().push_back(a);
    x_ += 0.1 * std::clamp(a[0], -1.0, 1.0);
    ++t;
    lwm::StepResult r;
    r.obs = obs();
    r.reward = -std::abs(1.0 - x_);
    r.success = std::abs(1.0 - x_) < 0.05;
    r.truncated = t >= spec_.horizon;
    return r;
  }
  lwm::State state() const override {
    lwm::State st;
    st.ee = lwm::Vec3(x_, 0, 0);
    return st;
  }
  const lwm::ActionModel& action_model() const override { return *this; }
  int dim() const override { return 2; }
  lwm::Vec3 predict_tcp(const lwm::Action&) const override { return lwm::Vec3::Zero(); }
  Eigen::MatrixXd jacobian(const lwm::Action&) const override { return Eigen::MatrixXd::Zero(3, 2); }
  void set_gripper(lwm::Action& a, double closure) const override { a[1] = 2 * closure - 1; }

 private:
  Eigen::VectorXd obs() const { return (Eigen::VectorXd(2) << x_, static_cast<double>(t)).finished(); }
  lwm::TaskSpec spec_;
  double x_ = 0;
};

/// Full speed towards x = 1; the gripper opens for the first 3 steps of an episode, then closes.
class LineOracle final : public lwm::PlannerOracle {
 public:
  explicit LineOracle(const LineWithGripper& task) : task_(task) {}
  bool begin_episode() override { return true; }
  std::optional<lwm::Action> action() override {
    return (lwm::Action(2) << std::min(1.0, (1.0 - task_.state().ee.x()) / 0.1), task_.t < 3 ? -1.0 : 1.0).finished();
  }
  void stepped(const lwm::StepResult&) override {}
  std::vector<lwm::Vec3> planned() const override { return {}; }

 private:
  const LineWithGripper& task_;
};

TEST(Learner, DemoLagDelaysTheGripperOfEachNoisyEpisodeAndNothingElse) {
  // Returns, for each noisy episode, the step at which its gripper closed.
  auto closing_steps = [](int lag) {
    LearnerOptions o = small("dpo-noisy");
    o.noisy_demos = 8;
    o.demo_noise = 0;
    o.demo_lag = lag;
    o.checkpoint_every = 0;
    o.trace_episodes = 0;
    LineWithGripper task;
    lwm::LearnRequest r = request(task, {}, fresh_dir("lag"));
    // Two planner episodes as demonstrations, recorded as the runner records them.
    LineOracle oracle(task);
    for (int e = 0; e < 2; ++e) {
      lwm::EpisodeTransitions ep;
      Eigen::VectorXd ob = task.reset(e);
      for (bool done = false; !done;) {
        const lwm::Action a = *oracle.action();
        const lwm::StepResult s = task.step(a);
        ep.push_back({ob, a, s.obs, s.reward, s.success, s.truncated, s.success});
        ob = s.obs;
        done = s.success || s.truncated;
      }
      r.used += static_cast<long>(ep.size());
      r.demonstrations.push_back(std::move(ep));
    }
    r.oracle = std::make_shared<LineOracle>(task);
    task.episodes.clear();
    const lwm::LearnResult res = learn(o, r);
    EXPECT_TRUE(res.ok) << res.error;
    EXPECT_EQ(res.stats.at("noisy_labels"), res.stats.at("noisy_demo_steps")) << "every noisy episode succeeds";
    fs::remove_all(r.checkpoint_dir);
    // The learner's first reset only measures the observation; the noisy episodes follow it.
    std::vector<int> closed_at;
    for (int e = 1; e <= o.noisy_demos; ++e) {
      const auto& acts = task.episodes.at(static_cast<std::size_t>(e));
      EXPECT_EQ(acts.size(), 10u) << "the move is never delayed: ten full-speed steps";
      int k = 0;
      while (k < static_cast<int>(acts.size()) && acts[static_cast<std::size_t>(k)][1] < 0) ++k;
      for (std::size_t i = 0; i < acts.size(); ++i) {
        EXPECT_DOUBLE_EQ(acts[i][0], 1.0);
        EXPECT_EQ(acts[i][1], static_cast<int>(i) < k ? -1.0 : 1.0) << "the gripper switches once";
      }
      closed_at.push_back(k);
    }
    return closed_at;
  };
  EXPECT_EQ(closing_steps(0), std::vector<int>(8, 3));
  const std::vector<int> late = closing_steps(4);
  EXPECT_EQ(late, closing_steps(4)) << "the lags are drawn from the learner's seed";
  for (int k : late) {
    EXPECT_GE(k, 3);
    EXPECT_LE(k, 3 + 4);
  }
  EXPECT_GT(*std::max_element(late.begin(), late.end()), *std::min_element(late.begin(), late.end()))
      << "each episode draws its own lag";
}

TEST(Learner, DemoSpreadStartsNoisyEpisodesFarFromTheStartsAlreadyDemonstrated) {
  // Returns the starts of the planner's demonstrations followed by the noisy episodes' starts.
  auto starts = [](int spread) {
    LearnerOptions o = small("dpo-noisy");
    o.noisy_demos = 12;
    o.demo_spread = spread;
    o.checkpoint_every = 0;
    o.trace_episodes = 0;
    lwm::test::PointTask demo_task, task;
    lwm::LearnRequest r = request(task, demo_task.demonstrations(3, 100), fresh_dir("spread"));
    r.budget = r.used + 600;
    auto oracle = std::make_shared<lwm::test::PointOracle>(task);
    r.oracle = oracle;
    const lwm::LearnResult res = learn(o, r);
    EXPECT_TRUE(res.ok) << res.error;
    fs::remove_all(r.checkpoint_dir);
    std::vector<Eigen::Vector4d> out;
    for (const auto& ep : r.demonstrations) out.push_back(ep.front().obs);
    EXPECT_EQ(oracle->starts.size(), 12u);
    out.insert(out.end(), oracle->starts.begin(), oracle->starts.end());
    return out;
  };
  // The distance from each noisy start to the nearest start before it: (smallest, mean).
  auto gaps = [](const std::vector<Eigen::Vector4d>& s) {
    double low = 1e9, sum = 0;
    for (std::size_t i = 3; i < s.size(); ++i) {
      double d = 1e9;
      for (std::size_t j = 0; j < i; ++j) d = std::min(d, (s[i] - s[j]).norm());
      low = std::min(low, d);
      sum += d;
    }
    return std::make_pair(low, sum / static_cast<double>(s.size() - 3));
  };
  const std::vector<Eigen::Vector4d> plain = starts(1), spread = starts(8);
  EXPECT_EQ(spread, starts(8)) << "the candidates come from the learner's seed";
  EXPECT_NE(plain, spread);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(plain[i], spread[i]) << "the planner's own starts stay";
  // The uniform box [-1, 1]^4 of the point task: twelve random starts come close to one another
  // (measured: 0.56 at least, 1.04 on average), the best of eight candidates each keep away from
  // those before (0.84, 1.32).
  const auto [plain_low, plain_mean] = gaps(plain);
  const auto [spread_low, spread_mean] = gaps(spread);
  EXPECT_GT(spread_low, 1.3 * plain_low);
  EXPECT_GT(spread_mean, 1.2 * plain_mean);
}

TEST(Learner, CleanEpisodesAreSpreadEvenlyAmongTheNoisyOnes) {
  using lwm::sac::clean_episode;
  for (const double share : {0.0, 0.25, 0.5, 1.0 / 3.0, 1.0}) {
    int clean = 0;
    for (long e = 0; e < 60; ++e) {
      clean += clean_episode(e, share) ? 1 : 0;
      EXPECT_EQ(clean, static_cast<int>(std::floor((e + 1) * share))) << "share " << share << ", after " << e + 1;
    }
  }
  EXPECT_FALSE(clean_episode(0, 0.5));
  EXPECT_TRUE(clean_episode(1, 0.5)) << "every second one";
  EXPECT_FALSE(clean_episode(2, 0.5));

  // Under noise that swamps the planner, the clean episodes still succeed and keep their labels.
  auto run = [](double share) {
    LearnerOptions o = small("dpo-noisy");
    o.noisy_demos = 4;
    o.demo_noise = 20.0;
    o.clean_demo_share = share;
    o.checkpoint_every = 0;
    lwm::test::PointTask demo_task, task;
    lwm::LearnRequest r = request(task, demo_task.demonstrations(3, 100), fresh_dir("clean"));
    r.oracle = std::make_shared<lwm::test::PointOracle>(task);
    const lwm::LearnResult res = learn(o, r);
    EXPECT_TRUE(res.ok) << res.error;
    fs::remove_all(r.checkpoint_dir);
    return res.stats;
  };
  const auto wild = run(0.0), half = run(0.5);
  EXPECT_EQ(wild.at("clean_demos"), 0);
  EXPECT_EQ(half.at("clean_demos"), 2);
  EXPECT_LE(half.at("noisy_failed"), 2) << "only the noisy ones may fail";
  EXPECT_GT(half.at("noisy_labels"), wild.at("noisy_labels"));
}

TEST(Learner, AdaptedNoiseHalvesAfterAFailureAndRecoversAfterSuccesses) {
  EXPECT_DOUBLE_EQ(lwm::sac::adapted_noise(0.1, 0.1, false), 0.05);
  EXPECT_DOUBLE_EQ(lwm::sac::adapted_noise(0.05, 0.1, true), 0.1);
  EXPECT_DOUBLE_EQ(lwm::sac::adapted_noise(0.1, 0.1, true), 0.1) << "never above the configured std";
  double s = 0.1;
  for (int k = 0; k < 10; ++k) s = lwm::sac::adapted_noise(s, 0.1, false);
  EXPECT_DOUBLE_EQ(s, 0.0125) << "never below an eighth of it";
  EXPECT_EQ(lwm::sac::tighter_cap(0, 0), 0);
  EXPECT_EQ(lwm::sac::tighter_cap(0, 7), 7);
  EXPECT_EQ(lwm::sac::tighter_cap(9, 0), 9);
  EXPECT_EQ(lwm::sac::tighter_cap(9, 7), 7);
}

TEST(Learner, AdaptedNoiseSettlesWhereTheTargetShareSucceeds) {
  using lwm::sac::adapted_noise;
  EXPECT_DOUBLE_EQ(adapted_noise(0.05, 0.1, true, 0.5), 0.1) << "target 0.5: doubled after a success";
  EXPECT_NEAR(adapted_noise(0.05, 0.1, true, 0.8), 0.05 * std::pow(2.0, 0.25), 1e-15);
  EXPECT_DOUBLE_EQ(adapted_noise(0.1, 0.1, false, 0.8), 0.05) << "halved after a failure, whatever the target";
  // Episodes that succeed exactly when the noise is below a threshold: the noise oscillates
  // around it, and the share of successes over a long run is the target.
  for (const double target : {0.5, 0.8}) {
    double s = 0.1;
    int successes = 0;
    const int n = 4000;
    for (int k = 0; k < n; ++k) {
      const bool ok = s < 0.03;
      successes += ok ? 1 : 0;
      s = adapted_noise(s, 0.1, ok, target);
    }
    EXPECT_NEAR(static_cast<double>(successes) / n, target, 0.02) << "target " << target;
  }
}

TEST(Learner, NoisyDemonstrationsNeverStarveTheRlPhase) {
  // Overwhelming noise: every noisy episode fails and would run to the horizon (30 steps).
  auto run = [](double share, double cut, bool adapt) {
    LearnerOptions o = small("dpo-noisy");
    o.noisy_demos = 0;  // as many as the caps allow
    o.noisy_demo_share = share;
    o.noisy_demo_cut = cut;
    o.demo_noise = 20.0;
    o.demo_noise_adapt = adapt;
    o.checkpoint_every = 0;
    lwm::test::PointTask demo_task, task;
    lwm::LearnRequest r = request(task, demo_task.demonstrations(3, 100), fresh_dir("starve"));
    long longest = 0;
    for (const auto& e : r.demonstrations) longest = std::max<long>(longest, static_cast<long>(e.size()));
    r.oracle = std::make_shared<lwm::test::PointOracle>(task);
    const lwm::LearnResult res = learn(o, r);
    EXPECT_TRUE(res.ok) << res.error;
    fs::remove_all(r.checkpoint_dir);
    return std::make_tuple(res, r.budget - r.used, longest);
  };
  const auto [capped, budget, longest] = run(0.25, 0, false);
  const double steps = capped.stats.at("noisy_demo_steps"), episodes = capped.stats.at("noisy_episodes");
  EXPECT_EQ(capped.stats.at("noisy_failed"), episodes);
  // No episode starts once a quarter of the budget is used; the last one runs to its end.
  EXPECT_GE(steps, 0.25 * budget);
  EXPECT_LT(steps, 0.25 * budget + 30);
  EXPECT_GT(capped.updates, 0) << "the RL phase keeps three quarters of the budget";

  // Cut at 1.5 times the longest demonstration: no noisy episode is longer.
  const auto [cut, budget2, longest2] = run(0.25, 1.5, false);
  const long cut_length = std::lround(1.5 * longest2);
  ASSERT_LT(cut_length, 30);
  EXPECT_LE(cut.stats.at("noisy_demo_steps"), cut.stats.at("noisy_episodes") * cut_length);
  EXPECT_GT(cut.stats.at("noisy_episodes"), episodes) << "shorter failures, more episodes in the same share";

  // Adapting the noise: failures halve it, and with less noise some episodes succeed, whose
  // labels the expert gets.
  const auto [adapted, b3, l3] = run(0.25, 1.5, true);
  const double final_std = adapted.stats.at("noisy_final_std");
  EXPECT_TRUE(final_std == 2.5 || final_std == 5.0 || final_std == 10.0) << final_std;
  EXPECT_LT(adapted.stats.at("noisy_failed"), adapted.stats.at("noisy_episodes"));
  EXPECT_GT(adapted.stats.at("noisy_labels"), 0.0);
}
