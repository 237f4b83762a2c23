<!-- What the Robosuite nut-assembly scenes share (robosuite's PegsArena; docs/robosuite.md,
     "Robosuite's definitions"): a 0.8 x 0.8 m table whose top is z = 0.82 (robosuite's table
     offset), two pegs standing in it with their tops at z = 0.95 - peg1, a square post 0.032 m
     across at (0.23, 0.1) for the square nut, and peg2, a round post of radius 0.02 m at
     (0.23, -0.1) for the round nut - the floor, and the Panda on its mount at (-0.56, 0, 0.912)
     as in lift. Task scenes <include> this file and add their nuts (square_nut.xml,
     round_nut.xml). -->
<scene name="robosuite/pegs">
  <robot name="panda" urdf="robots/panda.urdf" pos="-0.56 0 0.912"/>
  <body name="mount" pos="-0.56 0 0">
    <geom name="pedestal" type="box" size="0.11 0.11 0.451" pos="0 0 0.451"/>
  </body>
  <body name="floor" pos="0 0 0">
    <geom name="floor" type="box" size="10 10 0.5" pos="0 0 -0.5"/>
  </body>
  <body name="table" pos="0 0 0.82">
    <geom name="top" type="box" size="0.4 0.4 0.025" pos="0 0 -0.025"/>
    <geom name="leg" type="box" size="0.05 0.05 0.3975" pos="0 0 -0.4475"/>
  </body>
  <!-- The posts are robosuite's: 0.2 m long with their centres at z = 0.85, the lower 0.07 m
       inside the table. -->
  <body name="peg1" pos="0.23 0.1 0.85">
    <geom name="peg1" type="box" size="0.016 0.016 0.1"/>
  </body>
  <body name="peg2" pos="0.23 -0.1 0.85">
    <geom name="peg2" type="cylinder" size="0.02 0.1"/>
  </body>
</scene>
