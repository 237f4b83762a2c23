<!-- Robosuite Stack (docs/robosuite.md, "Robosuite's definitions"): lift's table (top z = 0.8) with
     two cubes on it, a red one of 0.04 m ("cubeA", 64 g) to be stacked on a green one of 0.05 m
     ("cubeB", 125 g), both density 1000; reset re-places both near the table's centre, apart,
     each with a random yaw (tasks/robosuite/task_ranges.hpp); the Panda on its mount at
     (-0.56, 0, 0.912). -->
<scene name="robosuite/stack">
  <robot name="panda" urdf="robots/panda.urdf" pos="-0.56 0 0.912"/>
  <body name="mount" pos="-0.56 0 0">
    <geom name="pedestal" type="box" size="0.11 0.11 0.451" pos="0 0 0.451"/>
  </body>
  <body name="floor" pos="0 0 0">
    <geom name="floor" type="box" size="10 10 0.5" pos="0 0 -0.5"/>
  </body>
  <body name="table" pos="0 0 0.8">
    <geom name="top" type="box" size="0.4 0.4 0.025" pos="0 0 -0.025"/>
    <geom name="leg" type="box" size="0.05 0.05 0.375" pos="0 0 -0.425"/>
  </body>
  <body name="cubeA" pos="0 0.05 0.82" mass="0.064">
    <joint type="free"/>
    <geom name="cubeA" type="box" size="0.02 0.02 0.02" friction="1"/>
  </body>
  <body name="cubeB" pos="0 -0.05 0.825" mass="0.125">
    <joint type="free"/>
    <geom name="cubeB" type="box" size="0.025 0.025 0.025" friction="1"/>
  </body>
</scene>
