#include "noisy_demos.hpp"

#include <lwm/episode_runner.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lwm::sac {

double adapted_noise(double current, double base, bool success, double target) {
  return success ? std::min(base, current * std::exp2((1.0 - target) / target)) : std::max(base / 8.0, 0.5 * current);
}

bool clean_episode(long e, double share) {
  return std::floor(static_cast<double>(e + 1) * share) > std::floor(static_cast<double>(e) * share);
}

long tighter_cap(long a, long b) {
  if (a <= 0) return std::max(0L, b);
  if (b <= 0) return a;
  return std::min(a, b);
}

std::vector<int> gripper_channels(const ActionModel& model) {
  Action open = Action::Zero(model.dim()), closed = Action::Zero(model.dim());
  model.set_gripper(open, 0.0);
  model.set_gripper(closed, 1.0);
  std::vector<int> out;
  for (int k = 0; k < model.dim(); ++k)
    if (open[k] != closed[k]) out.push_back(k);
  return out;
}

Eigen::VectorXd spread_start(Task& task, std::uint64_t seed, long e, int spread, std::vector<Eigen::VectorXd>& taken) {
  const auto reset = [&](long id) { return task.reset(episode_seed(seed, kNoisyDemoSeedBase + static_cast<int>(id))); };
  if (spread <= 1 || taken.empty()) {
    taken.push_back(reset(spread <= 1 ? e : e * spread));
    return taken.back();
  }
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(taken[0].size()), var = mean;
  for (const auto& x : taken) mean += x;
  mean /= static_cast<double>(taken.size());
  for (const auto& x : taken) var += (x - mean).cwiseAbs2();
  const Eigen::VectorXd sd = (var / static_cast<double>(taken.size())).cwiseSqrt();
  const Eigen::VectorXd inv = (sd.array() > 1e-9).select(sd.cwiseInverse(), 0.0);
  long best = 0;
  double best_gap = -1;
  for (int c = 0; c < spread; ++c) {
    const Eigen::VectorXd x = reset(e * spread + c);
    double gap = std::numeric_limits<double>::infinity();
    for (const auto& t : taken) gap = std::min(gap, (x - t).cwiseProduct(inv).squaredNorm());
    if (gap > best_gap) best_gap = gap, best = e * spread + c;
  }
  taken.push_back(reset(best));
  return taken.back();
}

NoisyDemoResult noisy_demonstrations(const Env& env, PlannerOracle& oracle, at::Generator& gen, std::uint64_t seed,
                                     const NoisyDemoOptions& o, std::vector<Eigen::VectorXd> taken,
                                     ReplayBuffer& replay, ReplayBuffer& labels) {
  const std::vector<int> gripper = gripper_channels(env.task.action_model());
  NoisyDemoResult res;
  res.final_noise = o.noise;
  // Every episode that starts takes a step, so max_steps bounds the episodes when only steps cap them.
  const long last = o.episodes > 0 ? o.episodes : o.max_steps;
  const long cap = tighter_cap(o.step_cap, o.max_steps);
  for (long e = 0; e < last && res.steps < cap; ++e) {
    Eigen::VectorXd obs = spread_start(env.task, seed, e, o.spread, taken);
    if (!oracle.begin_episode()) continue;
    const bool clean = clean_episode(e, o.clean_share);
    const double noise = clean ? 0.0 : res.final_noise;
    std::vector<Eigen::VectorXd> states, clean_labels;
    Eigen::VectorXd prev;  // the executed action of the step before: what a policy would see
    bool success = false;
    // A gripper that acts late, labelled with when it should act.
    const long lag = o.max_lag > 0 && !clean ? torch::randint(o.max_lag + 1, {1}, gen, torch::kInt64).item<long>() : 0;
    for (long len = 1; res.steps < o.max_steps; ++len) {
      const std::optional<Action> clean = oracle.action();
      if (!clean) break;
      const Eigen::VectorXd label = env.to_unit(*clean);
      torch::Tensor eps = torch::randn({label.size()}, gen, torch::kFloat64) * noise;
      for (int k : env.held) eps[k] = 0.0;  // a channel the planner never moves gets no noise
      Eigen::VectorXd executed = label;
      if (lag > 0 && !clean_labels.empty()) {  // before `lag` steps have passed, the first label holds
        const std::size_t n = clean_labels.size(), at = n >= static_cast<std::size_t>(lag) ? n - lag : 0;
        for (int k : gripper) executed[k] = clean_labels[at][k];
      }
      const Eigen::VectorXd a =
          (executed + Eigen::Map<const Eigen::VectorXd>(eps.data_ptr<double>(), label.size())).cwiseMax(-1.0).cwiseMin(1.0);
      const StepResult r = env.task.step(env.to_box(a));
      oracle.stepped(r);
      ++res.steps;
      const Eigen::VectorXd in = env.input(obs, prev, len - 1);
      replay.add(in, a, r.reward, env.input(r.obs, a, len), !bootstraps(env.recorded(r, len), o.success_is_terminal));
      states.push_back(in);
      prev = a;
      clean_labels.push_back(label);
      obs = r.obs;
      success = success || r.success;
      if (env.ends(r, len) || (o.cut_length > 0 && len >= o.cut_length)) break;
    }
    ++res.episodes;
    res.clean += clean ? 1 : 0;
    if (o.adapt && !clean) res.final_noise = adapted_noise(noise, o.noise, success, o.target);
    if (!success) {
      ++res.failed;
      continue;
    }
    for (std::size_t t = 0; t < states.size(); ++t) labels.add(states[t], clean_labels[t], 0.0, states[t], true);
  }
  return res;
}

}  // namespace lwm::sac
