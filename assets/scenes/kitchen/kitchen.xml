<!-- The Franka-Kitchen-like kitchen (docs/kitchen.md, "Franka Kitchen's definitions"): one scene
     for every kitchen task. A Panda stands on a 1.8 m pedestal at the origin facing +y (yaw 1.57),
     in front of a counter whose top is z = 1.6. The elements carry the joints of Franka Kitchen,
     with its names and ranges: burner knobs knob_Joint_1..4 (hinges -1.57..0) and their flame
     indicators {bottom,top}_{right,left}_burner (slides -0.009..0), light_switch (hinge -0.7..0)
     and its lamp light_joint (slide -0.05..0), slide_cabinet (slide along x, 0..0.44),
     left_hinge_cabinet (-1.57..0), right_hinge_cabinet (0..1.57), microwave (-2.094..0), and the
     kettle (free). The kettle starts where Franka Kitchen puts it, on the bottom-left burner; its
     goal is the top-left burner (both in tasks/kitchen/task_ranges.hpp). The microwave keeps
     Franka Kitchen's yaw of 0.3 rad. The other elements are placed (not at Franka Kitchen's
     positions) so that a gripper pointing down reaches every handle: the cabinets stand on the
     counter, not on the wall. Each door carries a pin on top of its free edge that the fingertips
     pull; knobs are dials with a fin on top; the light switch is an upright lever. Indicator slides
     are visual only (the task couples them to their knob or switch). -->
<scene name="kitchen/kitchen">
  <robot name="panda" urdf="robots/panda.urdf" pos="0 0 1.8" euler="0 0 1.57"/>
  <body name="floor" pos="0 0 -0.05">
    <geom type="box" size="3 3 0.05"/>
  </body>
  <body name="pedestal" pos="0 0 0.9">
    <geom type="cylinder" size="0.15 0.895"/>
  </body>
  <body name="counter" pos="0 0 0">
    <geom name="main" type="box" size="0.95 0.425 0.8" pos="-0.05 0.675 0.8"/>
    <geom name="wing" type="box" size="0.2 0.3 0.8" pos="0.7 -0.05 0.8"/>
  </body>

  <!-- Stove: a slab whose top (z 1.626) the kettle slides on; burners at (-0.269, 0.35),
       (-0.23, 0.75), (-0.05, 0.35), (-0.05, 0.75). -->
  <body name="stove" pos="-0.145 0.55 1.613">
    <geom name="top" type="box" size="0.205 0.3 0.013" friction="0.3"/>
  </body>
  <body name="burner_rig" pos="0 0 1.6265">
    <body name="burner_bottom_right" pos="-0.05 0.35 0" mass="0.01" inertia="1e-5 1e-5 1e-5">
      <joint name="bottom_right_burner" type="slide" axis="0 0 1" range="-0.009 0"/>
      <geom type="cylinder" size="0.06 0.0005" collide="false"/>
    </body>
    <body name="burner_bottom_left" pos="-0.269 0.35 0" mass="0.01" inertia="1e-5 1e-5 1e-5">
      <joint name="bottom_left_burner" type="slide" axis="0 0 1" range="-0.009 0"/>
      <geom type="cylinder" size="0.06 0.0005" collide="false"/>
    </body>
    <body name="burner_top_right" pos="-0.05 0.75 0" mass="0.01" inertia="1e-5 1e-5 1e-5">
      <joint name="top_right_burner" type="slide" axis="0 0 1" range="-0.009 0"/>
      <geom type="cylinder" size="0.06 0.0005" collide="false"/>
    </body>
    <body name="burner_top_left" pos="-0.23 0.75 0" mass="0.01" inertia="1e-5 1e-5 1e-5">
      <joint name="top_left_burner" type="slide" axis="0 0 1" range="-0.009 0"/>
      <geom type="cylinder" size="0.06 0.0005" collide="false"/>
    </body>
  </body>

  <!-- Kettle: a free body, origin at the centre of its base. -->
  <body name="kettle" pos="-0.269 0.35 1.626" mass="1.0">
    <joint type="free"/>
    <geom name="pot" type="cylinder" size="0.07 0.05" pos="0 0 0.05" friction="0.3"/>
    <geom name="lid" type="cylinder" size="0.04 0.01" pos="0 0 0.11" friction="0.3"/>
    <geom name="handle" type="box" size="0.012 0.05 0.008" pos="0 0 0.15" friction="0.3"/>
    <geom name="handle_front" type="box" size="0.01 0.008 0.02" pos="0 0.045 0.13"/>
    <geom name="handle_back" type="box" size="0.01 0.008 0.02" pos="0 -0.045 0.13"/>
  </body>

  <!-- Control panel on the counter, x [0.1, 0.5], y [0.26, 0.56], top z 1.64: four burner knobs
       (dials turning about +z; a fin 0.1 m long lies along x at rest; negative angles turn its
       -x end towards +y) and the light switch (a lever 8 cm tall hinged about +x at its foot;
       negative angles tip its top towards +y). Front row = "bottom" burners, back row = "top". -->
  <body name="control_panel" pos="0.3 0.41 1.62">
    <geom name="base" type="box" size="0.2 0.15 0.02"/>
    <body name="knob_bottom_left" pos="-0.12 -0.09 0.02" mass="0.1">
      <joint name="knob_Joint_2" type="hinge" axis="0 0 1" range="-1.57 0" damping="0.02" friction="0.05"/>
      <geom name="dial" type="cylinder" size="0.025 0.01" pos="0 0 0.01"/>
      <geom name="fin" type="box" size="0.05 0.008 0.015" pos="0 0 0.035"/>
      <site name="knob_bottom_left_tip" pos="-0.04 0 0.035"/>
    </body>
    <body name="knob_bottom_right" pos="0.02 -0.09 0.02" mass="0.1">
      <joint name="knob_Joint_1" type="hinge" axis="0 0 1" range="-1.57 0" damping="0.02" friction="0.05"/>
      <geom name="dial" type="cylinder" size="0.025 0.01" pos="0 0 0.01"/>
      <geom name="fin" type="box" size="0.05 0.008 0.015" pos="0 0 0.035"/>
      <site name="knob_bottom_right_tip" pos="-0.04 0 0.035"/>
    </body>
    <body name="knob_top_left" pos="-0.12 0.04 0.02" mass="0.1">
      <joint name="knob_Joint_4" type="hinge" axis="0 0 1" range="-1.57 0" damping="0.02" friction="0.05"/>
      <geom name="dial" type="cylinder" size="0.025 0.01" pos="0 0 0.01"/>
      <geom name="fin" type="box" size="0.05 0.008 0.015" pos="0 0 0.035"/>
      <site name="knob_top_left_tip" pos="-0.04 0 0.035"/>
    </body>
    <body name="knob_top_right" pos="0.02 0.04 0.02" mass="0.1">
      <joint name="knob_Joint_3" type="hinge" axis="0 0 1" range="-1.57 0" damping="0.02" friction="0.05"/>
      <geom name="dial" type="cylinder" size="0.025 0.01" pos="0 0 0.01"/>
      <geom name="fin" type="box" size="0.05 0.008 0.015" pos="0 0 0.035"/>
      <site name="knob_top_right_tip" pos="-0.04 0 0.035"/>
    </body>
    <body name="light_lever" pos="0.14 -0.01 0.02" mass="0.05">
      <joint name="light_switch" type="hinge" axis="1 0 0" range="-0.7 0" damping="0.01" friction="0.03"/>
      <geom name="lever" type="box" size="0.008 0.008 0.04" pos="0 0 0.04"/>
      <site name="light_lever_tip" pos="0 0 0.07"/>
    </body>
  </body>
  <body name="lamp_rig" pos="0.44 0.55 1.75">
    <body name="lamp" mass="0.01" inertia="1e-5 1e-5 1e-5">
      <joint name="light_joint" type="slide" axis="0 0 1" range="-0.05 0"/>
      <geom type="sphere" size="0.02" collide="false"/>
    </body>
  </body>

  <!-- Slide cabinet on the counter: carcass x [0.05, 0.55], y [0.62, 0.92], z [1.6, 1.95]; the
       door (x [0.05, 0.3] when closed) slides +x in front of it; a handle block 6 cm deep and 6 cm
       tall near the door's top-left corner. -->
  <body name="slide_cabinet_box" pos="0.3 0.77 1.775">
    <geom name="carcass" type="box" size="0.25 0.15 0.175"/>
    <body name="slide_door" pos="-0.125 -0.16 0" mass="1.0">
      <joint name="slide_cabinet" type="slide" axis="1 0 0" range="0 0.44" damping="10" friction="1"/>
      <geom name="panel" type="box" size="0.125 0.008 0.17"/>
      <geom name="handle" type="box" size="0.012 0.03 0.03" pos="-0.1 -0.038 0.055"/>
      <site name="slide_handle" pos="-0.1 -0.038 0.055"/>
    </body>
  </body>

  <!-- Hinge cabinet on the right wing, facing the robot (-x): carcass x [0.55, 0.85],
       y [-0.25, 0.25], z [1.6, 1.95] (frame yawed by -pi/2: local +x is world -y). Two doors; the
       right one (hinge at world y = -0.25) opens towards the robot for positive angles. A pin on
       each door's top, 0.2 m from the right door's hinge and 0.1 m from the left one's (the pins
       stand 0.2 m apart, so that the hand working one clears the other). -->
  <body name="hinge_cabinet_box" pos="0.55 0 1.6" euler="0 0 -1.5707963267948966">
    <geom name="carcass" type="box" size="0.25 0.15 0.175" pos="0 0.15 0.175"/>
    <body name="hinge_door_left" pos="-0.25 -0.01 0" mass="1.0">
      <joint name="left_hinge_cabinet" type="hinge" axis="0 0 1" range="-1.57 0" damping="1" friction="0.3"/>
      <geom name="panel" type="box" size="0.123 0.008 0.17" pos="0.124 0 0.175"/>
      <geom name="pin" type="capsule" size="0.01 0.02" pos="0.1 0 0.37"/>
      <site name="hinge_left_pin" pos="0.1 0 0.37"/>
    </body>
    <body name="hinge_door_right" pos="0.25 -0.01 0" mass="1.0">
      <joint name="right_hinge_cabinet" type="hinge" axis="0 0 1" range="0 1.57" damping="1" friction="0.3"/>
      <geom name="panel" type="box" size="0.123 0.008 0.17" pos="-0.124 0 0.175"/>
      <geom name="pin" type="capsule" size="0.01 0.02" pos="-0.2 0 0.37"/>
      <site name="hinge_right_pin" pos="-0.2 0 0.37"/>
    </body>
  </body>

  <!-- Microwave on the counter, yaw 0.3: carcass 0.4 wide, 0.3 deep, 0.3 tall; the door hinges
       on its left edge (local (-0.2, -0.16)) and opens towards the robot for negative angles;
       a pin on the door's top, 0.34 m from the hinge. -->
  <body name="microwave_box" pos="-0.63 0.55 1.6" euler="0 0 0.3">
    <geom name="carcass" type="box" size="0.2 0.15 0.15" pos="0 0 0.15"/>
    <body name="microwave_door" pos="-0.2 -0.16 0" mass="1.0">
      <joint name="microwave" type="hinge" axis="0 0 1" range="-2.094 0" damping="1" friction="0.3"/>
      <geom name="panel" type="box" size="0.198 0.008 0.1325" pos="0.2 0 0.1625"/>
      <geom name="pin" type="capsule" size="0.01 0.02" pos="0.34 0 0.32"/>
      <site name="microwave_pin" pos="0.34 0 0.32"/>
    </body>
  </body>
  <!-- Walls 1 m high round the 6 x 6 m floor, so that a kettle knocked off the counter stays in
       the room: on a floor without them it could roll off the edge and fall until its speed
       faulted the physics, in long kitchen/multi episodes. The last body of the scene, and 3 m
       from the robot, so nothing that stays on the floor meets them (the seven single-element
       tasks' planner episodes are bit-identical with and without them). -->
  <body name="walls" pos="0 0 0">
    <geom name="north" type="box" size="3.1 0.05 0.5" pos="0 3.05 0.5"/>
    <geom name="south" type="box" size="3.1 0.05 0.5" pos="0 -3.05 0.5"/>
    <geom name="east" type="box" size="0.05 3 0.5" pos="3.05 0 0.5"/>
    <geom name="west" type="box" size="0.05 3 0.5" pos="-3.05 0 0.5"/>
  </body>
</scene>
