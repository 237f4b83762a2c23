<!-- Meta-World button-press-topdown-wall (docs/metaworld-definitions.md): the
     upward button box of button-press-topdown (centre drawn as tasks/metaworld/task_ranges.hpp
     says) with a wall in front of it that
     spans x [0, 0.2], y [0.69, 0.71], z [0, 0.15]. The housing is 0.17 m deep so that it never
     meets the wall. -->
<scene name="metaworld/button-press-topdown-wall">
  <include file="sawyer_table.xml"/>
  <body name="wall" pos="0.1 0.7 0">
    <geom name="wall" type="box" size="0.1 0.01 0.075" pos="0 0 0.075"/>
  </body>
  <body name="box" pos="0 0.85 0.115">
    <geom name="housing" type="box" size="0.12 0.085 0.0875" pos="0 0 -0.0275"/>
    <site name="hole" pos="0 0 0.134"/>
    <body name="button" pos="0 0 0" mass="0.01">
      <joint name="button" type="slide" axis="0 0 1" range="-0.06 0" damping="1" stiffness="0.5"
             springref="0.5"/>
      <geom name="rod" type="cylinder" size="0.021 0.0575" pos="0 0 0.1145"/>
      <geom name="cap" type="cylinder" size="0.043 0.011" pos="0 0 0.183"/>
      <site name="button_face" pos="0 0 0.194"/>
    </body>
  </body>
</scene>
