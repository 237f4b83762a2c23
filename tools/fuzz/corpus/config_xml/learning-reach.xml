<?xml version="1.0"?>
<!-- docs/learning.md: LWM-DPO against the planner alone (LWM) and SAC from scratch on
     metaworld/reach, 10k environment steps (planner demonstrations included), three seeds, with
     learning-metaworld.xml's settings (lwm-dpo: 20 demonstrations; lwm-dpo and sac: a final
     evaluation of 100 episodes; lwm: 100 episodes).
     Runs into the same folder as learning-metaworld.xml, whose reach units these are:
       lwm batch learning-reach --jobs 1 --out results/batch/learning-metaworld -->
<experiment name="learning-reach">
  <task name="metaworld/reach"/>
  <pipeline name="lwm"/>
  <pipeline name="lwm-dpo"/>
  <pipeline name="lwm-dpo-plus"/>
  <pipeline name="sac"/>
  <seeds first="0" count="3"/>
  <set key="run.episodes" value="20"/>
  <set key="learner.final_eval_episodes" value="100" pipeline="lwm-dpo lwm-dpo-plus sac"/>
  <set key="run.episodes" value="100" pipeline="lwm"/>
  <limits unit_timeout_s="7200"/>
</experiment>
