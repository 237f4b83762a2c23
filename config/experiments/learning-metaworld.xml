<?xml version="1.0"?>
<!-- docs/learning.md (issue 6): LWM-DPO against the planner alone (LWM) and SAC from scratch on
     six Meta-World tasks, 10k environment steps (planner demonstrations included), three seeds.
     Every method sees 20 planner episodes (lwm: its measured episodes; lwm-dpo: its
     demonstrations). Units are task-major; learning-reach.xml is its reach part. -->
<experiment name="learning-metaworld">
  <task name="metaworld/reach"/>
  <task name="metaworld/push"/>
  <task name="metaworld/pick-place"/>
  <task name="metaworld/drawer-open"/>
  <task name="metaworld/button-press-topdown"/>
  <task name="metaworld/door-open"/>
  <pipeline name="lwm"/>
  <pipeline name="lwm-dpo"/>
  <pipeline name="sac"/>
  <seeds first="0" count="3"/>
  <set key="run.episodes" value="20"/>
  <limits unit_timeout_s="7200"/>
</experiment>
