<!-- The table with a square hole that hand-insert and sweep-into share
     (docs/metaworld-definitions.md): sawyer_table.xml's extent, surface (z = 0) and retaining
     walls, made of slabs around a hole 0.2 x 0.2 m centred at (0, 0.84), over a pocket whose floor
     is 0.04 m below the surface (x [-0.1, 0.1], y [0.74, 0.94], z [-0.04, 0]). Scenes include it
     with sawyer_arm.xml in place of sawyer_table.xml. -->
<scene name="metaworld/table_hole">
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
</scene>
