<!-- Meta-World hammer (docs/metaworld-definitions.md): a hammer lying on the table
     and a nail sticking out of a box. The hammer (0.3 kg, uniform density) is a handle, a capsule
     of radius 0.02 m along x with a 0.28 m straight part, and a head 0.16 m along +x from the
     handle's middle (the body's origin), a block 0.05 (x) x 0.08 (y) x 0.04 m: its faces
     at y +-0.04 strike. Lying flat, the origin is 0.02 m above the table. The nail box stands fixed
     at (0.24, 0.85); its front face is at y 0.81. The nail, at z 0.11, slides along +y into the box
     (joint NailSlideJoint, 0..0.1 m, dry friction 3 N, damping 5 N s/m); out, its head's face is at
     y 0.68 (site "nail_head"). -->
<scene name="metaworld/hammer">
  <include file="sawyer_table.xml"/>
  <body name="nail_box" pos="0.24 0.85 0">
    <geom name="nail_box" type="box" size="0.06 0.04 0.12" pos="0 0 0.12"/>
    <body name="nail" pos="0 -0.04 0.11" mass="0.05">
      <joint name="NailSlideJoint" type="slide" axis="0 1 0" range="0 0.1" friction="3" damping="5"/>
      <geom name="nail_rod" type="cylinder" size="0.006 0.06" pos="0 -0.06 0" euler="1.5707963 0 0"/>
      <geom name="nail_head" type="cylinder" size="0.02 0.005" pos="0 -0.125 0" euler="1.5707963 0 0"/>
      <site name="nail_head" pos="0 -0.13 0"/>
    </body>
  </body>
  <body name="hammer" pos="0 0.45 0.02" mass="0.3">
    <joint type="free"/>
    <geom name="handle" type="capsule" size="0.02 0.14" euler="0 1.5707963 0" friction="1"/>
    <geom name="head" type="box" size="0.025 0.04 0.02" pos="0.16 0 0" friction="1"/>
  </body>
</scene>
