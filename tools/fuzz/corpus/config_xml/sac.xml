<?xml version="1.0"?>
<!-- SAC from scratch: no planner, no demonstrations; all of run.budget is the learner's.
     (run.episodes is unused without a planner.) -->
<pipeline name="sac">
  <run episodes="1" seed="0" budget="10000"/>
  <learner plugin="sac_dpo" method="sac"/>
</pipeline>
