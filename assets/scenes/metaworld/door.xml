<!-- Meta-World's safe with its door (docs/metaworld-definitions.md), shared by
     door-open and door-close. The door body (the safe's centre) is drawn as
     tasks/metaworld/task_ranges.hpp says; the safe is 0.44 m wide, 0.3 m tall. The hinge is
     vertical, at the door body + (-0.185, -0.1, 0), range -2..0 rad (negative opens: the free edge
     swings towards -y, then -x). The panel is 0.246 m tall, its top 0.123 m above the hinge's
     centre. The handle is an L: a post sticking out 0.14 m from the panel 0.3 m from the hinge,
     and a bar along the panel, at the same height as the hinge's centre, 0.15 m in front of it,
     from 0.28 to 0.36 m from the hinge (the free edge is at 0.365 m). Nothing on the door is more
     than 0.4 m from the hinge, so the open door clears the robot's base. Site "handle" is the
     middle of the post. -->
<scene name="metaworld/door">
  <body name="door" pos="0.1 0.95 0.15">
    <geom name="safe" type="box" size="0.22 0.097 0.15" pos="0 0.009 0"/>
    <body name="door_link" pos="-0.185 -0.1 0" mass="1.5">
      <joint name="door" type="hinge" axis="0 0 1" range="-2 0" damping="2"/>
      <geom name="panel" type="box" size="0.18 0.01 0.123" pos="0.185 0 0"/>
      <geom name="handle_post" type="cylinder" size="0.012 0.07" pos="0.3 -0.08 0"
            euler="1.5707963 0 0"/>
      <geom name="handle_bar" type="cylinder" size="0.012 0.04" pos="0.32 -0.15 0"
            euler="0 1.5707963 0"/>
      <site name="handle" pos="0.3 -0.08 0"/>
    </body>
  </body>
</scene>
