<!-- Robosuite's round nut (docs/robosuite.md, "Robosuite's definitions"), built from the nine
     boxes of robosuite's collision model: a ring of eight blocks (0.0225 m deep, 0.045 m long,
     0.02 m thick) whose inner faces, 0.0312 m from the centre, make an octagonal hole round the
     round peg (radius 0.02 m: 11.2 mm of play), every other block turned 45 degrees; and a
     handle along +x, 0.0505 m long (x 0.03475..0.08525), 0.03175 m wide, its inner end sunk in
     the ring. 19.4 g: robosuite's density of 100 kg/m^3 over the nine boxes' volumes. Sites:
     "RoundNut_handle", robosuite's handle site (0.06 m out), and "RoundNut_grip", 0.012 m
     further out, where a top-down grip's fingers clear the ring (the programs' obj). -->
<scene name="robosuite/round_nut">
  <body name="RoundNut" pos="-0.11 -0.17 0.83" euler="0 0 3.14159265" mass="0.0194">
    <joint type="free"/>
    <geom name="RoundNut_ring_px" type="box" size="0.01125 0.0225 0.01" pos="0.04245 0 0" friction="0.95"/>
    <geom name="RoundNut_ring_nx" type="box" size="0.01125 0.0225 0.01" pos="-0.04245 0 0" friction="0.95"/>
    <geom name="RoundNut_ring_py" type="box" size="0.0225 0.01125 0.01" pos="0 0.04245 0" friction="0.95"/>
    <geom name="RoundNut_ring_ny" type="box" size="0.0225 0.01125 0.01" pos="0 -0.04245 0" friction="0.95"/>
    <geom name="RoundNut_ring_pp" type="box" size="0.01125 0.0225 0.01" pos="0.03 0.03 0" euler="0 0 0.78539816" friction="0.95"/>
    <geom name="RoundNut_ring_nn" type="box" size="0.01125 0.0225 0.01" pos="-0.03 -0.03 0" euler="0 0 0.78539816" friction="0.95"/>
    <geom name="RoundNut_ring_pn" type="box" size="0.0225 0.01125 0.01" pos="0.03 -0.03 0" euler="0 0 0.78539816" friction="0.95"/>
    <geom name="RoundNut_ring_np" type="box" size="0.0225 0.01125 0.01" pos="-0.03 0.03 0" euler="0 0 0.78539816" friction="0.95"/>
    <geom name="RoundNut_handle" type="box" size="0.02525 0.015875 0.01" pos="0.06 0 0" friction="0.95"/>
    <site name="RoundNut_handle" pos="0.06 0 0"/>
    <site name="RoundNut_grip" pos="0.072 0 0"/>
  </body>
</scene>
