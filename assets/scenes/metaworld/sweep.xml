<!-- Meta-World sweep (docs/metaworld-definitions.md): slide the block sideways along
     the table to a goal point near its +x edge. The block is Meta-World's block: a cube of half
     size 0.02 m, 0.1 kg, friction 1; reset moves it (tasks/metaworld/task_ranges.hpp). -->
<scene name="metaworld/sweep">
  <include file="sawyer_table.xml"/>
  <body name="block" pos="0 0.6 0.02" mass="0.1">
    <joint type="free"/>
    <geom name="block" type="box" size="0.02 0.02 0.02" friction="1"/>
  </body>
</scene>
