// Process-wide settings (threads, memory) and the distribution maths, TD targets and optimiser of
// learner/sac_dpo (sac_core.hpp).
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
  // these small GEMMs on every core, slower than on one (docs/notes/learning-log-1.md, "Throughput").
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

}  // namespace lwm::sac
