<?xml version="1.0"?>
<!-- docs/learning.md (issue 6): LWM-DPO against the planner alone (LWM) and SAC from scratch on
     six Meta-World tasks, 10k environment steps (planner demonstrations included), three seeds.
     Both learners learn from 20 planner episodes (their demonstrations); nothing here is
     task-specific. Units are task-major;
     learning-reach.xml is its reach part. -->
<experiment name="learning-metaworld">
  <task name="metaworld/reach"/>
  <task name="metaworld/push"/>
  <task name="metaworld/pick-place"/>
  <task name="metaworld/drawer-open"/>
  <task name="metaworld/button-press-topdown"/>
  <task name="metaworld/door-open"/>
  <pipeline name="lwm"/>
  <pipeline name="lwm-dpo"/>
  <pipeline name="lwm-dpo-plus"/>
  <pipeline name="sac"/>
  <seeds first="0" count="3"/>
  <set key="run.episodes" value="20"/>
  <!-- Ten evaluation episodes are too few to tell 90 % from 100 %: push's lwm-dpo units gave
       100, 100 and 90 % on ten starts and 91, 89 and 97 % on a hundred (docs/learning.md). So
       the final evaluation of the learners covers 100 starts, and the planner is measured on
       100 episodes. -->
  <set key="learner.final_eval_episodes" value="100" pipeline="lwm-dpo lwm-dpo-plus sac"/>
  <set key="run.episodes" value="100" pipeline="lwm"/>
  <limits unit_timeout_s="7200"/>
</experiment>
