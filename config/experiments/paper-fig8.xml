<?xml version="1.0"?>
<!-- The paper's Fig. 8/9: a terse task description (lwm-llm) against a detailed one that adds the
     geometry that matters, e.g. hoop diameter, wall extent, hole size (lwm-llm-detailed), on the
     tasks where geometry decides success. Endpoint and offline replay as in paper-table2.xml. -->
<experiment name="paper-fig8">
  <task name="metaworld/basketball"/>
  <task name="metaworld/assembly"/>
  <task name="metaworld/hand-insert"/>
  <task name="metaworld/reach-wall"/>
  <task name="metaworld/push-wall"/>
  <task name="metaworld/pick-place-wall"/>
  <task name="metaworld/button-press-wall"/>
  <task name="metaworld/button-press-topdown-wall"/>
  <pipeline name="lwm-llm"/>
  <pipeline name="lwm-llm-detailed"/>
  <seeds first="0" count="3"/>
  <set key="run.episodes" value="20"/>
  <limits unit_timeout_s="1800"/>
</experiment>
