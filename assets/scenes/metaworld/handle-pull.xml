<!-- Meta-World handle-pull (docs/metaworld-definitions.md): the handle press
     (handle.xml) facing the robot; tasks/metaworld/task_ranges.hpp draws where it stands. -->
<scene name="metaworld/handle-pull">
  <include file="sawyer_table.xml"/>
  <body name="box" pos="0 0.88 0"/>
  <include file="handle.xml"/>
</scene>
