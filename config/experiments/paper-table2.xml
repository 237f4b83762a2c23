<?xml version="1.0"?>
<!-- The paper's Table 2 ablation: the LLM writes a program in the code space (lwm-llm) or returns
     the waypoint list directly, without a code space (lwm-llm-direct). Needs an OpenAI-compatible
     endpoint (set world_model.base_url and world_model.model in the two pipelines or with <set>),
     or the exchanges in results/llm-cache: add
       <set key="world_model.cache" value="replay-only"/>
     to replay a recorded run offline (a miss is an error naming the request). -->
<experiment name="paper-table2">
  <task name="metaworld/reach"/>
  <task name="metaworld/push"/>
  <task name="metaworld/pick-place"/>
  <task name="metaworld/drawer-open"/>
  <task name="metaworld/button-press-topdown"/>
  <task name="metaworld/door-open"/>
  <task name="metaworld/basketball"/>
  <task name="metaworld/assembly"/>
  <pipeline name="lwm-llm"/>
  <pipeline name="lwm-llm-direct"/>
  <seeds first="0" count="3"/>
  <set key="run.episodes" value="20"/>
  <limits unit_timeout_s="1800"/>
</experiment>
