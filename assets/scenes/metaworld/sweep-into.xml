<!-- Meta-World sweep-into (docs/metaworld-definitions.md): slide the block into the
     table's hole (table_hole.xml), whose centre (0, 0.84) is the goal. The block is Meta-World's
     sweep-into block: a cube of half size 0.02 m, 0.01 kg, friction 1; reset moves it
     (tasks/metaworld/task_ranges.hpp). -->
<scene name="metaworld/sweep-into">
  <include file="sawyer_arm.xml"/>
  <include file="table_hole.xml"/>
  <body name="block" pos="0 0.6 0.02" mass="0.01">
    <joint type="free"/>
    <geom name="block" type="box" size="0.02 0.02 0.02" friction="1"/>
  </body>
</scene>
