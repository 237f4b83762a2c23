<!-- Meta-World reach (docs/metaworld-definitions.md): the puck stands on the table
     as a distractor; the goal is a point of the task, not a body. Reset moves the puck
     (tasks/metaworld/task_ranges.hpp). -->
<scene name="metaworld/reach">
  <include file="sawyer_table.xml"/>
  <body name="puck" pos="0 0.6 0.02" mass="0.75">
    <joint type="free"/>
    <geom name="puck" type="cylinder" size="0.02 0.02" friction="1"/>
  </body>
</scene>
