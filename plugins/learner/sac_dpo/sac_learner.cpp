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

}  // namespace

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
  env.prev_action_input = o.prev_action_input;
  env.time_input = o.time_input;
  if (o.time_input && env.horizon <= 0) throw Error("learner.time_input needs a task with a horizon; " + spec.full_name() + " has none");
  const int task_obs_dim = static_cast<int>(task.reset(episode_seed(seed, kTrainSeedBase)).size());
  const int obs_dim = task_obs_dim + env.extra_inputs();  // what the networks see

  long demo_steps = 0, longest_demo = 0;
  for (const auto& ep : req.demonstrations) {
    demo_steps += static_cast<long>(ep.size());
    longest_demo = std::max(longest_demo, static_cast<long>(ep.size()));
  }
  const long learner_budget = std::max(0L, req.budget - req.used);
  if (o.hold_unused_channels && method != Method::Sac) held_channels(env, req.demonstrations);
  const int final_episodes = o.final_eval_episodes > 0 ? o.final_eval_episodes : o.eval_episodes;

  AgentConfig ac = agent_config(o, method, obs_dim, act_dim, demo_steps > 0, seed);
  ac.horizon = env.horizon;
  Agent agent(ac);
  ReplayBuffer replay(obs_dim, act_dim, std::max(1L, std::min(o.buffer_size, demo_steps + learner_budget)));
  ReplayBuffer planned(obs_dim, act_dim, std::max(1L, demo_steps));
  // With dagger, D_p plus the planner's labels of the learner's states: what π^E keeps learning.
  const bool dagger = o.dagger && method != Method::Sac && req.oracle != nullptr && demo_steps > 0;
  if (dagger) env.oracle = req.oracle.get();
  ReplayBuffer labelled(obs_dim, act_dim, dagger ? demo_steps + learner_budget : 1);
  const bool noisy = (o.noisy_demos > 0 || o.noisy_demo_budget > 0 || o.noisy_demo_share > 0) &&
                     method != Method::Sac && req.oracle != nullptr && demo_steps > 0;
  ReplayBuffer noisy_labels(obs_dim, act_dim, noisy ? std::max(1L, learner_budget) : 1);

  std::ostringstream fps;
  fps << fingerprint(o) << "task=" << spec.full_name() << " run_seed=" << req.seed << " budget=" << req.budget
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
    // Phase 1, the planner's demonstrations: D_p and D start with its transitions (actions
    // clipped as the task clips them); BC's labels are their actions.
    for (const auto& ep : req.demonstrations) {
      Eigen::VectorXd prev;
      long elapsed = 0;
      for (const auto& t : ep) {
        if (t.obs.size() != task_obs_dim || t.next_obs.size() != task_obs_dim || t.action.size() != act_dim)
          throw Error("a demonstration transition has other sizes than the task's observation and action");
        const Eigen::VectorXd a = env.to_unit(t.action);
        const Eigen::VectorXd in = env.input(t.obs, prev, elapsed), next_in = env.input(t.next_obs, a, elapsed + 1);
        ++elapsed;
        const bool nb = !bootstraps(t, o.success_is_terminal);
        planned.add(in, a, t.reward, next_in, nb);
        replay.add(in, a, t.reward, next_in, nb);
        if (dagger) labelled.add(in, a, t.reward, next_in, nb);
        prev = a;
      }
    }
    // Phase 2, noisy demonstrations: more labels for BC, near the plan.
    if (noisy) {
      NoisyDemoOptions no;
      no.episodes = o.noisy_demos;
      no.step_cap = tighter_cap(o.noisy_demo_budget,
                                o.noisy_demo_share > 0 ? std::lround(o.noisy_demo_share * learner_budget) : 0);
      no.max_steps = learner_budget;
      no.cut_length = o.noisy_demo_cut > 0 ? std::max(1L, std::lround(o.noisy_demo_cut * longest_demo)) : 0;
      no.noise = o.demo_noise;
      no.adapt = o.demo_noise_adapt;
      no.target = o.demo_noise_target;
      no.max_lag = o.demo_lag;
      no.spread = o.demo_spread;
      no.clean_share = o.clean_demo_share;
      no.success_is_terminal = o.success_is_terminal;
      std::vector<Eigen::VectorXd> starts;
      for (const auto& ep : req.demonstrations)
        if (!ep.empty()) starts.push_back(ep.front().obs);  // the task's observations: spread_start compares resets
      const NoisyDemoResult nr = noisy_demonstrations(env, *req.oracle, agent.gen, seed, no, starts, replay, noisy_labels);
      st.step = st.noisy_demo_steps = nr.steps;
      st.noisy_labels = noisy_labels.size();
      st.noisy_episodes = nr.episodes;
      st.noisy_failed = nr.failed;
      st.clean_demos = nr.clean;
      st.noisy_final_std = nr.final_noise;
    }
    // Phase 3, the expert: BC by maximum likelihood, then the critic's warm-up on D_p.
    if (planned.size() > 0 && demo_steps > 0) {
      const Batch demos = noisy_labels.size() > 0 ? concat(planned.all(), noisy_labels.all()) : planned.all();
      if (o.normalise_obs) agent.set_obs_normaliser(demos.obs, o.obs_std_floor);
      if (method != Method::Sac) {
        st.bc_nll = agent.train_expert(demos, o.bc_epochs, o.batch, o.bc_action_clip, o.bc_weight_decay);
        if (o.actor_from_expert) agent.actor_from_expert();
        if (o.target_entropy == "expert" || o.target_entropy == "expert-batch") {
          // π is held near π^E by the KL; an entropy target the expert cannot meet would make
          // α grow without bound and drown the reward in the soft values (docs/notes/learning-log-1.md).
          st.target_entropy = agent.expert_entropy(demos.obs, 4);
          agent.set_target_entropy(st.target_entropy);
        }
      }
      // With the actor frozen, so that the first actor updates do not follow a random critic
      // away from the BC initialisation.
      for (long k = 0; k < o.critic_warmup_steps; ++k) {
        st.warmup_loss = agent.critic_step(mixed_sample(planned, planned, o.batch, o.demo_ratio, agent.gen));
        ++st.warmup_updates;
      }
    }
    st.curve.push_back(evaluate(agent, env, seed, learner_budget == 0 ? final_episodes : o.eval_episodes,
                                req.used + st.step));
  }

  const bool select = o.select_episodes > 0 && method != Method::Sac && demo_steps > 0;
  if (st.selected == 1) agent.act_as_expert(true);  // resumed after the choice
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

  // Phase 4, interaction: SAC (with the method's regulariser) on the rest of the budget.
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
    const Eigen::VectorXd in =
        env.input(st.obs, st.actions.empty() ? Eigen::VectorXd() : st.actions.back(), st.ep_length);
    Eigen::VectorXd a;
    if (st.step < o.learning_starts) {
      const torch::Tensor u = torch::rand({act_dim}, agent.gen, torch::kFloat64) * 2.0 - 1.0;
      a = Eigen::Map<const Eigen::VectorXd>(u.data_ptr<double>(), act_dim);
    } else {
      a = env.hold(agent.act(in, false));
    }
    if (dagger) {
      // The planner's action here is the label; only the state and the label are used.
      if (const std::optional<Action> label = env.oracle->action())
        labelled.add(in, env.to_unit(*label), 0.0, in, true);
    }
    const StepResult r = task.step(env.to_box(a));
    if (dagger) env.oracle->stepped();
    ++st.ep_length;
    replay.add(in, a, r.reward, env.input(r.obs, a, st.ep_length),
               !bootstraps(env.recorded(r, st.ep_length), o.success_is_terminal));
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
        const Batch b = mixed_sample(replay, planned, o.batch, o.demo_ratio, agent.gen);
        Batch demos;
        if (method == Method::Bc && planned.size() > 0 && demo_steps > 0) demos = planned.sample(o.batch, agent.gen);
        st.last = agent.update(b, demos.size() > 0 ? &demos : nullptr, reg_weight(st.step), gated);
        if (dagger) st.expert_nll = agent.expert_step(labelled.sample(o.batch, agent.gen), o.bc_action_clip);
        ++st.updates;
        st.credit -= 1.0;
      }
    }

    const long total = req.used + st.step;
    if (st.step == learner_budget && select) {
      // The final policy is the trained one or the expert, whichever succeeds more often from
      // validation starts that no evaluation uses (a tie keeps the trained policy).
      st.select_policy = evaluate(agent, env, seed, o.select_episodes, total, kSelectSeedBase).success_rate;
      agent.act_as_expert(true);
      st.select_expert = evaluate(agent, env, seed, o.select_episodes, total, kSelectSeedBase).success_rate;
      st.selected = st.select_expert > st.select_policy ? 1 : 0;
      agent.act_as_expert(st.selected == 1);
    }
    if (st.step == learner_budget || (o.eval_every > 0 && total % o.eval_every == 0)) {
      st.curve.push_back(evaluate(agent, env, seed, st.step == learner_budget ? final_episodes : o.eval_episodes, total));
      restore_episode(env, seed, st);
    }
    if (checkpoints && (st.step == learner_budget || (o.checkpoint_every > 0 && st.step % o.checkpoint_every == 0)))
      save_checkpoint(ckpt, fp, agent, replay, planned, labelled, st, act_dim);
    if (req.progress && (st.step % every == 0 || st.step == learner_budget)) req.progress(total, req.budget, status());
  }

  // Phase 5, the results: the exported policy, traces and statistics.
  if (checkpoints) {
    if (learner_budget == 0) save_checkpoint(ckpt, fp, agent, replay, planned, labelled, st, act_dim);
    res.policy_file = req.checkpoint_dir / kPolicyFile;
    if (agent.acts_as_expert())  // the expert alone is the policy
      export_actor(*agent.expert, ac, env.low, env.high, res.policy_file, nullptr, env.held, env.held_value);
    else
      export_actor(*agent.actor, ac, env.low, env.high, res.policy_file, ac.ibrl ? &agent : nullptr, env.held,
                   env.held_value);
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
               {"replay_mismatches", static_cast<double>(st.replay_mismatches)},
               {"held_channels", static_cast<double>(env.held.size())}};
  if (dagger) {
    res.stats["labelled_states"] = static_cast<double>(labelled.size() - demo_steps);
    res.stats["oracle_plans"] = static_cast<double>(st.oracle_plans);
    res.stats["expert_nll"] = st.expert_nll;
  }
  if (noisy) {
    res.stats["noisy_demo_steps"] = static_cast<double>(st.noisy_demo_steps);
    res.stats["noisy_labels"] = static_cast<double>(st.noisy_labels);
    res.stats["noisy_episodes"] = static_cast<double>(st.noisy_episodes);
    res.stats["noisy_failed"] = static_cast<double>(st.noisy_failed);
    res.stats["clean_demos"] = static_cast<double>(st.clean_demos);
    res.stats["noisy_final_std"] = st.noisy_final_std;
  }
  if (select) {
    res.stats["selected_expert"] = st.selected == 1 ? 1.0 : 0.0;
    res.stats["select_policy_success"] = st.select_policy;
    res.stats["select_expert_success"] = st.select_expert;
  }
  if (method == Method::Sac) {
    res.stats.erase("kl");
    res.stats.erase("reg_active");
  }
  return res;
}

}  // namespace lwm::sac
