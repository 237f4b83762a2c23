<?xml version="1.0"?>
<!-- Meta-World's MT10 with the planner alone: the family's task set metaworld/mt10 (its ten tasks
     in the benchmark's order, `lwm tasks` lists them; <task set="metaworld/mt50"/> selects all
     fifty), the `lwm` pipeline, one seed, 50 episodes per task as Meta-World evaluates.
       lwm batch mt10 --jobs 2
       lwm report results/batch/mt10 -->
<experiment name="mt10">
  <task set="metaworld/mt10"/>
  <pipeline name="lwm"/>
  <seeds first="0" count="1"/>
  <set key="run.episodes" value="50"/>
  <limits unit_timeout_s="600"/>
</experiment>
