<!-- Meta-World hand-insert (docs/metaworld.md, "Meta-World's definitions"): the table has a square
     hole, 0.2 x 0.2 m, centred at (0, 0.84), with a pocket whose floor is 0.04 m below the surface
     (x [-0.1, 0.1], y [0.74, 0.94], z [-0.04, 0]); the goal, drawn
     as tasks/metaworld/task_ranges.hpp says, is where the box's centre rests on the pocket
     floor. The table is sawyer_table.xml's (same extent, surface and walls) made of slabs around
     the hole. The box (half size 0.02 m, 0.01 kg) stands on the table
     (tasks/metaworld/task_ranges.hpp). -->
<scene name="metaworld/hand-insert">
  <include file="sawyer_arm.xml"/>
  <body name="table" pos="0 0.6 0">
    <geom name="top_left" type="box" size="0.3 0.4 0.027" pos="-0.4 0 -0.027"/>
    <geom name="top_right" type="box" size="0.3 0.4 0.027" pos="0.4 0 -0.027"/>
    <geom name="top_near" type="box" size="0.1 0.27 0.027" pos="0 -0.13 -0.027"/>
    <geom name="top_far" type="box" size="0.1 0.03 0.027" pos="0 0.37 -0.027"/>
    <geom name="pocket_floor" type="box" size="0.1 0.1 0.007" pos="0 0.24 -0.047"/>
    <geom name="wall_far" type="box" size="0.7 0.005 0.06" pos="0 0.395 0.06"/>
    <geom name="wall_left" type="box" size="0.005 0.4 0.06" pos="-0.695 0 0.06"/>
    <geom name="wall_right" type="box" size="0.005 0.4 0.06" pos="0.695 0 0.06"/>
    <geom name="wall_near_left" type="box" size="0.305 0.005 0.06" pos="-0.395 -0.395 0.06"/>
    <geom name="wall_near_right" type="box" size="0.305 0.005 0.06" pos="0.395 -0.395 0.06"/>
  </body>
  <body name="box" pos="0 0.6 0.02" mass="0.01">
    <joint type="free"/>
    <geom name="box" type="box" size="0.02 0.02 0.02" friction="1"/>
  </body>
</scene>
