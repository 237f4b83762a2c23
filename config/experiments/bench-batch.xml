<?xml version="1.0"?>
<!-- The batch-throughput benchmark's workload: equal units, enough of them to fill two cores. -->
<experiment name="bench-batch">
  <task name="metaworld/reach"/>
  <pipeline name="lwm"/>
  <seeds first="0" count="8"/>
  <set key="run.episodes" value="200"/>
</experiment>
