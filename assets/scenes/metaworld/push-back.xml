<!-- Meta-World push-back (docs/metaworld-definitions.md): bring the block from the
     far side of the table back towards the robot, to a goal point on the table. The block is
     Meta-World's push-back block: a cube of half size 0.02 m, 0.75 kg, friction 2; reset moves
     it (tasks/metaworld/task_ranges.hpp). -->
<scene name="metaworld/push-back">
  <include file="sawyer_table.xml"/>
  <body name="block" pos="0 0.8 0.02" mass="0.75">
    <joint type="free"/>
    <geom name="block" type="box" size="0.02 0.02 0.02" friction="2"/>
  </body>
</scene>
