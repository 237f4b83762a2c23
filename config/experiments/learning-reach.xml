<?xml version="1.0"?>
<!-- docs/learning.md: LWM-DPO against the planner alone (LWM), SAC from scratch and the BC
     ablation, 10k environment steps (planner demonstrations included), three seeds. -->
<experiment name="learning-reach">
  <task name="metaworld/reach"/>
  <pipeline name="lwm"/>
  <pipeline name="lwm-dpo"/>
  <pipeline name="lwm-bc"/>
  <pipeline name="sac"/>
  <seeds first="0" count="3"/>
  <limits unit_timeout_s="7200"/>
</experiment>
