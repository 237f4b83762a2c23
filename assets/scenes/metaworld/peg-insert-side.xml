<!-- Meta-World peg-insert-side (docs/metaworld-definitions.md): a square peg lying
     on the table and a block with a square tunnel through it at the side. The peg (body "peg",
     0.1 kg) is 0.24 m long along x with a 0.03 x 0.03 m section; lying flat, its centre is
     0.015 m above the table. Sites: "pegHead" 0.1 m along -x from the centre (the end that goes
     in), "pegEnd" 0.1 m along +x, "pegGrasp" 0.03 m along +x and 0.01 m up (the task's
     object). The block (body "box", placed per episode) is 0.192 m deep in x and 0.2 m wide in
     y, 0.2 m tall; the tunnel runs along x all through it, 0.06 m wide (y -0.03..0.03) and
     0.06 m high (z 0.1..0.16), its mouth facing +x at box + (0.096, 0, 0.13) (site "hole").
     Meta-World builds the same block in a frame turned 90 degrees about z; it is written here in
     the world's axes. -->
<scene name="metaworld/peg-insert-side">
  <include file="sawyer_table.xml"/>
  <body name="box" pos="-0.3 0.6 0">
    <geom name="box_base" type="box" size="0.096 0.09 0.05" pos="0 0 0.05"/>
    <geom name="box_left" type="box" size="0.096 0.03 0.03" pos="0 -0.06 0.13"/>
    <geom name="box_right" type="box" size="0.096 0.03 0.03" pos="0 0.06 0.13"/>
    <geom name="box_upper" type="box" size="0.096 0.09 0.015" pos="0 0 0.175"/>
    <geom name="box_top" type="box" size="0.1 0.09 0.005" pos="0 0 0.195"/>
    <geom name="box_side_left" type="box" size="0.1 0.005 0.1" pos="0 -0.095 0.1"/>
    <geom name="box_side_right" type="box" size="0.1 0.005 0.1" pos="0 0.095 0.1"/>
    <site name="hole" pos="0.096 0 0.13"/>
  </body>
  <body name="peg" pos="0 0.6 0.015" mass="0.1">
    <joint type="free"/>
    <geom name="peg" type="box" size="0.12 0.015 0.015" friction="1"/>
    <site name="pegHead" pos="-0.1 0 0"/>
    <site name="pegEnd" pos="0.1 0 0"/>
    <site name="pegGrasp" pos="0.03 0 0.01"/>
  </body>
</scene>
