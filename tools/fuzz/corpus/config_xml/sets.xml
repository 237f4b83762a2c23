<experiment name="sets">
  <task name="*/*"/><task name="metaworld/push"/>
  <pipeline name="lwm"/><pipeline name="sac"/>
  <seeds list="0 4 7"/>
  <set key="learner.utd" value="2" pipeline="sac" task="metaworld/push"/>
  <limits unit_timeout_s="3600"/>
  <doc>scoped overrides</doc>
</experiment>
