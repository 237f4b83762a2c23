<!-- What every Meta-World scene shares (task-suites.md A.1): the table, whose surface is z = 0,
     with its retaining walls, and the Sawyer-like arm on a 0.15 m riser at the table's near edge
     (docs/robots.md says why it is not at Meta-World's origin). Task scenes <include> this file
     and add their objects. -->
<scene name="metaworld/sawyer_table">
  <robot name="sawyer" urdf="robots/sawyer.urdf" pos="0 0.25 0.15"/>
  <body name="riser" pos="0 0.25 0">
    <geom name="riser" type="box" size="0.09 0.08 0.075" pos="0 0 0.075"/>
  </body>
  <body name="table" pos="0 0.6 0">
    <geom name="top" type="box" size="0.7 0.4 0.027" pos="0 0 -0.027"/>
    <geom name="wall_far" type="box" size="0.7 0.005 0.06" pos="0 0.395 0.06"/>
    <geom name="wall_left" type="box" size="0.005 0.4 0.06" pos="-0.695 0 0.06"/>
    <geom name="wall_right" type="box" size="0.005 0.4 0.06" pos="0.695 0 0.06"/>
    <!-- the near wall leaves room for the riser -->
    <geom name="wall_near_left" type="box" size="0.305 0.005 0.06" pos="-0.395 -0.395 0.06"/>
    <geom name="wall_near_right" type="box" size="0.305 0.005 0.06" pos="0.395 -0.395 0.06"/>
  </body>
</scene>
