<?xml version="1.0"?>
<!-- The paper's Fig. 3: success per task after 10k environment steps, for LWM-DPO (planner
     demonstrations + BC expert + SAC with KL distillation), the planner alone (LWM) and SAC from
     scratch, every task of the three manipulation families, 3 seeds. 300+ units of minutes each:
     run it in parts (it is resumable: a rerun skips complete units), on several machines with
     --shard K/N, or over MPI ranks with --mpi; `lwm report` merges what is there.
       lwm batch paper-fig3 --jobs 2
       lwm report results/batch/paper-fig3 -->
<experiment name="paper-fig3">
  <task name="metaworld/reach"/>
  <task name="metaworld/push"/>
  <task name="metaworld/pick-place"/>
  <task name="metaworld/assembly"/>
  <task name="metaworld/basketball"/>
  <task name="metaworld/bin-picking"/>
  <task name="metaworld/box-close"/>
  <task name="metaworld/hammer"/>
  <task name="metaworld/button-press"/>
  <task name="metaworld/button-press-topdown"/>
  <task name="metaworld/button-press-topdown-wall"/>
  <task name="metaworld/button-press-wall"/>
  <task name="metaworld/door-lock"/>
  <task name="metaworld/door-open"/>
  <task name="metaworld/drawer-open"/>
  <task name="metaworld/hand-insert"/>
  <task name="metaworld/reach-wall"/>
  <task name="metaworld/push-wall"/>
  <task name="metaworld/pick-place-wall"/>
  <task name="robosuite/*"/>
  <task name="kitchen/*"/>
  <pipeline name="lwm-dpo"/>
  <pipeline name="lwm"/>
  <pipeline name="sac"/>
  <seeds first="0" count="3"/>
  <set key="run.budget" value="10000"/>
  <!-- Measured before sessions 14 to 16 gave lwm-dpo its gripper lag, its cap on alpha, its
       KL weight of 5 and its spread starts (docs/learning.md, "A late gripper in the noisy
       demonstrations" and after): pinned to the earlier values so that this file reproduces
       the committed results (docs/results/paper-fig3/). -->
  <set key="learner.demo_lag" value="0" pipeline="lwm-dpo"/>
  <set key="learner.alpha_max" value="0" pipeline="lwm-dpo"/>
  <set key="learner.kl_weight" value="10" pipeline="lwm-dpo"/>
  <set key="learner.demo_spread" value="1" pipeline="lwm-dpo"/>
  <limits unit_timeout_s="7200"/>
</experiment>
