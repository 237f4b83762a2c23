<!-- Meta-World's faucet (docs/metaworld-definitions.md), shared by faucet-open and
     faucet-close. Body "faucet_base" (its origin on the table under the faucet's axis) is
     re-placed per episode as tasks/metaworld/task_ranges.hpp says: a foot (a disc of radius
     0.046 m, 0.018 m thick) and a stem (radius 0.017 m) up to the head. The head turns about the
     vertical axis 0.124 m up (body "faucet_handle", 0.27 kg; joint "faucet", range -1.57..1.57,
     damping 2): a drum of radius 0.032 m, 0.04 m tall, and the handle, a capsule of radius
     0.017 m along -y from 0.048 to 0.192 m off the axis (it points at the robot at 0; positive
     turns it towards +x). Sites 0.175 m out along the handle and 0.01 m below its axis, 0.015 m
     to either side: "handleStartOpen" on the -x side, "handleStartClose" on the +x side (where
     Meta-World reports the object: its sites 0.01 m lower). -->
<scene name="metaworld/faucet">
  <body name="faucet_base" pos="0 0.8 0">
    <geom name="foot" type="cylinder" size="0.046 0.009" pos="0 0 0.009"/>
    <geom name="stem" type="cylinder" size="0.017 0.044" pos="0 0 0.061"/>
    <body name="faucet_handle" pos="0 0 0.124" mass="0.27">
      <joint name="faucet" type="hinge" axis="0 0 1" range="-1.57 1.57" damping="2"/>
      <geom name="drum" type="cylinder" size="0.032 0.02" pos="0 0 0.001"/>
      <geom name="neck" type="cylinder" size="0.012 0.021" pos="0 -0.05 0.001" euler="1.5707963 0 0"/>
      <geom name="lever" type="capsule" size="0.017 0.055" pos="0 -0.12 0.001" euler="1.5707963 0 0"/>
      <site name="handleStartOpen" pos="-0.015 -0.175 -0.01"/>
      <site name="handleStartClose" pos="0.015 -0.175 -0.01"/>
    </body>
  </body>
</scene>
