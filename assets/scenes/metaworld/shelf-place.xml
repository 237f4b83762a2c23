<!-- Meta-World shelf-place (docs/metaworld-definitions.md): put the block on the
     shelf's middle board. The block is Meta-World's: a cube of half size 0.02 m, 0.01 kg,
     friction 2. Body "shelf" (its origin on the table under the shelf's middle) is moved on every
     reset to under the goal (tasks/metaworld/task_ranges.hpp); its colliders are Meta-World's
     boxes, open towards -y, cut down above the middle board: side walls at x +-0.11 and a back
     wall at y 0.09, the middle board (its top 0.25 m up) and a lower board (0.06 m up) reaching
     0.11 m in front of the origin, and a plinth 0.042 m tall. The walls end 0.06 m above the
     middle board and the shelf has no top (Meta-World's walls rise to 0.64 m under a top at
     0.65 m): this arm, standing 0.25 m nearer and 0.15 m higher than Meta-World's, reaches in
     with its forearm over the board, where it met Meta-World's walls and top in every episode
     (docs/metaworld-tasks.md). -->
<scene name="metaworld/shelf-place">
  <include file="sawyer_table.xml"/>
  <body name="block" pos="0 0.6 0.02" mass="0.01">
    <joint type="free"/>
    <geom name="block" type="box" size="0.02 0.02 0.02" friction="2"/>
  </body>
  <body name="shelf" pos="0 0.85 0">
    <geom name="shelf_left" type="box" size="0.01 0.1 0.155" pos="-0.11 0 0.155"/>
    <geom name="shelf_right" type="box" size="0.01 0.1 0.155" pos="0.11 0 0.155"/>
    <geom name="shelf_board" type="box" size="0.1 0.095 0.01" pos="0 -0.015 0.24"/>
    <geom name="shelf_lower" type="box" size="0.1 0.095 0.01" pos="0 -0.015 0.05"/>
    <geom name="shelf_back" type="box" size="0.1 0.01 0.155" pos="0 0.09 0.155"/>
    <geom name="shelf_plinth" type="box" size="0.1 0.088 0.021" pos="0 -0.008 0.021"/>
  </body>
</scene>
