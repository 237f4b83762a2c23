<!-- Robosuite PickPlaceMilk (single-object mode; docs/robosuite.md, "Robosuite's definitions"): the
     milk carton, a 0.046 x 0.046 x 0.16 m box of density 100 kg/m^3. Reset re-places it in bin1 at
     a yaw drawn per episode; its target is a quadrant of bin2 (tasks/robosuite/task_ranges.hpp).
     -->
<scene name="robosuite/pick-place-milk">
  <include file="bins.xml"/>
  <body name="milk" pos="0.1 -0.25 0.88" mass="0.0339">
    <joint type="free"/>
    <geom name="milk" type="box" size="0.023 0.023 0.08" friction="0.95"/>
  </body>
</scene>
