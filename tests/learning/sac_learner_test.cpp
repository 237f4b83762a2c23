// The learning loop of learner/sac_dpo on a tiny point task: a run stopped after a checkpoint and
// resumed ends exactly as an unbroken run; the exported actor round-trips through
// torch::pickle_load; evaluations and traces land where the budget says; bad configurations are
// refused. The noisy demonstrations and LWM-DPO+'s other mechanisms have files of their own.
#include "learner_support.hpp"
#include "point_task.hpp"
#include "sac_core.hpp"
#include "sac_learner.hpp"

#include <lwm/error.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "support/param_name.hpp"

namespace fs = std::filesystem;
using namespace lwm::sac;
using namespace lwm::sac::testing;

namespace {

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

INSTANTIATE_TEST_SUITE_P(Methods, Resume, ::testing::Values("sac", "dpo", "bc", "dpo-dagger", "dpo-noisy", "dpo-ensemble",
                                                                   "dpo-distil", "dpo-select", "dpo-chunk"),
                         lwm_test::ParamName());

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
  std::ifstream ck(dir / kCheckpointFile, std::ios::binary);
  const std::string sealed((std::istreambuf_iterator<char>(ck)), std::istreambuf_iterator<char>());
  std::istringstream archive(sealed.substr(sealed.find('\n') + 1));  // after the seal's header line
  ar.load_from(archive);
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
  std::map<std::string, std::string> v;
  for (const lwm::ParamSpec& p : options_table().specs()) v[p.name] = p.default_value;
  v["method"] = "ddpg";
  v["kl_weight"] = "1";
  v["bc_epochs"] = "200";
  v["critic_warmup_steps"] = "1000";
  v["actor_from_expert"] = "true";
  v["demo_noise"] = "0.3";
  v["obs_std_floor"] = "0.01";
  try {
    parse_options(lwm::Params(v));
    FAIL();
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("method: 'ddpg' is not one of sac, dpo, bc"), std::string::npos) << e.what();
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
    EXPECT_NE(std::string(e.what()).find("noisy_demo_share: 1.5 is outside [0, 1]"), std::string::npos) << e.what();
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
  v["act_mode"] = "always";
  EXPECT_THROW(parse_options(lwm::Params(v)), lwm::ParamError);
  v["act_mode"] = "choose";
  EXPECT_EQ(parse_options(lwm::Params(v)).act_mode, "choose");
}
