// The learning loop of learner/sac_dpo on a tiny point task: a run stopped after a checkpoint and
// resumed ends exactly as an unbroken run; the exported actor round-trips through
// torch::pickle_load; evaluations land where the budget says; bad configurations are refused.
#include "noisy_demos.hpp"
#include "point_task.hpp"
#include "sac_core.hpp"
#include "sac_learner.hpp"

#include <lwm/error.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace lwm::sac;

namespace {

struct Stop : std::runtime_error {
  Stop() : std::runtime_error("stopped by the test") {}
};

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("lwm-learning-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

/// "sac", "dpo", "bc", "dpo-dagger" (dpo with the point task's oracle relabelling) or
/// "dpo-noisy" (dpo with noise-injected oracle demonstrations).
LearnerOptions small(const std::string& variant) {
  const std::string method = variant.substr(0, variant.find('-'));
  LearnerOptions o;
  o.method = method;
  o.dagger = variant == "dpo-dagger";
  if (variant == "dpo-noisy") o.noisy_demos = 3;
  o.hidden = 32;
  o.batch = 32;
  o.learning_starts = method == "sac" ? 60 : 0;
  o.bc_epochs = 5;
  o.critic_warmup_steps = 20;
  o.eval_every = 100;
  o.eval_episodes = 3;
  o.checkpoint_every = 70;  // not a multiple of the evaluation period nor of episode lengths
  o.progress_every = 1;
  o.utd = 1.5;
  if (method == "dpo") o.target_entropy = "expert";  // measured after BC: must survive a resume
  return o;
}

lwm::LearnRequest request(lwm::Task& task, std::vector<lwm::EpisodeTransitions> demos, const fs::path& dir) {
  lwm::LearnRequest r;
  r.task = &task;
  r.used = 0;
  for (const auto& e : demos) r.used += static_cast<long>(e.size());
  r.demonstrations = std::move(demos);
  r.budget = 420;
  r.seed = 9;
  r.checkpoint_dir = dir;
  return r;
}

void expect_same_actor(const fs::path& a, const fs::path& b) {
  GaussianActor x = import_actor(a), y = import_actor(b);
  const auto px = x->named_parameters(), py = y->named_parameters();
  ASSERT_EQ(px.size(), py.size());
  for (const auto& p : px) EXPECT_TRUE(torch::equal(p.value(), py[p.key()])) << p.key();
}

class Resume : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(Resume, StoppedRunResumedEqualsUnbrokenRun) {
  const LearnerOptions o = small(GetParam());
  // With dagger or noisy demonstrations, every request gets an oracle on its own task.
  std::vector<std::shared_ptr<lwm::test::PointOracle>> oracles;
  auto request = [&](lwm::test::PointTask& task, std::vector<lwm::EpisodeTransitions> demos, const fs::path& dir) {
    lwm::LearnRequest r = ::request(task, std::move(demos), dir);
    if (o.dagger || o.noisy_demos > 0) r.oracle = oracles.emplace_back(std::make_shared<lwm::test::PointOracle>(task));
    return r;
  };
  lwm::test::PointTask demo_task;
  const bool demos = GetParam() != "sac";
  auto make_demos = [&] { return demos ? demo_task.demonstrations(3, 100) : std::vector<lwm::EpisodeTransitions>{}; };

  const fs::path whole_dir = fresh_dir("whole-" + GetParam()), broken_dir = fresh_dir("broken-" + GetParam());
  lwm::test::PointTask t1;
  const lwm::LearnResult whole = learn(o, request(t1, make_demos(), whole_dir));
  ASSERT_TRUE(whole.ok) << whole.error;

  lwm::test::PointTask t2;
  lwm::LearnRequest stopped = request(t2, make_demos(), broken_dir);
  const long stop_at = stopped.used + 250;  // last checkpoint before it: learner step 210
  stopped.progress = [&](long steps, long, const std::string&) {
    if (steps >= stop_at) throw Stop();
  };
  EXPECT_THROW(learn(o, stopped), Stop);
  ASSERT_TRUE(fs::exists(broken_dir / kCheckpointFile));
  EXPECT_FALSE(fs::exists(broken_dir / kPolicyFile));

  lwm::test::PointTask t3;  // a new process would have a new task too
  lwm::LearnRequest again = request(t3, make_demos(), broken_dir);
  again.resume = true;
  std::string first_status;
  again.progress = [&](long, long, const std::string& s) {
    if (first_status.empty()) first_status = s;
  };
  const lwm::LearnResult resumed = learn(o, again);
  ASSERT_TRUE(resumed.ok) << resumed.error;
  EXPECT_NE(first_status.find("(resumed)"), std::string::npos) << first_status;
  // The resumed run did not redo the 210 learner steps before its checkpoint (an unbroken rerun
  // would give the same numbers too): it replayed one unfinished episode instead.
  EXPECT_LT(t3.steps_taken, t1.steps_taken - 150) << "resumed " << t3.steps_taken << ", whole " << t1.steps_taken;

  EXPECT_EQ(resumed.env_steps, whole.env_steps);
  EXPECT_EQ(resumed.updates, whole.updates);
  ASSERT_EQ(resumed.curve.size(), whole.curve.size());
  for (std::size_t i = 0; i < whole.curve.size(); ++i) {
    EXPECT_EQ(resumed.curve[i].env_steps, whole.curve[i].env_steps);
    EXPECT_EQ(resumed.curve[i].success_rate, whole.curve[i].success_rate);
    EXPECT_EQ(resumed.curve[i].mean_return, whole.curve[i].mean_return) << "evaluation " << i;
    EXPECT_EQ(resumed.curve[i].mean_length, whole.curve[i].mean_length);
  }
  EXPECT_EQ(resumed.stats, whole.stats);
  EXPECT_EQ(resumed.stats.at("replay_mismatches"), 0.0);
  ASSERT_EQ(resumed.traces.size(), whole.traces.size());
  for (std::size_t i = 0; i < whole.traces.size(); ++i) {
    EXPECT_EQ(resumed.traces[i].path, whole.traces[i].path);
    EXPECT_EQ(resumed.traces[i].planner_path, whole.traces[i].planner_path);
  }
  if (o.dagger) {
    // Every learner step was labelled, and every training episode had a plan.
    EXPECT_EQ(whole.stats.at("labelled_states"), static_cast<double>(whole.env_steps - again.used));
    EXPECT_GE(whole.stats.at("oracle_plans"), whole.stats.at("train_episodes"));
    EXPECT_LE(whole.stats.at("oracle_plans"), whole.stats.at("train_episodes") + 1);
    // The oracle followed every episode, also across evaluations and the resume.
    for (const auto& oracle : oracles) EXPECT_EQ(oracle->out_of_step, 0);
  }
  if (o.noisy_demos > 0) {
    EXPECT_GT(whole.stats.at("noisy_demo_steps"), 0.0);
  }
  expect_same_actor(resumed.policy_file, whole.policy_file);
  fs::remove_all(whole_dir);
  fs::remove_all(broken_dir);
}

INSTANTIATE_TEST_SUITE_P(Methods, Resume, ::testing::Values("sac", "dpo", "bc", "dpo-dagger", "dpo-noisy"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

TEST(Learner, EvaluatesOnScheduleAndExportsAnActorThatRoundTrips) {
  LearnerOptions o = small("dpo");
  o.kl_schedule = "gated";
  o.normalise_obs = true;
  lwm::test::PointTask task;
  const fs::path dir = fresh_dir("export");
  lwm::LearnRequest r = request(task, task.demonstrations(4, 200), dir);
  const lwm::LearnResult res = learn(o, r);
  ASSERT_TRUE(res.ok) << res.error;
  EXPECT_EQ(res.env_steps, r.budget);
  // The first evaluation is of the initial policy (after BC), at the demonstrations' steps; then
  // every 100 total steps; the last at the budget.
  ASSERT_GE(res.curve.size(), 3u);
  EXPECT_EQ(res.curve.front().env_steps, r.used);
  EXPECT_EQ(res.curve[1].env_steps, (r.used / 100 + 1) * 100);
  EXPECT_EQ(res.curve.back().env_steps, r.budget);
  EXPECT_GT(res.stats.at("warmup_updates"), 0.0);
  EXPECT_NE(res.stats.at("target_entropy"), -2.0);  // "expert": the expert's entropy, not −dim A
  EXPECT_GE(res.stats.at("reg_active"), 0.0);
  EXPECT_LE(res.stats.at("reg_active"), 1.0);

  // The export is a pickled dict (what Python's torch.load reads) with the actor's tensors.
  std::ifstream in(res.policy_file, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto d = torch::pickle_load(bytes).toGenericDict();
  EXPECT_EQ(d.at("format").toStringRef(), "lwm-actor-2");
  EXPECT_EQ(d.at("obs_dim").toInt(), 4);
  // The demonstrations' statistics: positions and goals spread over [-1, 1], so the scale is
  // about 1/0.58 and not the identity.
  const torch::Tensor scale = d.at("obs_scale").toTensor();
  EXPECT_EQ(scale.sizes(), (std::vector<int64_t>{4}));
  EXPECT_GT(scale.min().item<float>(), 1.2f);
  EXPECT_LT(scale.max().item<float>(), 3.0f);
  EXPECT_GT(d.at("obs_mean").toTensor().abs().max().item<float>(), 0.0f);
  EXPECT_EQ(d.at("act_dim").toInt(), 2);
  const auto state = d.at("state_dict").toGenericDict();
  EXPECT_EQ(state.at("net.0.weight").toTensor().sizes(), (std::vector<int64_t>{32, 4}));
  EXPECT_EQ(state.at("net.4.weight").toTensor().sizes(), (std::vector<int64_t>{4, 32}));  // μ and log σ

  // The imported actor computes what the trained one did: compare with the checkpoint's actor.
  GaussianActor imported = import_actor(res.policy_file);
  AgentConfig c;
  c.obs_dim = 4;
  c.act_dim = 2;
  c.hidden = 32;
  Agent agent(c);
  torch::serialize::InputArchive ar, sub;
  ar.load_from((dir / kCheckpointFile).string());
  ar.read("agent", sub);
  agent.load(sub);
  const torch::Tensor obs = torch::randn({16, 4});
  torch::NoGradGuard g;
  auto [mu_a, ls_a] = agent.actor->forward(obs);
  auto [mu_b, ls_b] = imported->forward(obs);
  EXPECT_TRUE(torch::equal(mu_a, mu_b));
  EXPECT_TRUE(torch::equal(ls_a, ls_b));
  fs::remove_all(dir);
}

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
  void stepped() override {}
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

/// A task whose observation never changes: a 1-D action, and success once 8 steps in a row have
/// reversed the action before them (a·a_prev < −0.25). Its expert alternates ±0.8, which no
/// policy of the observation alone can copy.
class Alternate final : public lwm::Task, public lwm::ActionModel {
 public:
  Alternate() {
    spec_.family = "test";
    spec_.name = "alternate";
    spec_.horizon = 20;
    spec_.action_low = Eigen::VectorXd::Constant(1, -1.0);
    spec_.action_high = Eigen::VectorXd::Constant(1, 1.0);
  }
  const lwm::TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t) override {
    t_ = 0, run_ = 0, prev_ = 0;
    return Eigen::VectorXd::Ones(1);
  }
  lwm::StepResult step(const lwm::Action& a) override {
    run_ = a[0] * prev_ < -0.25 ? run_ + 1 : 0;
    prev_ = a[0];
    ++t_;
    lwm::StepResult r;
    r.obs = Eigen::VectorXd::Ones(1);
    r.success = run_ >= 8;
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
  std::vector<lwm::EpisodeTransitions> demonstrations(int episodes) {
    std::vector<lwm::EpisodeTransitions> out(episodes);
    for (auto& ep : out) {
      Eigen::VectorXd o = reset(0);
      for (int t = 0;; ++t) {
        const lwm::Action a = Eigen::VectorXd::Constant(1, t % 2 == 0 ? 0.8 : -0.8);
        const lwm::StepResult r = step(a);
        ep.push_back({o, a, r.obs, r.reward, r.success, r.truncated, r.success});
        o = r.obs;
        if (r.success || r.truncated) break;
      }
    }
    return out;
  }

 private:
  lwm::TaskSpec spec_;
  int t_ = 0, run_ = 0;
  double prev_ = 0;
};

TEST(Learner, ThePreviousActionAsInputLetsBcCopyAnExpertThatActsOnIt) {
  auto bc_success = [](bool prev_action_input) {
    LearnerOptions o = small("dpo");
    o.prev_action_input = prev_action_input;
    o.actor_from_expert = true;  // the evaluated policy is the expert
    o.bc_epochs = 300;
    o.final_eval_episodes = 3;
    Alternate task;
    lwm::LearnRequest r = request(task, task.demonstrations(4), fresh_dir("prev-action"));
    r.budget = r.used;  // BC and one evaluation, no SAC steps
    const lwm::LearnResult res = learn(o, r);
    EXPECT_TRUE(res.ok) << res.error;
    EXPECT_EQ(res.updates, 0);
    if (prev_action_input) {
      EXPECT_EQ(import_actor(res.policy_file)->obs_mean.size(0), 2) << "the observation and the previous action";
    }
    fs::remove_all(r.checkpoint_dir);
    return res.curve.back().success_rate;
  };
  EXPECT_EQ(bc_success(false), 0.0);
  EXPECT_EQ(bc_success(true), 1.0);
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

TEST(Learner, TheFinalEvaluationCanCoverMoreStartsAndChangesNothingElse) {
  lwm::test::PointTask demo_task;
  auto run = [&](int final_episodes, const std::string& dir) {
    LearnerOptions o = small("dpo");
    o.final_eval_episodes = final_episodes;
    o.checkpoint_every = 0;
    lwm::test::PointTask task;
    lwm::LearnRequest r = request(task, demo_task.demonstrations(3, 100), fresh_dir(dir));
    lwm::LearnResult res = learn(o, r);
    fs::remove_all(r.checkpoint_dir);
    return res;
  };
  const lwm::LearnResult plain = run(0, "final-eval-plain"), wide = run(7, "final-eval-wide");
  ASSERT_TRUE(plain.ok) << plain.error;
  ASSERT_TRUE(wide.ok) << wide.error;
  ASSERT_EQ(plain.curve.size(), wide.curve.size());
  ASSERT_GE(plain.curve.size(), 2u);
  for (std::size_t i = 0; i + 1 < plain.curve.size(); ++i) {
    EXPECT_EQ(wide.curve[i].episodes, 3);
    EXPECT_EQ(wide.curve[i].success_rate, plain.curve[i].success_rate);
    EXPECT_EQ(wide.curve[i].mean_return, plain.curve[i].mean_return) << "evaluation " << i;
  }
  EXPECT_EQ(plain.curve.back().episodes, 3);
  EXPECT_EQ(wide.curve.back().episodes, 7);
  EXPECT_EQ(wide.updates, plain.updates);
  EXPECT_EQ(wide.stats, plain.stats);
  // The wider evaluation's success count is a whole number of its 7 episodes.
  const double successes = wide.curve.back().success_rate * 7.0;
  EXPECT_NEAR(successes, std::round(successes), 1e-9);
}

TEST(Learner, TracesThePolicyAndThePlannerFromTheSameStarts) {
  LearnerOptions o = small("dpo");
  o.trace_episodes = 2;
  o.checkpoint_every = 0;
  lwm::test::PointTask demo_task, task;
  lwm::LearnRequest r = request(task, demo_task.demonstrations(3, 100), fresh_dir("traces"));
  r.oracle = std::make_shared<lwm::test::PointOracle>(task);
  const lwm::LearnResult res = learn(o, r);
  ASSERT_TRUE(res.ok) << res.error;
  ASSERT_EQ(res.traces.size(), 2u);
  EXPECT_NE(res.traces[0].seed, res.traces[1].seed);
  for (const lwm::PolicyTrace& t : res.traces) {
    // One point per step after the reset's, from one start: the planner's plan, its run and the policy's.
    ASSERT_GE(t.path.size(), 2u);
    ASSERT_EQ(t.planned.size(), 2u);
    ASSERT_GE(t.planner_path.size(), 2u);
    EXPECT_EQ(t.path.front(), t.planned.front());
    EXPECT_EQ(t.planner_path.front(), t.planned.front());
    EXPECT_LE(static_cast<int>(t.path.size()) - 1, task.spec().horizon);
    // The scripted expert reaches its goal (the plan's last sub-state) and the episode stops there.
    EXPECT_TRUE(t.planner_success);
    EXPECT_LT((t.planner_path.back() - t.planned.back()).norm(), 0.1);
    EXPECT_EQ(t.success, (t.path.back() - t.planned.back()).norm() < 0.1);
    // Each run records its gripper closure and object position per point and its actions per
    // step, and replaying the actions from the start gives back its path.
    ASSERT_EQ(t.actions.size() + 1, t.path.size());
    ASSERT_EQ(t.gripper.size(), t.path.size());
    ASSERT_EQ(t.object.size(), t.path.size());
    ASSERT_EQ(t.planner_actions.size() + 1, t.planner_path.size());
    ASSERT_EQ(t.planner_gripper.size(), t.planner_path.size());
    ASSERT_EQ(t.planner_object.size(), t.planner_path.size());
    struct Run {
      const std::vector<lwm::Action>& actions;
      const std::vector<lwm::Vec3>& path;
      const std::vector<lwm::Vec3>& object;
    };
    for (const Run& run : {Run{t.actions, t.path, t.object}, Run{t.planner_actions, t.planner_path, t.planner_object}}) {
      task.reset(t.seed);
      for (std::size_t i = 0; i < run.actions.size(); ++i) {
        task.step(run.actions[i]);
        EXPECT_EQ(task.state().ee, run.path[i + 1]) << "step " << i;
        EXPECT_EQ(task.state().obj, run.object[i + 1]) << "step " << i;
      }
    }
  }
  // Without a planner there is only the policy's path.
  lwm::test::PointTask bare;
  o = small("sac");
  o.checkpoint_every = 0;
  lwm::LearnRequest s = request(bare, {}, fresh_dir("traces-sac"));
  s.budget = 80;
  const lwm::LearnResult sac = learn(o, s);
  ASSERT_TRUE(sac.ok) << sac.error;
  ASSERT_EQ(sac.traces.size(), 1u);
  EXPECT_FALSE(sac.traces[0].path.empty());
  EXPECT_TRUE(sac.traces[0].planned.empty());
  EXPECT_TRUE(sac.traces[0].planner_path.empty());
  fs::remove_all(r.checkpoint_dir);
  fs::remove_all(s.checkpoint_dir);
}

TEST(Learner, RefusesToResumeUnderAnotherConfiguration) {
  LearnerOptions o = small("sac");
  lwm::test::PointTask task;
  const fs::path dir = fresh_dir("refuse");
  lwm::LearnRequest r = request(task, {}, dir);
  r.budget = 80;
  ASSERT_TRUE(learn(o, r).ok);
  o.hidden = 16;
  r.resume = true;
  try {
    learn(o, r);
    FAIL() << "resumed under another configuration";
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("written under another configuration"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hidden=16"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(Learner, OptionsAreChecked) {
  std::map<std::string, std::string> v = {
      {"method", "ddpg"},          {"hidden", "256"},           {"layers", "2"},
      {"lr", "3e-4"},              {"batch", "256"},            {"gamma", "0.99"},
      {"tau", "0.005"},            {"learning_starts", "1000"}, {"utd", "1"},
      {"kl_weight", "1"},          {"kl_schedule", "constant"}, {"kl_decay_steps", "0"},
      {"bc_epochs", "200"},        {"bc_weight_decay", "0"},    {"critic_warmup_steps", "1000"}, {"eval_every", "1000"},
      {"eval_episodes", "10"},     {"final_eval_episodes", "0"}, {"checkpoint_every", "1000"}, {"threads", "1"},
      {"seed", "-1"},              {"alpha_init", "1"},         {"alpha_max", "0"}, {"target_entropy", "auto"},
      {"entropy", "squashed"}, {"backup_entropy", "true"},
      {"log_std_min", "-5"},       {"log_std_max", "2"},        {"expert_log_std_min", "-2"},
      {"actor_from_expert", "true"}, {"dagger", "false"}, {"noisy_demos", "0"}, {"noisy_demo_budget", "0"}, {"demo_noise", "0.3"}, {"demo_lag", "0"}, {"demo_spread", "1"}, {"noisy_demo_share", "0"}, {"noisy_demo_cut", "0"}, {"demo_noise_adapt", "false"}, {"demo_ratio", "0"}, {"critic_norm", "false"}, {"ibrl", "false"}, {"prev_action_input", "false"}, {"hold_unused_channels", "false"}, {"select_episodes", "0"}, {"trace_episodes", "1"}, {"normalise_obs", "false"}, {"obs_std_floor", "0.01"},
      {"terminate_on_success", "true"}, {"success_is_terminal", "false"}, {"bc_action_clip", "0.995"},
      {"buffer_size", "1000000"}};
  try {
    parse_options(lwm::Params(v));
    FAIL();
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("method 'ddpg' is not one of sac, dpo, bc"), std::string::npos) << e.what();
  }
  v["method"] = "dpo";
  v["kl_schedule"] = "cosine";
  EXPECT_THROW(parse_options(lwm::Params(v)), lwm::Error);
  v["kl_schedule"] = "linear-decay";
  v["target_entropy"] = "-3x";
  EXPECT_THROW(parse_options(lwm::Params(v)), lwm::Error);
  v["target_entropy"] = "-3";
  EXPECT_EQ(parse_options(lwm::Params(v)).kl_schedule, "linear-decay");
  v["entropy"] = "tsallis";
  EXPECT_THROW(parse_options(lwm::Params(v)), lwm::Error);
  v["entropy"] = "gaussian";
  v["target_entropy"] = "expert-batch";
  EXPECT_EQ(parse_options(lwm::Params(v)).entropy, "gaussian");
  v["demo_lag"] = "-1";
  EXPECT_THROW(parse_options(lwm::Params(v)), lwm::Error);
  v["demo_lag"] = "4";
  EXPECT_EQ(parse_options(lwm::Params(v)).demo_lag, 4);
  v["demo_spread"] = "0";
  EXPECT_THROW(parse_options(lwm::Params(v)), lwm::Error);
  v["demo_spread"] = "8";
  EXPECT_EQ(parse_options(lwm::Params(v)).demo_spread, 8);
  v["demo_ratio"] = "1";
  EXPECT_THROW(parse_options(lwm::Params(v)), lwm::Error) << "a batch needs a share of the replay buffer";
  v["demo_ratio"] = "0.5";
  EXPECT_EQ(parse_options(lwm::Params(v)).demo_ratio, 0.5);
  v["noisy_demo_share"] = "1.5";
  try {
    parse_options(lwm::Params(v));
    FAIL();
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("noisy_demo_share = 1.5 is outside [0, 1]"), std::string::npos) << e.what();
  }
  v["noisy_demo_share"] = "0.3";
  v["ibrl"] = "true";
  EXPECT_TRUE(parse_options(lwm::Params(v)).ibrl);
  v["bc_weight_decay"] = "-0.1";
  EXPECT_THROW(parse_options(lwm::Params(v)), lwm::Error);
  v["bc_weight_decay"] = "0.5";
  EXPECT_EQ(parse_options(lwm::Params(v)).bc_weight_decay, 0.5);
  v["method"] = "sac";
  EXPECT_THROW(parse_options(lwm::Params(v)), lwm::Error) << "expert-batch needs the expert of dpo";
  v["target_entropy"] = "auto";
  EXPECT_THROW(parse_options(lwm::Params(v)), lwm::Error) << "ibrl needs the expert of dpo or bc";
  v["ibrl"] = "false";
  EXPECT_EQ(parse_options(lwm::Params(v)).method, "sac");
}
