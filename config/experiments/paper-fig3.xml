<?xml version="1.0"?>
<!-- The paper's Fig. 3: success per task after 10k environment steps, for LWM-DPO as the paper
     states it (planner demonstrations + BC expert + SAC with KL distillation), our improved
     learner LWM-DPO+ (lwm-dpo-plus), the planner alone (LWM) and SAC from scratch, every task of
     the three manipulation families, 3 seeds. No setting here is task-specific. 300+ units of minutes each:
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
  <task name="robosuite/lift"/>
  <task name="robosuite/door"/>
  <task name="robosuite/pick-place-bread"/>
  <task name="robosuite/pick-place-cereal"/>
  <task name="robosuite/pick-place-can"/>
  <task name="robosuite/pick-place-milk"/>
  <!-- the seven single-element kitchen tasks; kitchen/multi is not one of the paper's 32 -->
  <task name="kitchen/microwave"/>
  <task name="kitchen/kettle"/>
  <task name="kitchen/light-switch"/>
  <task name="kitchen/slide-cabinet"/>
  <task name="kitchen/bottom-burner"/>
  <task name="kitchen/top-burner"/>
  <task name="kitchen/hinge-cabinet"/>
  <pipeline name="lwm-dpo"/>
  <pipeline name="lwm-dpo-plus"/>
  <pipeline name="lwm"/>
  <pipeline name="sac"/>
  <seeds first="0" count="3"/>
  <set key="run.budget" value="10000"/>
  <limits unit_timeout_s="7200"/>
</experiment>
