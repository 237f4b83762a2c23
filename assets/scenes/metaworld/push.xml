<!-- Meta-World push (docs/metaworld-definitions.md): slide the puck (a cylinder of
     radius 0.02 m and half height 0.02 m, 0.75 kg) over the table to a goal point on the table; the
     goal is a point of the task, not a body. Reset moves the puck
     (tasks/metaworld/task_ranges.hpp). -->
<scene name="metaworld/push">
  <include file="sawyer_table.xml"/>
  <body name="puck" pos="0 0.6 0.02" mass="0.75">
    <joint type="free"/>
    <geom name="puck" type="cylinder" size="0.02 0.02" friction="1"/>
  </body>
</scene>
