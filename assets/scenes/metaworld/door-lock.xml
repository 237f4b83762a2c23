<!-- Meta-World door-lock (docs/metaworld-definitions.md): a locked safe door
     (safe.xml) with a lock lever to turn down. The lever hangs on a pin 0.075 m in front of the
     door panel (so that the palm clears the panel), at the door body + (0, -0.185, -0.01)
     (Meta-World has it 0.07 m higher; here that would be inside the hand's start pose). It points
     +x, reaching 0.12 m out from the pin (0.03 m wide, 0.02 m thick), and turns about the y axis,
     range 0..1.5708 rad (positive turns the tip down). Dry joint friction keeps it where it is
     left. Site "lockStartLock" is the top front edge of the lever, 0.09 m from the pin. -->
<scene name="metaworld/door-lock">
  <include file="sawyer_table.xml"/>
  <include file="safe.xml"/>
  <body name="lock_pin" parent="door" pos="0 -0.14 -0.01">
    <geom name="pin" type="cylinder" size="0.006 0.03" euler="1.5707963 0 0"/>
  </body>
  <body name="lock_link" parent="door" pos="0 -0.185 -0.01" mass="0.05">
    <joint name="lock" type="hinge" axis="0 1 0" range="0 1.5708" damping="0.2" friction="0.05"/>
    <geom name="lever" type="box" size="0.065 0.015 0.01" pos="0.055 0 0"/>
    <site name="lockStartLock" pos="0.09 -0.015 0.01"/>
  </body>
</scene>
