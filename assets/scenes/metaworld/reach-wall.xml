<!-- Meta-World reach-wall (docs/metaworld-definitions.md): reach a goal in the air
     behind a wall that spans x [-0.02, 0.22], y [0.74, 0.76], z [0, 0.12]. The puck (radius 0.03 m,
     half height 0.015 m) is only a distractor, placed as
     tasks/metaworld/task_ranges.hpp says. -->
<scene name="metaworld/reach-wall">
  <include file="sawyer_table.xml"/>
  <body name="wall" pos="0.1 0.75 0.06">
    <geom name="wall" type="box" size="0.12 0.01 0.06"/>
  </body>
  <body name="puck" pos="0 0.6 0.015" mass="0.75">
    <joint type="free"/>
    <geom name="puck" type="cylinder" size="0.03 0.015" friction="1"/>
  </body>
</scene>
