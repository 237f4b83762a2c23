<!-- Meta-World pick-out-of-hole (docs/metaworld-definitions.md): a raised layer,
     0.054 m thick, lies on the table with a square hole 0.3 x 0.3 m centred at (0, 0.8) down to
     the table; the puck (a cylinder of radius 0.02 m and half height 0.02 m, 0.01 kg) stands on
     the hole's floor at its fixed start (tasks/metaworld/task_ranges.hpp) and is lifted out to a
     goal in the air. The layer's near part starts at y 0.34, behind the arm's riser (Meta-World's
     covers the table from its near edge, where its robot stands off the table). -->
<scene name="metaworld/pick-out-of-hole">
  <include file="sawyer_table.xml"/>
  <body name="raised" pos="0 0.6 0">
    <geom name="raised_near" type="box" size="0.69 0.155 0.027" pos="0 -0.105 0.027"/>
    <geom name="raised_far" type="box" size="0.15 0.02 0.027" pos="0 0.37 0.027"/>
    <geom name="raised_left" type="box" size="0.27 0.17 0.027" pos="-0.42 0.22 0.027"/>
    <geom name="raised_right" type="box" size="0.27 0.17 0.027" pos="0.42 0.22 0.027"/>
  </body>
  <body name="puck" pos="0 0.75 0.02" mass="0.01">
    <joint type="free"/>
    <geom name="puck" type="cylinder" size="0.02 0.02" friction="1"/>
  </body>
</scene>
