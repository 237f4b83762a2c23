<!-- Meta-World hand-insert (docs/metaworld-definitions.md): the table with a
     square hole (table_hole.xml); the goal, drawn as tasks/metaworld/task_ranges.hpp says, is
     where the box's centre rests on the pocket floor. The box (half size 0.02 m, 0.01 kg) stands
     on the table (tasks/metaworld/task_ranges.hpp). -->
<scene name="metaworld/hand-insert">
  <include file="sawyer_arm.xml"/>
  <include file="table_hole.xml"/>
  <body name="box" pos="0 0.6 0.02" mass="0.01">
    <joint type="free"/>
    <geom name="box" type="box" size="0.02 0.02 0.02" friction="1"/>
  </body>
</scene>
