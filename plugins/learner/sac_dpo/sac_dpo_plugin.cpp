// learner/sac_dpo: the paper's learning stage. A BC expert π^E on the planner's demonstrations
// D_p and a SAC actor π trained with −γ·KL(π‖π^E) (method dpo), plain SAC (sac), or SAC plus a BC
// loss on D_p (bc, the paper's ablation). This file holds the manifest only; libtorch code lives
// in sac_core.cpp and sac_learner.cpp.
#include "sac_learner.hpp"

#include <lwm/error.hpp>

namespace {

class SacDpoLearner final : public lwm::Learner {
 public:
  SacDpoLearner(const lwm::Params& p, const lwm::HostContext&) : options_(lwm::sac::parse_options(p)) {}

  lwm::LearnResult learn(const lwm::LearnRequest& request) override {
    try {
      return lwm::sac::learn(options_, request);
    } catch (const std::exception& e) {
      lwm::LearnResult r;
      r.error = std::string("learner/sac_dpo: ") + e.what();
      return r;
    }
  }

 private:
  lwm::sac::LearnerOptions options_;
};

}  // namespace

LWM_PLUGIN(SacDpoLearner, "learner", "sac_dpo", "1.0.0",
           "SAC with a BC expert and the distillation term -gamma*KL(pi||pi_E) (LWM-DPO), on libtorch",
           {"method", "string", "dpo", "sac (plain SAC) | dpo (SAC + kl_weight*KL(pi||pi_E)) | bc (SAC + kl_weight*BC loss on D_p)"},
           {"hidden", "int", "256", "units per hidden layer (actor, expert and critics)"},
           {"layers", "int", "2", "hidden layers"},
           {"lr", "double", "3e-4", "Adam learning rate of actor, critics, entropy coefficient and the BC expert"},
           {"batch", "int", "256", "minibatch size (SAC updates and BC)"},
           {"gamma", "double", "0.99", "discount"},
           {"tau", "double", "0.005", "Polyak rate of the target critics"},
           {"learning_starts", "int", "1000", "the learner's first N environment steps take uniform random actions and make no updates"},
           {"utd", "double", "1", "gradient updates per environment step (fractions allowed)"},
           {"kl_weight", "double", "10", "gamma of the distillation term (dpo), or the BC-loss weight (bc); 1 let the critic pull the actor off a working expert within 10k steps (docs/learning.md)"},
           {"kl_schedule", "string", "constant", "constant | linear-decay (to 0 over kl_decay_steps) | gated (per sample, on where Q(s, pi_E) >= Q(s, pi))"},
           {"kl_decay_steps", "int", "0", "linear-decay: learner steps until the weight is 0 (0: the whole budget)"},
           {"bc_epochs", "int", "1000", "epochs of behaviour cloning of the expert on D_p"},
           {"bc_weight_decay", "double", "0", "decoupled weight decay of the expert's behaviour cloning (AdamW's): theta *= 1 - lr * this after each step"},
           {"critic_warmup_steps", "int", "1000", "critic-only updates on D_p before the first environment step (with demonstrations)"},
           {"eval_every", "int", "1000", "environment steps between evaluations of the deterministic policy (0: first and last only)"},
           {"eval_episodes", "int", "10", "episodes per evaluation, on fixed seeds derived from the run seed"},
           {"final_eval_episodes", "int", "0", "episodes of the last evaluation, the one results tables report (0: eval_episodes); its first eval_episodes starts are the other evaluations'"},
           {"checkpoint_every", "int", "1000", "learner steps between checkpoints (0: only at the end)"},
           {"threads", "int", "1", "torch and BLAS threads (1 is fastest at these sizes and deterministic)"},
           {"seed", "int", "-1", "seed of the networks, sampling and the learner's episodes (-1: the run seed)"},
           {"alpha_init", "double", "1", "initial entropy coefficient (tuned automatically towards target_entropy)"},
           {"alpha_max", "double", "0", "cap on the tuned entropy coefficient (0: none)"},
           {"target_entropy", "string", "auto", "entropy target: auto (-dim A), expert (the BC expert's mean entropy on D_p), expert-batch (dpo: the expert's entropy at each sampled state) or a number"},
           {"entropy", "string", "squashed", "whose entropy the entropy terms measure: squashed (the tanh policy's, standard SAC) or gaussian (the pre-tanh Gaussian's, bounded below by log_std_min)"},
           {"backup_entropy", "bool", "true", "the TD target includes the entropy bonus -alpha log pi (soft values); false: plain Q values on the reward's scale"},
           {"log_std_min", "double", "-5", "lower bound of the actor's pre-tanh log sigma"},
           {"log_std_max", "double", "2", "upper bound of the pre-tanh log sigma (actor and expert)"},
           {"expert_log_std_min", "double", "-2", "lower bound of the expert's log sigma: the KL pulls pi's sigma towards it, keep it compatible with target_entropy"},
           {"actor_from_expert", "bool", "true", "dpo/bc with demonstrations: the actor starts as a copy of the BC expert"},
           {"terminate_on_success", "bool", "true", "the learner's own and evaluation episodes end at the first success"},
           {"success_is_terminal", "bool", "false", "a success-ended step is terminal for the TD target (default: bootstrap, the task goes on after success)"},
           {"dagger", "bool", "false", "dpo/bc: the planner relabels every state the learner visits, and the expert keeps learning from D_p plus those labels (one BC step per update)"},
           {"noisy_demos", "int", "0", "dpo/bc: extra planner episodes with Gaussian noise on its actions; their states, labelled with the planner's clean actions, join D_p for BC (their steps count against the budget); 0: as many as noisy_demo_budget allows"},
           {"noisy_demo_budget", "int", "0", "a cap on the noisy episodes' environment steps: no episode starts once this many are used (0: none; with noisy_demos 0 too, no noisy episodes)"},
           {"demo_lag", "int", "0", "noisy_demos: each episode's gripper executes the planner's gripper action from d steps before (d uniform in [0, demo_lag] per episode), labelled with the current one"},
           {"demo_spread", "int", "1", "noisy_demos: each episode starts from the farthest (per-dimension standardised) of this many candidate starts from those already demonstrated; 1: the next seed"},
           {"demo_noise", "double", "0.1", "noisy_demos: the noise std, in the action box mapped onto [-1, 1]"},
           {"relabel_idle", "bool", "false", "dpo/bc: the expert's BC labels of steps on which the planner only waited (the plan holding the hand where it was, the gripper at its closure or stopped short of it) take the arm's part of the label of the next step that acts"},
           {"trace_episodes", "int", "1", "after training: the policy's end-effector paths from this many evaluation starts, next to the planner's from the same starts (the x-z figures)"},
           {"normalise_obs", "bool", "true", "with demonstrations: every network standardises observations by the mean and std of D_p (BC from raw observations failed on drawer-open, docs/learning.md)"},
           {"obs_std_floor", "double", "0.2", "normalise_obs: the smallest std used; smaller floors amplify dimensions that barely vary in D_p (0.01 and 0.05 cost reach 10-30 % after BC, docs/learning.md)"},
           {"bc_action_clip", "double", "0.995", "demonstration actions are clipped to +-this before atanh (BC targets)"},
           {"buffer_size", "int", "1000000", "replay buffer capacity (transitions)"});
