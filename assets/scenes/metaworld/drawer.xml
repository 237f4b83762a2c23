<!-- Meta-World's drawer (docs/metaworld-definitions.md), shared by drawer-open and
     drawer-close. The cabinet (body "drawer", origin on the table under its centre) is
     0.236 m wide, 0.2 m deep, 0.168 m tall, open at the front (y = 0.8 when its centre is at
     y = 0.9). The drawer slides out along -y by up to 0.16 m (joint "drawer", range -0.16..0
     along +y). Its handle is a bar along x (radius 0.01 m, 0.12 m long) 0.11 m in front of the
     drawer front, held by two posts at x = +-0.05. Sites: "handle", the bar's middle, 0.21 m in
     front of the cabinet centre and 0.09 m above the table when closed; "front", 0.16 m in front
     of the centre at the same height when closed (between the bar and the drawer front), the
     point Meta-World's drawer-close reports. -->
<scene name="metaworld/drawer">
  <body name="drawer" pos="0 0.9 0">
    <geom name="case_left" type="box" size="0.008 0.1 0.084" pos="-0.11 0 0.084"/>
    <geom name="case_right" type="box" size="0.008 0.1 0.084" pos="0.11 0 0.084"/>
    <geom name="case_back" type="box" size="0.102 0.008 0.076" pos="0 0.092 0.076"/>
    <geom name="case_bottom" type="box" size="0.102 0.1 0.014" pos="0 0 0.014"/>
    <geom name="case_top" type="box" size="0.102 0.1 0.008" pos="0 0 0.16"/>
    <body name="drawer_link" pos="0 -0.01 0.09" mass="0.5">
      <joint name="drawer" type="slide" axis="0 1 0" range="-0.16 0" damping="2"/>
      <geom name="front" type="box" size="0.1 0.008 0.052" pos="0 -0.082 0.008"/>
      <geom name="back" type="box" size="0.1 0.008 0.052" pos="0 0.082 0.008"/>
      <geom name="left" type="box" size="0.008 0.074 0.052" pos="-0.092 0 0.008"/>
      <geom name="right" type="box" size="0.008 0.074 0.052" pos="0.092 0 0.008"/>
      <geom name="bottom" type="box" size="0.1 0.09 0.008" pos="0 0 -0.052"/>
      <geom name="post_left" type="cylinder" size="0.01 0.055" pos="-0.05 -0.145 0"
            euler="1.5707963 0 0"/>
      <geom name="post_right" type="cylinder" size="0.01 0.055" pos="0.05 -0.145 0"
            euler="1.5707963 0 0"/>
      <geom name="bar" type="cylinder" size="0.01 0.06" pos="0 -0.2 0" euler="0 1.5707963 0"/>
      <site name="handle" pos="0 -0.2 0"/>
      <site name="front" pos="0 -0.15 0"/>
    </body>
  </body>
</scene>
