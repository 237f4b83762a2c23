<!-- Meta-World pick-place-wall (docs/metaworld-definitions.md): the puck of
     pick-place (radius 0.02 m, half height 0.02 m, 0.75 kg) on the near side of a wall; the goal is
     a point in the air beyond it. The wall spans x [-0.02, 0.22], y [0.74, 0.76], z [0, 0.12].
     Reset moves the puck (tasks/metaworld/task_ranges.hpp). -->
<scene name="metaworld/pick-place-wall">
  <include file="sawyer_table.xml"/>
  <body name="wall" pos="0.1 0.75 0.06">
    <geom name="wall" type="box" size="0.12 0.01 0.06"/>
  </body>
  <body name="puck" pos="0 0.6 0.02" mass="0.75">
    <joint type="free"/>
    <geom name="puck" type="cylinder" size="0.02 0.02" friction="1"/>
  </body>
</scene>
