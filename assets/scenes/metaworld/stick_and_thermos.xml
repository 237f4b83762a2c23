<!-- Meta-World's stick and thermos (docs/metaworld-definitions.md), shared by
     stick-push and stick-pull, which place both per episode (tasks/metaworld/task_ranges.hpp).
     The stick (free body "stick") is a box 0.1 m long along x with a 0.04 x 0.04 m section, its
     collider and its mesh alike, of 0.1 kg (Meta-World: 0.02 kg, see docs/metaworld-tasks.md); site
     "stick_end" is the middle of its +x face. The thermos (body "thermos", 3.285 kg: what
     MuJoCo's default density gives Meta-World's colliders) slides on the table on two joints
     from its rail at (0.2, 0.6, 0): "obj_slidex" along x, -0.2..0.3 (Meta-World's -0.2..0.2
     widened, see docs/metaworld-tasks.md), carried by a 1 g carriage, and "obj_slidey" along y,
     -0.2..0.2; damping 1 each; it does not turn. Its colliders, from its origin on the table
     under its axis: a foot (cylinder of radius 0.062 m up to z 0.04), the body (radius 0.06 m,
     z 0.04..0.24), the trim and the cap as cylinders of their meshes' extents (radius 0.0515 m
     to z 0.2444, then radius 0.0474 m to z 0.33), and on the -y side a loop for the stick in the
     y-z plane, 0.02 m thick in x: a post at y -0.18 (z 0.064..0.2) joined to the body by two bars
     at z 0.069 and 0.195, which leave an opening y -0.175..-0.06, z 0.074..0.19. The loop stands
     0.045 m further out than Meta-World's (its post at -0.135), for this hand's palm (see
     docs/metaworld-tasks.md). Site "insertion" is 0.04 m from the post's inner face, as
     Meta-World's, at (0, -0.135, 0.132); site "thermos_axis" the axis at the same height,
     (0, 0, 0.132); site "thermos_com" the centre of mass of Meta-World's colliders (its trim and
     cap are meshes), where Meta-World measures the thermos's start. -->
<scene name="metaworld/stick_and_thermos">
  <body name="stick" pos="-0.1 0.6 0.02" mass="0.1">
    <joint type="free"/>
    <geom name="stick" type="box" size="0.05 0.02 0.02"/>
    <site name="stick_end" pos="0.05 0 0"/>
  </body>
  <body name="thermos_rail" pos="0.2 0.6 0">
    <body name="thermos_carriage" mass="0.001">
      <joint name="obj_slidex" type="slide" axis="1 0 0" range="-0.2 0.3" damping="1"/>
      <body name="thermos" mass="3.285">
        <joint name="obj_slidey" type="slide" axis="0 1 0" range="-0.2 0.2" damping="1"/>
        <geom name="thermos_foot" type="cylinder" size="0.062 0.02" pos="0 0 0.02"/>
        <geom name="thermos_body" type="cylinder" size="0.06 0.1" pos="0 0 0.14"/>
        <geom name="thermos_trim" type="cylinder" size="0.0515 0.0022" pos="0 0 0.2422"/>
        <geom name="thermos_cap" type="cylinder" size="0.0474 0.0428" pos="0 0 0.2872"/>
        <geom name="loop_post" type="box" size="0.01 0.005 0.068" pos="0 -0.18 0.132"/>
        <geom name="loop_top" type="box" size="0.01 0.0625 0.005" pos="0 -0.1125 0.195"/>
        <geom name="loop_bottom" type="box" size="0.01 0.0625 0.005" pos="0 -0.1125 0.069"/>
        <site name="insertion" pos="0 -0.135 0.132"/>
        <site name="thermos_axis" pos="0 0 0.132"/>
        <site name="thermos_com" pos="0 -0.002 0.1438"/>
      </body>
    </body>
  </body>
</scene>
