<!-- Meta-World door-unlock (docs/metaworld-definitions.md): the locked safe door
     (safe.xml) with its lock lever turned down; turn it back up to pointing +x. The lever is
     door-lock's, on a pin at Meta-World's height, the door body + (0, -0.185, 0.061), 0.075 m in
     front of the door panel (so that the palm clears the panel): 0.12 m long from the pin along
     +x at 0 (0.03 m wide, 0.02 m thick), turning about the y axis, range 0..1.5708 rad, positive
     turning the tip down; the task starts it at 1.5708, hanging down. Dry joint friction keeps it
     where it is left. Site "lockStartUnlock" is the lever's bottom front edge 0.09 m from the pin
     (at 0). -->
<scene name="metaworld/door-unlock">
  <include file="sawyer_table.xml"/>
  <include file="safe.xml"/>
  <body name="lock_pin" parent="door" pos="0 -0.14 0.061">
    <geom name="pin" type="cylinder" size="0.006 0.03" euler="1.5707963 0 0"/>
  </body>
  <body name="lock_link" parent="door" pos="0 -0.185 0.061" mass="0.05">
    <joint name="lock" type="hinge" axis="0 1 0" range="0 1.5708" damping="0.2" friction="0.05"/>
    <geom name="lever" type="box" size="0.065 0.015 0.01" pos="0.055 0 0"/>
    <site name="lockStartUnlock" pos="0.09 -0.015 -0.01"/>
  </body>
</scene>
