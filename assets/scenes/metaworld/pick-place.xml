<!-- Meta-World pick-place (docs/metaworld-definitions.md): the puck (a cylinder of
     radius 0.02 m and half height 0.02 m, 0.75 kg) stands on the table; the goal is a point in the
     air, not a body. Reset moves the puck
     (tasks/metaworld/task_ranges.hpp). -->
<scene name="metaworld/pick-place">
  <include file="sawyer_table.xml"/>
  <body name="puck" pos="0 0.6 0.02" mass="0.75">
    <joint type="free"/>
    <geom name="puck" type="cylinder" size="0.02 0.02" friction="1"/>
  </body>
</scene>
