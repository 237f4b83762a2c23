<?xml version="1.0"?>
<!-- A first look in minutes: a few tasks, the planner-only LWM method, small runs. -->
<experiment name="quick">
  <task name="metaworld/reach"/>
  <pipeline name="lwm"/>
  <seeds first="0" count="3"/>
  <set key="run.episodes" value="20"/>
  <limits unit_timeout_s="600"/>
</experiment>
