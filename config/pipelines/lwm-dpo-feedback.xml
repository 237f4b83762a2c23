<?xml version="1.0"?>
<!-- LWM-DPO as the paper states it (lwm-dpo.xml), with the planner's feedback loop of
     lwm-feedback.xml: its demonstrations D_p are the episodes of the planner with feedback/fcl
     watching and replan/ompl detouring, at most run.max_replans times per episode. For the
     dynamic environments, where an obstacle appears across the planned path (docs/dynamic.md,
     "Learning in dynamic environments"). The learner is lwm-dpo's, unchanged. -->
<pipeline name="lwm-dpo-feedback">
  <run episodes="20" seed="0" budget="10000" max_replans="3"/>
  <world_model plugin="reference"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.01"/>
  <action plugin="newton"/>
  <feedback plugin="fcl"/>
  <replan plugin="ompl" planner="RRTConnect" time_limit="1"/>
  <learner plugin="sac_dpo" method="dpo"/>
</pipeline>
