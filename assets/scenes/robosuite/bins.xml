<!-- What every Robosuite pick-place scene shares (robosuite's BinsArena;
     docs/robosuite.md, "Robosuite's definitions"): two open bins whose floors are z = 0.8,
     0.39 x 0.49 m, with 0.06 m high walls: bin1 (the source) centred at (0.1, -0.25), bin2 (the
     target, four quadrants) at (0.1, 0.28); the floor; and the Panda on its mount at
     (-0.35, -0.05, 0.912) (robosuite: x -0.5, y -0.1; moved in so that the gripper, pointing
     straight down, reaches bin1's far corners and bin2's quadrant centres). Task scenes <include>
     this file and add their object. -->
<scene name="robosuite/bins">
  <robot name="panda" urdf="robots/panda.urdf" pos="-0.35 -0.05 0.912"/>
  <body name="mount" pos="-0.35 -0.05 0">
    <geom name="pedestal" type="box" size="0.11 0.11 0.451" pos="0 0 0.451"/>
  </body>
  <body name="floor" pos="0 0 0">
    <geom name="floor" type="box" size="10 10 0.5" pos="0 0 -0.5"/>
  </body>
  <body name="bin1" pos="0.1 -0.25 0.8">
    <geom name="bin1_base" type="box" size="0.195 0.245 0.4" pos="0 0 -0.4"/>
    <geom name="bin1_wall_far" type="box" size="0.005 0.245 0.03" pos="0.19 0 0.03"/>
    <geom name="bin1_wall_near" type="box" size="0.005 0.245 0.03" pos="-0.19 0 0.03"/>
    <geom name="bin1_wall_right" type="box" size="0.185 0.005 0.03" pos="0 -0.24 0.03"/>
    <geom name="bin1_wall_left" type="box" size="0.185 0.005 0.03" pos="0 0.24 0.03"/>
  </body>
  <body name="bin2" pos="0.1 0.28 0.8">
    <geom name="bin2_base" type="box" size="0.195 0.245 0.4" pos="0 0 -0.4"/>
    <geom name="bin2_wall_far" type="box" size="0.005 0.245 0.03" pos="0.19 0 0.03"/>
    <geom name="bin2_wall_near" type="box" size="0.005 0.245 0.03" pos="-0.19 0 0.03"/>
    <geom name="bin2_wall_right" type="box" size="0.185 0.005 0.03" pos="0 -0.24 0.03"/>
    <geom name="bin2_wall_left" type="box" size="0.185 0.005 0.03" pos="0 0.24 0.03"/>
  </body>
</scene>
