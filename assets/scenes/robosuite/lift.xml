<!-- Robosuite Lift (docs/robosuite.md, "Robosuite's definitions"): a 0.8 x 0.8 m table whose top is
     z = 0.8, a red cube on it (its half size drawn per episode; reset re-places it near the table's
     centre with a random yaw: tasks/robosuite/task_ranges.hpp), and the Panda on its mount at
     (-0.56, 0, 0.912). -->
<scene name="robosuite/lift">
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
  <body name="cube" pos="0 0 0.821" mass="0.074">
    <joint type="free"/>
    <geom name="cube" type="box" size="0.021 0.021 0.021" friction="1"/>
  </body>
</scene>
