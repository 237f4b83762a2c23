<!-- Robosuite Door (docs/robosuite.md, "Robosuite's definitions"): a table (0.8 x 0.3 m, top z =
     0.8, centred at (-0.2, -0.35)), a door on it and the Panda on its mount at (-0.56, 0, 0.912).
     The door's frame ("door_frame", re-placed and turned about z per episode as
     tasks/robosuite/task_ranges.hpp says; its yaw is robosuite's plus pi/2 in this frame) is the
     hinge's vertical axis at the table top. The panel (0.04 x 0.44 x 0.58 m) faces the robot (-x)
     0.1 m behind the hinge axis and spans y 0..0.44 from it; the hinge "door_hinge" (z, 0..0.4 rad,
     damping 1, friction 1 N m) opens it towards the robot. The handle is a lever: a spindle 0.1 m
     out of the panel at y 0.4, z 0.12 (below the gripper's start), and a bar (radius 0.012 m) from
     the spindle 0.1 m back towards the hinge, in the hinge's plane; "door_latch" turns it about the
     panel's normal, 0..1 rad (positive pushes the bar's free end down), with a spring of 1 N m/rad.
     Site "handle" is the bar's middle. -->
<scene name="robosuite/door">
  <robot name="panda" urdf="robots/panda.urdf" pos="-0.56 0 0.912"/>
  <body name="mount" pos="-0.56 0 0">
    <geom name="pedestal" type="box" size="0.11 0.11 0.451" pos="0 0 0.451"/>
  </body>
  <body name="floor" pos="0 0 0">
    <geom name="floor" type="box" size="10 10 0.5" pos="0 0 -0.5"/>
  </body>
  <body name="table" pos="-0.2 -0.35 0.8">
    <geom name="top" type="box" size="0.4 0.15 0.025" pos="0 0 -0.025"/>
    <geom name="leg" type="box" size="0.05 0.05 0.375" pos="0 0 -0.425"/>
  </body>
  <body name="door_frame" pos="-0.12 -0.35 0.8">
    <geom name="hinge_post" type="box" size="0.02 0.02 0.31" pos="0.1 -0.04 0.31"/>
    <body name="door" pos="0 0 0" mass="2">
      <joint name="door_hinge" type="hinge" axis="0 0 1" range="0 0.4" damping="1" friction="1"/>
      <geom name="panel" type="box" size="0.02 0.22 0.29" pos="0.12 0.22 0.3"/>
      <geom name="knuckle" type="box" size="0.05 0.01 0.05" pos="0.05 0.01 0.3"/>
      <site name="door_centre" pos="0.12 0.22 0.3"/>
      <body name="handle" pos="0 0.4 0.12" mass="0.1">
        <joint name="door_latch" type="hinge" axis="1 0 0" range="0 1" stiffness="1" damping="0.02"/>
        <geom name="bar" type="cylinder" size="0.012 0.05" pos="0 -0.05 0" euler="1.5707963 0 0"/>
        <geom name="spindle" type="cylinder" size="0.012 0.05" pos="0.05 0 0" euler="0 1.5707963 0"/>
        <site name="handle" pos="0 -0.05 0"/>
      </body>
    </body>
  </body>
</scene>
