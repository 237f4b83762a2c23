<!-- Meta-World box-close (docs/metaworld-definitions.md): an open box and its lid.
     The lid (body "top_link", 0.2 kg) is a 0.14 x 0.14 x 0.02 m plate with a handle on top, a bar
     0.1 m long in x, 0.02 m thick in y and 0.04 m high, which the claws (closing along y) grip; the
     body's origin is the middle of the plate's top face, 0.02 m above the table when the lid lies
     flat. The box (body "box") is 0.14 x 0.14 m outside, its walls 0.01 m thick and 0.113 m high,
     so a lid resting on them has its origin at z 0.133, the goal. Meta-World's lid is a 0.23 m
     plate, but its ranges put the lid's centre only 0.15 m in front of the box's at the closest:
     lid and box 0.14 m wide keep apart. Reset re-places the box (goal x-y) and the lid. -->
<scene name="metaworld/box-close">
  <include file="sawyer_table.xml"/>
  <body name="box" pos="0 0.75 0">
    <geom name="box_floor" type="box" size="0.07 0.07 0.002" pos="0 0 0.002"/>
    <geom name="box_wall_near" type="box" size="0.07 0.005 0.0565" pos="0 -0.065 0.0565"/>
    <geom name="box_wall_far" type="box" size="0.07 0.005 0.0565" pos="0 0.065 0.0565"/>
    <geom name="box_wall_left" type="box" size="0.005 0.06 0.0565" pos="-0.065 0 0.0565"/>
    <geom name="box_wall_right" type="box" size="0.005 0.06 0.0565" pos="0.065 0 0.0565"/>
    <site name="goal" pos="0 0 0.133"/>
  </body>
  <body name="top_link" pos="0 0.525 0.02" mass="0.2">
    <joint type="free"/>
    <geom name="lid" type="box" size="0.07 0.07 0.01" pos="0 0 -0.01"/>
    <geom name="handle" type="box" size="0.05 0.01 0.02" pos="0 0 0.02"/>
    <site name="handle_grip" pos="0 0 0.02"/>
  </body>
</scene>
