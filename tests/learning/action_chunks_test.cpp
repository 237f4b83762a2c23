// learner/sac_dpo's expert of action chunks (`expert_chunk`, docs/learning.md): its BC targets,
// the temporal ensemble it acts with, its first action as π^E, the actor copied from it, and its
// export.
#include "learner_support.hpp"
#include "point_task.hpp"
#include "sac_core.hpp"
#include "sac_learner.hpp"

#include <lwm/error.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>
#include <random>

namespace fs = std::filesystem;
using namespace lwm::sac;
using namespace lwm::sac::testing;

namespace {

AgentConfig chunked(int chunk) {
  AgentConfig c;
  c.obs_dim = 3;
  c.act_dim = 2;
  c.hidden = 32;
  c.lr = 1e-3;
  c.seed = 5;
  c.log_std_min = c.expert_log_std_min = -2.0;  // the actor's copy maps the raw log σ through its own bounds
  c.expert_chunk = chunk;
  return c;
}

}  // namespace

TEST(ActionChunks, TargetsAreTheNextActionsOfTheSameEpisodeMaskedPastItsEnd) {
  // Two episodes of 1-D actions: 1, 2, 3 and 10, 20.
  const torch::Tensor act = torch::tensor({1.f, 2.f, 3.f, 10.f, 20.f}).unsqueeze(1);
  const ChunkTargets c = chunk_targets(act, {3, 2}, 3);
  const torch::Tensor want = torch::tensor({1.f, 2.f, 3.f, 2.f, 3.f, 0.f, 3.f, 0.f, 0.f, 10.f, 20.f, 0.f, 20.f, 0.f, 0.f})
                                 .reshape({5, 3});
  const torch::Tensor mask = torch::tensor({1.f, 1.f, 1.f, 1.f, 1.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 1.f, 0.f, 0.f})
                                 .reshape({5, 3});
  EXPECT_TRUE(torch::equal(c.act, want)) << c.act;
  EXPECT_TRUE(torch::equal(c.mask, mask)) << c.mask;
  // Several dimensions are laid out step after step; a chunk of one is the actions themselves.
  const torch::Tensor two = torch::tensor({1.f, -1.f, 2.f, -2.f}).reshape({2, 2});
  EXPECT_TRUE(torch::equal(chunk_targets(two, {2}, 2).act, torch::tensor({1.f, -1.f, 2.f, -2.f, 2.f, -2.f, 0.f, 0.f}).reshape({2, 4})));
  EXPECT_TRUE(torch::equal(chunk_targets(two, {1, 1}, 1).act, two));
  EXPECT_THROW(chunk_targets(act, {3, 3}, 2), lwm::Error) << "lengths that do not add up to the rows";
}

TEST(ActionChunks, TheMemoryAveragesWhatTheLastPredictionsSaidForThisStep) {
  ChunkMemory m(3);
  // Predictions [chunk 3, A 1]: made at step 0 for steps 0, 1, 2; at step 1 for 1, 2, 3; ...
  auto pred = [](float a, float b, float c) { return torch::tensor({a, b, c}).unsqueeze(1); };
  EXPECT_FLOAT_EQ(m.next(0, pred(1, 2, 3)).item<float>(), 1.f);
  EXPECT_FLOAT_EQ(m.next(1, pred(10, 20, 30)).item<float>(), (2.f + 10.f) / 2);
  EXPECT_FLOAT_EQ(m.next(2, pred(100, 200, 300)).item<float>(), (3.f + 20.f + 100.f) / 3);
  // Step 0's prediction says nothing about step 3 and has expired.
  EXPECT_FLOAT_EQ(m.next(3, pred(7, 8, 9)).item<float>(), (30.f + 200.f + 7.f) / 3);
  // A step without a prediction (a random action) leaves a gap: step 5 hears from steps 3 and 5.
  EXPECT_FLOAT_EQ(m.next(5, pred(4, 5, 6)).item<float>(), (9.f + 4.f) / 2);
  EXPECT_THROW(m.next(5, pred(0, 0, 0)), lwm::Error) << "a step twice";
  EXPECT_THROW(m.next(6, torch::zeros({2, 1})), lwm::Error) << "a prediction of another chunk";
  m.clear();
  EXPECT_FLOAT_EQ(m.next(0, pred(-1, -2, -3)).item<float>(), -1.f) << "a new episode starts empty";
}

TEST(ActionChunks, TheExpertLearnsEachStepOfItsChunkAndItsFirstActionIsPiE) {
  // States s in [-1, 1]^3; the demonstrations' action at step t is (0.5 s0, −0.5 s1) for the
  // state of that step; the chunk's second step is then the next state's action.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 400;
  ReplayBuffer demos(3, 2, n);
  std::vector<Eigen::VectorXd> states;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd s(3);
    for (int k = 0; k < 3; ++k) s[k] = u(rng);
    states.push_back(s);
  }
  for (int i = 0; i < n; ++i) {
    // The next state is what this state's second chunk step sees: put it in s2 (s2 = next s0).
    if (i + 1 < n) states[i][2] = states[i + 1][0];
  }
  for (int i = 0; i < n; ++i) demos.add(states[i], Eigen::Vector2d(0.5 * states[i][0], -0.5 * states[i][1]), 0, states[i], false);
  const Batch all = demos.all();
  const ChunkTargets targets = chunk_targets(all.act, {n}, 2);
  Agent agent(chunked(2));
  EXPECT_THROW(agent.train_expert(all, 1, 64, 0.995), lwm::Error) << "a chunked expert needs chunk targets";
  agent.train_expert(all, 300, 64, 0.995, 0.0, &targets);
  torch::NoGradGuard no_grad;
  const auto [mu, log_std] = agent.expert_chunk_pi(all.obs);
  ASSERT_EQ(mu.size(1), 4);
  const torch::Tensor first = torch::tanh(mu.narrow(1, 0, 2)), second = torch::tanh(mu.narrow(1, 2, 2));
  EXPECT_LT((first - all.act).abs().mean().item<double>(), 0.05);
  // The second step's first channel is 0.5 · the next s0 = 0.5 s2.
  EXPECT_LT((second.select(1, 0) - 0.5 * all.obs.select(1, 2)).abs().narrow(0, 0, n - 1).mean().item<double>(), 0.05);
  EXPECT_TRUE(torch::equal(agent.expert_pi(all.obs).first, mu.narrow(1, 0, 2))) << "pi_E is the first action";
  // The actor copied from it is that first action, μ and σ.
  agent.actor_from_expert(all, 0, 64);
  const auto [amu, alog] = agent.actor->forward(all.obs);
  EXPECT_TRUE(torch::allclose(amu, mu.narrow(1, 0, 2)));
  EXPECT_TRUE(torch::allclose(alog, log_std.narrow(1, 0, 2)));
  // Acting as the expert: the memory's mean from the second step on; without one, the first action.
  agent.act_as_expert(true);
  ChunkMemory memory(2);
  const Eigen::VectorXd s0 = states[0], s1 = states[1];
  const Eigen::VectorXd a0 = agent.act(s0, true, nullptr, &memory, 0), a1 = agent.act(s1, true, nullptr, &memory, 1);
  const torch::Tensor p0 = torch::tanh(agent.expert_chunk_pi(to_tensor(s0).unsqueeze(0)).first).reshape({2, 2});
  const torch::Tensor p1 = torch::tanh(agent.expert_chunk_pi(to_tensor(s1).unsqueeze(0)).first).reshape({2, 2});
  for (int k = 0; k < 2; ++k) {
    EXPECT_FLOAT_EQ(static_cast<float>(a0[k]), p0[0][k].item<float>());
    EXPECT_FLOAT_EQ(static_cast<float>(a1[k]), ((p0[1][k] + p1[0][k]) / 2).item<float>());
    EXPECT_FLOAT_EQ(static_cast<float>(agent.act(s1, true)[k]), p1[0][k].item<float>());
  }
}

TEST(ActionChunks, TheLearnerFitsTheChunkedExpertAndExportsIt) {
  LearnerOptions o = small("dpo-chunk");
  o.select_episodes = 2;
  lwm::test::PointTask task;
  lwm::test::PointTask demo_task;
  lwm::LearnRequest r = request(task, demo_task.demonstrations(3, 100), fresh_dir("chunk"));
  r.oracle = std::make_shared<lwm::test::PointOracle>(task);
  r.budget = r.used + 150;
  const lwm::LearnResult res = learn(o, r);
  ASSERT_TRUE(res.ok) << res.error;
  EXPECT_GT(res.stats.at("noisy_labels"), 0.0) << "the noisy episodes' labels are chunked too";
  const c10::IValue v = [&] {
    std::ifstream in(res.policy_file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return torch::pickle_load(bytes);
  }();
  const auto d = v.toGenericDict();
  if (res.stats.at("selected_expert") > 0) {
    EXPECT_EQ(d.at("chunk").toInt(), o.expert_chunk);
    EXPECT_EQ(import_actor(res.policy_file)->act_dim, o.expert_chunk * 2) << "the whole chunk's net";
  } else {
    EXPECT_EQ(d.at("expert_chunk").toInt(), o.expert_chunk);
    EXPECT_EQ(import_actor(res.policy_file)->act_dim, 2);
  }
  fs::remove_all(r.checkpoint_dir);
  std::map<std::string, std::string> opts;
  for (const lwm::ParamSpec& p : options_table().specs()) opts[p.name] = p.default_value;
  opts["expert_chunk"] = "4";
  EXPECT_NO_THROW(parse_options(lwm::Params(opts)));
  opts["dagger"] = "true";
  EXPECT_THROW(parse_options(lwm::Params(opts)), lwm::Error) << "dagger fits one action per state";
}
