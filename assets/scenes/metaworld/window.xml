<!-- Meta-World's horizontal sliding window (docs/metaworld-definitions.md), shared
     by window-open and window-close. Body "window" is the frame's centre, drawn per episode as
     tasks/metaworld/task_ranges.hpp says. The frame: two posts at x = +-0.216, rails along x at
     z = +-0.166 and a base 0.192 m below the centre, all 0.06 m deep. The fixed pane fills the
     +x half (its glass 0.02 m behind the frame's centre plane); the sliding pane (body
     "window_pane", 0.5 kg) fills x -0.2..0 in front of it and slides along +x, joint
     "window_slide", range 0..0.2, damping 2. Its handle is a vertical bar (radius 0.008 m,
     0.09 m long) 0.095 m in front of the frame's centre plane at pane x -0.014, held by two
     stand-offs at z = +-0.045. Sites, at the bar's height and depth: "handleOpenStart"
     0.026 m on the bar's -x side, "handleCloseStart" 0.024 m on its +x side. -->
<scene name="metaworld/window">
  <body name="window" pos="0 0.785 0.16">
    <geom name="post_left" type="box" size="0.015 0.03 0.181" pos="-0.216 0 0"/>
    <geom name="post_right" type="box" size="0.015 0.03 0.181" pos="0.216 0 0"/>
    <geom name="rail_bottom" type="box" size="0.201 0.03 0.015" pos="0 0 -0.166"/>
    <geom name="rail_top" type="box" size="0.201 0.03 0.015" pos="0 0 0.166"/>
    <geom name="base" type="box" size="0.25 0.06 0.01" pos="0 0 -0.192"/>
    <geom name="pane_fixed" type="box" size="0.1 0.008 0.15" pos="0.1 0.02 0"/>
    <body name="window_pane" pos="0 0 0" mass="0.5">
      <joint name="window_slide" type="slide" axis="1 0 0" range="0 0.2" damping="2"/>
      <geom name="pane" type="box" size="0.1 0.012 0.15" pos="-0.1 -0.013 0"/>
      <geom name="standoff_top" type="capsule" size="0.008 0.035" pos="-0.014 -0.06 0.045"
            euler="1.5707963 0 0"/>
      <geom name="standoff_bottom" type="capsule" size="0.008 0.035" pos="-0.014 -0.06 -0.045"
            euler="1.5707963 0 0"/>
      <geom name="handle" type="capsule" size="0.008 0.045" pos="-0.014 -0.095 0"/>
      <site name="handleOpenStart" pos="-0.04 -0.095 0"/>
      <site name="handleCloseStart" pos="0.01 -0.095 0"/>
    </body>
  </body>
</scene>
