<!-- Robosuite PickPlaceBread (single-object mode; docs/robosuite.md, "Robosuite's definitions"):
     the bread, a 0.08 x 0.04 x 0.07 m loaf (box) of density 50 kg/m^3. Reset re-places it in bin1,
     its long side along x, at a yaw drawn per episode; its target is a quadrant of bin2
     (tasks/robosuite/task_ranges.hpp). -->
<scene name="robosuite/pick-place-bread">
  <include file="bins.xml"/>
  <body name="bread" pos="0.1 -0.25 0.835" mass="0.0112">
    <joint type="free"/>
    <geom name="bread" type="box" size="0.04 0.02 0.035" friction="0.95"/>
  </body>
</scene>
