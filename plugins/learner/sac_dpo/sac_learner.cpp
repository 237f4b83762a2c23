// learner/sac_dpo's learn(): the phases of one unit, in order: the planner's demonstrations,
// noisy demonstrations, the expert and the critic's warm-up, interaction, the final choice, and
// the results.
#include "sac_learner.hpp"

#include "learner_loop.hpp"
#include "noisy_demos.hpp"

#include <lwm/episode_runner.hpp>
#include <lwm/error.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>

namespace fs = std::filesystem;

namespace lwm::sac {

namespace {

/// The agent's configuration from the options and the task's sizes.
AgentConfig agent_config(const LearnerOptions& o, Method method, int obs_dim, int act_dim, bool demos,
                         std::uint64_t seed) {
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
  ac.critic_norm = o.critic_norm;
  ac.expert_members = o.expert_ensemble;
  ac.expert_chunk = o.expert_chunk;
  ac.bc_squared_error = o.bc_loss == "squared-error";
  ac.ibrl = o.ibrl && method != Method::Sac && demos;  // an expert fitted to something
  ac.prev_action_input = o.prev_action_input;
  ac.time_input = o.time_input;
  ac.method = method;
  ac.seed = seed;
  return ac;
}

/// hold_unused_channels: the normalised action channels on which every planner demonstration
/// step gives the same value (to 1e-9) are held there (Env::held). None without demonstrations.
void held_channels(Env& env, const std::vector<EpisodeTransitions>& demos) {
  Eigen::VectorXd first, lo, hi;
  for (const auto& ep : demos)
    for (const auto& t : ep) {
      if (t.action.size() != env.low.size()) throw Error("a demonstration action has another size than the task's");
      const Eigen::VectorXd a = env.to_unit(t.action);
      if (first.size() == 0) first = lo = hi = a;
      lo = lo.cwiseMin(a);
      hi = hi.cwiseMax(a);
    }
  env.held.clear();
  env.held_value = first;
  for (Eigen::Index k = 0; k < first.size(); ++k)
    if (hi[k] - lo[k] <= 1e-9) env.held.push_back(static_cast<int>(k));
}

/// One unit's learning, as named phases over shared state. The constructor sizes everything from
/// the options, the task and the demonstrations; learn() below runs the phases in order.
class LearnerRun {
 public:
  LearnerRun(const LearnerOptions& o, const LearnRequest& req);

  /// Loads the checkpoint when asked to and there is one; false when starting afresh.
  bool resume();
  /// Phase 1, the planner's demonstrations: D_p and D start with its transitions (actions
  /// clipped as the task clips them); BC's labels are their actions.
  void planner_demonstrations();
  /// Phase 2, noisy demonstrations: more labels for BC, near the plan.
  void noisy_demonstrations();
  /// Phase 3, the expert: BC by maximum likelihood, then the critic's warm-up on D_p; then the
  /// first evaluation.
  void fit_expert();
  /// Phase 4, interaction: SAC (with the method's regulariser) on the rest of the budget, with
  /// the final choice of policy, evaluations, checkpoints and progress on the way.
  void interact();
  /// Phase 5, the results: the exported policy, traces and statistics.
  LearnResult results();

 private:
  void begin_training_episode();
  void training_step();
  void updates();
  void choose_final_policy(long total);
  void select_expert_member();
  double reg_weight(long step) const;
  std::string status() const;
  void save() { save_checkpoint(ckpt_, fp_, agent_, replay_, planned_, labelled_, st_, act_dim_); }

  const LearnerOptions& o_;
  const LearnRequest& req_;
  const Method method_;
  const std::uint64_t seed_;
  Task& task_;
  Env env_;
  int act_dim_ = 0, task_obs_dim_ = 0, obs_dim_ = 0;
  long demo_steps_ = 0, longest_demo_ = 0, learner_budget_ = 0;
  int final_episodes_ = 0;
  AgentConfig ac_;
  std::unique_ptr<Agent> agent_ptr_;
  Agent& agent_;
  ReplayBuffer replay_, planned_;
  bool dagger_ = false;  ///< D_p plus the planner's labels of the learner's states: what π^E keeps learning
  ReplayBuffer labelled_;
  bool noisy_ = false;
  ReplayBuffer noisy_labels_;
  ChunkMemory train_memory_;         ///< the training episode's expert predictions (expert_chunk)
  std::string fp_;
  bool checkpoints_ = false;
  fs::path ckpt_;
  bool select_ = false, resumed_ = false;
  bool sample_ = false;  ///< the policy acts with samples (act_mode sample, or chosen)
  LoopState st_;

  static Env make_env(const LearnerOptions& o, Task& task);
  static std::unique_ptr<Agent> make_agent(LearnerRun& r);
};

Env LearnerRun::make_env(const LearnerOptions& o, Task& task) {
  const TaskSpec& spec = task.spec();
  Env env{task, spec.action_low, spec.action_high, spec.horizon, o.terminate_on_success};
  if (env.low.size() == 0) {
    env.low = Eigen::VectorXd::Constant(task.action_model().dim(), -1.0);
    env.high = Eigen::VectorXd::Constant(task.action_model().dim(), 1.0);
  }
  env.prev_action_input = o.prev_action_input;
  env.time_input = o.time_input;
  if (o.time_input && env.horizon <= 0)
    throw Error("learner.time_input needs a task with a horizon; " + spec.full_name() + " has none");
  return env;
}

std::unique_ptr<Agent> LearnerRun::make_agent(LearnerRun& r) {
  r.act_dim_ = static_cast<int>(r.env_.low.size());
  r.task_obs_dim_ = static_cast<int>(r.task_.reset(episode_seed(r.seed_, kTrainSeedBase)).size());
  r.obs_dim_ = r.task_obs_dim_ + r.env_.extra_inputs();  // what the networks see
  for (const auto& ep : r.req_.demonstrations) {
    r.demo_steps_ += static_cast<long>(ep.size());
    r.longest_demo_ = std::max(r.longest_demo_, static_cast<long>(ep.size()));
  }
  r.learner_budget_ = std::max(0L, r.req_.budget - r.req_.used);
  if (r.o_.hold_unused_channels && r.method_ != Method::Sac) held_channels(r.env_, r.req_.demonstrations);
  r.final_episodes_ = r.o_.final_eval_episodes > 0 ? r.o_.final_eval_episodes : r.o_.eval_episodes;
  r.ac_ = agent_config(r.o_, r.method_, r.obs_dim_, r.act_dim_, r.demo_steps_ > 0, r.seed_);
  r.ac_.horizon = r.env_.horizon;
  return std::make_unique<Agent>(r.ac_);
}

LearnerRun::LearnerRun(const LearnerOptions& o, const LearnRequest& req)
    : o_(o),
      req_(req),
      method_(parse_method(o.method)),
      seed_(o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : req.seed),
      task_(*req.task),
      env_(make_env(o, *req.task)),
      agent_ptr_(make_agent(*this)),
      agent_(*agent_ptr_),
      replay_(obs_dim_, act_dim_, std::max(1L, std::min(o.buffer_size, demo_steps_ + learner_budget_))),
      planned_(obs_dim_, act_dim_, std::max(1L, demo_steps_)),
      dagger_(o.dagger && method_ != Method::Sac && req.oracle != nullptr && demo_steps_ > 0),
      labelled_(obs_dim_, act_dim_, dagger_ ? demo_steps_ + learner_budget_ : 1),
      noisy_((o.noisy_demos > 0 || o.noisy_demo_budget > 0 || o.noisy_demo_share > 0) && method_ != Method::Sac &&
             req.oracle != nullptr && demo_steps_ > 0),
      noisy_labels_(obs_dim_, act_dim_, noisy_ ? std::max(1L, learner_budget_) : 1),
      train_memory_(o.expert_chunk) {
  if (dagger_) env_.oracle = req.oracle.get();
  std::ostringstream fps;
  fps << fingerprint(o) << "task=" << task_.spec().full_name() << " run_seed=" << req.seed << " budget=" << req.budget
      << " used=" << req.used << " demo_steps=" << demo_steps_ << " obs_dim=" << obs_dim_;
  fp_ = fps.str();
  checkpoints_ = !req.checkpoint_dir.empty();
  ckpt_ = req.checkpoint_dir / kCheckpointFile;
  select_ = o.select_episodes > 0 && method_ != Method::Sac && demo_steps_ > 0;
  sample_ = o.act_mode == "sample";
  st_.target_entropy = ac_.target_entropy;
}

double LearnerRun::reg_weight(long step) const {
  if (o_.kl_schedule != "linear-decay") return o_.kl_weight;
  const double horizon =
      static_cast<double>(o_.kl_decay_steps > 0 ? o_.kl_decay_steps : std::max(1L, learner_budget_));
  return o_.kl_weight * std::max(0.0, 1.0 - static_cast<double>(step) / horizon);
}

std::string LearnerRun::status() const {
  char b[200];
  const LearningCurvePoint& p = st_.curve.back();
  std::snprintf(b, sizeof b, "%s%s | eval@%ld success %.0f%% return %.1f | alpha %.3g | Q %.1f", o_.method.c_str(),
                resumed_ ? " (resumed)" : "", p.env_steps, 100 * p.success_rate, p.mean_return, st_.last.alpha,
                st_.last.q);
  return b;
}

bool LearnerRun::resume() {
  if (!(req_.resume && checkpoints_ && fs::exists(ckpt_))) return false;
  load_checkpoint(ckpt_, fp_, agent_, replay_, planned_, labelled_, st_);
  agent_.set_target_entropy(st_.target_entropy);
  resumed_ = true;
  // The training episode's expert predictions, as training_step's act() made them: IBRL's
  // proposals at every step after the random ones.
  const long first = st_.step - static_cast<long>(st_.actions.size());
  std::function<void(const Eigen::VectorXd&, long)> seen;
  if (ac_.ibrl && ac_.expert_chunk > 1)
    seen = [&](const Eigen::VectorXd& in, long t) {
      if (first + t >= o_.learning_starts) agent_.remember_expert(in, t, train_memory_);
    };
  restore_episode(env_, seed_, st_, seen);
  return true;
}

void LearnerRun::planner_demonstrations() {
  for (const auto& ep : req_.demonstrations) {
    Eigen::VectorXd prev;
    long elapsed = 0;
    for (const auto& t : ep) {
      if (t.obs.size() != task_obs_dim_ || t.next_obs.size() != task_obs_dim_ || t.action.size() != act_dim_)
        throw Error("a demonstration transition has other sizes than the task's observation and action");
      const Eigen::VectorXd a = env_.to_unit(t.action);
      const Eigen::VectorXd in = env_.input(t.obs, prev, elapsed), next_in = env_.input(t.next_obs, a, elapsed + 1);
      ++elapsed;
      const bool nb = !bootstraps(t, o_.success_is_terminal);
      planned_.add(in, a, t.reward, next_in, nb);
      replay_.add(in, a, t.reward, next_in, nb);
      if (dagger_) labelled_.add(in, a, t.reward, next_in, nb);
      prev = a;
    }
  }
}

void LearnerRun::noisy_demonstrations() {
  if (!noisy_) return;
  NoisyDemoOptions no;
  no.episodes = o_.noisy_demos;
  no.step_cap = tighter_cap(o_.noisy_demo_budget,
                            o_.noisy_demo_share > 0 ? std::lround(o_.noisy_demo_share * learner_budget_) : 0);
  no.max_steps = learner_budget_;
  no.cut_length = o_.noisy_demo_cut > 0 ? std::max(1L, std::lround(o_.noisy_demo_cut * longest_demo_)) : 0;
  no.noise = o_.demo_noise;
  no.adapt = o_.demo_noise_adapt;
  no.target = o_.demo_noise_target;
  no.max_lag = o_.demo_lag;
  no.spread = o_.demo_spread;
  no.clean_share = o_.clean_demo_share;
  no.success_is_terminal = o_.success_is_terminal;
  std::vector<Eigen::VectorXd> starts;
  for (const auto& ep : req_.demonstrations)
    if (!ep.empty()) starts.push_back(ep.front().obs);  // the task's observations: spread_start compares resets
  const NoisyDemoResult nr =
      lwm::sac::noisy_demonstrations(env_, *req_.oracle, agent_.gen, seed_, no, starts, replay_, noisy_labels_);
  st_.step = st_.noisy_demo_steps = nr.steps;
  st_.noisy_labels = noisy_labels_.size();
  st_.noisy_episodes = nr.episodes;
  st_.noisy_failed = nr.failed;
  st_.clean_demos = nr.clean;
  st_.noisy_final_std = nr.final_noise;
}

void LearnerRun::fit_expert() {
  if (planned_.size() > 0 && demo_steps_ > 0) {
    const Batch demos = noisy_labels_.size() > 0 ? concat(planned_.all(), noisy_labels_.all()) : planned_.all();
    if (o_.normalise_obs)
      agent_.set_obs_normaliser(demos.obs, to_tensor(env_.std_floors(task_obs_dim_, o_.obs_floor_share, o_.obs_std_floor)));
    if (method_ != Method::Sac) {
      ChunkTargets chunks;
      if (o_.expert_chunk > 1) {
        // Rows: the planner's episodes, then the noisy labels. A noisy episode's later labels
        // answer its noise and its late gripper, not the plan, so each of its rows teaches its
        // own action only: one step long (docs/notes/learning-log-11.md).
        std::vector<long> lengths;
        for (const auto& ep : req_.demonstrations) lengths.push_back(static_cast<long>(ep.size()));
        lengths.insert(lengths.end(), static_cast<std::size_t>(noisy_labels_.size()), 1L);
        chunks = chunk_targets(demos.act, lengths, o_.expert_chunk);
      }
      st_.bc_nll = agent_.train_expert(demos, o_.bc_epochs, o_.batch, o_.bc_action_clip, o_.bc_weight_decay,
                                       o_.expert_chunk > 1 ? &chunks : nullptr);
      if (o_.expert_select > 0) select_expert_member();
      // At most one of the two fits a network to an ensemble (the other then has one network).
      if (o_.expert_distil) st_.distil_kl = agent_.distil_expert(demos, o_.bc_epochs, o_.batch);
      if (o_.actor_from_expert) st_.distil_kl += agent_.actor_from_expert(demos, o_.bc_epochs, o_.batch);
      if (o_.target_entropy == "expert" || o_.target_entropy == "expert-batch") {
        // π is held near π^E by the KL; an entropy target the expert cannot meet would make
        // α grow without bound and drown the reward in the soft values (docs/notes/learning-log-1.md).
        st_.target_entropy = agent_.expert_entropy(demos.obs, 4);
        agent_.set_target_entropy(st_.target_entropy);
      }
    }
    // With the actor frozen, so that the first actor updates do not follow a random critic
    // away from the BC initialisation.
    for (long k = 0; k < o_.critic_warmup_steps; ++k) {
      st_.warmup_loss = agent_.critic_step(mixed_sample(planned_, planned_, o_.batch, o_.demo_ratio, agent_.gen));
      ++st_.warmup_updates;
    }
  }
  st_.curve.push_back(evaluate(agent_, env_, seed_, learner_budget_ == 0 ? final_episodes_ : o_.eval_episodes,
                               req_.used + st_.step, sample_));
}

void LearnerRun::begin_training_episode() {
  st_.obs = task_.reset(episode_seed(seed_, kTrainSeedBase + static_cast<int>(st_.episode)));
  st_.in_episode = true;
  st_.ep_success = false;
  st_.ep_return = 0;
  st_.ep_length = 0;
  st_.actions.clear();
  train_memory_.clear();
  if (dagger_ && env_.oracle->begin_episode()) ++st_.oracle_plans;
}

void LearnerRun::training_step() {
  const Eigen::VectorXd in =
      env_.input(st_.obs, st_.actions.empty() ? Eigen::VectorXd() : st_.actions.back(), st_.ep_length);
  Eigen::VectorXd a;
  if (st_.step < o_.learning_starts) {
    const torch::Tensor u = torch::rand({act_dim_}, agent_.gen, torch::kFloat64) * 2.0 - 1.0;
    a = Eigen::Map<const Eigen::VectorXd>(u.data_ptr<double>(), act_dim_);
  } else {
    a = env_.hold(agent_.act(in, false, nullptr, &train_memory_, st_.ep_length));
  }
  if (dagger_) {
    // The planner's action here is the label; only the state and the label are used.
    if (const std::optional<Action> label = env_.oracle->action())
      labelled_.add(in, env_.to_unit(*label), 0.0, in, true);
  }
  const StepResult r = task_.step(env_.to_box(a));
  if (dagger_) env_.oracle->stepped(r);
  ++st_.ep_length;
  replay_.add(in, a, r.reward, env_.input(r.obs, a, st_.ep_length),
              !bootstraps(env_.recorded(r, st_.ep_length), o_.success_is_terminal));
  st_.actions.push_back(a);
  st_.obs = r.obs;
  st_.ep_return += r.reward;
  st_.ep_success = st_.ep_success || r.success;
  if (env_.ends(r, st_.ep_length)) {
    st_.in_episode = false;
    ++st_.episode;
    ++st_.episodes_done;
    st_.train_successes += st_.ep_success ? 1 : 0;
  }
  ++st_.step;
}

void LearnerRun::updates() {
  if (st_.step <= o_.learning_starts) return;
  const bool gated = o_.kl_schedule == "gated";
  st_.credit += o_.utd;
  while (st_.credit >= 1.0) {
    const Batch b = mixed_sample(replay_, planned_, o_.batch, o_.demo_ratio, agent_.gen);
    Batch demos;
    if (method_ == Method::Bc && planned_.size() > 0 && demo_steps_ > 0) demos = planned_.sample(o_.batch, agent_.gen);
    st_.last = agent_.update(b, demos.size() > 0 ? &demos : nullptr, reg_weight(st_.step), gated);
    if (dagger_) st_.expert_nll = agent_.expert_step(labelled_.sample(o_.batch, agent_.gen), o_.bc_action_clip);
    ++st_.updates;
    st_.credit -= 1.0;
  }
}

void LearnerRun::select_expert_member() {
  // One network's BC is a lottery over its initialisation (docs/notes/learning-log-10.md): each
  // member acts alone with its mean action from validation starts that no other evaluation uses,
  // and the most successful becomes π^E (a tie: the shorter episodes, then the earlier member).
  if (agent_.expert_count() < 2) return;
  const bool as_expert = agent_.acts_as_expert();
  agent_.act_as_expert(true);
  std::vector<LearningCurvePoint> members(static_cast<std::size_t>(agent_.expert_count()));
  for (int k = 0; k < agent_.expert_count(); ++k)
    agent_.with_expert_member(k, [&] {
      members[static_cast<std::size_t>(k)] =
          evaluate(agent_, env_, seed_, o_.expert_select, req_.used + st_.step, false, kExpertSelectSeedBase);
    });
  agent_.act_as_expert(as_expert);
  st_.expert_selected = most_successful(members);
  st_.expert_select_success = members[static_cast<std::size_t>(st_.expert_selected)].success_rate;
  agent_.keep_expert_member(st_.expert_selected);
}

void LearnerRun::choose_final_policy(long total) {
  // The final policy is the trained one or the expert, acting as act_mode says (choose: with
  // its mean or with samples), whichever succeeds more often from validation starts that no
  // evaluation uses; a tie keeps the earlier in this order.
  std::vector<Candidate> order;
  if (o_.act_mode != "sample") order.push_back(policy_mean);
  if (o_.act_mode != "mean") order.push_back(policy_sample);
  if (o_.act_mode != "sample") order.push_back(expert_mean);
  if (o_.act_mode != "mean") order.push_back(expert_sample);
  for (Candidate c : order) {
    agent_.act_as_expert(is_expert(c));
    st_.select[c] = evaluate(agent_, env_, seed_, o_.select_episodes, total, is_sample(c), kSelectSeedBase).success_rate;
    if (st_.selected < 0 || st_.select[c] > st_.select[st_.selected]) st_.selected = c;
  }
  agent_.act_as_expert(is_expert(st_.selected));
  sample_ = is_sample(st_.selected);
}

void LearnerRun::interact() {
  if (st_.selected >= 0) {  // resumed after the choice
    agent_.act_as_expert(is_expert(st_.selected));
    sample_ = is_sample(st_.selected);
  }
  const long every = o_.progress_every > 0 ? o_.progress_every : std::max(1L, learner_budget_ / 200);
  if (req_.progress) req_.progress(req_.used + st_.step, req_.budget, status());
  while (st_.step < learner_budget_) {
    if (!st_.in_episode) begin_training_episode();
    training_step();
    updates();
    const long total = req_.used + st_.step;
    const bool last = st_.step == learner_budget_;
    if (last && select_) choose_final_policy(total);
    if (last || (o_.eval_every > 0 && total % o_.eval_every == 0)) {
      st_.curve.push_back(evaluate(agent_, env_, seed_, last ? final_episodes_ : o_.eval_episodes, total, sample_));
      restore_episode(env_, seed_, st_);
    }
    if (checkpoints_ && (last || (o_.checkpoint_every > 0 && st_.step % o_.checkpoint_every == 0))) save();
    if (req_.progress && (st_.step % every == 0 || last)) req_.progress(total, req_.budget, status());
  }
}

LearnResult LearnerRun::results() {
  LearnResult res;
  if (checkpoints_) {
    if (learner_budget_ == 0) save();
    res.policy_file = req_.checkpoint_dir / kPolicyFile;
    if (agent_.acts_as_expert())  // the expert alone is the policy
      export_actor(*agent_.expert, ac_, env_.low, env_.high, res.policy_file, nullptr, env_.held, env_.held_value,
                   sample_, agent_.expert_more);
    else
      export_actor(*agent_.actor, ac_, env_.low, env_.high, res.policy_file, ac_.ibrl ? &agent_ : nullptr, env_.held,
                   env_.held_value, sample_);
  }
  res.traces = trace_policy(agent_, env_, req_.oracle.get(), seed_, o_.trace_episodes, sample_);
  res.ok = true;
  res.curve = st_.curve;
  res.env_steps = req_.used + st_.step;
  res.updates = st_.updates;
  const LoopState& st = st_;
  res.stats = {{"critic_loss", st.last.critic_loss},
               {"actor_loss", st.last.actor_loss},
               {"alpha", agent_.alpha()},
               {"entropy", st.last.entropy},
               {"q", st.last.q},
               {method_ == Method::Bc ? "bc_loss" : "kl", st.last.reg},
               {"reg_active", st.last.reg_active},
               {"reg_weight", method_ == Method::Sac ? 0.0 : reg_weight(st.step)},
               {"bc_nll", st.bc_nll},
               {"target_entropy", st.target_entropy},
               {"warmup_updates", static_cast<double>(st.warmup_updates)},
               {"warmup_critic_loss", st.warmup_loss},
               {"demo_transitions", static_cast<double>(demo_steps_)},
               {"train_episodes", static_cast<double>(st.episodes_done)},
               {"train_success_rate",
                st.episodes_done > 0 ? static_cast<double>(st.train_successes) / st.episodes_done : 0.0},
               {"replay_mismatches", static_cast<double>(st.replay_mismatches)},
               {"held_channels", static_cast<double>(env_.held.size())}};
  if (o_.expert_ensemble > 1) res.stats["distil_kl"] = st.distil_kl;
  if (o_.expert_ensemble > 1 && o_.expert_select > 0) {
    res.stats["expert_selected"] = st.expert_selected;
    res.stats["expert_select_success"] = st.expert_select_success;
  }
  if (dagger_) {
    res.stats["labelled_states"] = static_cast<double>(labelled_.size() - demo_steps_);
    res.stats["oracle_plans"] = static_cast<double>(st.oracle_plans);
    res.stats["expert_nll"] = st.expert_nll;
  }
  if (noisy_) {
    res.stats["noisy_demo_steps"] = static_cast<double>(st.noisy_demo_steps);
    res.stats["noisy_labels"] = static_cast<double>(st.noisy_labels);
    res.stats["noisy_episodes"] = static_cast<double>(st.noisy_episodes);
    res.stats["noisy_failed"] = static_cast<double>(st.noisy_failed);
    res.stats["clean_demos"] = static_cast<double>(st.clean_demos);
    res.stats["noisy_final_std"] = st.noisy_final_std;
  }
  if (select_) {
    res.stats["selected_expert"] = is_expert(st.selected) ? 1.0 : 0.0;
    res.stats["selected_sample"] = is_sample(st.selected) ? 1.0 : 0.0;
    const char* keys[] = {"select_policy_success", "select_expert_success", "select_policy_sample_success",
                          "select_expert_sample_success"};
    for (int c = 0; c < 4; ++c)
      if (st.select[c] >= 0) res.stats[keys[c]] = st.select[c];
  }
  if (method_ == Method::Sac) {
    res.stats.erase("kl");
    res.stats.erase("reg_active");
  }
  return res;
}

}  // namespace

LearnResult learn(const LearnerOptions& o, const LearnRequest& req) {
  if (req.task == nullptr) {
    LearnResult res;
    res.error = "no task to learn on";
    return res;
  }
  set_threads(o.threads);
  keep_freed_memory();
  LearnerRun run(o, req);
  if (!run.resume()) {
    run.planner_demonstrations();
    run.noisy_demonstrations();
    run.fit_expert();
  }
  run.interact();
  return run.results();
}

}  // namespace lwm::sac
