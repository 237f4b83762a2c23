#include "sac_learner.hpp"

#include "sac_core.hpp"

#include <lwm/episode_runner.hpp>
#include <lwm/error.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

namespace fs = std::filesystem;

namespace lwm::sac {

namespace {

// Episode-seed index ranges, apart from the planner's (0, 1, ...): the learner's own episodes and
// the fixed evaluation set, both functions of the run seed only.
constexpr int kTrainSeedBase = 1000000;
constexpr int kEvalSeedBase = 2000000;
constexpr int kNoisyDemoSeedBase = 3000000;
constexpr const char* kCheckpointFormat = "lwm-sac-dpo-checkpoint-3";

/// The task with its action box: the actor's [-1, 1] maps affinely onto [low, high].
struct Env {
  Task& task;
  Eigen::VectorXd low, high;
  int horizon = 0;
  bool terminate_on_success = true;
  PlannerOracle* oracle = nullptr;  ///< set with dagger: follows the learner's training episodes

  Eigen::VectorXd to_box(const Eigen::VectorXd& a) const {
    return low + (a.array() + 1.0).matrix().cwiseProduct(high - low) * 0.5;
  }
  Eigen::VectorXd to_unit(const Eigen::VectorXd& a) const {
    Eigen::VectorXd y = (2.0 * a - low - high).cwiseQuotient(high - low);
    return y.cwiseMax(-1.0).cwiseMin(1.0);
  }
  /// How a step that made an episode `length` long is recorded: an end by success (with
  /// terminate_on_success) or a physics fault terminates it, the horizon truncates it.
  Transition recorded(const StepResult& r, long length) const {
    Transition t;
    t.terminated = r.terminated || r.physics_fault || (r.success && terminate_on_success);
    t.truncated = r.truncated || (horizon > 0 && length >= horizon);
    t.success = r.success;
    return t;
  }
  bool ends(const StepResult& r, long length) const {
    return r.terminated || r.truncated || r.physics_fault || (horizon > 0 && length >= horizon) ||
           (r.success && terminate_on_success);
  }
};

/// Everything of the loop that a checkpoint must carry besides the agent and the buffers.
struct LoopState {
  long step = 0;      ///< learner environment steps done
  long updates = 0;
  double credit = 0;  ///< fractional updates owed (utd < 1 or non-integer)
  long episode = 0;   ///< index of the current (or next) training episode
  bool in_episode = false;
  bool ep_success = false;
  double ep_return = 0;
  long ep_length = 0;
  std::vector<Eigen::VectorXd> actions;  ///< this episode's actions, to rebuild the task's state
  Eigen::VectorXd obs;
  long episodes_done = 0, train_successes = 0, replay_mismatches = 0;
  double bc_nll = 0, warmup_loss = 0;
  double expert_nll = 0;   ///< the expert's last BC step on D_p plus the labels (dagger)
  long oracle_plans = 0;   ///< training episodes the oracle had a plan for (dagger)
  long noisy_demo_steps = 0, noisy_labels = 0;  ///< noisy_demos: steps used, labels kept for BC
  long relabelled = 0;                          ///< relabel_idle: BC labels changed
  double target_entropy = 0;
  long warmup_updates = 0;
  UpdateStats last;
  std::vector<LearningCurvePoint> curve;
};

/// One episode of the deterministic policy tanh(μ) from the reset with `reset_seed`; with `path`,
/// the tool-centre point after the reset and after every step is appended to it.
struct PolicyEpisode {
  bool success = false;
  double ret = 0;
  long length = 0;
};
/// Appends the task's tool-centre point, gripper closure and object position to a trace's run.
void record_point(const Task& task, std::vector<Vec3>& path, std::vector<double>& gripper,
                  std::vector<Vec3>& object) {
  const State s = task.state();
  path.push_back(s.ee);
  gripper.push_back(s.gripper);
  object.push_back(s.obj);
}

PolicyEpisode run_policy(Agent& agent, const Env& env, std::uint64_t reset_seed, PolicyTrace* trace) {
  PolicyEpisode ep;
  Eigen::VectorXd obs = env.task.reset(reset_seed);
  if (trace != nullptr) record_point(env.task, trace->path, trace->gripper, trace->object);
  for (;;) {
    const Action a = env.to_box(agent.act(obs, true));
    const StepResult r = env.task.step(a);
    if (trace != nullptr) {
      trace->actions.push_back(a);
      record_point(env.task, trace->path, trace->gripper, trace->object);
    }
    ep.ret += r.reward;
    ++ep.length;
    ep.success = ep.success || r.success;
    obs = r.obs;
    if (env.ends(r, ep.length)) return ep;
  }
}

LearningCurvePoint evaluate(Agent& agent, const Env& env, std::uint64_t seed, int episodes, long env_steps) {
  LearningCurvePoint p;
  p.env_steps = env_steps;
  p.episodes = episodes;
  for (int i = 0; i < episodes; ++i) {
    const PolicyEpisode ep = run_policy(agent, env, episode_seed(seed, kEvalSeedBase + i), nullptr);
    p.success_rate += ep.success ? 1.0 : 0.0;
    p.mean_return += ep.ret;
    p.mean_length += static_cast<double>(ep.length);
  }
  if (episodes > 0) {
    p.success_rate /= episodes;
    p.mean_return /= episodes;
    p.mean_length /= episodes;
  }
  return p;
}

/// The trained policy's episodes from the first `episodes` evaluation starts, each next to the
/// planner's from the same start when there is an oracle. Deterministic, and run after training,
/// so it changes nothing else.
std::vector<PolicyTrace> trace_policy(Agent& agent, const Env& env, PlannerOracle* oracle, std::uint64_t seed,
                                      int episodes) {
  std::vector<PolicyTrace> out;
  for (int i = 0; i < episodes; ++i) {
    PolicyTrace tr;
    tr.seed = episode_seed(seed, kEvalSeedBase + i);
    tr.success = run_policy(agent, env, tr.seed, &tr).success;
    if (oracle != nullptr) {
      env.task.reset(tr.seed);
      if (oracle->begin_episode()) {
        tr.planned = oracle->planned();
        record_point(env.task, tr.planner_path, tr.planner_gripper, tr.planner_object);
        for (long len = 1;; ++len) {
          const std::optional<Action> a = oracle->action();
          if (!a) break;
          const StepResult r = env.task.step(*a);
          oracle->stepped();
          tr.planner_actions.push_back(*a);
          record_point(env.task, tr.planner_path, tr.planner_gripper, tr.planner_object);
          tr.planner_success = tr.planner_success || r.success;
          if (env.ends(r, len)) break;
        }
      }
    }
    out.push_back(std::move(tr));
  }
  return out;
}

/// Puts the task back into the state of the unfinished training episode by replaying its actions
/// from its seed (tasks are deterministic), after an evaluation or when resuming.
void restore_episode(const Env& env, std::uint64_t seed, LoopState& st) {
  if (!st.in_episode) return;
  Eigen::VectorXd obs = env.task.reset(episode_seed(seed, kTrainSeedBase + static_cast<int>(st.episode)));
  if (env.oracle != nullptr) env.oracle->begin_episode();
  for (const auto& a : st.actions) {
    obs = env.task.step(env.to_box(a)).obs;
    if (env.oracle != nullptr) env.oracle->stepped();
  }
  if (obs.size() != st.obs.size() || obs != st.obs) {
    ++st.replay_mismatches;
    st.obs = obs;
  }
}

torch::Tensor rows(const std::vector<Eigen::VectorXd>& v, long width) {
  torch::Tensor t = torch::zeros({static_cast<long>(v.size()), width}, torch::kFloat64);
  double* p = t.data_ptr<double>();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (long k = 0; k < width; ++k) p[i * width + k] = v[i][k];
  return t;
}

Eigen::VectorXd row(const torch::Tensor& t, long i) {
  const long w = t.size(1);
  Eigen::VectorXd v(w);
  const double* p = t.data_ptr<double>() + i * w;
  for (long k = 0; k < w; ++k) v[k] = p[k];
  return v;
}

void save_checkpoint(const fs::path& file, const std::string& fp, Agent& agent, const ReplayBuffer& d,
                     const ReplayBuffer& dp, const ReplayBuffer& labelled, const LoopState& st, int act_dim) {
  torch::serialize::OutputArchive ar;
  ar.write("format", c10::IValue(std::string(kCheckpointFormat)));
  ar.write("fingerprint", c10::IValue(fp));
  torch::serialize::OutputArchive a, b, c, e;
  agent.save(a);
  d.save(b);
  dp.save(c);
  labelled.save(e);
  ar.write("agent", a);
  ar.write("replay", b);
  ar.write("planned", c);
  ar.write("labelled", e);
  auto integer = [&](const char* k, long v) { ar.write(k, c10::IValue(static_cast<int64_t>(v))); };
  auto real = [&](const char* k, double v) { ar.write(k, c10::IValue(v)); };
  integer("step", st.step);
  integer("updates", st.updates);
  real("credit", st.credit);
  integer("episode", st.episode);
  integer("in_episode", st.in_episode);
  integer("ep_success", st.ep_success);
  real("ep_return", st.ep_return);
  integer("ep_length", st.ep_length);
  integer("episodes_done", st.episodes_done);
  integer("train_successes", st.train_successes);
  integer("replay_mismatches", st.replay_mismatches);
  real("bc_nll", st.bc_nll);
  real("target_entropy", st.target_entropy);
  real("warmup_loss", st.warmup_loss);
  integer("warmup_updates", st.warmup_updates);
  real("expert_nll", st.expert_nll);
  integer("oracle_plans", st.oracle_plans);
  integer("noisy_demo_steps", st.noisy_demo_steps);
  integer("noisy_labels", st.noisy_labels);
  integer("relabelled", st.relabelled);
  ar.write("actions", rows(st.actions, act_dim), true);
  ar.write("obs", rows({st.obs}, st.obs.size()), true);
  const UpdateStats& u = st.last;
  ar.write("last", torch::tensor({u.critic_loss, u.actor_loss, u.alpha, u.entropy, u.q, u.reg, u.reg_active},
                                 torch::kFloat64),
           true);
  std::vector<Eigen::VectorXd> curve;
  for (const auto& p : st.curve)
    curve.push_back(Eigen::Vector4d(static_cast<double>(p.env_steps), p.success_rate, p.mean_return, p.mean_length));
  ar.write("curve", rows(curve, 4), true);
  fs::create_directories(file.parent_path());
  fs::path tmp = file;
  tmp += ".tmp";
  ar.save_to(tmp.string());
  fs::rename(tmp, file);  // a kill mid-write leaves the previous checkpoint intact
}

void load_checkpoint(const fs::path& file, const std::string& fp, Agent& agent, ReplayBuffer& d, ReplayBuffer& dp,
                     ReplayBuffer& labelled, LoopState& st) {
  torch::serialize::InputArchive ar;
  ar.load_from(file.string());
  c10::IValue v;
  ar.read("format", v);
  if (v.toStringRef() != kCheckpointFormat) throw Error(file.string() + " is not a learner/sac_dpo checkpoint");
  ar.read("fingerprint", v);
  if (v.toStringRef() != fp)
    throw Error("the checkpoint " + file.string() + " was written under another configuration; it has\n  " +
                v.toStringRef() + "\nthis run has\n  " + fp);
  torch::serialize::InputArchive a, b, c, e;
  ar.read("agent", a);
  ar.read("replay", b);
  ar.read("planned", c);
  ar.read("labelled", e);
  agent.load(a);
  d.load(b);
  dp.load(c);
  labelled.load(e);
  auto integer = [&](const char* k) {
    ar.read(k, v);
    return static_cast<long>(v.toInt());
  };
  auto real = [&](const char* k) {
    ar.read(k, v);
    return v.toDouble();
  };
  st.step = integer("step");
  st.updates = integer("updates");
  st.credit = real("credit");
  st.episode = integer("episode");
  st.in_episode = integer("in_episode") != 0;
  st.ep_success = integer("ep_success") != 0;
  st.ep_return = real("ep_return");
  st.ep_length = integer("ep_length");
  st.episodes_done = integer("episodes_done");
  st.train_successes = integer("train_successes");
  st.replay_mismatches = integer("replay_mismatches");
  st.bc_nll = real("bc_nll");
  st.target_entropy = real("target_entropy");
  st.warmup_loss = real("warmup_loss");
  st.warmup_updates = integer("warmup_updates");
  st.expert_nll = real("expert_nll");
  st.oracle_plans = integer("oracle_plans");
  st.noisy_demo_steps = integer("noisy_demo_steps");
  st.noisy_labels = integer("noisy_labels");
  st.relabelled = integer("relabelled");
  torch::Tensor t;
  ar.read("actions", t, true);
  st.actions.clear();
  for (long i = 0; i < t.size(0); ++i) st.actions.push_back(row(t, i));
  ar.read("obs", t, true);
  st.obs = row(t, 0);
  ar.read("last", t, true);
  const double* l = t.data_ptr<double>();
  st.last = {l[0], l[1], l[2], l[3], l[4], l[5], l[6]};
  ar.read("curve", t, true);
  st.curve.clear();
  for (long i = 0; i < t.size(0); ++i) {
    const Eigen::VectorXd r = row(t, i);
    st.curve.push_back({static_cast<long>(r[0]), r[1], r[2], r[3]});
  }
}

/// The action channels that carry the gripper: those set_gripper writes.
std::vector<int> gripper_channels(const ActionModel& model) {
  Action open = Action::Zero(model.dim()), closed = Action::Zero(model.dim());
  model.set_gripper(open, 0.0);
  model.set_gripper(closed, 1.0);
  std::vector<int> out;
  for (int k = 0; k < model.dim(); ++k)
    if (open[k] != closed[k]) out.push_back(k);
  return out;
}

/// Start of noisy demonstration e: with spread 1 the start of seed base + e; with spread C > 1 the
/// one of C candidate starts (seeds base + e·C + c) farthest from every start in `taken`, in
/// units of the per-dimension spread of `taken` (dimensions that do not vary there are skipped).
/// The chosen start is appended to `taken` and the task is left reset to it.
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

/// Noise-injected demonstrations: `episodes` episodes (0: no limit), started while fewer than
/// `step_cap` steps are used (0: no cap) and cut at `max_steps` steps in all, in which the
/// planner drives with N(0, noise²) added to its normalised actions, and with its gripper
/// channels `lag` steps late (lag uniform in [0, max_lag] per episode). Their starts are chosen
/// by spread_start, with `taken` holding the planner demonstrations' starts. Every executed
/// transition goes to `replay`. The states of the episodes that succeed, each with the planner's
/// clean action there, go to `labels` (a failed episode's labels push toward a plan that no
/// longer holds). Returns the environment steps used.
long noisy_demonstrations(const Env& env, PlannerOracle& oracle, Agent& agent, std::uint64_t seed, int episodes,
                          long step_cap, double noise, int max_lag, int spread, std::vector<Eigen::VectorXd> taken,
                          long max_steps, bool success_is_terminal, bool relabel, ReplayBuffer& replay,
                          ReplayBuffer& labels, long& relabelled) {
  const std::vector<int> gripper = gripper_channels(env.task.action_model());
  long steps = 0;
  // Every episode that starts takes a step, so max_steps bounds the episodes when only steps cap them.
  const long last = episodes > 0 ? episodes : max_steps;
  const long cap = step_cap > 0 ? std::min(step_cap, max_steps) : max_steps;
  for (long e = 0; e < last && steps < cap; ++e) {
    Eigen::VectorXd obs = spread_start(env.task, seed, e, spread, taken);
    if (!oracle.begin_episode()) continue;
    std::vector<Eigen::VectorXd> states, clean_labels;
    std::vector<bool> idle;
    bool success = false;
    // A gripper that acts late, labelled with when it should act.
    const long lag = max_lag > 0 ? torch::randint(max_lag + 1, {1}, agent.gen, torch::kInt64).item<long>() : 0;
    for (long len = 1; steps < max_steps; ++len) {
      const std::optional<Action> clean = oracle.action();
      if (!clean) break;
      const Eigen::VectorXd label = env.to_unit(*clean);
      const torch::Tensor eps = torch::randn({label.size()}, agent.gen, torch::kFloat64) * noise;
      Eigen::VectorXd executed = label;
      if (lag > 0 && !clean_labels.empty()) {  // before `lag` steps have passed, the first label holds
        const std::size_t n = clean_labels.size(), at = n >= static_cast<std::size_t>(lag) ? n - lag : 0;
        for (int k : gripper) executed[k] = clean_labels[at][k];
      }
      // A late gripper not yet doing what the planner asks is not waiting on it.
      bool caught_up = true;
      for (int k : gripper) caught_up = caught_up && executed[k] == label[k];
      idle.push_back(relabel && caught_up && oracle.idle());
      const Eigen::VectorXd a =
          (executed + Eigen::Map<const Eigen::VectorXd>(eps.data_ptr<double>(), label.size())).cwiseMax(-1.0).cwiseMin(1.0);
      const StepResult r = env.task.step(env.to_box(a));
      oracle.stepped();
      ++steps;
      replay.add(obs, a, r.reward, r.obs, !bootstraps(env.recorded(r, len), success_is_terminal));
      states.push_back(obs);
      clean_labels.push_back(label);
      obs = r.obs;
      success = success || r.success;
      if (env.ends(r, len)) break;
    }
    if (!success) continue;
    if (relabel) relabelled += relabel_idle(clean_labels, idle, gripper);
    for (std::size_t t = 0; t < states.size(); ++t) labels.add(states[t], clean_labels[t], 0.0, states[t], true);
  }
  return steps;
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

}  // namespace

long relabel_idle(std::vector<Eigen::VectorXd>& labels, const std::vector<bool>& idle, const std::vector<int>& gripper) {
  if (idle.size() != labels.size()) throw Error("relabel_idle: one idle flag per label is needed");
  long changed = 0;
  const Eigen::VectorXd* next = nullptr;  // the label of the next step that acts
  for (std::size_t t = labels.size(); t-- > 0;) {
    if (!idle[t]) {
      next = &labels[t];
      continue;
    }
    if (next == nullptr) continue;
    Eigen::VectorXd relabelled = *next;
    for (int k : gripper) relabelled[k] = labels[t][k];
    labels[t] = relabelled;
    ++changed;
  }
  return changed;
}

LearnerOptions parse_options(const Params& p) {
  LearnerOptions o;
  o.method = p.str("method");
  parse_method(o.method);
  o.hidden = static_cast<int>(p.integer("hidden"));
  o.layers = static_cast<int>(p.integer("layers"));
  o.lr = p.num("lr");
  o.batch = static_cast<int>(p.integer("batch"));
  o.gamma = p.num("gamma");
  o.tau = p.num("tau");
  o.learning_starts = p.integer("learning_starts");
  o.utd = p.num("utd");
  o.kl_weight = p.num("kl_weight");
  o.kl_schedule = p.str("kl_schedule");
  o.kl_decay_steps = p.integer("kl_decay_steps");
  o.bc_epochs = static_cast<int>(p.integer("bc_epochs"));
  o.bc_weight_decay = p.num("bc_weight_decay");
  o.critic_warmup_steps = p.integer("critic_warmup_steps");
  o.eval_every = p.integer("eval_every");
  o.eval_episodes = static_cast<int>(p.integer("eval_episodes"));
  o.final_eval_episodes = static_cast<int>(p.integer("final_eval_episodes"));
  o.checkpoint_every = p.integer("checkpoint_every");
  o.threads = static_cast<int>(p.integer("threads"));
  o.seed = p.integer("seed");
  o.alpha_init = p.num("alpha_init");
  o.alpha_max = p.num("alpha_max");
  o.target_entropy = p.str("target_entropy");
  o.entropy = p.str("entropy");
  o.backup_entropy = p.flag("backup_entropy");
  o.log_std_min = p.num("log_std_min");
  o.log_std_max = p.num("log_std_max");
  o.expert_log_std_min = p.num("expert_log_std_min");
  o.actor_from_expert = p.flag("actor_from_expert");
  o.dagger = p.flag("dagger");
  o.noisy_demos = static_cast<int>(p.integer("noisy_demos"));
  o.noisy_demo_budget = p.integer("noisy_demo_budget");
  o.demo_noise = p.num("demo_noise");
  o.demo_lag = static_cast<int>(p.integer("demo_lag"));
  o.demo_spread = static_cast<int>(p.integer("demo_spread"));
  o.relabel_idle = p.flag("relabel_idle");
  o.trace_episodes = static_cast<int>(p.integer("trace_episodes"));
  o.normalise_obs = p.flag("normalise_obs");
  o.obs_std_floor = p.num("obs_std_floor");
  o.terminate_on_success = p.flag("terminate_on_success");
  o.success_is_terminal = p.flag("success_is_terminal");
  o.bc_action_clip = p.num("bc_action_clip");
  o.buffer_size = p.integer("buffer_size");
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw Error("learner/sac_dpo: " + what);
  };
  need(o.hidden >= 1 && o.layers >= 1, "hidden and layers must be at least 1");
  need(o.lr > 0, "lr must be > 0");
  need(o.batch >= 1, "batch must be at least 1");
  need(o.gamma >= 0 && o.gamma < 1, "gamma must be in [0, 1)");
  need(o.tau > 0 && o.tau <= 1, "tau must be in (0, 1]");
  need(o.learning_starts >= 0, "learning_starts must be >= 0");
  need(o.utd >= 0, "utd must be >= 0");
  need(o.kl_weight >= 0, "kl_weight must be >= 0");
  need(o.kl_schedule == "constant" || o.kl_schedule == "linear-decay" || o.kl_schedule == "gated",
       "kl_schedule '" + o.kl_schedule + "' is not one of constant, linear-decay, gated");
  need(o.kl_decay_steps >= 0, "kl_decay_steps must be >= 0");
  need(o.bc_epochs >= 0 && o.critic_warmup_steps >= 0 && o.bc_weight_decay >= 0,
       "bc_epochs, bc_weight_decay and critic_warmup_steps must be >= 0");
  need(o.eval_every >= 0 && o.eval_episodes >= 0 && o.final_eval_episodes >= 0,
       "eval_every, eval_episodes and final_eval_episodes must be >= 0");
  need(o.checkpoint_every >= 0, "checkpoint_every must be >= 0");
  need(o.threads >= 1, "threads must be at least 1");
  need(o.alpha_init > 0, "alpha_init must be > 0");
  need(o.alpha_max >= 0, "alpha_max must be >= 0 (0: no cap)");
  need(o.target_entropy != "expert-batch" || o.method == "dpo", "target_entropy 'expert-batch' needs method dpo");
  if (o.target_entropy != "auto" && o.target_entropy != "expert" && o.target_entropy != "expert-batch") {
    std::size_t used = 0;
    bool ok = true;
    try {
      std::stod(o.target_entropy, &used);
    } catch (const std::exception&) {
      ok = false;
    }
    need(ok && used == o.target_entropy.size(), "target_entropy must be 'auto', 'expert', 'expert-batch' or a number");
  }
  need(o.entropy == "squashed" || o.entropy == "gaussian",
       "entropy '" + o.entropy + "' is not one of squashed, gaussian");
  need(o.log_std_min < o.log_std_max && o.expert_log_std_min < o.log_std_max,
       "log_std_min and expert_log_std_min must be below log_std_max");
  need(o.bc_action_clip > 0 && o.bc_action_clip < 1, "bc_action_clip must be in (0, 1)");
  need(o.buffer_size >= 1, "buffer_size must be at least 1");
  need(o.obs_std_floor > 0, "obs_std_floor must be > 0");
  need(o.noisy_demos >= 0 && o.noisy_demo_budget >= 0 && o.demo_noise >= 0 && o.demo_lag >= 0,
       "noisy_demos, noisy_demo_budget, demo_noise and demo_lag must be >= 0");
  need(o.demo_spread >= 1, "demo_spread must be at least 1");
  need(o.trace_episodes >= 0, "trace_episodes must be >= 0");
  return o;
}

std::string fingerprint(const LearnerOptions& o) {
  std::ostringstream s;
  s << "method=" << o.method << " hidden=" << o.hidden << " layers=" << o.layers << " lr=" << number(o.lr)
    << " batch=" << o.batch << " gamma=" << number(o.gamma) << " tau=" << number(o.tau)
    << " learning_starts=" << o.learning_starts << " utd=" << number(o.utd) << " kl_weight=" << number(o.kl_weight)
    << " kl_schedule=" << o.kl_schedule << " kl_decay_steps=" << o.kl_decay_steps << " bc_epochs=" << o.bc_epochs << " bc_weight_decay=" << number(o.bc_weight_decay)
    << " critic_warmup_steps=" << o.critic_warmup_steps << " eval_every=" << o.eval_every
    << " eval_episodes=" << o.eval_episodes << " final_eval_episodes=" << o.final_eval_episodes << " seed=" << o.seed << " alpha_init=" << number(o.alpha_init)
    << " alpha_max=" << number(o.alpha_max)
    << " target_entropy=" << o.target_entropy << " entropy=" << o.entropy << " backup_entropy=" << o.backup_entropy << " log_std=" << number(o.log_std_min) << ","
    << number(o.log_std_max) << " expert_log_std_min=" << number(o.expert_log_std_min) << " actor_from_expert=" << o.actor_from_expert
    << " dagger=" << o.dagger << " noisy_demos=" << o.noisy_demos << " noisy_demo_budget=" << o.noisy_demo_budget << " demo_noise=" << number(o.demo_noise) << " demo_lag=" << o.demo_lag
    << " demo_spread=" << o.demo_spread << " relabel_idle=" << o.relabel_idle
    << " normalise_obs=" << o.normalise_obs << " obs_std_floor=" << number(o.obs_std_floor)
    << " terminate_on_success=" << o.terminate_on_success << " success_is_terminal=" << o.success_is_terminal
    << " bc_action_clip=" << number(o.bc_action_clip) << " buffer_size=" << o.buffer_size;
  return s.str();
}

LearnResult learn(const LearnerOptions& o, const LearnRequest& req) {
  LearnResult res;
  if (req.task == nullptr) {
    res.error = "no task to learn on";
    return res;
  }
  set_threads(o.threads);
  keep_freed_memory();
  const Method method = parse_method(o.method);
  const std::uint64_t seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : req.seed;
  Task& task = *req.task;
  const TaskSpec& spec = task.spec();

  Env env{task, spec.action_low, spec.action_high, spec.horizon, o.terminate_on_success};
  if (env.low.size() == 0) {
    env.low = Eigen::VectorXd::Constant(task.action_model().dim(), -1.0);
    env.high = Eigen::VectorXd::Constant(task.action_model().dim(), 1.0);
  }
  const int act_dim = static_cast<int>(env.low.size());
  const int obs_dim = static_cast<int>(task.reset(episode_seed(seed, kTrainSeedBase)).size());

  long demo_steps = 0;
  for (const auto& ep : req.demonstrations) demo_steps += static_cast<long>(ep.size());
  const long learner_budget = std::max(0L, req.budget - req.used);
  const int final_episodes = o.final_eval_episodes > 0 ? o.final_eval_episodes : o.eval_episodes;

  AgentConfig ac;
  ac.obs_dim = obs_dim;
  ac.act_dim = act_dim;
  ac.hidden = o.hidden;
  ac.layers = o.layers;
  ac.lr = o.lr;
  ac.gamma = o.gamma;
  ac.tau = o.tau;
  ac.alpha_init = o.alpha_init;
  ac.alpha_max = o.alpha_max;
  const bool named_target = o.target_entropy == "auto" || o.target_entropy == "expert" || o.target_entropy == "expert-batch";
  ac.target_entropy = named_target ? -static_cast<double>(act_dim) : std::stod(o.target_entropy);
  ac.expert_batch_target = o.target_entropy == "expert-batch";
  ac.log_std_min = o.log_std_min;
  ac.log_std_max = o.log_std_max;
  ac.expert_log_std_min = o.expert_log_std_min;
  ac.gaussian_entropy = o.entropy == "gaussian";
  ac.backup_entropy = o.backup_entropy;
  ac.method = method;
  ac.seed = seed;
  Agent agent(ac);
  ReplayBuffer replay(obs_dim, act_dim, std::max(1L, std::min(o.buffer_size, demo_steps + learner_budget)));
  ReplayBuffer planned(obs_dim, act_dim, std::max(1L, demo_steps));
  // With dagger, D_p plus the planner's labels of the learner's states: what π^E keeps learning.
  const bool dagger = o.dagger && method != Method::Sac && req.oracle != nullptr && demo_steps > 0;
  if (dagger) env.oracle = req.oracle.get();
  ReplayBuffer labelled(obs_dim, act_dim, dagger ? demo_steps + learner_budget : 1);
  const bool noisy = (o.noisy_demos > 0 || o.noisy_demo_budget > 0) && method != Method::Sac && req.oracle != nullptr && demo_steps > 0;
  ReplayBuffer noisy_labels(obs_dim, act_dim, noisy ? std::max(1L, learner_budget) : 1);

  std::ostringstream fps;
  fps << fingerprint(o) << " task=" << spec.full_name() << " run_seed=" << req.seed << " budget=" << req.budget
      << " used=" << req.used << " demo_steps=" << demo_steps << " obs_dim=" << obs_dim;
  const std::string fp = fps.str();
  const bool checkpoints = !req.checkpoint_dir.empty();
  const fs::path ckpt = req.checkpoint_dir / kCheckpointFile;

  const bool gated = o.kl_schedule == "gated";
  auto reg_weight = [&](long step) {
    if (o.kl_schedule != "linear-decay") return o.kl_weight;
    const double horizon = static_cast<double>(o.kl_decay_steps > 0 ? o.kl_decay_steps : std::max(1L, learner_budget));
    return o.kl_weight * std::max(0.0, 1.0 - static_cast<double>(step) / horizon);
  };

  LoopState st;
  st.target_entropy = ac.target_entropy;
  bool resumed = false;
  if (req.resume && checkpoints && fs::exists(ckpt)) {
    load_checkpoint(ckpt, fp, agent, replay, planned, labelled, st);
    agent.set_target_entropy(st.target_entropy);
    resumed = true;
    restore_episode(env, seed, st);
  } else {
    // D_p and D start with the planner's transitions (actions clipped as the task clips them);
    // BC's labels are their actions, with relabel_idle the idle ones relabelled.
    const std::vector<int> gripper = gripper_channels(task.action_model());
    ReplayBuffer expert_labels(obs_dim, act_dim, std::max(1L, demo_steps));
    for (const auto& ep : req.demonstrations) {
      std::vector<Eigen::VectorXd> labels;
      std::vector<bool> idle;
      for (const auto& t : ep) {
        if (t.obs.size() != obs_dim || t.next_obs.size() != obs_dim || t.action.size() != act_dim)
          throw Error("a demonstration transition has other sizes than the task's observation and action");
        const Eigen::VectorXd a = env.to_unit(t.action);
        const bool nb = !bootstraps(t, o.success_is_terminal);
        planned.add(t.obs, a, t.reward, t.next_obs, nb);
        replay.add(t.obs, a, t.reward, t.next_obs, nb);
        if (dagger) labelled.add(t.obs, a, t.reward, t.next_obs, nb);
        labels.push_back(a);
        idle.push_back(t.idle);
      }
      if (o.relabel_idle) st.relabelled += relabel_idle(labels, idle, gripper);
      for (std::size_t k = 0; k < ep.size(); ++k) expert_labels.add(ep[k].obs, labels[k], 0.0, ep[k].obs, true);
    }
    if (noisy) {
      std::vector<Eigen::VectorXd> starts;
      for (const auto& ep : req.demonstrations)
        if (!ep.empty()) starts.push_back(ep.front().obs);
      st.step = noisy_demonstrations(env, *req.oracle, agent, seed, o.noisy_demos, o.noisy_demo_budget, o.demo_noise, o.demo_lag,
                                     o.demo_spread, starts, learner_budget, o.success_is_terminal, o.relabel_idle, replay,
                                     noisy_labels, st.relabelled);
      st.noisy_demo_steps = st.step;
      st.noisy_labels = noisy_labels.size();
    }
    if (planned.size() > 0 && demo_steps > 0) {
      const Batch demos = noisy_labels.size() > 0 ? concat(expert_labels.all(), noisy_labels.all()) : expert_labels.all();
      if (o.normalise_obs) agent.set_obs_normaliser(demos.obs, o.obs_std_floor);
      if (method != Method::Sac) {
        st.bc_nll = agent.train_expert(demos, o.bc_epochs, o.batch, o.bc_action_clip, o.bc_weight_decay);
        if (o.actor_from_expert) agent.actor_from_expert();
        if (o.target_entropy == "expert" || o.target_entropy == "expert-batch") {
          // π is held near π^E by the KL; an entropy target the expert cannot meet would make
          // α grow without bound and drown the reward in the soft values (docs/learning.md).
          st.target_entropy = agent.expert_entropy(demos.obs, 4);
          agent.set_target_entropy(st.target_entropy);
        }
      }
      // Critic warm-up on D_p with the actor frozen, so that the first actor updates do not
      // follow a random critic away from the BC initialisation.
      for (long k = 0; k < o.critic_warmup_steps; ++k) {
        st.warmup_loss = agent.critic_step(planned.sample(o.batch, agent.gen));
        ++st.warmup_updates;
      }
    }
    st.curve.push_back(evaluate(agent, env, seed, learner_budget == 0 ? final_episodes : o.eval_episodes,
                                req.used + st.step));
  }

  const long every = o.progress_every > 0 ? o.progress_every : std::max(1L, learner_budget / 200);
  auto status = [&]() {
    char b[200];
    const LearningCurvePoint& p = st.curve.back();
    std::snprintf(b, sizeof b, "%s%s | eval@%ld success %.0f%% return %.1f | alpha %.3g | Q %.1f", o.method.c_str(),
                  resumed ? " (resumed)" : "", p.env_steps, 100 * p.success_rate, p.mean_return, st.last.alpha,
                  st.last.q);
    return std::string(b);
  };
  if (req.progress) req.progress(req.used + st.step, req.budget, status());

  while (st.step < learner_budget) {
    if (!st.in_episode) {
      st.obs = task.reset(episode_seed(seed, kTrainSeedBase + static_cast<int>(st.episode)));
      st.in_episode = true;
      st.ep_success = false;
      st.ep_return = 0;
      st.ep_length = 0;
      st.actions.clear();
      if (dagger && env.oracle->begin_episode()) ++st.oracle_plans;
    }
    Eigen::VectorXd a;
    if (st.step < o.learning_starts) {
      const torch::Tensor u = torch::rand({act_dim}, agent.gen, torch::kFloat64) * 2.0 - 1.0;
      a = Eigen::Map<const Eigen::VectorXd>(u.data_ptr<double>(), act_dim);
    } else {
      a = agent.act(st.obs, false);
    }
    if (dagger) {
      // The planner's action here is the label; only the state and the label are used.
      if (const std::optional<Action> label = env.oracle->action())
        labelled.add(st.obs, env.to_unit(*label), 0.0, st.obs, true);
    }
    const StepResult r = task.step(env.to_box(a));
    if (dagger) env.oracle->stepped();
    ++st.ep_length;
    replay.add(st.obs, a, r.reward, r.obs, !bootstraps(env.recorded(r, st.ep_length), o.success_is_terminal));
    st.actions.push_back(a);
    st.obs = r.obs;
    st.ep_return += r.reward;
    st.ep_success = st.ep_success || r.success;
    if (env.ends(r, st.ep_length)) {
      st.in_episode = false;
      ++st.episode;
      ++st.episodes_done;
      st.train_successes += st.ep_success ? 1 : 0;
    }
    ++st.step;

    if (st.step > o.learning_starts) {
      st.credit += o.utd;
      while (st.credit >= 1.0) {
        const Batch b = replay.sample(o.batch, agent.gen);
        Batch demos;
        if (method == Method::Bc && planned.size() > 0 && demo_steps > 0) demos = planned.sample(o.batch, agent.gen);
        st.last = agent.update(b, demos.size() > 0 ? &demos : nullptr, reg_weight(st.step), gated);
        if (dagger) st.expert_nll = agent.expert_step(labelled.sample(o.batch, agent.gen), o.bc_action_clip);
        ++st.updates;
        st.credit -= 1.0;
      }
    }

    const long total = req.used + st.step;
    if (st.step == learner_budget || (o.eval_every > 0 && total % o.eval_every == 0)) {
      st.curve.push_back(evaluate(agent, env, seed, st.step == learner_budget ? final_episodes : o.eval_episodes, total));
      restore_episode(env, seed, st);
    }
    if (checkpoints && (st.step == learner_budget || (o.checkpoint_every > 0 && st.step % o.checkpoint_every == 0)))
      save_checkpoint(ckpt, fp, agent, replay, planned, labelled, st, act_dim);
    if (req.progress && (st.step % every == 0 || st.step == learner_budget)) req.progress(total, req.budget, status());
  }

  if (checkpoints) {
    if (learner_budget == 0) save_checkpoint(ckpt, fp, agent, replay, planned, labelled, st, act_dim);
    res.policy_file = req.checkpoint_dir / kPolicyFile;
    export_actor(*agent.actor, ac, env.low, env.high, res.policy_file);
  }
  res.traces = trace_policy(agent, env, req.oracle.get(), seed, o.trace_episodes);
  res.ok = true;
  res.curve = st.curve;
  res.env_steps = req.used + st.step;
  res.updates = st.updates;
  res.stats = {{"critic_loss", st.last.critic_loss},
               {"actor_loss", st.last.actor_loss},
               {"alpha", agent.alpha()},
               {"entropy", st.last.entropy},
               {"q", st.last.q},
               {method == Method::Bc ? "bc_loss" : "kl", st.last.reg},
               {"reg_active", st.last.reg_active},
               {"reg_weight", method == Method::Sac ? 0.0 : reg_weight(st.step)},
               {"bc_nll", st.bc_nll},
               {"target_entropy", st.target_entropy},
               {"warmup_updates", static_cast<double>(st.warmup_updates)},
               {"warmup_critic_loss", st.warmup_loss},
               {"demo_transitions", static_cast<double>(demo_steps)},
               {"train_episodes", static_cast<double>(st.episodes_done)},
               {"train_success_rate",
                st.episodes_done > 0 ? static_cast<double>(st.train_successes) / st.episodes_done : 0.0},
               {"replay_mismatches", static_cast<double>(st.replay_mismatches)}};
  if (dagger) {
    res.stats["labelled_states"] = static_cast<double>(labelled.size() - demo_steps);
    res.stats["oracle_plans"] = static_cast<double>(st.oracle_plans);
    res.stats["expert_nll"] = st.expert_nll;
  }
  if (noisy) {
    res.stats["noisy_demo_steps"] = static_cast<double>(st.noisy_demo_steps);
    res.stats["noisy_labels"] = static_cast<double>(st.noisy_labels);
  }
  if (o.relabel_idle) res.stats["relabelled_labels"] = static_cast<double>(st.relabelled);
  if (method == Method::Sac) {
    res.stats.erase("kl");
    res.stats.erase("reg_active");
  }
  return res;
}

}  // namespace lwm::sac
