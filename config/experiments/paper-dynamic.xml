<?xml version="1.0"?>
<!-- The paper's headline read as learning in dynamic environments (docs/dynamic.md, "Learning in
     dynamic environments"): every dynamic variant, where an obstacle appears across the planned
     path while the episode runs, after 10k environment steps, 3 seeds. The planner without
     feedback (lwm) and with it (lwm-feedback), LWM-DPO as the paper states it and LWM-DPO+ with
     their demonstrations from the planner with feedback (lwm-dpo-feedback,
     lwm-dpo-plus-feedback), and SAC from scratch. The planners run 50 episodes; the learners'
     headline is their final evaluation. No setting here is task-specific.
       lwm batch paper-dynamic --jobs 2
       lwm report results/batch/paper-dynamic -->
<experiment name="paper-dynamic">
  <task name="metaworld/reach-dynamic"/>
  <task name="metaworld/push-dynamic"/>
  <task name="metaworld/pick-place-dynamic"/>
  <task name="metaworld/reach-wall-dynamic"/>
  <task name="metaworld/pick-place-wall-dynamic"/>
  <task name="metaworld/button-press-dynamic"/>
  <task name="maze/paper-dynamic"/>
  <task name="maze/large-dynamic"/>
  <pipeline name="lwm"/>
  <pipeline name="lwm-feedback"/>
  <pipeline name="lwm-dpo-feedback"/>
  <pipeline name="lwm-dpo-plus-feedback"/>
  <pipeline name="sac"/>
  <seeds first="0" count="3"/>
  <set key="run.episodes" value="50" pipeline="lwm lwm-feedback"/>
  <set key="run.budget" value="10000"/>
  <limits unit_timeout_s="7200"/>
</experiment>
