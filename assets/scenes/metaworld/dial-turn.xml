<!-- Meta-World dial-turn (docs/metaworld-definitions.md): a dial on the table, its
     knob turned about the vertical axis. Body "dial" (its origin on the table under the dial's
     axis) is drawn as tasks/metaworld/task_ranges.hpp says. Body "dial_knob" turns about that
     axis (joint "dial", -3.14..3.14 rad, damping 1): Meta-World's two colliders, a disc of radius
     0.05 m and 0.036 m tall on the table and a grip bar on top of it, 0.03 m across (x), 0.092 m
     long (y) and 0.03 m tall (top 0.066 m up); 0.37 kg, what MuJoCo's default density gives them.
     Site "dialStart" is 0.05 m from the axis at the table's height, along -y at 0 and turning
     with the knob: Meta-World's object point. -->
<scene name="metaworld/dial-turn">
  <include file="sawyer_table.xml"/>
  <body name="dial" pos="0 0.75 0">
    <body name="dial_knob" pos="0 0 0" mass="0.37">
      <joint name="dial" type="hinge" axis="0 0 1" range="-3.14 3.14" damping="1"/>
      <geom name="disc" type="cylinder" size="0.05 0.018" pos="0 0 0.018"/>
      <geom name="grip" type="box" size="0.015 0.046 0.015" pos="0 0 0.051"/>
      <site name="dialStart" pos="0 -0.05 0"/>
    </body>
  </body>
</scene>
