// The networks and the replay buffers of learner/sac_dpo (sac_core.hpp).
#include "sac_core.hpp"

#include <lwm/demand.hpp>
#include <lwm/error.hpp>

#include <cmath>

namespace lwm::sac {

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
  auto [mu, log_std] = actor->forward(obs);
  return sample_gaussian(mu, log_std, gen);
}

PolicySample sample_gaussian(const torch::Tensor& mu, const torch::Tensor& log_std, at::Generator& gen) {
  PolicySample s;
  s.mu = mu;
  s.log_std = log_std;
  const torch::Tensor eps = torch::randn(s.mu.sizes(), gen, s.mu.options());
  s.u = s.mu + torch::exp(s.log_std) * eps;
  s.action = torch::tanh(s.u);
  s.log_prob = squashed_log_prob(s.u, s.mu, s.log_std);
  return s;
}

std::pair<torch::Tensor, torch::Tensor> ensemble_gaussian(const std::vector<std::pair<torch::Tensor, torch::Tensor>>& members,
                                                          double log_std_max) {
  LWM_DEMAND(!members.empty());
  if (members.size() == 1) return members.front();
  torch::Tensor sum_mu = torch::zeros_like(members.front().first), sum_second = torch::zeros_like(sum_mu);
  for (const auto& [mu, log_std] : members) {
    sum_mu = sum_mu + mu;
    sum_second = sum_second + torch::exp(2.0 * log_std) + mu * mu;
  }
  const double k = static_cast<double>(members.size());
  const torch::Tensor mu = sum_mu / k;
  // Clamped at 1e-30 only against rounding: the variance is at least the smallest σ_k².
  const torch::Tensor var = torch::clamp_min(sum_second / k - mu * mu, 1e-30);
  return {mu, torch::clamp_max(0.5 * torch::log(var), log_std_max)};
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

Batch mixed_sample(const ReplayBuffer& replay, const ReplayBuffer& demos, long n, double demo_ratio, at::Generator& gen) {
  const long from_demos = demos.size() > 0 ? std::lround(demo_ratio * static_cast<double>(n)) : 0;
  if (from_demos == 0) return replay.sample(n, gen);
  return concat(demos.sample(from_demos, gen), replay.sample(n - from_demos, gen));
}

}  // namespace lwm::sac
