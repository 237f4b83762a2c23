// The maths of learner/sac_dpo against independent references: the squashed-Gaussian density by
// finite differences of its CDF, the closed-form KL by Monte Carlo, Polyak averaging by hand, the
// sign of the entropy-coefficient gradient, TD targets through truncation, and BC on a known
// linear expert.
#include "point_task.hpp"
#include "sac_core.hpp"

#include <lwm/error.hpp>

#include <gtest/gtest.h>

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>

using namespace lwm::sac;

namespace {

torch::Tensor scalar64(double v) { return torch::full({1}, v, torch::kFloat64); }

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

}  // namespace

TEST(SquashedGaussian, DensityMatchesFiniteDifferencesOfTheCdf) {
  // a = tanh(u), u ~ N(μ, σ²): P(a ≤ y) = Φ((atanh y − μ)/σ); its derivative is the density.
  const double mu = 0.3, sigma = 0.7, h = 1e-6;
  for (double y = -0.995; y <= 0.995; y += 0.0125) {
    const double fd = (normal_cdf((std::atanh(y + h) - mu) / sigma) - normal_cdf((std::atanh(y - h) - mu) / sigma)) /
                      (2 * h);
    const double lp =
        squashed_log_prob(scalar64(std::atanh(y)), scalar64(mu), scalar64(std::log(sigma))).item<double>();
    EXPECT_NEAR(std::exp(lp), fd, 1e-5 * std::max(1.0, fd)) << "at a = " << y;
  }
}

TEST(SquashedGaussian, DensityIntegratesToOneOverTheOpenInterval) {
  const double mu = -0.8, sigma = 1.3;
  const long n = 400000;
  // Midpoint rule in a on (-1, 1); one row per grid point, a 1-D distribution each.
  const torch::Tensor y = (-1.0 + (torch::arange(n, torch::kFloat64) + 0.5) * (2.0 / n)).unsqueeze(1);
  const torch::Tensor lp = squashed_log_prob(torch::atanh(y), torch::full_like(y, mu), torch::full_like(y, std::log(sigma)));
  EXPECT_NEAR(torch::exp(lp).sum().item<double>() * 2.0 / n, 1.0, 1e-3);
}

TEST(SquashedGaussian, StableJacobianHoldsWhereTheEpsilonFormFails) {
  // log(1 − tanh²u) = −2 log cosh u, exactly −2(|u| − log 2 + log1p(e^{−2|u|})).
  for (double u : {-30.0, -12.0, -3.0, 0.0, 0.5, 4.0, 12.0, 30.0}) {
    const double exact = -2.0 * (std::abs(u) - std::log(2.0) + std::log1p(std::exp(-2.0 * std::abs(u))));
    const float got = log1m_tanh_sq(torch::full({1}, u, torch::kFloat32)).item<float>();
    EXPECT_NEAR(got, exact, 1e-5 * std::max(1.0, std::abs(exact))) << "u = " << u;
  }
  // The ε-form of several libraries saturates at log(1e-6) ≈ −13.8 in float32.
  const torch::Tensor u = torch::full({1}, 12.0f);
  const float eps_form = torch::log(1 - torch::tanh(u).pow(2) + 1e-6).item<float>();
  EXPECT_GT(std::abs(eps_form - log1m_tanh_sq(u).item<float>()), 5.0f);
}

TEST(GaussianKl, ClosedFormMatchesMonteCarlo) {
  auto gen = at::make_generator<at::CPUGeneratorImpl>(7);
  const auto opt = torch::TensorOptions().dtype(torch::kFloat64);
  const torch::Tensor mu_p = torch::tensor({0.2, -1.0, 0.5}, opt), ls_p = torch::tensor({-0.5, 0.1, -1.2}, opt);
  const torch::Tensor mu_q = torch::tensor({0.0, -0.4, 1.0}, opt), ls_q = torch::tensor({-0.2, 0.3, -0.7}, opt);
  const long n = 400000;
  const torch::Tensor u = mu_p + torch::exp(ls_p) * torch::randn({n, 3}, gen, opt);
  const torch::Tensor diff = gaussian_log_prob(u, mu_p, ls_p) - gaussian_log_prob(u, mu_q, ls_q);
  const double mc = diff.mean().item<double>();
  const double se = diff.std().item<double>() / std::sqrt(static_cast<double>(n));
  const double closed = gaussian_kl(mu_p, ls_p, mu_q, ls_q).item<double>();
  EXPECT_NEAR(mc, closed, 4 * se);
  EXPECT_GT(closed, 0.0);
  // After the shared tanh the tanh Jacobians cancel sample by sample: the same KL.
  const torch::Tensor squashed = squashed_log_prob(u, mu_p, ls_p) - squashed_log_prob(u, mu_q, ls_q);
  EXPECT_NEAR(squashed.mean().item<double>(), mc, 1e-9);
  EXPECT_NEAR(gaussian_kl(mu_p, ls_p, mu_p, ls_p).item<double>(), 0.0, 1e-12);
}

TEST(Polyak, MovesTargetTowardsSourceByTau) {
  torch::nn::Linear a(2, 3), b(2, 3);
  {
    torch::NoGradGuard g;
    for (auto& p : a->parameters()) p.fill_(1.0);
    for (auto& p : b->parameters()) p.fill_(5.0);
  }
  polyak_update(*a, *b, 0.25);
  for (auto& p : a->parameters()) EXPECT_TRUE(torch::allclose(p, torch::full_like(p, 2.0)));
  for (auto& p : b->parameters()) EXPECT_TRUE(torch::allclose(p, torch::full_like(p, 5.0)));  // untouched
  polyak_update(*a, *b, 1.0);
  for (auto& p : a->parameters()) EXPECT_TRUE(torch::equal(p, torch::full_like(p, 5.0)));
  torch::nn::Linear c(3, 3);
  EXPECT_THROW(polyak_update(*a, *c, 0.5), lwm::Error);
}

TEST(FlatAdam, StepsExactlyAsTorchAdamAndKeepsTheModulesParametersLive) {
  auto gen = at::make_generator<at::CPUGeneratorImpl>(3);
  torch::nn::Sequential a = make_mlp(5, 2, 16, 2), b = make_mlp(5, 2, 16, 2);
  init_mlp(a, gen);
  polyak_update(*b, *a, 1.0);
  torch::optim::Adam reference(a->parameters(), torch::optim::AdamOptions(1e-2));
  FlatAdam flat(b->parameters(), 1e-2);
  EXPECT_EQ(flat.flat().numel(), (5 * 16 + 16) + (16 * 16 + 16) + (16 * 2 + 2));
  const torch::Tensor x = torch::randn({32, 5}, gen), y = torch::randn({32, 2}, gen);
  for (int step = 0; step < 25; ++step) {
    reference.zero_grad();
    torch::mse_loss(a->forward(x), y).backward();
    reference.step();
    flat.zero_grad();
    torch::mse_loss(b->forward(x), y).backward();
    flat.step();
  }
  const auto pa = a->parameters(), pb = b->parameters();
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i])) << "parameter " << i;
  // The module's parameters are views of the flat tensor: a change through one is seen by the other.
  {
    torch::NoGradGuard g;
    flat.flat().zero_();
  }
  for (const auto& p : b->parameters()) EXPECT_EQ(p.abs().sum().item<double>(), 0.0);
}

TEST(EntropyCoefficient, RisesWhenEntropyIsBelowTargetAndFallsAbove) {
  const double target = -2.0;  // −dim A for two action dimensions
  for (double entropy : {-5.0, 1.0}) {
    torch::Tensor log_alpha = torch::zeros({1}).set_requires_grad(true);
    torch::optim::Adam opt({log_alpha}, torch::optim::AdamOptions(0.1));
    const torch::Tensor log_prob = torch::full({64}, -entropy);
    torch::Tensor loss = alpha_loss(log_alpha, log_prob, target);
    loss.backward();
    const double grad = log_alpha.grad().item<double>();
    opt.step();
    if (entropy < target) {
      EXPECT_LT(grad, 0.0);
      EXPECT_GT(log_alpha.item<double>(), 0.0) << "alpha must rise";
    } else {
      EXPECT_GT(grad, 0.0);
      EXPECT_LT(log_alpha.item<double>(), 0.0) << "alpha must fall";
    }
  }
}

TEST(EntropyCoefficient, AlphaMaxCapsARunaway) {
  // An entropy target no policy meets: α rises at every update, up to alpha_max when it is set.
  auto alpha_after = [](double alpha_max) {
    AgentConfig c;
    c.obs_dim = 4;
    c.act_dim = 2;
    c.hidden = 16;
    c.method = Method::Sac;
    c.alpha_init = 0.4;
    c.alpha_max = alpha_max;
    c.target_entropy = 100.0;
    c.lr = 0.05;
    c.seed = 5;
    Agent agent(c);
    ReplayBuffer buf(4, 2, 16);
    for (int i = 0; i < 16; ++i)
      buf.add(Eigen::VectorXd::Constant(4, 0.1 * i), Eigen::VectorXd::Zero(2), 1.0, Eigen::VectorXd::Zero(4), false);
    for (int k = 0; k < 30; ++k) agent.update(buf.all(), nullptr, 0.0, false);
    return agent.alpha();
  };
  EXPECT_GT(alpha_after(0.0), 0.6) << "uncapped, alpha runs away";
  EXPECT_NEAR(alpha_after(0.5), 0.5, 1e-5) << "capped at alpha_max";
}

namespace {

/// Sets the bias of the log σ half of a policy's last layer, so that σ sits at one of its bounds.
void set_log_std_bias(GaussianActor& policy, double bias) {
  torch::NoGradGuard no_grad;
  auto* last = policy->net->children().back()->as<torch::nn::Linear>();
  last->weight.narrow(0, policy->act_dim, policy->act_dim).zero_();
  last->bias.narrow(0, policy->act_dim, policy->act_dim).fill_(bias);
}

/// A small agent: 3-D observations, 2-D actions, 16 hidden units.
AgentConfig small_config(Method method, std::uint64_t seed) {
  AgentConfig c;
  c.obs_dim = 3;
  c.act_dim = 2;
  c.hidden = 16;
  c.method = method;
  c.seed = seed;
  return c;
}

/// log α after one update of a dpo agent (Gaussian entropy) whose actor's and expert's log σ
/// sit near a bound of their squash (log σ biases of ±6), with a fixed target `fixed_target`.
double log_alpha_after(bool expert_batch_target, double actor_bias, double expert_bias, double fixed_target) {
  AgentConfig c = small_config(Method::Dpo, 9);
  c.gaussian_entropy = true;
  c.expert_batch_target = expert_batch_target;
  c.target_entropy = fixed_target;
  Agent agent(c);
  set_log_std_bias(agent.actor, actor_bias);
  set_log_std_bias(agent.expert, expert_bias);
  ReplayBuffer buf(3, 2, 64);
  for (int i = 0; i < 64; ++i)
    buf.add(Eigen::VectorXd::Constant(3, 0.01 * i), Eigen::VectorXd::Zero(2), 1.0, Eigen::VectorXd::Zero(3), false);
  agent.update(buf.all(), nullptr, 1.0, false);
  return agent.log_alpha.item<double>();
}

}  // namespace

TEST(EntropyCoefficient, ExpertBatchTargetIsTheExpertsEntropyAtTheSampledStates) {
  // Actor wide (log σ near 2), expert narrow (near −2): the actor is above the expert's entropy,
  // so α falls, although the fixed target (100) alone would make it rise. And the reverse.
  EXPECT_GT(log_alpha_after(false, 6.0, -6.0, 100.0), 0.0);
  EXPECT_LT(log_alpha_after(true, 6.0, -6.0, 100.0), 0.0);
  EXPECT_LT(log_alpha_after(false, -6.0, 6.0, -100.0), 0.0);
  EXPECT_GT(log_alpha_after(true, -6.0, 6.0, -100.0), 0.0);
}

TEST(EntropyCoefficient, GaussianEntropyIgnoresTheSquashAndSquashedEntropyCountsIt) {
  // A saturated actor (|μ| large): its Gaussian entropy is Σ(log σ + ½ log 2πe) whatever μ is;
  // the squashed policy's is far lower (the tanh Jacobian), which is what makes α run away.
  for (bool gaussian : {true, false}) {
    AgentConfig c = small_config(Method::Sac, 4);
    c.gaussian_entropy = gaussian;
    c.target_entropy = -2;
    Agent agent(c);
    set_log_std_bias(agent.actor, 0.0);  // log σ at the middle of [−5, 2]
    {
      torch::NoGradGuard no_grad;
      auto* last = agent.actor->net->children().back()->as<torch::nn::Linear>();
      last->weight.narrow(0, 0, 2).zero_();
      last->bias.narrow(0, 0, 2).fill_(8.0);  // μ = 8: tanh saturated
    }
    ReplayBuffer buf(3, 2, 256);
    for (int i = 0; i < 256; ++i)
      buf.add(Eigen::VectorXd::Constant(3, 0.001 * i), Eigen::VectorXd::Zero(2), 1.0, Eigen::VectorXd::Zero(3), false);
    const double log_std = -5.0 + 0.5 * 7.0 * (std::tanh(0.0) + 1.0);
    const double gaussian_entropy = 2 * (log_std + 0.5 * std::log(2 * M_PI * M_E));
    const double entropy = agent.update(buf.all(), nullptr, 0.0, false).entropy;
    if (gaussian) EXPECT_NEAR(entropy, gaussian_entropy, 0.25);
    else EXPECT_LT(entropy, gaussian_entropy - 20.0);  // log(1 − tanh²8) ≈ −14.6 per dimension
  }
}

TEST(TdTarget, WithoutTheEntropyBackupTargetsDoNotDependOnAlpha) {
  auto target = [](bool backup, double alpha) {
    AgentConfig c = small_config(Method::Dpo, 3);
    c.alpha_init = alpha;
    c.backup_entropy = backup;
    Agent agent(c);
    ReplayBuffer buf(3, 2, 8);
    buf.add(Eigen::VectorXd::Constant(3, 0.1), Eigen::VectorXd::Zero(2), 2.0, Eigen::VectorXd::Constant(3, 0.7), false);
    return static_cast<double>(agent.td_targets(buf.all())[0].item<float>());
  };
  const double plain = target(false, 0.1);
  EXPECT_EQ(plain, target(false, 10.0));
  // With the backup the target is plain − γ·α·log π(a'|s'), the same sample for both α: linear in α.
  const double bonus_small = target(true, 0.1) - plain, bonus_large = target(true, 10.0) - plain;
  EXPECT_NE(bonus_small, 0.0);
  EXPECT_NEAR(bonus_large, 100.0 * bonus_small, 1e-3 * std::abs(bonus_large) + 1e-4);
}

TEST(TdTarget, BootstrapsThroughTruncationNotThroughTermination) {
  const torch::Tensor r = torch::tensor({1.0f, 1.0f, 1.0f});
  const torch::Tensor nb = torch::tensor({0.0f, 1.0f, 0.0f});
  const torch::Tensor v = torch::tensor({10.0f, 10.0f, -4.0f});
  const torch::Tensor y = td_target(r, nb, v, 0.9);
  EXPECT_FLOAT_EQ(y[0].item<float>(), 10.0f);
  EXPECT_FLOAT_EQ(y[1].item<float>(), 1.0f);
  EXPECT_FLOAT_EQ(y[2].item<float>(), 1.0f - 3.6f);

  lwm::Transition t;
  t.truncated = true;  // the horizon cut it: the state still has a future
  EXPECT_TRUE(bootstraps(t, false));
  t.truncated = false;
  t.terminated = true;  // the task ended (or the physics failed)
  EXPECT_FALSE(bootstraps(t, false));
  t.success = true;  // ended by the success rule: the task would go on
  EXPECT_TRUE(bootstraps(t, false));
  EXPECT_FALSE(bootstraps(t, true));
  t.truncated = true;
  t.terminated = false;
  t.success = false;
  EXPECT_TRUE(bootstraps(t, true));
}

TEST(TdTarget, AgentTargetsIgnoreNextStatesExactlyWhereTheyMayNot) {
  AgentConfig c;
  c.obs_dim = 4;
  c.act_dim = 2;
  c.hidden = 16;
  c.target_entropy = -2;
  c.seed = 3;
  Agent agent(c);
  ReplayBuffer buf(4, 2, 8);
  const Eigen::VectorXd o = Eigen::VectorXd::Constant(4, 0.1), n = Eigen::VectorXd::Constant(4, 0.7);
  buf.add(o, Eigen::VectorXd::Zero(2), 2.0, n, true);   // terminated
  buf.add(o, Eigen::VectorXd::Zero(2), 2.0, n, false);  // truncated: bootstraps
  const Batch b = buf.all();
  const torch::Tensor y = agent.td_targets(b);
  EXPECT_EQ(y[0].item<float>(), 2.0f);
  EXPECT_NE(y[1].item<float>(), 2.0f);
  // Moving the next state changes the bootstrapped target only.
  Batch moved = b;
  moved.next_obs = b.next_obs * -3.0;
  const torch::Tensor y2 = agent.td_targets(moved);
  EXPECT_EQ(y2[0].item<float>(), 2.0f);
  EXPECT_NE(y2[1].item<float>(), y[1].item<float>());
}

TEST(ReplayBuffer, RingOverwritesOldestAndSamplesOnlyStoredRows) {
  ReplayBuffer buf(1, 1, 3);
  for (int i = 0; i < 5; ++i)
    buf.add(Eigen::VectorXd::Constant(1, i), Eigen::VectorXd::Constant(1, 2.0), i, Eigen::VectorXd::Constant(1, i), false);
  EXPECT_EQ(buf.size(), 3);
  auto gen = at::make_generator<at::CPUGeneratorImpl>(1);
  const Batch b = buf.sample(200, gen);
  EXPECT_GE(b.reward.min().item<float>(), 2.0f);  // rows 0 and 1 were overwritten
  EXPECT_EQ(b.act.max().item<float>(), 1.0f);     // actions are clipped as the task clips them
}

TEST(BehaviourCloning, FitsALinearExpert) {
  // Demonstrations from a = 0.5·W s (inside the action box); the expert must reproduce them on
  // states it has not seen, with a small σ: by likelihood (the paper's BC), and with bc_loss
  // squared-error (the mean by squared error, σ by likelihood with the mean held).
  for (const bool squared : {false, true}) {
  SCOPED_TRACE(squared ? "squared error" : "likelihood");
  const int od = 3, ad = 2;
  Eigen::MatrixXd W(ad, od);
  W << 0.8, -0.4, 0.3, -0.2, 0.9, -0.7;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto state = [&] {
    Eigen::VectorXd s(od);
    for (int i = 0; i < od; ++i) s[i] = u(rng);
    return s;
  };
  ReplayBuffer demos(od, ad, 2000);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::VectorXd s = state();
    demos.add(s, 0.5 * W * s, 0.0, s, false);
  }
  AgentConfig c;
  c.obs_dim = od;
  c.act_dim = ad;
  c.hidden = 64;
  c.lr = 1e-3;
  c.expert_log_std_min = -5.0;  // let σ go as low as the data allows
  c.seed = 5;
  c.bc_squared_error = squared;
  Agent agent(c);
  const double nll = agent.train_expert(demos.all(), 60, 128, 0.995);
  EXPECT_LT(nll, -2.0) << "the expert's likelihood of the demonstrations stayed low";
  double se = 0, sigma = 0;
  const int m = 500;
  for (int i = 0; i < m; ++i) {
    const Eigen::VectorXd s = state();
    torch::NoGradGuard g;
    auto [mu, log_std] = agent.expert->forward(to_tensor(s).unsqueeze(0));
    const torch::Tensor a = torch::tanh(mu).squeeze(0).to(torch::kFloat64);
    const Eigen::VectorXd want = 0.5 * W * s;
    for (int k = 0; k < ad; ++k) se += std::pow(a[k].item<double>() - want[k], 2);
    sigma += torch::exp(log_std).mean().item<double>();
  }
  EXPECT_LT(se / (m * ad), 1e-3);
  EXPECT_LT(sigma / m, 0.1);
  // The actor can start as the expert, exactly.
  EXPECT_EQ(agent.actor_from_expert(demos.all(), 10, 128), 0.0);  // one network: copied, not fitted
  const torch::Tensor s = to_tensor(state()).unsqueeze(0);
  EXPECT_TRUE(torch::equal(agent.actor->forward(s).first, agent.expert->forward(s).first));
  }
}

TEST(BehaviourCloning, WeightDecayShrinksTheExpert) {
  // The same data and seed, with and without a decoupled weight decay: the decayed expert ends
  // with a smaller weight norm, and a decay of 1/lr zeroes the parameters after each step.
  ReplayBuffer demos(3, 2, 500);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    Eigen::VectorXd s(3);
    for (int k = 0; k < 3; ++k) s[k] = u(rng);
    demos.add(s, Eigen::Vector2d(0.6 * s[0] - 0.3 * s[2], 0.5 * s[1]), 0.0, s, false);
  }
  auto norm_after = [&](double weight_decay) {
    AgentConfig c;
    c.obs_dim = 3;
    c.act_dim = 2;
    c.hidden = 32;
    c.lr = 1e-3;
    c.seed = 4;
    Agent agent(c);
    agent.train_expert(demos.all(), 20, 100, 0.995, weight_decay);
    double sq = 0;
    for (const auto& t : agent.expert->parameters()) sq += t.pow(2).sum().item<double>();
    return std::sqrt(sq);
  };
  const double plain = norm_after(0.0);
  EXPECT_LT(norm_after(50.0), 0.9 * plain);
  EXPECT_LT(norm_after(1.0 / 1e-3), 1e-6);
}

TEST(Ibrl, SelectsRowByRowWhicheverProposalHasTheHigherValue) {
  const torch::Tensor a = torch::tensor({{0.1f, 0.2f}, {0.3f, 0.4f}, {0.5f, 0.6f}});
  const torch::Tensor b = torch::tensor({{-0.1f, -0.2f}, {-0.3f, -0.4f}, {-0.5f, -0.6f}});
  const torch::Tensor chosen = select_higher(a, torch::tensor({1.0f, 0.0f, 2.0f}), b, torch::tensor({0.5f, 3.0f, 2.0f}));
  EXPECT_TRUE(torch::equal(chosen[0], a[0]));
  EXPECT_TRUE(torch::equal(chosen[1], b[1]));
  EXPECT_TRUE(torch::equal(chosen[2], a[2])) << "a tie keeps the first proposal";
}

TEST(Ibrl, BootstrapsFromTheHigherOfTheActorsAndTheExpertsValueAndActsTheSameWay) {
  AgentConfig c = small_config(Method::Dpo, 5);
  c.backup_entropy = false;
  Agent plain(c);
  c.ibrl = true;
  Agent ibrl(c);  // the same seed: the same initial networks
  ReplayBuffer buf(3, 2, 64);
  for (int i = 0; i < 64; ++i)
    buf.add(Eigen::VectorXd::Constant(3, 0.02 * i), Eigen::VectorXd::Zero(2), 0.5, Eigen::VectorXd::Constant(3, -0.03 * i),
            false);
  const Batch b = buf.all();
  const torch::Tensor y_plain = plain.td_targets(b), y_ibrl = ibrl.td_targets(b);
  torch::NoGradGuard no_grad;
  const torch::Tensor v_expert = ibrl.critic_target->min_q(b.next_obs, torch::tanh(ibrl.expert->forward(b.next_obs).first));
  const torch::Tensor y_expert = 0.5 + c.gamma * v_expert;
  // Each IBRL target is the larger of the actor's (the plain agent drew the same sample) and the expert's.
  EXPECT_TRUE(torch::allclose(y_ibrl, torch::max(y_plain, y_expert), 1e-6, 1e-6));
  EXPECT_TRUE((y_ibrl >= y_plain - 1e-6).all().item<bool>());
  EXPECT_GT((y_ibrl > y_plain + 1e-6).sum().item<long>(), 0) << "the expert wins somewhere at random weights";

  // Acting: the deterministic action is whichever of tanh(μ) and tanh(μ_E) the critic values higher.
  for (int i = 0; i < 8; ++i) {
    const Eigen::VectorXd obs = Eigen::VectorXd::Constant(3, 0.2 * i - 0.7);
    const torch::Tensor x = to_tensor(obs).unsqueeze(0);
    const torch::Tensor a_actor = torch::tanh(ibrl.actor->forward(x).first), a_expert = torch::tanh(ibrl.expert->forward(x).first);
    const bool expert_wins = ibrl.critic->min_q(x, a_expert).item<float>() > ibrl.critic->min_q(x, a_actor).item<float>();
    const torch::Tensor want = (expert_wins ? a_expert : a_actor).squeeze(0);
    const Eigen::VectorXd got = ibrl.act(obs, true);
    for (int k = 0; k < 2; ++k) EXPECT_FLOAT_EQ(static_cast<float>(got[k]), want[k].item<float>()) << i;
  }
}

TEST(CriticNorm, HiddenLayersAreNormalisedPerSample) {
  torch::nn::Sequential net = make_mlp(5, 1, 32, 2, true);
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(3);
  init_mlp(net, gen);
  int norms = 0;
  for (const auto& m : net->children()) norms += m->as<torch::nn::LayerNorm>() != nullptr ? 1 : 0;
  EXPECT_EQ(norms, 2);
  // The first hidden layer's output, before its ReLU, has mean 0 and variance 1 in every row,
  // whatever the input's scale: a critic's hidden features cannot grow with the inputs.
  torch::NoGradGuard no_grad;
  const torch::Tensor x = 1000.0 * torch::randn({4, 5}, gen);
  torch::Tensor h = net->ptr(0)->as<torch::nn::Linear>()->forward(x);
  h = net->ptr(1)->as<torch::nn::LayerNorm>()->forward(h);
  EXPECT_TRUE(torch::allclose(h.mean(-1), torch::zeros({4}), 1e-4, 1e-4));
  EXPECT_TRUE(torch::allclose(h.var(-1, false), torch::ones({4}), 1e-3, 1e-3));
  TwinCritic critic(3, 2, 16, 2, true);
  EXPECT_EQ(critic->q1->size(), 7u) << "Linear, LayerNorm, ReLU twice, then the output Linear";
}

TEST(SymmetricSampling, TheDemonstrationsShareOfEveryBatchIsExact) {
  ReplayBuffer replay(3, 2, 100), demos(3, 2, 10);
  for (int i = 0; i < 100; ++i)
    replay.add(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2), 1.0, Eigen::VectorXd::Zero(3), false);
  for (int i = 0; i < 10; ++i)
    demos.add(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2), -1.0, Eigen::VectorXd::Zero(3), false);
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(1);
  for (double ratio : {0.0, 0.25, 0.5}) {
    const Batch b = mixed_sample(replay, demos, 64, ratio, gen);
    ASSERT_EQ(b.size(), 64);
    const long k = std::lround(ratio * 64);
    EXPECT_TRUE((b.reward.narrow(0, 0, k) == -1.0f).all().item<bool>()) << ratio;
    EXPECT_TRUE((b.reward.narrow(0, k, 64 - k) == 1.0f).all().item<bool>()) << ratio;
  }
  const ReplayBuffer empty(3, 2, 1);
  EXPECT_TRUE((mixed_sample(replay, empty, 16, 0.5, gen).reward == 1.0f).all().item<bool>()) << "no demonstrations";
}
