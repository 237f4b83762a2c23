<!-- Meta-World's plate and goal net (docs/metaworld-definitions.md), shared by
     plate-slide, plate-slide-side, plate-slide-back and plate-slide-back-side. The plate (body
     "plate", a box 0.1 x 0.1 x 0.03 m, 50 g) slides on the table on two joints from its channel
     at (0, 0.6, 0.015): "plate_x" along x, range -0.3..0.2 (Meta-World's -0.2..0.2 widened, see
     docs/metaworld-tasks.md), carried by a 1 g carriage, and "plate_y" along y, range 0..0.3; both
     damping 1. The goal net hangs from body "puck_goal", which the task's own scene declares
     first (upright, mouth towards -y, or turned +90 degrees about z, mouth towards +x). In its
     frame: the mouth is at y = -0.0685, between two posts at x = +-0.1 joined by a crossbar
     0.174 m up; a rail runs back along the table under each side panel (inner faces at
     x = +-0.098) to a bar at y = 0.077; a roof covers the front 0.107 m at z 0.174, and a back
     panel leans from y = 0.082 at the table to y = 0.035 under the roof's end. -->
<scene name="metaworld/plate_slide">
  <body name="puck_channel" pos="0 0.6 0.015">
    <body name="plate_carriage" mass="0.001">
      <joint name="plate_x" type="slide" axis="1 0 0" range="-0.3 0.2" damping="1"/>
      <body name="plate" mass="0.05">
        <joint name="plate_y" type="slide" axis="0 1 0" range="0 0.3" damping="1"/>
        <geom name="plate" type="box" size="0.05 0.05 0.015"/>
      </body>
    </body>
  </body>
  <body name="net" parent="puck_goal">
    <geom name="rail_left" type="capsule" size="0.008 0.073" pos="-0.1 0.004 0.009"
          euler="1.5707963 0 0"/>
    <geom name="rail_right" type="capsule" size="0.008 0.073" pos="0.1 0.004 0.009"
          euler="1.5707963 0 0"/>
    <geom name="post_left" type="capsule" size="0.008 0.082" pos="-0.1 -0.0685 0.091"/>
    <geom name="post_right" type="capsule" size="0.008 0.082" pos="0.1 -0.0685 0.091"/>
    <geom name="crossbar" type="capsule" size="0.008 0.1" pos="0 -0.0685 0.174"
          euler="0 1.5707963 0"/>
    <geom name="back_bar" type="capsule" size="0.008 0.1" pos="0 0.077 0.009"
          euler="0 1.5707963 0"/>
    <geom name="side_left" type="box" size="0.0036 0.0748 0.084" pos="-0.1014 0.005 0.0934"/>
    <geom name="side_right" type="box" size="0.0036 0.0748 0.084" pos="0.1014 0.005 0.0934"/>
    <geom name="roof" type="box" size="0.1031 0.0537 0.0027" pos="0 -0.0162 0.1767"/>
    <geom name="back" type="box" size="0.1031 0.002 0.0872" pos="0 0.0585 0.0935"
          euler="0.2695 0 0"/>
  </body>
</scene>
