<!-- Meta-World's handle press (docs/metaworld-definitions.md), shared by
     handle-press, handle-press-side, handle-pull and handle-pull-side. It hangs from body "box",
     which the task's own scene declares first (upright, or turned +90 degrees about z for the
     side variants) and the task re-places per episode as tasks/metaworld/task_ranges.hpp says.
     In the box's frame (origin on the table under the housing's centre, the handle towards -y):
     the housing is 0.234 m wide (x), 0.22 m deep (y) and 0.22 m tall, with a slot 0.07 m wide at
     its front, from y = -0.11 back to y = -0.055, whose floor is 0.028 m high. The handle
     (body "handle_link", 2 g) slides along z, joint "handle", range -0.1..0, damping 30, no
     spring, and dry friction 0.05 N (2.5 times its weight) so that it stays where it is left
     (docs/metaworld-tasks.md says why): a lever (0.064 m wide, 0.022 m thick) runs from inside the slot out to a grip, a
     cylinder along x (radius 0.022 m, 0.14 m long) whose axis is 0.216 m in front of the box and
     0.15 m up at joint 0. Sites on the handle: "handleStart" on top of the grip's middle,
     "handleRight" 0.05 m along +x on the grip, 0.014 m above its axis, "handleCenter" on the
     lever 0.046 m behind the grip's axis. Sites on the box: "goalPress" 0.075 m and "goalPull"
     0.172 m up, both above the grip's axis. -->
<scene name="metaworld/handle">
  <body name="handle_housing" parent="box">
    <geom name="housing_left" type="box" size="0.041 0.11 0.11" pos="-0.076 0 0.11"/>
    <geom name="housing_right" type="box" size="0.041 0.11 0.11" pos="0.076 0 0.11"/>
    <geom name="housing_back" type="box" size="0.035 0.0825 0.11" pos="0 0.0275 0.11"/>
    <geom name="slot_floor" type="box" size="0.035 0.0275 0.014" pos="0 -0.0825 0.014"/>
    <site name="goalPress" pos="0 -0.216 0.075"/>
    <site name="goalPull" pos="0 -0.216 0.172"/>
    <body name="handle_link" pos="0 -0.05 0.15" mass="0.002">
      <joint name="handle" type="slide" axis="0 0 1" range="-0.1 0" damping="30" friction="0.05"/>
      <geom name="lever" type="box" size="0.032 0.075 0.011" pos="0 -0.081 0"/>
      <geom name="grip" type="cylinder" size="0.022 0.07" pos="0 -0.166 0" euler="0 1.5707963 0"/>
      <site name="handleStart" pos="0 -0.166 0.022"/>
      <site name="handleRight" pos="0.05 -0.166 0.014"/>
      <site name="handleCenter" pos="0 -0.12 0"/>
    </body>
  </body>
</scene>
