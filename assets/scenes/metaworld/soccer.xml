<!-- Meta-World soccer (docs/metaworld-definitions.md): get the ball into the goal.
     The ball is Meta-World's: a sphere of radius 0.026 m, 0.04 kg. Body "soccer_goal" (its origin
     on the table in the middle of the goal, the goal's target point) is moved to the goal on every
     reset (tasks/metaworld/task_ranges.hpp); its colliders are Meta-World's four collision
     meshes as boxes of their extents, the mouth towards -y: two side walls (x +-0.090..0.103,
     y +-0.064, up to 0.165 m), a roof (y -0.064..0.014, z 0.154..0.165) and a back slab 0.0146 m
     thick (in y) leaning from y 0.049..0.064 at the table to y -0.001..0.014 at the top. -->
<scene name="metaworld/soccer">
  <include file="sawyer_table.xml"/>
  <body name="ball" pos="0 0.6 0.03" mass="0.04">
    <joint type="free"/>
    <geom name="ball" type="sphere" size="0.026" friction="1"/>
  </body>
  <body name="soccer_goal" pos="0 0.9 0">
    <geom name="goal_right" type="box" size="0.00625 0.0636 0.0825" pos="0.09645 0 0.0825"/>
    <geom name="goal_left" type="box" size="0.00625 0.0636 0.0825" pos="-0.09645 0 0.0825"/>
    <geom name="goal_roof" type="box" size="0.09045 0.0386 0.0057" pos="0.00025 -0.0251 0.1593"/>
    <geom name="goal_back" type="box" size="0.1027 0.007 0.0862" pos="0 0.0312 0.0825" euler="0.2944 0 0"/>
  </body>
</scene>
