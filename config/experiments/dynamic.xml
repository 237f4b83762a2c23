<?xml version="1.0"?>
<!-- docs/dynamic.md: dynamic environments, where an obstacle appears across the reference path
     while the episode runs. The planner without feedback (lwm) against the planner with the
     feedback loop (lwm-feedback: feedback/fcl re-sweeps the plan when the scene changes,
     replan/ompl detours), 50 episodes per variant, seed 0; the maze's static tasks as well.
       lwm batch dynamic --jobs 1
       lwm report results/batch/dynamic -->
<experiment name="dynamic">
  <task name="metaworld/reach-dynamic"/>
  <task name="metaworld/push-dynamic"/>
  <task name="metaworld/pick-place-dynamic"/>
  <task name="metaworld/reach-wall-dynamic"/>
  <task name="metaworld/pick-place-wall-dynamic"/>
  <task name="metaworld/button-press-dynamic"/>
  <task name="maze/paper-dynamic"/>
  <task name="maze/large-dynamic"/>
  <task name="maze/paper"/>
  <task name="maze/large"/>
  <pipeline name="lwm"/>
  <pipeline name="lwm-feedback"/>
  <seeds first="0" count="1"/>
  <set key="run.episodes" value="50"/>
  <limits unit_timeout_s="1800"/>
</experiment>
