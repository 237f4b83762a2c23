// learner/sac_dpo's ensemble expert (`expert_ensemble`, docs/learning.md): the moment-matched
// Gaussian of its members, members that differ, a π^E that is that Gaussian wherever the agent
// uses it, the actor fitted to it, a checkpoint that restores every member, and the ensemble
// distilled into one network (`expert_distil`).
#include "learner_loop.hpp"
#include "sac_core.hpp"

#include <lwm/error.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <sstream>

using namespace lwm::sac;

namespace {

std::pair<torch::Tensor, torch::Tensor> gaussian(std::vector<float> mu, std::vector<float> log_std) {
  return {torch::tensor(mu).unsqueeze(0), torch::tensor(log_std).unsqueeze(0)};
}

/// 600 states in [-1, 1]^3 labelled a = (0.6 s0 − 0.3 s2, 0.5 s1).
ReplayBuffer linear_demos() {
  ReplayBuffer demos(3, 2, 600);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 600; ++i) {
    Eigen::VectorXd s(3);
    for (int k = 0; k < 3; ++k) s[k] = u(rng);
    demos.add(s, Eigen::Vector2d(0.6 * s[0] - 0.3 * s[2], 0.5 * s[1]), 0.0, s, false);
  }
  return demos;
}

AgentConfig small(int members) {
  AgentConfig c;
  c.obs_dim = 3;
  c.act_dim = 2;
  c.hidden = 32;
  c.lr = 1e-3;
  c.seed = 3;
  c.expert_members = members;
  return c;
}

/// A new agent of `members` expert networks loaded from `agent`'s checkpoint.
Agent saved_and_restored(Agent& agent, int members) {
  std::stringstream bytes;
  {
    torch::serialize::OutputArchive ar;
    agent.save(ar);
    ar.save_to(bytes);
  }
  Agent restored(small(members));
  torch::serialize::InputArchive ar;
  ar.load_from(bytes);
  restored.load(ar);
  return restored;
}

}  // namespace

TEST(ExpertEnsemble, MomentMatchingKeepsOneMemberAndWidensWhereMembersDisagree) {
  const auto one = gaussian({0.3f, -0.2f}, {-1.0f, -0.5f});
  const auto same = ensemble_gaussian({one}, 2.0);
  EXPECT_TRUE(torch::equal(same.first, one.first));
  EXPECT_TRUE(torch::equal(same.second, one.second));
  // Means ±0.4 with σ = e^-1 each: the mean is 0, the variance σ² + 0.4².
  const auto [mu, log_std] = ensemble_gaussian({gaussian({0.4f, 1.0f}, {-1.0f, -1.0f}), gaussian({-0.4f, 1.0f}, {-1.0f, -1.0f})}, 2.0);
  EXPECT_NEAR(mu[0][0].item<float>(), 0.0, 1e-6);
  EXPECT_NEAR(mu[0][1].item<float>(), 1.0, 1e-6);
  EXPECT_NEAR(std::exp(2 * log_std[0][0].item<float>()), std::exp(-2.0) + 0.16, 1e-5);
  EXPECT_NEAR(log_std[0][1].item<float>(), -1.0, 1e-5);  // agreeing members: their own σ
  // Members far apart: the log σ stops at the bound.
  const auto wide = ensemble_gaussian({gaussian({30.0f}, {0.0f}), gaussian({-30.0f}, {0.0f})}, 2.0);
  EXPECT_FLOAT_EQ(wide.second[0][0].item<float>(), 2.0f);
}

TEST(ExpertEnsemble, MembersDifferAndTheAgentsExpertIsTheirGaussian) {
  ReplayBuffer demos = linear_demos();
  Agent agent(small(3));
  ASSERT_EQ(agent.expert_more.size(), 2u);
  const double nll = agent.train_expert(demos.all(), 40, 64, 0.995);
  EXPECT_LT(nll, 0.0);
  torch::NoGradGuard no_grad;
  const torch::Tensor s = torch::tensor({0.2f, -0.5f, 0.7f}).unsqueeze(0);
  const auto m0 = agent.expert->forward(s), m1 = agent.expert_more[0]->forward(s), m2 = agent.expert_more[1]->forward(s);
  EXPECT_FALSE(torch::equal(m0.first, m1.first)) << "two members from one initialisation";
  const auto want = ensemble_gaussian({m0, m1, m2}, agent.config().log_std_max);
  const auto got = agent.expert_pi(s);
  EXPECT_TRUE(torch::equal(got.first, want.first));
  EXPECT_TRUE(torch::equal(got.second, want.second));
  // Each member learnt the map; so does the ensemble mean.
  EXPECT_NEAR(torch::tanh(got.first)[0][0].item<float>(), 0.6 * 0.2 - 0.3 * 0.7, 0.05);
  EXPECT_NEAR(torch::tanh(got.first)[0][1].item<float>(), 0.5 * -0.5, 0.05);
  // The agent acting as the expert takes the ensemble's mean action.
  agent.act_as_expert(true);
  const Eigen::VectorXd a = agent.act(Eigen::Vector3d(0.2, -0.5, 0.7), true);
  EXPECT_FLOAT_EQ(static_cast<float>(a[0]), torch::tanh(want.first)[0][0].item<float>());
}

TEST(ExpertEnsemble, TheActorIsFittedToTheEnsembleAndACheckpointRestoresEveryMember) {
  ReplayBuffer demos = linear_demos();
  Agent agent(small(3));
  agent.train_expert(demos.all(), 40, 64, 0.995);
  const Batch all = demos.all();
  const auto kl_to_expert = [&](Agent& a) {
    torch::NoGradGuard no_grad;
    const auto [mu_e, ls_e] = a.expert_pi(all.obs);
    const auto [mu, ls] = a.actor->forward(all.obs);
    return gaussian_kl(mu_e, ls_e, mu, ls).mean().item<double>();
  };
  const double before = kl_to_expert(agent);
  const double last = agent.actor_from_expert(all, 60, 64);
  const double after = kl_to_expert(agent);
  EXPECT_GT(last, 0.0);
  EXPECT_LT(after, 0.1 * before) << "KL before " << before << ", after " << after;
  EXPECT_LT(after, 0.05);

  Agent restored = saved_and_restored(agent, 3);
  torch::NoGradGuard no_grad;
  const torch::Tensor s = torch::tensor({-0.3f, 0.1f, 0.4f}).unsqueeze(0);
  EXPECT_TRUE(torch::equal(restored.expert_pi(s).first, agent.expert_pi(s).first));
  EXPECT_TRUE(torch::equal(restored.expert_pi(s).second, agent.expert_pi(s).second));
}

TEST(ExpertEnsemble, DistillingLeavesOneNetworkCloseToTheEnsembleAndACheckpointKeepsIt) {
  ReplayBuffer demos = linear_demos();
  Agent agent(small(3));
  agent.train_expert(demos.all(), 40, 64, 0.995);
  const Batch all = demos.all();
  torch::Tensor mu_e, ls_e;
  {
    torch::NoGradGuard no_grad;
    std::tie(mu_e, ls_e) = agent.expert_pi(all.obs);
  }
  const double last = agent.distil_expert(all, 60, 64);
  EXPECT_GT(last, 0.0);
  EXPECT_TRUE(agent.expert_more.empty());
  torch::NoGradGuard no_grad;
  const auto [mu, ls] = agent.expert_pi(all.obs);
  EXPECT_TRUE(torch::equal(mu, agent.expert->forward(all.obs).first));  // one network now
  EXPECT_LT(gaussian_kl(mu_e, ls_e, mu, ls).mean().item<double>(), 0.05);
  EXPECT_EQ(agent.distil_expert(all, 60, 64), 0.0);  // nothing left to distil

  // Saved after the distillation, restored into an agent configured for three members.
  Agent restored = saved_and_restored(agent, 3);
  EXPECT_TRUE(restored.expert_more.empty());
  EXPECT_TRUE(torch::equal(restored.expert_pi(all.obs).first, mu));
}

TEST(ExpertEnsemble, OneMemberActsAloneAndThenIsKeptAsTheWholeExpert) {
  // expert_select's two steps: each member acts alone for its validation episodes, then the
  // chosen one becomes π^E and the others go.
  ReplayBuffer demos = linear_demos();
  Agent agent(small(3));
  agent.train_expert(demos.all(), 40, 64, 0.995);
  const torch::Tensor s = torch::tensor({0.4f, 0.3f, -0.6f}).unsqueeze(0);
  auto guarded = std::make_unique<torch::NoGradGuard>();
  const auto ensemble = agent.expert_pi(s);
  const auto member2 = agent.expert_more[1]->forward(s);
  ASSERT_FALSE(torch::equal(ensemble.first, member2.first));
  agent.act_as_expert(true);
  Eigen::VectorXd alone;
  agent.with_expert_member(2, [&] {
    EXPECT_EQ(agent.expert_count(), 1);
    EXPECT_TRUE(torch::equal(agent.expert_pi(s).first, member2.first));
    alone = agent.act(Eigen::Vector3d(0.4, 0.3, -0.6), true);
  });
  EXPECT_FLOAT_EQ(static_cast<float>(alone[0]), torch::tanh(member2.first)[0][0].item<float>());
  // Afterwards the ensemble is as it was, member order included.
  EXPECT_EQ(agent.expert_count(), 3);
  EXPECT_TRUE(torch::equal(agent.expert_pi(s).first, ensemble.first));
  EXPECT_TRUE(torch::equal(agent.expert_more[1]->forward(s).first, member2.first));
  EXPECT_THROW(agent.with_expert_member(3, [] {}), lwm::Error);

  agent.keep_expert_member(2);
  EXPECT_EQ(agent.expert_count(), 1);
  EXPECT_TRUE(torch::equal(agent.expert_pi(s).first, member2.first));
  // It still learns (its own optimiser came with it), and a checkpoint keeps the one network.
  guarded.reset();
  EXPECT_LT(agent.expert_step(demos.all(), 0.995), 0.0);
  torch::NoGradGuard no_grad;
  Agent restored = saved_and_restored(agent, 3);
  EXPECT_EQ(restored.expert_count(), 1);
  EXPECT_TRUE(torch::equal(restored.expert_pi(s).first, agent.expert_pi(s).first));
}

TEST(ExpertEnsemble, TheMostSuccessfulMemberWinsThenTheShorterThenTheEarlier) {
  auto point = [](double success, double length) {
    lwm::LearningCurvePoint p;
    p.success_rate = success;
    p.mean_length = length;
    return p;
  };
  EXPECT_EQ(most_successful({}), -1);
  EXPECT_EQ(most_successful({point(0.2, 50)}), 0);
  EXPECT_EQ(most_successful({point(0.2, 50), point(0.7, 300), point(0.4, 40)}), 1);
  EXPECT_EQ(most_successful({point(0.7, 120), point(0.7, 90), point(0.7, 90)}), 1);
  EXPECT_EQ(most_successful({point(0.0, 500), point(0.0, 500)}), 0);
}
