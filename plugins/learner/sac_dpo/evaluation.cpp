// Evaluating, tracing and restoring episodes for learner/sac_dpo (learner_loop.hpp).
#include "learner_loop.hpp"

#include <lwm/episode_runner.hpp>

namespace lwm::sac {

namespace {

/// Appends the task's tool-centre point, gripper closure and object position to a trace's run.
void record_point(const Task& task, std::vector<Vec3>& path, std::vector<double>& gripper,
                  std::vector<Vec3>& object) {
  const State s = task.state();
  path.push_back(s.ee);
  gripper.push_back(s.gripper);
  object.push_back(s.obj);
}

}  // namespace

PolicyEpisode run_policy(Agent& agent, const Env& env, std::uint64_t reset_seed, PolicyTrace* trace, bool sample) {
  PolicyEpisode ep;
  at::Generator draws = at::make_generator<at::CPUGeneratorImpl>(reset_seed ^ 0x73616d706c650000ull);
  Eigen::VectorXd obs = env.task.reset(reset_seed), prev;
  ChunkMemory memory(agent.config().expert_chunk);
  if (trace != nullptr) record_point(env.task, trace->path, trace->gripper, trace->object);
  for (;;) {
    prev = env.hold(agent.act(env.input(obs, prev, ep.length), !sample, &draws, &memory, ep.length));
    const Action a = env.to_box(prev);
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

int most_successful(const std::vector<LearningCurvePoint>& candidates) {
  int best = -1;
  for (int k = 0; k < static_cast<int>(candidates.size()); ++k) {
    const LearningCurvePoint& p = candidates[static_cast<std::size_t>(k)];
    if (best < 0) {
      best = k;
      continue;
    }
    const LearningCurvePoint& b = candidates[static_cast<std::size_t>(best)];
    if (p.success_rate > b.success_rate || (p.success_rate == b.success_rate && p.mean_length < b.mean_length))
      best = k;
  }
  return best;
}

LearningCurvePoint evaluate(Agent& agent, const Env& env, std::uint64_t seed, int episodes, long env_steps,
                            bool sample, int seed_base) {
  LearningCurvePoint p;
  p.env_steps = env_steps;
  p.episodes = episodes;
  for (int i = 0; i < episodes; ++i) {
    const PolicyEpisode ep = run_policy(agent, env, episode_seed(seed, seed_base + i), nullptr, sample);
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

std::vector<PolicyTrace> trace_policy(Agent& agent, const Env& env, PlannerOracle* oracle, std::uint64_t seed,
                                      int episodes, bool sample) {
  std::vector<PolicyTrace> out;
  for (int i = 0; i < episodes; ++i) {
    PolicyTrace tr;
    tr.seed = episode_seed(seed, kEvalSeedBase + i);
    tr.success = run_policy(agent, env, tr.seed, &tr, sample).success;
    if (oracle != nullptr) {
      env.task.reset(tr.seed);
      if (oracle->begin_episode()) {
        tr.planned = oracle->planned();
        record_point(env.task, tr.planner_path, tr.planner_gripper, tr.planner_object);
        for (long len = 1;; ++len) {
          const std::optional<Action> a = oracle->action();
          if (!a) break;
          const StepResult r = env.task.step(*a);
          oracle->stepped(r);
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

void restore_episode(const Env& env, std::uint64_t seed, LoopState& st,
                     const std::function<void(const Eigen::VectorXd&, long)>& seen) {
  if (!st.in_episode) return;
  Eigen::VectorXd obs = env.task.reset(episode_seed(seed, kTrainSeedBase + static_cast<int>(st.episode)));
  if (env.oracle != nullptr) env.oracle->begin_episode();
  for (std::size_t k = 0; k < st.actions.size(); ++k) {
    const long t = static_cast<long>(k);
    if (seen) seen(env.input(obs, k > 0 ? st.actions[k - 1] : Eigen::VectorXd(), t), t);
    StepResult r = env.task.step(env.to_box(st.actions[k]));
    if (env.oracle != nullptr) env.oracle->stepped(r);
    obs = std::move(r.obs);
  }
  if (obs.size() != st.obs.size() || obs != st.obs) {
    ++st.replay_mismatches;
    st.obs = obs;
  }
}

}  // namespace lwm::sac
