<!-- Robosuite's square nut (docs/robosuite.md, "Robosuite's definitions"), built from the five
     boxes of robosuite's collision model: four walls round a square hole 0.0455 m across (the
     square peg is 0.032 m across: 6.75 mm of play on each side), 0.0875 m across outside and
     0.02 m thick, and a handle along +x, 0.0505 m long (x 0.02875..0.07925), 0.03175 m wide.
     15.8 g: robosuite's density of 100 kg/m^3 over the five boxes' volumes (overlaps counted
     twice, as MuJoCo does). Sites: "SquareNut_handle", robosuite's handle site in the handle's
     middle (its reach reward measures to it), and "SquareNut_grip", 0.012 m further out, where
     a top-down grip's fingers clear the walls (the programs' obj). -->
<scene name="robosuite/square_nut">
  <body name="SquareNut" pos="-0.11 0.17 0.83" euler="0 0 3.14159265" mass="0.0158">
    <joint type="free"/>
    <geom name="SquareNut_wall_back" type="box" size="0.0105 0.04375 0.01" pos="-0.03325 0 0" friction="0.95"/>
    <geom name="SquareNut_wall_left" type="box" size="0.03125 0.0105 0.01" pos="0 0.03325 0" friction="0.95"/>
    <geom name="SquareNut_wall_right" type="box" size="0.03125 0.0105 0.01" pos="0 -0.03325 0" friction="0.95"/>
    <geom name="SquareNut_wall_front" type="box" size="0.0105 0.04375 0.01" pos="0.03325 0 0" friction="0.95"/>
    <geom name="SquareNut_handle" type="box" size="0.02525 0.015875 0.01" pos="0.054 0 0" friction="0.95"/>
    <site name="SquareNut_handle" pos="0.054 0 0"/>
    <site name="SquareNut_grip" pos="0.066 0 0"/>
  </body>
</scene>
