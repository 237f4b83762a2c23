#pragma once
// The training loop of learner/sac_dpo, behind a torch-free interface: options parsed from the
// plugin's parameters, and learn(), which builds the buffers from the planner's demonstrations,
// trains the BC expert, warms the critic up, then interacts with the task until the budget of
// environment steps is spent, evaluating, checkpointing and exporting the actor on the way.
#include <lwm/plugin.hpp>
#include <lwm/stage.hpp>

#include <string>

namespace lwm::sac {

struct LearnerOptions {
  std::string method = "dpo";          ///< sac | dpo | bc
  int hidden = 256, layers = 2;
  double lr = 3e-4;
  int batch = 256;
  double gamma = 0.99, tau = 0.005;
  long learning_starts = 1000;         ///< learner steps with uniform random actions, no updates
  double utd = 1.0;                    ///< gradient updates per environment step (may be < 1)
  double kl_weight = 10.0;             ///< γ of the paper's eq. 5 (the BC weight for method bc)
  std::string kl_schedule = "constant";  ///< constant | linear-decay | gated
  long kl_decay_steps = 0;             ///< linear-decay: steps to reach 0 (0: the learner's budget)
  int bc_epochs = 1000;
  double bc_weight_decay = 0.0;        ///< decoupled weight decay (AdamW's) of the BC before SAC, not of dagger's steps
  long critic_warmup_steps = 1000;
  long eval_every = 1000;              ///< environment steps between evaluations (0: first and last only)
  int eval_episodes = 10;
  int final_eval_episodes = 0;         ///< the last evaluation's episodes (0: eval_episodes)
  long checkpoint_every = 1000;        ///< learner steps between checkpoints (0: only at the end)
  int threads = 1;
  long seed = -1;                      ///< -1: the run seed
  double alpha_init = 1.0;
  double alpha_max = 0.0;              ///< > 0: a cap on the tuned entropy coefficient
  /// "auto" (−dim A), "expert" (the BC expert's mean entropy on D_p; auto without demonstrations)
  /// or a number.
  std::string target_entropy = "auto";
  /// "squashed" (the tanh-squashed policy's, standard SAC) or "gaussian" (the pre-tanh Gaussian's):
  /// what the entropy terms and the `expert` target measure.
  std::string entropy = "squashed";
  bool backup_entropy = true;          ///< the TD target includes −α log π (soft values)
  double log_std_min = -5.0, log_std_max = 2.0;
  double expert_log_std_min = -2.0;    ///< floor of the expert's log σ
  bool actor_from_expert = true;       ///< dpo/bc with demonstrations: the actor starts as π^E
  /// dpo/bc with a planner oracle: the planner labels every state the learner visits (DAgger), and
  /// π^E takes one BC step on D_p plus the labels per update.
  bool dagger = false;
  /// dpo/bc with a planner oracle: before BC, this many extra episodes in which the planner drives
  /// with Gaussian noise (std demo_noise, in the normalised action box) on its actions. Their
  /// states, labelled with the planner's clean action there, join D_p for BC (noise-injected
  /// demonstrations, as DART does); their steps count against the budget. noisy_demo_budget caps
  /// their steps: no episode starts once that many have been used (the last one runs to its end).
  /// Either limit may be 0 (none of that kind); with both 0 there are no noisy episodes.
  int noisy_demos = 0;
  long noisy_demo_budget = 0;
  double demo_noise = 0.1;
  /// noisy_demos: each episode's gripper executes the planner's gripper action of d steps
  /// before, d uniform in [0, demo_lag] per episode (the labels stay the current actions).
  int demo_lag = 0;
  /// noisy_demos: each episode starts from the farthest of demo_spread candidate starts from the
  /// starts already demonstrated (the planner's and the earlier noisy ones); 1: the next seed.
  int demo_spread = 1;
  /// dpo/bc: in the expert's BC labels, steps on which the planner only waited (Transition::idle,
  /// PlannerOracle::idle) take the arm's part of the label of the first step after them that acts
  /// (relabel_idle below), so that a still state is not labelled "stay" and "go" at once. The
  /// critic's data and the bc method's loss keep the executed actions.
  bool relabel_idle = false;
  /// After training: the trained policy's episodes from this many evaluation starts, each next to
  /// the planner's from the same start, with their end-effector paths (LearnResult::traces).
  int trace_episodes = 1;
  /// With demonstrations: every network standardises observations by D_p's mean and standard
  /// deviation, floored at obs_std_floor.
  bool normalise_obs = true;
  double obs_std_floor = 0.2;
  bool terminate_on_success = true;    ///< the learner's own and evaluation episodes stop at success
  bool success_is_terminal = false;    ///< no bootstrapping after a success-ended step
  double bc_action_clip = 0.995;       ///< demonstration actions clipped to ±this before atanh
  long buffer_size = 1000000;
  int progress_every = 0;              ///< learner steps between progress calls (0: about 1/200 of the budget)
};

/// Reads and checks the plugin's parameters; throws lwm::Error naming a bad one.
LearnerOptions parse_options(const Params& params);
/// The options that change results, as text (checkpoints refuse to resume under other ones).
std::string fingerprint(const LearnerOptions& options);

/// In one episode's labels, each run of idle steps takes the components other than `gripper`'s of
/// the label of the first step after the run that is not idle; the gripper's stay (the grip it
/// waits on). A run that ends the episode keeps its labels. Returns the labels changed.
long relabel_idle(std::vector<Eigen::VectorXd>& labels, const std::vector<bool>& idle, const std::vector<int>& gripper);

/// Runs the whole learning phase of a unit. Throws lwm::Error (or a torch error) on problems, and
/// lets a throw from request.progress through, which tests use to stop a run as a kill would; the
/// plugin turns throws into LearnResult::error.
LearnResult learn(const LearnerOptions& options, const LearnRequest& request);

/// File names inside request.checkpoint_dir.
inline constexpr const char* kCheckpointFile = "learner.pt";
inline constexpr const char* kPolicyFile = "policy.pt";

}  // namespace lwm::sac
