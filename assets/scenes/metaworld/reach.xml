<!-- Meta-World reach (task-suites.md A.1-A.3): table surface at z = 0, the puck on it, a
     Sawyer-like arm on a 0.15 m riser at the table's near edge (docs/robots.md says why it is
     not at Meta-World's origin). The goal is a point of the task, not a body. -->
<scene name="metaworld/reach">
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
  <body name="puck" pos="0 0.6 0.02" mass="0.75">
    <joint type="free"/>
    <geom name="puck" type="cylinder" size="0.02 0.02" friction="1"/>
  </body>
</scene>
