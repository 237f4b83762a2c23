<!-- Robosuite PickPlaceCan (single-object mode; docs/robosuite.md, "Robosuite's definitions"): the
     can, a cylinder of radius 0.03 m and height 0.1 m, density 100 kg/m^3. Reset re-places it in
     bin1 at a yaw drawn per episode; its target is a quadrant of bin2
     (tasks/robosuite/task_ranges.hpp). -->
<scene name="robosuite/pick-place-can">
  <include file="bins.xml"/>
  <body name="can" pos="0.1 -0.25 0.85" mass="0.0283">
    <joint type="free"/>
    <geom name="can" type="cylinder" size="0.03 0.05" friction="0.95"/>
  </body>
</scene>
