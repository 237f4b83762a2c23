<?xml version="1.0"?>
<!-- LWM-DPO as the paper states it: the planner's episodes (run.episodes of them) are the
     planned buffer D_p; a BC expert is fitted to D_p by maximum likelihood (eq. 3); SAC trains
     the policy with the distillation term kl_weight * KL(pi || pi_E) in the actor loss (eq. 4-5)
     on the rest of run.budget (the demonstrations' steps count against it). Nothing is added.
     Where the paper is silent the learner's defaults are SAC's standard values (twin critics
     256 x 2, Adam 3e-4, batch 256, gamma 0.99, tau 0.005, one update per step, 1000 uniform
     random steps first, alpha tuned from 1 towards -dim(A), soft values in the TD target), a
     randomly initialised actor, raw observations, and a KL weight of 10 (docs/learning.md,
     "LWM-DPO as the paper states it"). The improved learner is lwm-dpo-plus. -->
<pipeline name="lwm-dpo">
  <run episodes="20" seed="0" budget="10000"/>
  <world_model plugin="reference"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.01"/>
  <action plugin="newton"/>
  <learner plugin="sac_dpo" method="dpo"/>
</pipeline>
