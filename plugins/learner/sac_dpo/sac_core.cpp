#include "sac_core.hpp"

#include <lwm/error.hpp>

#include <ATen/CPUGeneratorImpl.h>

#include <dlfcn.h>
#include <malloc.h>

#include <cmath>
#include <fstream>
#include <iterator>

namespace lwm::sac {

namespace {

constexpr double kLog2 = 0.69314718055994530942;
constexpr double kHalfLog2Pi = 0.91893853320467274178;

}  // namespace

void set_threads(int n) {
  torch::set_num_threads(n);
  // OpenBLAS keeps its own pool, which torch::set_num_threads does not reach; left alone it runs
  // these small GEMMs on every core, slower than on one (docs/learning.md).
  using SetThreads = void (*)(int);
  for (const char* lib : {"libopenblas.so.0", "libblas.so.3"}) {
    void* h = ::dlopen(lib, RTLD_NOW | RTLD_NOLOAD);
    if (h == nullptr) continue;
    auto f = reinterpret_cast<SetThreads>(::dlsym(h, "openblas_set_num_threads"));
    if (f != nullptr) f(n);
    ::dlclose(h);
  }
}

void keep_freed_memory() {
  ::mallopt(M_MMAP_THRESHOLD, 64 << 20);
  ::mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

// ---- distribution maths ----

torch::Tensor log1m_tanh_sq(const torch::Tensor& u) {
  return 2.0 * (kLog2 - u - torch::nn::functional::softplus(-2.0 * u));
}

torch::Tensor gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mu, const torch::Tensor& log_std) {
  const torch::Tensor z = (u - mu) * torch::exp(-log_std);
  return (-0.5 * z * z - log_std - kHalfLog2Pi).sum(-1);
}

torch::Tensor squashed_log_prob(const torch::Tensor& u, const torch::Tensor& mu, const torch::Tensor& log_std) {
  return gaussian_log_prob(u, mu, log_std) - log1m_tanh_sq(u).sum(-1);
}

torch::Tensor gaussian_kl(const torch::Tensor& mu_p, const torch::Tensor& log_std_p, const torch::Tensor& mu_q,
                          const torch::Tensor& log_std_q) {
  const torch::Tensor var_ratio = torch::exp(2.0 * (log_std_p - log_std_q));
  const torch::Tensor d = (mu_p - mu_q) * torch::exp(-log_std_q);
  return (log_std_q - log_std_p + 0.5 * (var_ratio + d * d) - 0.5).sum(-1);
}

torch::Tensor atanh_clipped(const torch::Tensor& y, double clip) {
  return torch::atanh(y.clamp(-clip, clip));
}

torch::Tensor td_target(const torch::Tensor& reward, const torch::Tensor& no_bootstrap,
                        const torch::Tensor& next_value, double gamma) {
  return reward + gamma * (1.0 - no_bootstrap) * next_value;
}

torch::Tensor alpha_loss(const torch::Tensor& log_alpha, const torch::Tensor& log_prob, double target_entropy) {
  return -(log_alpha * (log_prob + target_entropy).detach()).mean();
}

void polyak_update(torch::nn::Module& target, const torch::nn::Module& source, double tau) {
  torch::NoGradGuard no_grad;
  const auto t = target.parameters();
  const auto s = source.parameters();
  if (t.size() != s.size()) throw Error("polyak_update: the modules have different layouts");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!t[i].sizes().equals(s[i].sizes())) throw Error("polyak_update: the modules have different layouts");
    if (tau >= 1.0) t[i].copy_(s[i]);
    else t[i].mul_(1.0 - tau).add_(s[i], tau);
  }
}

void polyak_update(torch::Tensor& target, const torch::Tensor& source, double tau) {
  torch::NoGradGuard no_grad;
  if (!target.sizes().equals(source.sizes())) throw Error("polyak_update: the tensors have different layouts");
  if (tau >= 1.0) target.copy_(source);
  else target.mul_(1.0 - tau).add_(source, tau);
}

torch::Tensor flatten_parameters(const std::vector<torch::Tensor>& params) {
  torch::NoGradGuard no_grad;
  long total = 0;
  for (const auto& p : params) total += p.numel();
  torch::Tensor flat = torch::empty({total}, torch::kFloat32);
  long offset = 0;
  for (const auto& p : params) {
    const long n = p.numel();
    flat.narrow(0, offset, n).copy_(p.reshape({n}));
    const_cast<torch::Tensor&>(p).set_(flat.storage(), offset, p.sizes(), p.contiguous().strides());
    offset += n;
  }
  return flat;
}

FlatAdam::FlatAdam(std::vector<torch::Tensor> params, double lr) : params_(std::move(params)), lr_(lr) {
  flatten();
  exp_avg_ = torch::zeros_like(value_);
  exp_avg_sq_ = torch::zeros_like(value_);
}

void FlatAdam::flatten() {
  value_ = flatten_parameters(params_);
  grad_ = torch::zeros_like(value_);
  long offset = 0;
  for (auto& p : params_) {
    const long n = p.numel();
    p.mutable_grad() = grad_.narrow(0, offset, n).view(p.sizes());
    offset += n;
  }
}

void FlatAdam::zero_grad() { grad_.zero_(); }

void FlatAdam::step() {
  torch::NoGradGuard no_grad;
  constexpr double beta1 = 0.9, beta2 = 0.999, eps = 1e-8;
  ++steps_;
  const double bias_correction1 = 1.0 - std::pow(beta1, static_cast<double>(steps_));
  const double bias_correction2 = 1.0 - std::pow(beta2, static_cast<double>(steps_));
  exp_avg_.mul_(beta1).add_(grad_, 1.0 - beta1);
  exp_avg_sq_.mul_(beta2).addcmul_(grad_, grad_, 1.0 - beta2);
  const torch::Tensor denom = (exp_avg_sq_.sqrt() / std::sqrt(bias_correction2)).add_(eps);
  value_.addcdiv_(exp_avg_, denom, -lr_ / bias_correction1);
}

void FlatAdam::save(torch::serialize::OutputArchive& ar) const {
  ar.write("steps", c10::IValue(steps_));
  ar.write("exp_avg", exp_avg_, true);
  ar.write("exp_avg_sq", exp_avg_sq_, true);
}

void FlatAdam::load(torch::serialize::InputArchive& ar) {
  c10::IValue v;
  ar.read("steps", v);
  steps_ = v.toInt();
  torch::Tensor m, s;
  ar.read("exp_avg", m, true);
  ar.read("exp_avg_sq", s, true);
  if (!m.sizes().equals(exp_avg_.sizes()) || !s.sizes().equals(exp_avg_sq_.sizes()))
    throw Error("checkpoint: an optimiser's state has another size than its parameters");
  exp_avg_.copy_(m);
  exp_avg_sq_.copy_(s);
}

bool bootstraps(const Transition& t, bool success_is_terminal) {
  if (!t.terminated) return true;
  return t.success && !success_is_terminal;
}

// ---- networks ----

torch::nn::Sequential make_mlp(int in, int out, int hidden, int layers, bool layer_norm) {
  torch::nn::Sequential net;
  int width = in;
  for (int l = 0; l < layers; ++l) {
    net->push_back(torch::nn::Linear(width, hidden));
    if (layer_norm) net->push_back(torch::nn::LayerNorm(torch::nn::LayerNormOptions({hidden})));
    net->push_back(torch::nn::ReLU(torch::nn::ReLUOptions().inplace(true)));
    width = hidden;
  }
  net->push_back(torch::nn::Linear(width, out));
  return net;
}

void init_mlp(torch::nn::Sequential& net, at::Generator& gen) {
  torch::NoGradGuard no_grad;
  for (const auto& m : net->children()) {
    auto* lin = m->as<torch::nn::Linear>();
    if (lin == nullptr) continue;
    const double bound = 1.0 / std::sqrt(static_cast<double>(lin->weight.size(1)));
    lin->weight.uniform_(-bound, bound, gen);
    lin->bias.uniform_(-bound, bound, gen);
  }
}

GaussianActorImpl::GaussianActorImpl(int obs_dim, int act_dim_, int hidden, int layers, double lo, double hi)
    : act_dim(act_dim_), log_std_min(lo), log_std_max(hi) {
  net = register_module("net", make_mlp(obs_dim, 2 * act_dim, hidden, layers));
  obs_mean = register_buffer("obs_mean", torch::zeros({obs_dim}));
  obs_scale = register_buffer("obs_scale", torch::ones({obs_dim}));
}

std::pair<torch::Tensor, torch::Tensor> GaussianActorImpl::forward(const torch::Tensor& obs) {
  const torch::Tensor out = net->forward((obs - obs_mean) * obs_scale);
  torch::Tensor mu = out.narrow(-1, 0, act_dim);
  // A smooth squash into [min, max] keeps gradients alive at the bounds (a clamp would not).
  torch::Tensor log_std =
      log_std_min + 0.5 * (log_std_max - log_std_min) * (torch::tanh(out.narrow(-1, act_dim, act_dim)) + 1.0);
  return {mu, log_std};
}

TwinCriticImpl::TwinCriticImpl(int obs_dim, int act_dim, int hidden, int layers, bool layer_norm) {
  q1 = register_module("q1", make_mlp(obs_dim + act_dim, 1, hidden, layers, layer_norm));
  q2 = register_module("q2", make_mlp(obs_dim + act_dim, 1, hidden, layers, layer_norm));
  obs_mean = register_buffer("obs_mean", torch::zeros({obs_dim}));
  obs_scale = register_buffer("obs_scale", torch::ones({obs_dim}));
}

std::pair<torch::Tensor, torch::Tensor> TwinCriticImpl::forward(const torch::Tensor& obs, const torch::Tensor& act) {
  const torch::Tensor x = torch::cat({(obs - obs_mean) * obs_scale, act}, -1);
  return {q1->forward(x).squeeze(-1), q2->forward(x).squeeze(-1)};
}

torch::Tensor TwinCriticImpl::min_q(const torch::Tensor& obs, const torch::Tensor& act) {
  auto [a, b] = forward(obs, act);
  return torch::min(a, b);
}

PolicySample sample_policy(GaussianActor& actor, const torch::Tensor& obs, at::Generator& gen) {
  PolicySample s;
  std::tie(s.mu, s.log_std) = actor->forward(obs);
  const torch::Tensor eps = torch::randn(s.mu.sizes(), gen, s.mu.options());
  s.u = s.mu + torch::exp(s.log_std) * eps;
  s.action = torch::tanh(s.u);
  s.log_prob = squashed_log_prob(s.u, s.mu, s.log_std);
  return s;
}

torch::Tensor select_higher(const torch::Tensor& a, const torch::Tensor& q_a, const torch::Tensor& b,
                            const torch::Tensor& q_b) {
  return torch::where((q_b > q_a).unsqueeze(-1), b, a);
}

torch::Tensor to_tensor(const Eigen::VectorXd& v) {
  torch::Tensor t = torch::empty({static_cast<long>(v.size())}, torch::kFloat32);
  float* p = t.data_ptr<float>();
  for (Eigen::Index i = 0; i < v.size(); ++i) p[i] = static_cast<float>(v[i]);
  return t;
}

// ---- replay buffers ----

Batch concat(const Batch& a, const Batch& b) {
  return {torch::cat({a.obs, b.obs}), torch::cat({a.act, b.act}), torch::cat({a.reward, b.reward}),
          torch::cat({a.next_obs, b.next_obs}), torch::cat({a.no_bootstrap, b.no_bootstrap})};
}

ReplayBuffer::ReplayBuffer(int obs_dim, int act_dim, long capacity)
    : obs_dim_(obs_dim), act_dim_(act_dim), capacity_(capacity) {
  if (capacity < 1) throw Error("replay buffer: capacity must be at least 1");
  obs_ = torch::zeros({capacity, obs_dim});
  act_ = torch::zeros({capacity, act_dim});
  reward_ = torch::zeros({capacity});
  next_obs_ = torch::zeros({capacity, obs_dim});
  no_bootstrap_ = torch::zeros({capacity});
}

void ReplayBuffer::add(const Eigen::VectorXd& obs, const Eigen::VectorXd& act, double reward,
                       const Eigen::VectorXd& next_obs, bool no_bootstrap) {
  if (obs.size() != obs_dim_ || next_obs.size() != obs_dim_ || act.size() != act_dim_)
    throw Error("replay buffer: a transition has the wrong size (obs " + std::to_string(obs.size()) + ", action " +
                std::to_string(act.size()) + "; expected " + std::to_string(obs_dim_) + ", " +
                std::to_string(act_dim_) + ")");
  const long i = next_;
  float* o = obs_.data_ptr<float>() + i * obs_dim_;
  float* n = next_obs_.data_ptr<float>() + i * obs_dim_;
  for (int k = 0; k < obs_dim_; ++k) {
    o[k] = static_cast<float>(obs[k]);
    n[k] = static_cast<float>(next_obs[k]);
  }
  float* a = act_.data_ptr<float>() + i * act_dim_;
  for (int k = 0; k < act_dim_; ++k) a[k] = static_cast<float>(std::clamp(act[k], -1.0, 1.0));
  reward_.data_ptr<float>()[i] = static_cast<float>(reward);
  no_bootstrap_.data_ptr<float>()[i] = no_bootstrap ? 1.0f : 0.0f;
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
}

Batch ReplayBuffer::gather(const torch::Tensor& index) const {
  return {obs_.index_select(0, index), act_.index_select(0, index), reward_.index_select(0, index),
          next_obs_.index_select(0, index), no_bootstrap_.index_select(0, index)};
}

Batch ReplayBuffer::sample(long n, at::Generator& gen) const {
  if (size_ == 0) throw Error("replay buffer: sampling from an empty buffer");
  return gather(torch::randint(size_, {n}, gen, torch::kLong));
}

Batch ReplayBuffer::all() const {
  return {obs_.narrow(0, 0, size_), act_.narrow(0, 0, size_), reward_.narrow(0, 0, size_),
          next_obs_.narrow(0, 0, size_), no_bootstrap_.narrow(0, 0, size_)};
}

void ReplayBuffer::save(torch::serialize::OutputArchive& ar) const {
  ar.write("obs_dim", c10::IValue(static_cast<int64_t>(obs_dim_)));
  ar.write("act_dim", c10::IValue(static_cast<int64_t>(act_dim_)));
  ar.write("capacity", c10::IValue(static_cast<int64_t>(capacity_)));
  ar.write("size", c10::IValue(static_cast<int64_t>(size_)));
  ar.write("next", c10::IValue(static_cast<int64_t>(next_)));
  ar.write("obs", obs_.narrow(0, 0, size_).clone(), true);
  ar.write("act", act_.narrow(0, 0, size_).clone(), true);
  ar.write("reward", reward_.narrow(0, 0, size_).clone(), true);
  ar.write("next_obs", next_obs_.narrow(0, 0, size_).clone(), true);
  ar.write("no_bootstrap", no_bootstrap_.narrow(0, 0, size_).clone(), true);
}

void ReplayBuffer::load(torch::serialize::InputArchive& ar) {
  c10::IValue v;
  auto integer = [&](const char* key) {
    ar.read(key, v);
    return v.toInt();
  };
  if (integer("obs_dim") != obs_dim_ || integer("act_dim") != act_dim_)
    throw Error("replay buffer: the checkpoint's buffer has other observation or action sizes");
  const long capacity = integer("capacity"), size = integer("size"), next = integer("next");
  *this = ReplayBuffer(obs_dim_, act_dim_, capacity);
  size_ = size;
  next_ = next;
  auto fill = [&](const char* key, torch::Tensor& dst) {
    torch::Tensor t;
    ar.read(key, t, true);
    dst.narrow(0, 0, size_).copy_(t);
  };
  fill("obs", obs_);
  fill("act", act_);
  fill("reward", reward_);
  fill("next_obs", next_obs_);
  fill("no_bootstrap", no_bootstrap_);
}

// ---- the agent ----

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
  expert = GaussianActor(c.obs_dim, c.act_dim, c.hidden, c.layers, c.expert_log_std_min, c.log_std_max);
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
}

double Agent::alpha() const { return std::exp(log_alpha.item<float>()); }

double Agent::train_expert(const Batch& demos, int epochs, int batch, double action_clip, double weight_decay) {
  const long n = demos.size();
  if (n == 0 || epochs <= 0) return 0.0;
  const torch::Tensor target_u = atanh_clipped(demos.act, action_clip);
  FlatAdam& opt = *expert_opt_;
  double last = 0.0;
  for (int e = 0; e < epochs; ++e) {
    const torch::Tensor perm = torch::randperm(n, gen, torch::kLong);
    double sum = 0.0;
    long seen = 0;
    for (long start = 0; start < n; start += batch) {
      const long len = std::min<long>(batch, n - start);
      const torch::Tensor idx = perm.narrow(0, start, len);
      auto [mu, log_std] = expert->forward(demos.obs.index_select(0, idx));
      const torch::Tensor nll = -gaussian_log_prob(target_u.index_select(0, idx), mu, log_std).mean();
      opt.zero_grad();
      nll.backward();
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
  auto [mu, log_std] = expert->forward(labelled.obs);
  const torch::Tensor nll = -gaussian_log_prob(atanh_clipped(labelled.act, action_clip), mu, log_std).mean();
  expert_opt_->zero_grad();
  nll.backward();
  expert_opt_->step();
  return nll.item<double>();
}

double Agent::expert_entropy(const torch::Tensor& obs, int samples) {
  torch::NoGradGuard no_grad;
  double sum = 0;
  for (int i = 0; i < samples; ++i) sum -= entropy_log_prob(sample_policy(expert, obs, gen)).mean().item<double>();
  return sum / samples;
}

void Agent::set_obs_normaliser(const torch::Tensor& obs, double std_floor) {
  torch::NoGradGuard no_grad;
  const torch::Tensor mean = obs.mean(0);
  const torch::Tensor scale = 1.0 / obs.std(0, /*unbiased=*/false).clamp_min(std_floor);
  for (auto* m : {&actor->obs_mean, &expert->obs_mean, &critic->obs_mean, &critic_target->obs_mean}) m->copy_(mean);
  for (auto* s : {&actor->obs_scale, &expert->obs_scale, &critic->obs_scale, &critic_target->obs_scale}) s->copy_(scale);
}

void Agent::actor_from_expert() {
  torch::NoGradGuard no_grad;
  const auto src = expert->parameters();
  const auto dst = actor->parameters();
  for (std::size_t i = 0; i < dst.size(); ++i) dst[i].copy_(src[i]);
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
    const torch::Tensor v_expert = critic_target->min_q(b.next_obs, torch::tanh(expert->forward(b.next_obs).first));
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

std::pair<torch::Tensor, torch::Tensor> Agent::expert_at(const Batch& b) {
  torch::NoGradGuard no_grad;
  return expert->forward(b.obs);
}

torch::Tensor Agent::regulariser(const Batch& b, const Batch* demos, const PolicySample& pi,
                                 const std::pair<torch::Tensor, torch::Tensor>& expert_pi, bool gated, double& active) {
  active = 1.0;
  if (config_.method == Method::Dpo) {
    const auto& [mu_e, log_std_e] = expert_pi;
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
  std::pair<torch::Tensor, torch::Tensor> expert_pi;
  if (config_.method == Method::Dpo) expert_pi = expert_at(b);
  if (config_.method != Method::Sac) {
    double active = 1.0;
    const torch::Tensor reg = regulariser(b, demos, pi, expert_pi, gated, active);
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
      const auto& [mu_e, log_std_e] = expert_pi;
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

Eigen::VectorXd Agent::act(const Eigen::VectorXd& obs, bool deterministic) {
  torch::NoGradGuard no_grad;
  const torch::Tensor x = to_tensor(obs).unsqueeze(0);
  auto [mu, log_std] = (expert_acts_ ? expert : actor)->forward(x);
  torch::Tensor a = deterministic ? torch::tanh(mu)
                                  : torch::tanh(mu + torch::exp(log_std) * torch::randn(mu.sizes(), gen, mu.options()));
  if (config_.ibrl && !expert_acts_) {
    const torch::Tensor a_expert = torch::tanh(expert->forward(x).first);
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
  torch::Tensor la, rng;
  ar.read("log_alpha", la, true);
  {
    torch::NoGradGuard no_grad;
    log_alpha.copy_(la);
  }
  ar.read("rng", rng, true);
  gen.set_state(rng);
}

// ---- export ----

void export_actor(GaussianActorImpl& actor, const AgentConfig& c, const Eigen::VectorXd& low,
                  const Eigen::VectorXd& high, const std::filesystem::path& file, Agent* ibrl_agent,
                  const std::vector<int>& held, const Eigen::VectorXd& held_value) {
  c10::Dict<std::string, torch::Tensor> state;
  for (const auto& p : actor.named_parameters()) state.insert(p.key(), p.value().detach().clone());
  c10::impl::GenericDict d(c10::StringType::get(), c10::AnyType::get());
  d.insert("format", std::string("lwm-actor-2"));
  d.insert("obs_dim", static_cast<int64_t>(c.obs_dim));
  d.insert("act_dim", static_cast<int64_t>(c.act_dim));
  d.insert("hidden", static_cast<int64_t>(c.hidden));
  d.insert("layers", static_cast<int64_t>(c.layers));
  d.insert("log_std_min", actor.log_std_min);
  d.insert("log_std_max", actor.log_std_max);
  d.insert("action_low", torch::from_blob(const_cast<double*>(low.data()), {low.size()}, torch::kFloat64).clone());
  d.insert("action_high", torch::from_blob(const_cast<double*>(high.data()), {high.size()}, torch::kFloat64).clone());
  d.insert("state_dict", state);
  d.insert("obs_mean", actor.obs_mean.detach().clone());
  d.insert("obs_scale", actor.obs_scale.detach().clone());
  d.insert("prev_action_input", c.prev_action_input);
  std::vector<int64_t> channels(held.begin(), held.end());
  std::vector<double> values;
  for (int k : held) values.push_back(held_value[k]);
  d.insert("held_channels", torch::tensor(channels, torch::kInt64));
  d.insert("held_values", torch::tensor(values, torch::kFloat64));
  if (ibrl_agent != nullptr) {
    const auto dict = [](torch::nn::Module& m) {
      c10::Dict<std::string, torch::Tensor> out;
      for (const auto& p : m.named_parameters()) out.insert(p.key(), p.value().detach().clone());
      return out;
    };
    d.insert("select", std::string("ibrl"));
    d.insert("expert_state_dict", dict(*ibrl_agent->expert));
    d.insert("expert_log_std_min", ibrl_agent->expert->log_std_min);
    d.insert("critic_state_dict", dict(*ibrl_agent->critic));
    d.insert("critic_layer_norm", ibrl_agent->config().critic_norm);
  }
  const std::vector<char> bytes = torch::pickle_save(c10::IValue(d));
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw Error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

GaussianActor import_actor(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string());
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const c10::IValue v = torch::pickle_load(bytes);
  const auto d = v.toGenericDict();
  if (d.at("format").toStringRef() != "lwm-actor-2") throw Error(file.string() + " is not an lwm actor (lwm-actor-2)");
  GaussianActor actor(static_cast<int>(d.at("obs_dim").toInt()), static_cast<int>(d.at("act_dim").toInt()),
                      static_cast<int>(d.at("hidden").toInt()), static_cast<int>(d.at("layers").toInt()),
                      d.at("log_std_min").toDouble(), d.at("log_std_max").toDouble());
  const auto state = d.at("state_dict").toGenericDict();
  torch::NoGradGuard no_grad;
  for (auto& p : actor->named_parameters()) p.value().copy_(state.at(p.key()).toTensor());
  actor->obs_mean.copy_(d.at("obs_mean").toTensor());
  actor->obs_scale.copy_(d.at("obs_scale").toTensor());
  return actor;
}

}  // namespace lwm::sac
