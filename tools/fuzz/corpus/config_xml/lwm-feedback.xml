<?xml version="1.0"?>
<!-- The paper's LWM method with its feedback loop, offline: the reference world model's program
     is swept through the FCL mirror before execution and watched while it runs (stall, jam,
     lost object); failures are repaired by OMPL detours around what the mirror shows
     (replan/ompl), at most run.max_replans times per episode. See docs/feedback.md. -->
<pipeline name="lwm-feedback">
  <run episodes="10" seed="0" max_replans="3"/>
  <world_model plugin="reference"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.01"/>
  <action plugin="newton"/>
  <feedback plugin="fcl"/>
  <replan plugin="ompl" planner="RRTConnect" time_limit="1"/>
</pipeline>
