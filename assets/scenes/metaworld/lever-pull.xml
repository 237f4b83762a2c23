<!-- Meta-World lever-pull (docs/metaworld-definitions.md): a lever on a stand,
     pulled up from pointing at the robot to pointing straight up. Body "lever" (its origin on the
     table under the stand) is drawn as tasks/metaworld/task_ranges.hpp says. The stand (Meta-World's
     colliders): a foot 0.1 x 0.184 m, 0.026 m thick, a post 0.082 m wide (x) and 0.166 m deep up
     to 0.25 m, and a round top, a cylinder along x of radius 0.083 m centred 0.25 m up. The lever
     (body "lever_link", 4 g) turns about an axis along x 0.12 m to the +x side of the stand and
     0.25 m up, joint "lever", range 0..1.57 rad, damping 2: at 0 it points -y, and positive turns
     it up (the opposite sense to Meta-World's joint, docs/metaworld-tasks.md says why). It is a hub
     (radius 0.038 m), an axle into the stand, a rod (radius 0.012 m) and a ball of radius 0.03 m
     at its end, 0.2 m from the axis; site "leverStart" is the ball's centre. -->
<scene name="metaworld/lever-pull">
  <include file="sawyer_table.xml"/>
  <body name="lever" pos="0 0.75 0">
    <geom name="stand_foot" type="box" size="0.05 0.092 0.013" pos="0 0 0.013"/>
    <geom name="stand_post" type="box" size="0.041 0.083 0.125" pos="0 0 0.125"/>
    <geom name="stand_top" type="cylinder" size="0.083 0.041" pos="0 0 0.25" euler="0 1.5707963 0"/>
    <body name="lever_link" pos="0.12 0 0.25" mass="0.004">
      <joint name="lever" type="hinge" axis="-1 0 0" range="0 1.57" damping="2"/>
      <geom name="hub" type="cylinder" size="0.038 0.016" euler="0 1.5707963 0"/>
      <geom name="axle" type="cylinder" size="0.016 0.046" pos="-0.025 0 0" euler="0 1.5707963 0"/>
      <geom name="rod" type="cylinder" size="0.012 0.1" pos="0 -0.091 0" euler="1.5707963 0 0"/>
      <geom name="ball" type="sphere" size="0.03" pos="0 -0.2 0"/>
      <site name="leverStart" pos="0 -0.2 0"/>
    </body>
  </body>
</scene>
