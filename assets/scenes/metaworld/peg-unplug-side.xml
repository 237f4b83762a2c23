<!-- Meta-World peg-unplug-side (docs/metaworld-definitions.md): pull the plug out of
     its socket along +x. Body "socket" (its origin on the table under the socket wall's middle)
     is drawn as tasks/metaworld/task_ranges.hpp says; its colliders are Meta-World's boxes: a wall
     0.05 m thick (x), 0.2 m wide (y) and 0.2 m tall with a square hole 0.044 x 0.044 m through it
     along x, its floor 0.109 m up. The plug (free body "plug", 0.08 kg) lies in the hole along +x:
     a plug pin inside the wall, a disc of radius 0.045 m against the wall's +x face, a box 0.07 m long
     and 0.076 m square and a knob of radius 0.04 m outside, its mass where Meta-World's is (its
     0.05 kg inner ball: the centre of mass 0.0129 m behind the origin; the moments follow from its
     parts); site "pegEnd", 0.04 m out from the
     plug's origin along +x, is the task's object. Meta-World's inside part is a ball of radius
     0.03 m in the 0.044 m hole, wedged there by MuJoCo's soft contacts; here it is a pin that fits
     the hole, a cylinder along x of radius 0.021 m through the wall's whole thickness (a ball that
     fits lets the plug tip out of the hole during the reset), and the disc stands 1 mm further out
     than Meta-World's, touching the wall instead of in it. -->
<scene name="metaworld/peg-unplug-side">
  <include file="sawyer_table.xml"/>
  <body name="socket" pos="-0.2 0.7 0">
    <geom name="socket_top" type="box" size="0.025 0.1 0.023" pos="0 0 0.176"/>
    <geom name="socket_bottom" type="box" size="0.025 0.1 0.055" pos="0 0 0.054"/>
    <geom name="socket_left" type="box" size="0.025 0.039 0.022" pos="0 -0.061 0.131"/>
    <geom name="socket_right" type="box" size="0.025 0.039 0.022" pos="0 0.061 0.131"/>
  </body>
  <body name="plug" pos="-0.156 0.7 0.131" mass="0.08" com="-0.0129 0 0" inertia="4.4e-5 1.3e-4 1.3e-4">
    <joint type="free"/>
    <geom name="plug_inner" type="cylinder" size="0.021 0.025" pos="-0.044 0 0" euler="0 1.5707963 0"/>
    <geom name="plug_disc" type="cylinder" size="0.045 0.007" pos="-0.012 0 0" euler="0 1.5707963 0"/>
    <geom name="plug_body" type="box" size="0.035 0.038 0.038" pos="0.025 0 0"/>
    <geom name="plug_knob" type="sphere" size="0.04" pos="0.06 0 0"/>
    <site name="pegEnd" pos="0.04 0 0"/>
  </body>
</scene>
