<?xml version="1.0"?>
<!-- LWM-DPO+, our improved learner: one configuration for every task (docs/learning.md, "LWM-DPO+"). The same D_p, BC expert and SAC with the KL term as lwm-dpo, plus:
     - noise-injected planner demonstrations for BC (noisy_demos, DART-style), from spread starts,
       with a late gripper (demo_lag); their noise halves after each failed one
       (demo_noise_adapt); they may use at most 30 % of the budget, and each stops at twice the
       longest planner episode and counts as failed (noisy_demo_share, noisy_demo_cut), so they
       never starve SAC and slow ones give no labels;
     - action channels the planner never moves (robosuite's orientation, the gripper on tasks
       that never grasp) are held by the policy and get no noise (hold_unused_channels);
     - standardised observations, the actor started as the expert, and a critic warm-up on D_p;
     - half of every SAC batch from D_p (demo_ratio, RLPD's symmetric sampling), LayerNorm
       critics (critic_norm);
     - IBRL's rule (ibrl): act, bootstrap and evaluate with whichever of the expert's and the
       actor's action the critic values higher;
     - the final policy is the trained one or the BC expert, each acting with its mean action or
       with samples, whichever of the four succeeds most often from 10 validation starts that no
       evaluation uses (select_episodes, act_mode choose);
     - the BC expert predicts the next 16 actions from each state and acts with the mean of what
       its last 16 predictions said for this step (expert_chunk, ACT's temporal ensemble), its
       mean action fitted by squared error (bc_loss squared-error; sigma by likelihood);
     - plain Q values (no entropy backup), the expert's entropy as the target, alpha capped at
       0.3, the actor's log sigma floored at the expert's, a KL weight of 5, no random steps. -->
<pipeline name="lwm-dpo-plus">
  <run episodes="20" seed="0" budget="10000"/>
  <world_model plugin="reference"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.01"/>
  <action plugin="newton"/>
  <learner plugin="sac_dpo" method="dpo" learning_starts="0" utd="2" kl_weight="5"
           target_entropy="expert" alpha_max="0.3" backup_entropy="false" log_std_min="-2"
           normalise_obs="true" actor_from_expert="true" critic_warmup_steps="1000"
           noisy_demos="40" demo_noise="0.1" demo_noise_adapt="true" demo_lag="4" demo_spread="8"
           noisy_demo_share="0.3" noisy_demo_cut="2"
           demo_ratio="0.5" critic_norm="true" ibrl="true" hold_unused_channels="true"
           select_episodes="10" act_mode="choose" expert_chunk="16" bc_loss="squared-error"/>
</pipeline>
