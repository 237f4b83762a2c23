<!-- Meta-World button-press-wall (docs/metaworld-definitions.md): the button box of
     button-press (centre drawn as tasks/metaworld/task_ranges.hpp says) behind a wall that
     spans x [0, 0.2], y [0.59, 0.61], z [0, 0.15], between the robot and the button. -->
<scene name="metaworld/button-press-wall">
  <include file="sawyer_table.xml"/>
  <body name="wall" pos="0.1 0.6 0">
    <geom name="wall" type="box" size="0.1 0.01 0.075" pos="0 0 0.075"/>
  </body>
  <body name="box" pos="0 0.9 0.115">
    <geom name="housing" type="box" size="0.12 0.087 0.115" pos="0 0.027 0"/>
    <site name="hole" pos="0 -0.134 0"/>
    <body name="button" pos="0 0 0" mass="0.01">
      <joint name="button" type="slide" axis="0 -1 0" range="-0.06 0" damping="1" stiffness="0.5"
             springref="0.5"/>
      <geom name="rod" type="cylinder" size="0.021 0.0575" pos="0 -0.1145 0" euler="1.5707963 0 0"/>
      <geom name="cap" type="cylinder" size="0.043 0.011" pos="0 -0.183 0" euler="1.5707963 0 0"/>
      <site name="button_face" pos="0 -0.194 0"/>
    </body>
  </body>
</scene>
