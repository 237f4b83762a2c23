<?xml version="1.0"?>
<!-- LWM-DPO, the paper's method: the planner's episodes (run.episodes of them) are the
     demonstrations D_p; a BC expert is fitted to them, and SAC trains the policy with the
     distillation term -kl_weight * KL(pi || pi_E) on the remaining environment steps of
     run.budget (demonstration steps count against it). The entropy target is the expert's own
     entropy: with -dim(A) the KL and the entropy bonus pull against each other and alpha runs away
     (docs/learning.md). 20 demonstrations: with 10, BC alone reached 90-100 % on reach, with
     20 100 % on three seeds (docs/learning.md). 40 more planner episodes with noise (std 0.1) on
     the planner's actions, labelled with its clean actions, join the expert's data (DART-style):
     BC alone on push went from 5 % to 90 % (docs/learning.md). The actor's log sigma floor is
     the expert's (-2): below it the critic's gradient collapsed sigma, the KL grew to 2-4 and
     alpha ran away; and the critic learns plain Q values (no entropy backup), so a large alpha
     cannot drown the reward. With both, push went from 83 % to 97 % and pick-place from 30 % to
     53 % (3 seeds, docs/learning.md). Two gradient updates per environment step (utd 2) took
     pick-place from 53 % to 100 % on 3 seeds, with shorter episodes than the planner's
     (docs/learning.md, "Two updates per environment step"). In the noisy episodes the gripper
     acts up to 4 steps late (demo_lag), so that BC sees a hand at the grasp with its pads still
     open, labelled "close": BC alone on pick-place went from 13 % to 82 % (docs/learning.md, "A
     late gripper"). With that expert, a capped alpha does better than a free one: capped at 0.3,
     98 % on push and pick-place (3 seeds), against 96 and 95 % free and 97 and 98 % capped at 1,
     and the other four tasks as good or better (docs/learning.md, "Alpha capped at 0.3"). A KL
     weight of 5 instead of 10 lets SAC correct more of the expert's mistakes: push 97.0 % and
     pick-place 98.5 % over six seeds, against 95.3 and 94.8 % (docs/learning.md, "A KL weight
     of 5"). Each noisy episode starts from the one of 8 candidate starts farthest from those
     already demonstrated (demo_spread), so that D_p covers the edges of the start space: over
     six seeds push 98.0 % and pick-place 99.3 %, against 97.0 and 98.5 % (docs/learning.md,
     "Noisy demonstrations spread over the starts"). -->
<pipeline name="lwm-dpo">
  <run episodes="20" seed="0" budget="10000"/>
  <world_model plugin="reference"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.01"/>
  <action plugin="newton"/>
  <learner plugin="sac_dpo" method="dpo" learning_starts="0" target_entropy="expert"
           noisy_demos="40" demo_noise="0.1" log_std_min="-2" backup_entropy="false"
           utd="2" demo_lag="4" alpha_max="0.3" kl_weight="5" demo_spread="8"/>
</pipeline>
