#pragma once
// The learner's loop state and the phases around the loop (learn() in sac_learner.cpp):
// evaluating the policy, tracing it next to the planner, restoring the unfinished training
// episode, and checkpoints.
#include "sac_core.hpp"
#include "sac_env.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace lwm::sac {

/// What the final choice (select_episodes) chooses among: the trained policy or the BC expert,
/// acting with its mean action or with samples (act_mode).
enum Candidate : int { policy_mean = 0, expert_mean = 1, policy_sample = 2, expert_sample = 3 };
inline bool is_expert(int c) { return c == expert_mean || c == expert_sample; }
inline bool is_sample(int c) { return c == policy_sample || c == expert_sample; }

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
  double distil_kl = 0;    ///< expert_ensemble > 1 with actor_from_expert: the actor's last KL to π^E
  int expert_selected = 0;           ///< expert_select: the member kept as π^E
  double expert_select_success = 0;  ///< expert_select: its validation success
  double expert_nll = 0;   ///< the expert's last BC step on D_p plus the labels (dagger)
  long oracle_plans = 0;   ///< training episodes the oracle had a plan for (dagger)
  long noisy_demo_steps = 0, noisy_labels = 0;  ///< noisy_demos: steps used, labels kept for BC
  long noisy_episodes = 0, noisy_failed = 0;     ///< noisy_demos: episodes run, of them failed
  long clean_demos = 0;                          ///< noisy_demos: episodes run without noise
  double noisy_final_std = 0;                    ///< noisy_demos: the std after the last episode
  /// select_episodes: the final policy, a Candidate, or -1 before the choice.
  int selected = -1;
  /// select_episodes: each Candidate's validation success, -1 where it was not run.
  double select[4] = {-1, -1, -1, -1};
  double target_entropy = 0;
  long warmup_updates = 0;
  UpdateStats last;
  std::vector<LearningCurvePoint> curve;
};

/// One episode of the policy from the reset with `reset_seed`: its mean action, or with `sample`
/// (act_mode) actions drawn from it by a generator seeded from `reset_seed` alone, so that an
/// episode's draws depend on its start only and never touch the training's generator. With
/// `trace`, its path, gripper, object and actions are recorded.
struct PolicyEpisode {
  bool success = false;
  double ret = 0;
  long length = 0;
};
PolicyEpisode run_policy(Agent& agent, const Env& env, std::uint64_t reset_seed, PolicyTrace* trace, bool sample);
/// `episodes` episodes of the policy (run_policy) from the starts episode_seed(seed, seed_base + i).
LearningCurvePoint evaluate(Agent& agent, const Env& env, std::uint64_t seed, int episodes, long env_steps,
                            bool sample, int seed_base = kEvalSeedBase);
/// expert_select's rule: the index of the highest success rate; a tie, the shorter mean length,
/// then the earlier. -1 for none.
int most_successful(const std::vector<LearningCurvePoint>& candidates);
/// The trained policy's episodes from the first `episodes` evaluation starts, each next to the
/// planner's from the same start when there is an oracle. Run after training, so it changes
/// nothing else.
std::vector<PolicyTrace> trace_policy(Agent& agent, const Env& env, PlannerOracle* oracle, std::uint64_t seed,
                                      int episodes, bool sample);
/// Puts the task back into the state of the unfinished training episode by replaying its actions
/// from its seed (tasks are deterministic), after an evaluation or when resuming. `seen`, when
/// set, is called with each replayed step's network input and episode step before its action.
void restore_episode(const Env& env, std::uint64_t seed, LoopState& st,
                     const std::function<void(const Eigen::VectorXd&, long)>& seen = {});

/// Writes the agent, the buffers and the loop state (to a temporary file, then renamed).
void save_checkpoint(const std::filesystem::path& file, const std::string& fingerprint, Agent& agent,
                     const ReplayBuffer& d, const ReplayBuffer& dp, const ReplayBuffer& labelled, const LoopState& st,
                     int act_dim);
/// Reads them back; refuses a checkpoint written under another fingerprint, naming both.
void load_checkpoint(const std::filesystem::path& file, const std::string& fingerprint, Agent& agent, ReplayBuffer& d,
                     ReplayBuffer& dp, ReplayBuffer& labelled, LoopState& st);

}  // namespace lwm::sac
