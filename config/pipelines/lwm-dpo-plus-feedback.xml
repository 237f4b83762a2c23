<?xml version="1.0"?>
<!-- LWM-DPO+ (lwm-dpo-plus.xml, the same learner settings), with the planner's feedback loop of
     lwm-feedback.xml: its demonstrations, its noise-injected demonstrations and its planner
     oracle all come from the planner with feedback/fcl watching and replan/ompl detouring, at
     most run.max_replans times per episode. For the dynamic environments, where an obstacle
     appears across the planned path (docs/dynamic.md, "Learning in dynamic environments"). -->
<pipeline name="lwm-dpo-plus-feedback">
  <run episodes="20" seed="0" budget="10000" max_replans="3"/>
  <world_model plugin="reference"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.01"/>
  <action plugin="newton"/>
  <feedback plugin="fcl"/>
  <replan plugin="ompl" planner="RRTConnect" time_limit="1"/>
  <learner plugin="sac_dpo" method="dpo" learning_starts="0" utd="2" kl_weight="5"
           target_entropy="expert" alpha_max="0.3" backup_entropy="false" log_std_min="-2"
           normalise_obs="true" actor_from_expert="true" critic_warmup_steps="1000"
           noisy_demos="40" demo_noise="0.1" demo_noise_adapt="true" demo_lag="4" demo_spread="8"
           noisy_demo_share="0.3" noisy_demo_cut="2"
           demo_ratio="0.5" critic_norm="true" ibrl="true" hold_unused_channels="true"
           select_episodes="10" act_mode="choose" expert_chunk="16" bc_loss="squared-error"/>
</pipeline>
