// The agent of learner/sac_dpo (sac_core.hpp): behaviour cloning of the expert, SAC updates with
// the method's regulariser, IBRL's choice, acting, and its checkpoint state.
#include "sac_core.hpp"

#include <lwm/error.hpp>

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>

namespace lwm::sac {

namespace {

constexpr double kHalfLog2Pi = 0.91893853320467274178;

}  // namespace

Method parse_method(const std::string& name) {
  if (name == "sac") return Method::Sac;
  if (name == "dpo") return Method::Dpo;
  if (name == "bc") return Method::Bc;
  throw Error("learner/sac_dpo: method '" + name + "' is not one of sac, dpo, bc");
}

std::string method_name(Method m) {
  switch (m) {
    case Method::Sac: return "sac";
    case Method::Dpo: return "dpo";
    case Method::Bc: return "bc";
  }
  return "?";
}

Agent::Agent(const AgentConfig& c) : gen(at::make_generator<at::CPUGeneratorImpl>(c.seed)), config_(c) {
  actor = GaussianActor(c.obs_dim, c.act_dim, c.hidden, c.layers, c.log_std_min, c.log_std_max);
  if (c.expert_chunk < 1) throw Error("an expert predicts at least one action");
  const int expert_out = c.act_dim * c.expert_chunk;  // a chunked expert predicts expert_chunk actions
  expert = GaussianActor(c.obs_dim, expert_out, c.hidden, c.layers, c.expert_log_std_min, c.log_std_max);
  critic = TwinCritic(c.obs_dim, c.act_dim, c.hidden, c.layers, c.critic_norm);
  critic_target = TwinCritic(c.obs_dim, c.act_dim, c.hidden, c.layers, c.critic_norm);
  init_mlp(actor->net, gen);
  init_mlp(expert->net, gen);
  init_mlp(critic->q1, gen);
  init_mlp(critic->q2, gen);
  polyak_update(*critic_target, *critic, 1.0);
  for (auto& p : critic_target->parameters()) p.set_requires_grad(false);
  critic_target_flat_ = flatten_parameters(critic_target->parameters());
  log_alpha = torch::full({1}, std::log(c.alpha_init)).set_requires_grad(true);
  actor_opt_ = std::make_unique<FlatAdam>(actor->parameters(), c.lr);
  critic_opt_ = std::make_unique<FlatAdam>(critic->parameters(), c.lr);
  alpha_opt_ = std::make_unique<FlatAdam>(std::vector<torch::Tensor>{log_alpha}, c.lr);
  expert_opt_ = std::make_unique<FlatAdam>(expert->parameters(), c.lr);
  // After every other draw, so that one member starts exactly as a lone expert did.
  for (int k = 1; k < c.expert_members; ++k) {
    expert_more.emplace_back(c.obs_dim, expert_out, c.hidden, c.layers, c.expert_log_std_min, c.log_std_max);
    init_mlp(expert_more.back()->net, gen);
    expert_more_opts_.push_back(std::make_unique<FlatAdam>(expert_more.back()->parameters(), c.lr));
  }
}

std::pair<torch::Tensor, torch::Tensor> Agent::expert_chunk_pi(const torch::Tensor& obs) {
  if (expert_more.empty()) return expert->forward(obs);
  std::vector<std::pair<torch::Tensor, torch::Tensor>> members{expert->forward(obs)};
  for (auto& m : expert_more) members.push_back(m->forward(obs));
  return ensemble_gaussian(members, config_.log_std_max);  // per dimension: its first action is the members' first
}

std::pair<torch::Tensor, torch::Tensor> Agent::expert_pi(const torch::Tensor& obs) {
  auto pi = expert_chunk_pi(obs);
  if (config_.expert_chunk == 1) return pi;
  return {pi.first.narrow(-1, 0, config_.act_dim), pi.second.narrow(-1, 0, config_.act_dim)};
}

torch::Tensor Agent::chunk_action(const torch::Tensor& a, ChunkMemory* memory, long t) const {
  if (config_.expert_chunk == 1) return a;
  if (memory == nullptr) return a.narrow(-1, 0, config_.act_dim);
  if (memory->chunk() != config_.expert_chunk) throw Error("the episode's chunk memory does not fit the expert");
  return memory->next(t, a.reshape({config_.expert_chunk, config_.act_dim})).unsqueeze(0);
}

torch::Tensor Agent::expert_proposal(const torch::Tensor& x, ChunkMemory* memory, long t) {
  return chunk_action(torch::tanh(expert_chunk_pi(x).first), memory, t);
}

void Agent::remember_expert(const Eigen::VectorXd& obs, long t, ChunkMemory& memory) {
  torch::NoGradGuard no_grad;
  expert_proposal(to_tensor(obs).unsqueeze(0), &memory, t);
}

double Agent::alpha() const { return std::exp(log_alpha.item<float>()); }

double Agent::train_expert(const Batch& demos, int epochs, int batch, double action_clip, double weight_decay,
                           const ChunkTargets* chunks) {
  if (demos.size() == 0 || epochs <= 0) return 0.0;
  if ((config_.expert_chunk > 1) != (chunks != nullptr) ||
      (chunks != nullptr && chunks->act.size(1) != static_cast<long>(config_.expert_chunk) * config_.act_dim))
    throw Error("a chunked expert needs chunk targets of its chunk, and only it");
  const torch::Tensor target_u = atanh_clipped(chunks != nullptr ? chunks->act : demos.act, action_clip);
  const torch::Tensor mask = chunks != nullptr ? chunks->mask : torch::Tensor();
  double sum = fit_member(*expert, *expert_opt_, demos.obs, target_u, epochs, batch, weight_decay, mask);
  for (std::size_t k = 0; k < expert_more.size(); ++k)
    sum += fit_member(*expert_more[k], *expert_more_opts_[k], demos.obs, target_u, epochs, batch, weight_decay, mask);
  return sum / static_cast<double>(1 + expert_more.size());
}

double Agent::fit_member(GaussianActorImpl& net, FlatAdam& opt, const torch::Tensor& obs, const torch::Tensor& target_u,
                         int epochs, int batch, double weight_decay, const torch::Tensor& mask) {
  const long n = obs.size(0);
  double last = 0.0;
  for (int e = 0; e < epochs; ++e) {
    const torch::Tensor perm = torch::randperm(n, gen, torch::kLong);
    double sum = 0.0;
    long seen = 0;
    for (long start = 0; start < n; start += batch) {
      const long len = std::min<long>(batch, n - start);
      const torch::Tensor idx = perm.narrow(0, start, len);
      auto [mu, log_std] = net.forward(obs.index_select(0, idx));
      const torch::Tensor u = target_u.index_select(0, idx);
      torch::Tensor nll, loss;
      if (!mask.defined() && !config_.bc_squared_error) {
        loss = nll = -gaussian_log_prob(u, mu, log_std).mean();
      } else {  // per chunk step, over the steps that exist
        const long h = mask.defined() ? mask.size(1) : 1;
        const torch::Tensor m = mask.defined() ? mask.index_select(0, idx) : torch::ones({len, 1});
        const auto steps = [&](const torch::Tensor& x) { return x.reshape({len, h, -1}); };
        const auto masked_mean = [&](const torch::Tensor& x) { return (x * m).sum() / m.sum(); };
        // With the squared error the mean is fitted in the action box and σ alone by likelihood.
        const torch::Tensor mean = config_.bc_squared_error ? mu.detach() : mu;
        loss = nll = -masked_mean(gaussian_log_prob(steps(u), steps(mean), steps(log_std)));
        if (config_.bc_squared_error)
          loss = nll + masked_mean((torch::tanh(steps(mu)) - torch::tanh(steps(u))).pow(2).sum(-1));
      }
      opt.zero_grad();
      loss.backward();
      opt.step();
      if (weight_decay > 0) {
        torch::NoGradGuard no_grad;
        torch::Tensor flat = opt.flat();
        flat.mul_(1.0 - config_.lr * weight_decay);
      }
      sum += nll.item<double>() * static_cast<double>(len);
      seen += len;
    }
    last = sum / static_cast<double>(seen);
  }
  return last;
}

double Agent::expert_step(const Batch& labelled, double action_clip) {
  const torch::Tensor target_u = atanh_clipped(labelled.act, action_clip);
  double sum = 0.0;
  for (std::size_t k = 0; k <= expert_more.size(); ++k) {
    GaussianActorImpl& net = k == 0 ? *expert : *expert_more[k - 1];
    FlatAdam& opt = k == 0 ? *expert_opt_ : *expert_more_opts_[k - 1];
    auto [mu, log_std] = net.forward(labelled.obs);
    const torch::Tensor nll = -gaussian_log_prob(target_u, mu, log_std).mean();
    opt.zero_grad();
    nll.backward();
    opt.step();
    sum += nll.item<double>();
  }
  return sum / static_cast<double>(1 + expert_more.size());
}

double Agent::expert_entropy(const torch::Tensor& obs, int samples) {
  torch::NoGradGuard no_grad;
  double sum = 0;
  const auto [mu, log_std] = expert_pi(obs);
  for (int i = 0; i < samples; ++i) sum -= entropy_log_prob(sample_gaussian(mu, log_std, gen)).mean().item<double>();
  return sum / samples;
}

void Agent::set_obs_normaliser(const torch::Tensor& obs, const torch::Tensor& std_floor) {
  torch::NoGradGuard no_grad;
  const torch::Tensor mean = obs.mean(0);
  const torch::Tensor scale = 1.0 / torch::max(obs.std(0, /*unbiased=*/false), std_floor.to(obs.dtype()));
  for (auto* m : {&actor->obs_mean, &expert->obs_mean, &critic->obs_mean, &critic_target->obs_mean}) m->copy_(mean);
  for (auto* s : {&actor->obs_scale, &expert->obs_scale, &critic->obs_scale, &critic_target->obs_scale}) s->copy_(scale);
  for (auto& m : expert_more) {
    m->obs_mean.copy_(mean);
    m->obs_scale.copy_(scale);
  }
}

double Agent::fit_to_expert(GaussianActorImpl& net, FlatAdam& opt, const Batch& demos, int epochs, int batch) {
  const long n = demos.size();
  torch::Tensor mu_e, log_std_e;
  {
    torch::NoGradGuard no_grad;
    std::tie(mu_e, log_std_e) = expert_pi(demos.obs);
  }
  double last = 0.0;
  for (int e = 0; e < epochs && n > 0; ++e) {
    const torch::Tensor perm = torch::randperm(n, gen, torch::kLong);
    double sum = 0.0;
    for (long start = 0; start < n; start += batch) {
      const torch::Tensor idx = perm.narrow(0, start, std::min<long>(batch, n - start));
      auto [mu, log_std] = net.forward(demos.obs.index_select(0, idx));
      const torch::Tensor kl = gaussian_kl(mu_e.index_select(0, idx), log_std_e.index_select(0, idx), mu, log_std).mean();
      opt.zero_grad();
      kl.backward();
      opt.step();
      sum += kl.item<double>() * static_cast<double>(idx.size(0));
    }
    last = sum / static_cast<double>(n);
  }
  return last;
}

double Agent::actor_from_expert(const Batch& demos, int epochs, int batch) {
  if (expert_more.empty()) {
    torch::NoGradGuard no_grad;
    const auto src = expert->parameters();
    const auto dst = actor->parameters();
    const long a = config_.act_dim, out = static_cast<long>(config_.act_dim) * config_.expert_chunk;
    for (std::size_t i = 0; i < dst.size(); ++i) {
      if (dst[i].sizes() == src[i].sizes()) {
        dst[i].copy_(src[i]);
        continue;
      }
      // A chunked expert's output layer: its first action's μ rows and raw log σ rows.
      dst[i].narrow(0, 0, a).copy_(src[i].narrow(0, 0, a));
      dst[i].narrow(0, a, a).copy_(src[i].narrow(0, out, a));
    }
    return 0.0;
  }
  const double kl = fit_to_expert(*actor, *actor_opt_, demos, epochs, batch);
  actor_opt_ = std::make_unique<FlatAdam>(actor->parameters(), config_.lr);  // SAC starts with fresh moments
  return kl;
}

double Agent::distil_expert(const Batch& demos, int epochs, int batch) {
  if (expert_more.empty()) return 0.0;
  const double kl = fit_to_expert(*expert, *expert_opt_, demos, epochs, batch);
  expert_more.clear();
  expert_more_opts_.clear();
  expert_opt_ = std::make_unique<FlatAdam>(expert->parameters(), config_.lr);
  return kl;
}

void Agent::with_expert_member(int k, const std::function<void()>& f) {
  if (k < 0 || k >= expert_count()) throw Error("no expert member " + std::to_string(k));
  if (k > 0) std::swap(expert, expert_more[static_cast<std::size_t>(k - 1)]);
  std::vector<GaussianActor> others = std::move(expert_more);
  expert_more.clear();
  auto restore = [&] {
    expert_more = std::move(others);
    if (k > 0) std::swap(expert, expert_more[static_cast<std::size_t>(k - 1)]);
  };
  try {
    f();
  } catch (...) {
    restore();
    throw;
  }
  restore();
}

void Agent::keep_expert_member(int k) {
  if (k < 0 || k >= expert_count()) throw Error("no expert member " + std::to_string(k));
  if (k > 0) {
    std::swap(expert, expert_more[static_cast<std::size_t>(k - 1)]);
    std::swap(expert_opt_, expert_more_opts_[static_cast<std::size_t>(k - 1)]);
  }
  expert_more.clear();
  expert_more_opts_.clear();
}

torch::Tensor Agent::entropy_log_prob(const PolicySample& pi) const {
  return config_.gaussian_entropy ? gaussian_log_prob(pi.u, pi.mu, pi.log_std) : pi.log_prob;
}

torch::Tensor Agent::td_targets(const Batch& b) {
  torch::NoGradGuard no_grad;
  const PolicySample next = sample_policy(actor, b.next_obs, gen);
  torch::Tensor v = critic_target->min_q(b.next_obs, next.action);
  if (config_.backup_entropy) v = v - log_alpha.exp() * entropy_log_prob(next);
  if (config_.ibrl) {
    // IBRL: bootstrap from whichever proposal the target critic values higher.
    const torch::Tensor v_expert = critic_target->min_q(b.next_obs, torch::tanh(expert_pi(b.next_obs).first));
    v = torch::max(v, v_expert);
  }
  return td_target(b.reward, b.no_bootstrap, v, config_.gamma);
}

double Agent::critic_step(const Batch& b) {
  const torch::Tensor y = td_targets(b);
  auto [q1, q2] = critic->forward(b.obs, b.act);
  const torch::Tensor loss = torch::mse_loss(q1, y) + torch::mse_loss(q2, y);
  critic_opt_->zero_grad();
  loss.backward();
  critic_opt_->step();
  return loss.item<double>();
}

torch::Tensor Agent::regulariser(const Batch& b, const Batch* demos, const PolicySample& pi,
                                 const std::pair<torch::Tensor, torch::Tensor>& pi_e, bool gated, double& active) {
  active = 1.0;
  if (config_.method == Method::Dpo) {
    const auto& [mu_e, log_std_e] = pi_e;
    torch::Tensor mask;
    {
      torch::NoGradGuard no_grad;
      if (gated) {
        // On where the critic prefers the expert's mean action to the actor's (a Q-filter).
        mask = (critic->min_q(b.obs, torch::tanh(mu_e)) >= critic->min_q(b.obs, torch::tanh(pi.mu.detach())))
                   .to(torch::kFloat32);
        active = mask.mean().item<double>();
      }
    }
    const torch::Tensor kl = gaussian_kl(pi.mu, pi.log_std, mu_e, log_std_e);
    return gated ? (mask * kl).mean() : kl.mean();
  }
  if (config_.method == Method::Bc && demos != nullptr && demos->size() > 0) {
    auto [mu_d, log_std_d] = actor->forward(demos->obs);
    const torch::Tensor pred = torch::tanh(mu_d);
    const torch::Tensor se = (pred - demos->act).pow(2).sum(-1);
    if (!gated) return se.mean();
    torch::Tensor mask;
    {
      torch::NoGradGuard no_grad;
      mask = (critic->min_q(demos->obs, demos->act) >= critic->min_q(demos->obs, pred.detach())).to(torch::kFloat32);
      active = mask.mean().item<double>();
    }
    return (mask * se).mean();
  }
  return torch::zeros({}, torch::kFloat32);
}

UpdateStats Agent::update(const Batch& b, const Batch* demos, double reg_weight, bool gated) {
  UpdateStats st;
  st.critic_loss = critic_step(b);

  for (auto& p : critic->parameters()) p.set_requires_grad(false);
  const PolicySample pi = sample_policy(actor, b.obs, gen);
  const torch::Tensor q = critic->min_q(b.obs, pi.action);
  const torch::Tensor alpha = log_alpha.exp().detach();
  const torch::Tensor log_prob = entropy_log_prob(pi);
  torch::Tensor loss = (alpha * log_prob - q).mean();
  std::pair<torch::Tensor, torch::Tensor> pi_e;
  if (config_.method == Method::Dpo) {
    torch::NoGradGuard no_grad;
    pi_e = expert_pi(b.obs);
  }
  if (config_.method != Method::Sac) {
    double active = 1.0;
    const torch::Tensor reg = regulariser(b, demos, pi, pi_e, gated, active);
    st.reg = reg.item<double>();
    st.reg_active = active;
    if (gated && active > 0) st.reg /= active;  // the mean over the samples that were let through
    if (reg_weight > 0) loss = loss + reg_weight * reg;
  }
  actor_opt_->zero_grad();
  loss.backward();
  actor_opt_->step();
  for (auto& p : critic->parameters()) p.set_requires_grad(true);

  torch::Tensor a_loss;
  if (config_.expert_batch_target && config_.method == Method::Dpo) {
    torch::Tensor expert_log_prob;
    {
      torch::NoGradGuard no_grad;
      const auto& [mu_e, log_std_e] = pi_e;
      // Gaussian: the expert's entropy in closed form; squashed: one sample of it.
      expert_log_prob = config_.gaussian_entropy
                            ? -(log_std_e + (0.5 + kHalfLog2Pi)).sum(-1)
                            : squashed_log_prob(mu_e + torch::exp(log_std_e) * torch::randn(mu_e.sizes(), gen), mu_e,
                                                log_std_e);
    }
    a_loss = -(log_alpha * (log_prob.detach() - expert_log_prob)).mean();
  } else {
    a_loss = alpha_loss(log_alpha, log_prob.detach(), config_.target_entropy);
  }
  alpha_opt_->zero_grad();
  a_loss.backward();
  alpha_opt_->step();
  if (config_.alpha_max > 0) {
    torch::NoGradGuard no_grad;
    log_alpha.clamp_max_(std::log(config_.alpha_max));
  }

  polyak_update(critic_target_flat_, critic_opt_->flat(), config_.tau);

  st.actor_loss = loss.item<double>();
  st.alpha = alpha.item<double>();
  st.entropy = -log_prob.mean().item<double>();
  st.q = q.mean().item<double>();
  return st;
}

Eigen::VectorXd Agent::act(const Eigen::VectorXd& obs, bool deterministic, at::Generator* draws, ChunkMemory* memory,
                           long t) {
  torch::NoGradGuard no_grad;
  const torch::Tensor x = to_tensor(obs).unsqueeze(0);
  auto [mu, log_std] = expert_acts_ ? expert_chunk_pi(x) : actor->forward(x);
  torch::Tensor a = deterministic ? torch::tanh(mu)
                                  : torch::tanh(mu + torch::exp(log_std) * torch::randn(mu.sizes(), draws != nullptr ? *draws : gen, mu.options()));
  if (expert_acts_) a = chunk_action(a, memory, t);
  if (config_.ibrl && !expert_acts_) {
    const torch::Tensor a_expert = expert_proposal(x, memory, t);
    a = select_higher(a, critic->min_q(x, a), a_expert, critic->min_q(x, a_expert));
  }
  a = a.squeeze(0).contiguous();
  Eigen::VectorXd out(a.size(0));
  const float* p = a.data_ptr<float>();
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = p[i];
  return out;
}

void Agent::save(torch::serialize::OutputArchive& ar) {
  auto module = [&](const char* key, torch::nn::Module& m) {
    torch::serialize::OutputArchive sub;
    m.save(sub);
    ar.write(key, sub);
  };
  auto optimizer = [&](const char* key, const FlatAdam& o) {
    torch::serialize::OutputArchive sub;
    o.save(sub);
    ar.write(key, sub);
  };
  module("actor", *actor);
  module("expert", *expert);
  module("critic", *critic);
  module("critic_target", *critic_target);
  optimizer("actor_opt", *actor_opt_);
  optimizer("critic_opt", *critic_opt_);
  optimizer("alpha_opt", *alpha_opt_);
  optimizer("expert_opt", *expert_opt_);
  if (config_.expert_members > 1) ar.write("expert_members", torch::tensor(static_cast<int64_t>(1 + expert_more.size())), true);
  for (std::size_t k = 0; k < expert_more.size(); ++k) {
    module(("expert" + std::to_string(k + 1)).c_str(), *expert_more[k]);
    optimizer(("expert_opt" + std::to_string(k + 1)).c_str(), *expert_more_opts_[k]);
  }
  ar.write("log_alpha", log_alpha.detach().clone(), true);
  ar.write("rng", gen.get_state(), true);
}

void Agent::load(torch::serialize::InputArchive& ar) {
  auto module = [&](const char* key, torch::nn::Module& m) {
    torch::serialize::InputArchive sub;
    ar.read(key, sub);
    m.load(sub);
  };
  auto optimizer = [&](const char* key, FlatAdam& o) {
    torch::serialize::InputArchive sub;
    ar.read(key, sub);
    o.load(sub);
  };
  module("actor", *actor);
  module("expert", *expert);
  module("critic", *critic);
  module("critic_target", *critic_target);
  for (auto& p : critic_target->parameters()) p.set_requires_grad(false);
  // Module::load gave every parameter a new storage: gather them into flat buffers again.
  critic_target_flat_ = flatten_parameters(critic_target->parameters());
  for (FlatAdam* o : {actor_opt_.get(), critic_opt_.get(), expert_opt_.get()}) o->flatten();
  optimizer("actor_opt", *actor_opt_);
  optimizer("critic_opt", *critic_opt_);
  optimizer("alpha_opt", *alpha_opt_);
  optimizer("expert_opt", *expert_opt_);
  if (config_.expert_members > 1) {  // distil_expert may have left one network of the ensemble
    torch::Tensor members;
    ar.read("expert_members", members, true);
    const long kept = members.item<int64_t>() - 1;
    if (kept < 0 || kept > static_cast<long>(expert_more.size())) throw Error("the checkpoint's expert ensemble does not fit this configuration");
    expert_more.erase(expert_more.begin() + kept, expert_more.end());
    expert_more_opts_.erase(expert_more_opts_.begin() + kept, expert_more_opts_.end());
  }
  for (std::size_t k = 0; k < expert_more.size(); ++k) {
    module(("expert" + std::to_string(k + 1)).c_str(), *expert_more[k]);
    expert_more_opts_[k]->flatten();
    optimizer(("expert_opt" + std::to_string(k + 1)).c_str(), *expert_more_opts_[k]);
  }
  torch::Tensor la, rng;
  ar.read("log_alpha", la, true);
  {
    torch::NoGradGuard no_grad;
    log_alpha.copy_(la);
  }
  ar.read("rng", rng, true);
  gen.set_state(rng);
}

}  // namespace lwm::sac
