<!-- What every Meta-World scene shares (docs/metaworld-definitions.md): the table,
     whose surface is z = 0, with its retaining walls, and the Sawyer-like arm on its riser
     (sawyer_arm.xml). Task scenes
     <include> this file and add their objects. -->
<scene name="metaworld/sawyer_table">
  <include file="sawyer_arm.xml"/>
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
