#pragma once
// The options of learner/sac_dpo, written once. LWM_SAC_OPTIONS lists every option as
//   X(name, C++ type, default, range, changes results, doc)
// and SEP() between entries, the range in ParamRange's syntax (lwm/param_table.hpp). From it come
// the LearnerOptions struct (sac_learner.hpp) and the plugin's ParamTable (sac_options.cpp),
// which yields the manifest, parsing with range checks and the checkpoint fingerprint. An option
// whose "changes results" column is false (threads, checkpoints, traces) does not change the
// learned policy, so a checkpoint may resume under another value. Rules between options are
// checked in sac_options.cpp.

// clang-format off
#define LWM_SAC_OPTIONS(X, SEP) \
  X(method, std::string, "dpo", "sac|dpo|bc", true, "sac (plain SAC) | dpo (SAC + kl_weight*KL(pi||pi_E), the paper's) | bc (SAC + kl_weight*BC loss on D_p)") SEP() \
  X(hidden, int, "256", "[1, 65536]", true, "units per hidden layer (actor, expert and critics)") SEP() \
  X(layers, int, "2", "[1, 64]", true, "hidden layers") SEP() \
  X(lr, double, "3e-4", "[1e-12, 1]", true, "Adam learning rate of actor, critics, entropy coefficient and the BC expert") SEP() \
  X(batch, int, "256", "[1, 1048576]", true, "minibatch size (SAC updates and BC)") SEP() \
  X(gamma, double, "0.99", "[0, 0.999999]", true, "discount") SEP() \
  X(tau, double, "0.005", "[1e-9, 1]", true, "Polyak rate of the target critics") SEP() \
  X(learning_starts, long, "1000", "[0, inf)", true, "the learner's first N environment steps take uniform random actions and make no updates") SEP() \
  X(utd, double, "1", "[0, 1000]", true, "gradient updates per environment step (fractions allowed)") SEP() \
  X(kl_weight, double, "10", "[0, inf)", true, "gamma of the distillation term (dpo), or the BC-loss weight (bc)") SEP() \
  X(kl_schedule, std::string, "constant", "constant|linear-decay|gated", true, "constant | linear-decay (to 0 over kl_decay_steps) | gated (per sample, on where Q(s, pi_E) >= Q(s, pi))") SEP() \
  X(kl_decay_steps, long, "0", "[0, inf)", true, "linear-decay: learner steps until the weight is 0 (0: the whole budget)") SEP() \
  X(bc_epochs, int, "1000", "[0, 1e7]", true, "epochs of behaviour cloning of the expert on D_p (maximum likelihood)") SEP() \
  X(bc_weight_decay, double, "0", "[0, inf)", true, "decoupled weight decay of the expert's behaviour cloning (AdamW's): theta *= 1 - lr * this after each step") SEP() \
  X(expert_ensemble, int, "1", "[1, 64]", true, "networks of the BC expert, each fitted by maximum likelihood from its own initialisation and epochs' order; with more than one, pi_E is the Gaussian of their mean and total variance (moment matching), and actor_from_expert fits the actor to it by KL on D_p's states") SEP() \
  X(expert_select, int, "0", "[0, 1000]", true, "expert_ensemble > 1: each network acts alone (mean action) for this many episodes from validation starts no other evaluation uses, and the most successful (a tie: shorter episodes, then the earlier) becomes pi_E, the others dropped; 0: off") SEP() \
  X(expert_chunk, int, "1", "[1, 64]", true, "actions the BC expert predicts from each state: the next this many of its demonstration (each fitted as bc_loss says, masked past the episode's end; a noisy episode's rows teach their own action only); acting, the expert's action is the mean of what its last this many predictions said for this step (ACT's temporal ensemble); its first action is pi_E wherever one is needed (the KL, bootstrapping, the entropy target); 1: one action") SEP() \
  X(bc_loss, std::string, "likelihood", "likelihood|squared-error", true, "how BC fits the expert: likelihood (maximum likelihood of mean and sigma, the paper's eq. 3) or squared-error (the mean action tanh(mu) by squared error to the demonstrations' actions, sigma alone by likelihood with the mean held)") SEP() \
  X(expert_distil, bool, "false", "", true, "expert_ensemble > 1: after fitting, the ensemble's Gaussian is distilled into its first network by KL on D_p's states and the others are dropped, so that pi_E costs one network in SAC's updates and in acting") SEP() \
  X(critic_warmup_steps, long, "0", "[0, inf)", true, "critic-only updates on D_p before the first environment step (with demonstrations)") SEP() \
  X(eval_every, long, "1000", "[0, inf)", true, "environment steps between evaluations of the deterministic policy (0: first and last only)") SEP() \
  X(eval_episodes, int, "10", "[0, 1e6]", true, "episodes per evaluation, on fixed seeds derived from the run seed") SEP() \
  X(act_mode, std::string, "mean", "mean|sample|choose", true, "how the learned policy acts in evaluations, traces and the export: mean (tanh of its mean action, as SAC is evaluated), sample (actions drawn from it, each episode's draws seeded by its start) or choose (the final choice, select_episodes, also decides between the two on its validation starts; a tie keeps mean; without that choice: mean)") SEP() \
  X(final_eval_episodes, int, "0", "[0, 1e6]", true, "episodes of the last evaluation, the one results tables report (0: eval_episodes); its first eval_episodes starts are the other evaluations'") SEP() \
  X(checkpoint_every, long, "1000", "[0, inf)", false, "learner steps between checkpoints (0: only at the end)") SEP() \
  X(threads, int, "1", "[1, 256]", false, "torch and BLAS threads (1 is fastest at these sizes and deterministic)") SEP() \
  X(seed, long, "-1", "[-1, inf)", true, "seed of the networks, sampling and the learner's episodes (-1: the run seed)") SEP() \
  X(alpha_init, double, "1", "[1e-12, inf)", true, "initial entropy coefficient (tuned automatically towards target_entropy)") SEP() \
  X(alpha_max, double, "0", "[0, inf)", true, "cap on the tuned entropy coefficient (0: none)") SEP() \
  X(target_entropy, std::string, "auto", "", true, "entropy target: auto (-dim A), expert (the BC expert's mean entropy on D_p), expert-batch (dpo: the expert's entropy at each sampled state) or a number") SEP() \
  X(entropy, std::string, "squashed", "squashed|gaussian", true, "whose entropy the entropy terms measure: squashed (the tanh policy's, standard SAC) or gaussian (the pre-tanh Gaussian's)") SEP() \
  X(backup_entropy, bool, "true", "", true, "the TD target includes the entropy bonus -alpha log pi (soft values, standard SAC); false: plain Q values on the reward's scale") SEP() \
  X(log_std_min, double, "-5", "", true, "lower bound of the actor's pre-tanh log sigma") SEP() \
  X(log_std_max, double, "2", "", true, "upper bound of the pre-tanh log sigma (actor and expert)") SEP() \
  X(expert_log_std_min, double, "-2", "", true, "lower bound of the expert's log sigma (a KL to a collapsed sigma_E would be unbounded)") SEP() \
  X(actor_from_expert, bool, "false", "", true, "dpo/bc with demonstrations: the actor starts as a copy of the BC expert") SEP() \
  X(terminate_on_success, bool, "true", "", true, "the learner's own and evaluation episodes end at the first success") SEP() \
  X(success_is_terminal, bool, "false", "", true, "a success-ended step is terminal for the TD target (default: bootstrap, the task goes on after success)") SEP() \
  X(dagger, bool, "false", "", true, "dpo/bc: the planner relabels every state the learner visits, and the expert keeps learning from D_p plus those labels (one BC step per update)") SEP() \
  X(noisy_demos, int, "0", "[0, 1e6]", true, "dpo/bc: extra planner episodes with Gaussian noise on its actions; their states, labelled with the planner's clean actions, join D_p for BC (their steps count against the budget); 0: as many as the caps allow") SEP() \
  X(noisy_demo_budget, long, "0", "[0, inf)", true, "a cap on the noisy episodes' environment steps: no episode starts once this many are used (0: none)") SEP() \
  X(noisy_demo_share, double, "0", "[0, 1]", true, "a cap on the noisy episodes' steps as a share of the learner's budget, so that they never starve the RL phase (0: none)") SEP() \
  X(noisy_demo_cut, double, "0", "[0, inf)", true, "a noisy episode ends, failed, after this many times the longest planner demonstration's length (0: at the horizon)") SEP() \
  X(demo_noise, double, "0.1", "[0, inf)", true, "noisy_demos: the noise std, in the action box mapped onto [-1, 1]") SEP() \
  X(demo_noise_adapt, bool, "false", "", true, "noisy_demos: the noise std halves after a failed noisy episode (down to demo_noise/8) and grows after a successful one (up to demo_noise), by 2^((1 - t) / t) with t = demo_noise_target") SEP() \
  X(demo_noise_target, double, "0.5", "[0.05, 0.95]", true, "demo_noise_adapt: the share of noisy episodes the adaptation aims to see succeed (0.5: the noise doubles after a success; 0.8: it grows by 2^0.25)") SEP() \
  X(demo_lag, int, "0", "[0, 1e6]", true, "noisy_demos: each episode's gripper executes the planner's gripper action from d steps before (d uniform in [0, demo_lag] per episode), labelled with the current one") SEP() \
  X(demo_spread, int, "1", "[1, 1e6]", true, "noisy_demos: each episode starts from the farthest (per-dimension standardised) of this many candidate starts from those already demonstrated; 1: the next seed") SEP() \
  X(clean_demo_share, double, "0", "[0, 1]", true, "noisy_demos: this share of those episodes runs without noise or lag, spread evenly among them (0.5: every second one): clean planner demonstrations from more starts") SEP() \
  X(demo_ratio, double, "0", "[0, 0.99]", true, "share of every SAC batch drawn from the planner's demonstrations D_p, the rest from the replay buffer (RLPD's symmetric sampling at 0.5; 0: the replay buffer alone)") SEP() \
  X(critic_norm, bool, "false", "", true, "LayerNorm after every hidden layer of the critics (RLPD, IBRL), against Q overestimation") SEP() \
  X(ibrl, bool, "false", "", true, "dpo/bc: act, bootstrap and evaluate with whichever of the expert's mean action and the actor's action has the higher Q (IBRL's rule); the exported policy carries the expert and the critics") SEP() \
  X(prev_action_input, bool, "false", "", true, "every network also sees the previous normalised action (zeros at an episode's start): a Markov input for a planner that acts on its phase; the exported policy's input is [obs, previous action]") SEP() \
  X(time_input, bool, "false", "", true, "every network also sees the steps the episode has taken divided by the task's horizon (0 at a reset): a Markov input for a planner that waits on timeouts; the exported policy's input ends with it") SEP() \
  X(hold_unused_channels, bool, "false", "", true, "dpo/bc: action channels that every planner demonstration step leaves at one value (robosuite's orientation, which the planner does not turn) are held there by the policy, and get no noise in the noisy demonstrations") SEP() \
  X(select_episodes, int, "0", "[0, 1e6]", true, "dpo/bc: at the end, the trained policy and the BC expert each run this many episodes from validation starts no evaluation uses, and the one that succeeds more often is the final policy (a tie keeps the trained one); 0: the trained policy") SEP() \
  X(trace_episodes, int, "1", "[0, 1e6]", false, "after training: the policy's end-effector paths from this many evaluation starts, next to the planner's from the same starts (the x-z figures)") SEP() \
  X(normalise_obs, bool, "false", "", true, "with demonstrations: every network standardises observations by the mean and std of D_p") SEP() \
  X(obs_std_floor, double, "0.2", "[1e-12, inf)", true, "normalise_obs: the smallest std used; smaller floors amplify dimensions that barely vary in D_p") SEP() \
  X(obs_floor_share, double, "0", "[0, 1]", true, "normalise_obs: when > 0, each input's std floor is this share of its declared range (the task's observation bounds) instead of obs_std_floor, so that a quantity with a small range (a finger's opening) is not shrunk as one with a wide range is") SEP() \
  X(bc_action_clip, double, "0.995", "[1e-9, 0.999999999]", true, "demonstration actions are clipped to +-this before atanh (BC targets)") SEP() \
  X(buffer_size, long, "1000000", "[1, inf)", true, "replay buffer capacity (transitions)")
// clang-format on
