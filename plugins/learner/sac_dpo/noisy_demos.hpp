#pragma once
// Noise-injected planner demonstrations (DART-style), the learner's first phase after the
// planner's own episodes: the planner drives with Gaussian noise on its actions, and the states
// it visits, labelled with its clean actions there, join D_p for behaviour cloning.
#include "sac_core.hpp"
#include "sac_env.hpp"

#include <vector>

namespace lwm::sac {

struct NoisyDemoOptions {
  int episodes = 0;          ///< at most this many episodes (0: as many as the step cap allows)
  long step_cap = 0;         ///< no episode starts once this many steps are used (0: none)
  long max_steps = 0;        ///< hard bound on the steps in all (the learner's budget)
  long cut_length = 0;       ///< an episode ends, failed, after this many steps (0: at the horizon)
  double noise = 0.1;        ///< std of the noise, in the normalised action box
  bool adapt = false;        ///< the std follows adapted_noise after every episode
  double target = 0.5;       ///< adapted_noise's share of successful episodes
  int max_lag = 0;           ///< the gripper acts d steps late, d uniform in [0, max_lag] per episode
  int spread = 1;            ///< candidate starts per episode (spread_start)
  double clean_share = 0;    ///< this share of the episodes runs without noise or lag (clean_episode)
  bool success_is_terminal = false;
};

struct NoisyDemoResult {
  long steps = 0;       ///< environment steps used
  int episodes = 0, failed = 0;
  int clean = 0;           ///< episodes run without noise or lag
  double final_noise = 0;  ///< the std the next episode would have used
};

/// The noise std after an episode with std `current`: halved after a failure, down to base/8;
/// multiplied by 2^((1 - target) / target) after a success, up to `base`. The planner corrects
/// small perturbations, so a failure says the noise is too large for this task's action space.
/// Where the noise settles, a share `target` of the episodes succeeds (0.5: doubled after a
/// success).
double adapted_noise(double current, double base, bool success, double target = 0.5);

/// Whether extra episode e (0, 1, ...) runs clean, without noise or lag, when a share `share` of
/// them does: the clean ones are spread evenly, so that after any n episodes floor(n * share) of
/// them ran clean (0.5: every second one, starting with the second). Clean episodes leave the
/// adapted noise as it is.
bool clean_episode(long e, double share);

/// The smallest positive cap, or 0 when both are 0.
long tighter_cap(long a, long b);

/// The action channels that carry the gripper: those set_gripper writes.
std::vector<int> gripper_channels(const ActionModel& model);

/// Resets the task to the start of noisy episode e: with spread 1 the start of the e-th noisy
/// seed; with spread C > 1 the one of C candidate starts farthest from every start in `taken`, in
/// units of the per-dimension spread of `taken`. The start is appended to `taken`.
Eigen::VectorXd spread_start(Task& task, std::uint64_t seed, long e, int spread, std::vector<Eigen::VectorXd>& taken);

/// Runs the noisy episodes. Every executed transition goes to `replay`; the states of the
/// episodes that succeed, each with the planner's clean action there, go to `labels` (a failed
/// episode's labels push toward a plan that no longer holds). `taken` starts as the planner
/// demonstrations' starts. Draws from `gen` only.
NoisyDemoResult noisy_demonstrations(const Env& env, PlannerOracle& oracle, at::Generator& gen, std::uint64_t seed,
                                     const NoisyDemoOptions& o, std::vector<Eigen::VectorXd> taken,
                                     ReplayBuffer& replay, ReplayBuffer& labels);

}  // namespace lwm::sac
