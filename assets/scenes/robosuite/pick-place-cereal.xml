<!-- Robosuite PickPlaceCereal (single-object mode; docs/robosuite.md, "Robosuite's definitions"):
     the cereal box, 0.08 x 0.04 x 0.13 m, density 150 kg/m^3. Reset re-places it in bin1, its long
     side along x, at a yaw drawn per episode; its target is a quadrant of bin2
     (tasks/robosuite/task_ranges.hpp). -->
<scene name="robosuite/pick-place-cereal">
  <include file="bins.xml"/>
  <body name="cereal" pos="0.1 -0.25 0.865" mass="0.0624">
    <joint type="free"/>
    <geom name="cereal" type="box" size="0.04 0.02 0.065" friction="0.95"/>
  </body>
</scene>
